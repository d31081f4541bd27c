"""Bad input for the station's port, from hypothesis: noise, and valid datagrams of both protocols mutated.

`fuzz_datagrams()` is a hypothesis strategy of datagrams (bytes) a hostile or broken
sender might put on the station's port:

- noise: random bytes, and random bytes behind each protocol's first bytes ("DC" 0x01,
  "_inventory"), so they get past the sniffing and into each decoder;
- valid datagrams, as a headset would send them: link v1 HeadsetFrames (whole, and as
  fragments of a frame cut small), StationUpdates (the wrong direction), and the reference
  app's text frames (controller and hand-tracking forms), unchanged or mutated;
- mutations: bit flips, bytes and 4-byte words set to edge values (0, -1, NaN, infinity,
  huge), truncation, insertion, deletion, duplicated runs, splices of two datagrams; on
  the v1 header, each field set to an edge value; on the text, lines dropped, repeated or
  swapped and numbers replaced by words that are not numbers.

Every datagram is a sender of its own (its own v1 session), so none of them belongs to a
paired or live headset. The choices come from hypothesis (`fuzz_datagrams`, a strategy:
generated, and shrunk when a test fails) or, for the benchmark's 100 000, from a seeded
PRNG running the same operators (`random_datagrams`: hypothesis's engine spends about
10 ms on each of these, the PRNG 0.06 ms). Needs hypothesis (the `dev` extra).
`bench/fuzz_bench.py` sends them at a running station over UDP; the tests send fewer.
"""

from __future__ import annotations

import math
import random
import struct
from collections.abc import Iterator, Sequence
from typing import Any, Protocol

import numpy as np
from hypothesis import strategies as st

from democollect.geometry import Pose
from democollect.link.codec import HEADER, HEADER_SIZE, encode_datagrams
from democollect.link.messages import Buttons, GoalFeedback, HeadsetFrame, ObjectUpdate, StationUpdate
from democollect.link.text_codec import MAX_DATAGRAM, AppFrame, encode_headset_text

_F32 = struct.Struct("<f")
_I32 = struct.Struct("<i")
EDGE_WORDS = [_F32.pack(x) for x in (math.nan, math.inf, -math.inf, 3.4e38, -3.4e38, 1e-45, 0.0, -1.0, 1e6)] + [
    _I32.pack(x) for x in (0, -1, 1, 2**31 - 1, -(2**31), 65535, 65536)]
EDGE_BYTES = [0, 1, 0x7F, 0x80, 0xFE, 0xFF]
# v1 header fields: (struct index, edge values); see codec.HEADER
HEADER_FIELDS = {
    1: [0, 2, 255],  # version
    2: [0, 1, 2, 3, 255],  # type
    3: [0, 1, 2**32 - 1],  # session
    4: [0, 1, 2, 2**31, 2**32 - 1],  # seq
    5: [0, -1, 2**63 - 1, -(2**63)],  # sent_ns
    6: [0, 1, 2, 1023, 65535],  # fragment index
    7: [0, 1, 2, 1024, 1025, 65535],  # fragment count
    8: [0, 1, 1199, 1200, 65535],  # payload length
    9: [0, 1, 65535],  # flags
}
HEADER_FIELD_INDICES = sorted(HEADER_FIELDS)
TEXT_WORDS = ["nan", "inf", "-inf", "1e309", "-1e309", "", "0x1f", "1,2", "(", ")", "\t", "\n", "é", "\x00", "_hand",
              "_inventory", "9" * 400, "-0", "1e-400"]


def _frame(rng: np.random.Generator, keys: int = 0) -> HeadsetFrame:
    goal = Pose(np.array([0.5, 0.0, 0.35]) + rng.normal(0, 0.05, 3), np.array([1.0, 0.0, 0.0, 0.0]))
    buttons = Buttons()
    for name in ("start_stop", "pause", "success", "failure", "discard")[: int(rng.integers(0, 3))]:
        buttons = buttons.press(name)
    frame = HeadsetFrame(goal_pose=goal, gripper_width=float(rng.uniform(0, 0.08)), controller_pose=goal, buttons=buttons,
                         known_keys=[f"block_{i}" for i in range(keys)], unknown_keys=["block_x"] if keys else [],
                         finger_bends=rng.uniform(0, 1, 5) if rng.random() < 0.3 else None)
    frame.session_id, frame.seq, frame.sent_ns = int(rng.integers(1, 2**32)), int(rng.integers(1, 1000)), 1
    return frame


def seed_datagrams(seed: int = 0) -> list[bytes]:
    """Valid datagrams of both protocols, as a headset (or a station) would send them."""
    rng = np.random.default_rng(seed)
    out: list[bytes] = []
    for i in range(12):
        out += encode_datagrams(_frame(rng, keys=i % 3))
    for _ in range(3):  # a frame cut into fragments
        out += encode_datagrams(_frame(rng, keys=40), max_payload=200)
    update = StationUpdate(hand_pose=Pose(np.array([0.5, 0.0, 0.3])), gripper_width=0.04, goal=GoalFeedback(),
                           objects=[ObjectUpdate(f"block_{i}", Pose(np.array([0.5, 0.1 * i, 0.02]))) for i in range(3)])
    update.session_id, update.seq, update.sent_ns = 7, 1, 1
    out += encode_datagrams(update)
    for i in range(8):
        goal = Pose(np.array([0.5, 0.0, 0.3]) + rng.normal(0, 0.05, 3))
        app = AppFrame(goal, [f"block_{j}" for j in range(i % 3)], ["block_9"] if i % 2 else [])
        if i % 3 == 2:
            app.finger_angles = rng.uniform(0.5, 3.0, 5)
        elif i % 3 == 1:
            app.half_width = float(rng.uniform(0, 0.04))
        out.append(encode_headset_text(app))
    return out


class Choices(Protocol):
    """Where a fuzzer's choices come from: hypothesis's draws (`HypothesisChoices`) or a seeded PRNG (`RandomChoices`)."""

    def integer(self, lo: int, hi: int) -> int:
        """An integer in lo..hi."""

    def pick(self, options: Sequence[Any]) -> Any:
        """One of `options`."""

    def blob(self, lo: int, hi: int) -> bytes:
        """Random bytes, lo..hi of them."""


class HypothesisChoices:
    """Choices drawn by hypothesis (inside an `st.composite`): generated and shrunk by its engine."""

    def __init__(self, draw: st.DrawFn) -> None:
        self._draw = draw

    def integer(self, lo: int, hi: int) -> int:
        """st.integers."""
        return self._draw(st.integers(lo, hi))

    def pick(self, options: Sequence[Any]) -> Any:
        """st.sampled_from."""
        return self._draw(st.sampled_from(options))

    def blob(self, lo: int, hi: int) -> bytes:
        """st.binary."""
        return self._draw(st.binary(min_size=lo, max_size=hi))


class RandomChoices:
    """Choices from a seeded random.Random: the same operators as hypothesis's, a hundred times faster
    (hypothesis spends some 10 ms on each of these datagrams; a run of 100 000 needs them fast)."""

    def __init__(self, seed: int) -> None:
        self._rng = random.Random(seed)

    def integer(self, lo: int, hi: int) -> int:
        """Uniform in lo..hi."""
        return self._rng.randint(lo, hi)

    def pick(self, options: Sequence[Any]) -> Any:
        """Uniform among `options`."""
        return options[self._rng.randrange(len(options))]

    def blob(self, lo: int, hi: int) -> bytes:
        """Uniform length, uniform bytes."""
        return self._rng.randbytes(self._rng.randint(lo, hi))


def mutate(data: bytearray, seeds: Sequence[bytes], c: Choices) -> bytearray:
    """One mutation of `data` (in place; also returned)."""
    n = len(data)
    op = c.integer(0, 9)
    at = c.integer(0, max(n - 1, 0))
    if op == 0 and n:  # flip a bit
        data[at] ^= 1 << c.integer(0, 7)
    elif op == 1 and n:  # an edge byte
        data[at] = c.pick(EDGE_BYTES)
    elif op == 2 and n >= 4:  # an edge word (float32 or int32)
        at = min(at, n - 4)
        data[at:at + 4] = c.pick(EDGE_WORDS)
    elif op == 3:  # truncate
        del data[at:]
    elif op == 4:  # insert bytes
        data[at:at] = c.blob(1, 64)
    elif op == 5 and n:  # delete a run
        del data[at:at + c.integer(1, 64)]
    elif op == 6 and n:  # repeat a run
        run = data[at:at + c.integer(1, 64)]
        data[at:at] = run * c.integer(1, 8)
    elif op == 7:  # splice with another datagram
        other = c.pick(seeds)
        data[at:] = other[c.integer(0, max(len(other) - 1, 0)):]
    elif op == 8 and n >= HEADER_SIZE and data[:2] == b"DC":  # a v1 header field to an edge value
        fields = list(HEADER.unpack_from(bytes(data)))
        index = c.pick(HEADER_FIELD_INDICES)
        fields[index] = c.pick(HEADER_FIELDS[index])
        data[:HEADER_SIZE] = HEADER.pack(*fields)
    elif op == 9 and data[:10] == b"_inventory":  # the text protocol's lines and numbers
        data[:] = mutate_text(bytes(data), c)
    else:  # append noise
        data += c.blob(1, 32)
    return data


def mutate_text(text: bytes, c: Choices) -> bytes:
    """One line-level mutation of a text-protocol message."""
    lines = text.split(b"\n")
    op = c.integer(0, 3)
    i = c.integer(0, len(lines) - 1)
    if op == 0:
        del lines[i]
    elif op == 1:
        lines.insert(i, lines[i])
    elif op == 2:
        j = c.integer(0, len(lines) - 1)
        lines[i], lines[j] = lines[j], lines[i]
    else:  # a number (or any token) replaced by something that is not one
        tokens = lines[i].replace(b"\t", b" \t ").replace(b",", b" , ").split(b" ")
        tokens[c.integer(0, len(tokens) - 1)] = c.pick(TEXT_WORDS).encode("utf-8")
        lines[i] = b"".join(tokens)
    return b"\n".join(lines)


def one_datagram(seeds: Sequence[bytes], c: Choices) -> bytes:
    """Noise (3 times in 8) or a valid datagram with 0..4 mutations."""
    kind = c.integer(0, 7)
    if kind == 0:
        return c.blob(0, 1500)
    if kind == 1:
        return b"DC\x01" + c.blob(0, 400)  # past the sniffing, into the v1 decoder
    if kind == 2:
        return b"_inventory" + c.blob(0, 400)  # ... and into the text decoder
    data = bytearray(c.pick(seeds))
    for _ in range(c.integer(0, 4)):  # 0: the valid datagram as it is
        data = mutate(data, seeds, c)
    return bytes(data[:MAX_DATAGRAM])


def fuzz_datagrams(seed: int = 0) -> st.SearchStrategy[bytes]:
    """The hypothesis strategy of fuzz datagrams (see the module docstring)."""
    seeds = seed_datagrams(seed)
    return st.composite(lambda draw: one_datagram(seeds, HypothesisChoices(draw)))()


def random_datagrams(seed: int = 0) -> Iterator[bytes]:
    """The same datagrams from a seeded PRNG, endlessly (the benchmark's bulk)."""
    seeds, c = seed_datagrams(seed), RandomChoices(seed)
    while True:
        yield one_datagram(seeds, c)


def kind_of(datagram: bytes) -> str:
    """Which protocol a datagram starts like: "v1", "openvr" or "other"."""
    if datagram.startswith(b"DC\x01"):
        return "v1"
    if datagram.startswith(b"_inventory"):
        return "openvr"
    return "other"


def make_fuzz(count: int, seed: int = 0, engine: str = "random") -> list[bytes]:
    """`count` fuzz datagrams: drawn by hypothesis's engine (`fuzz_datagrams`; its generate phase only,
    nothing fails an example) or, with engine "random", by the same operators on a seeded PRNG."""
    if engine == "random":
        source = random_datagrams(seed)
        return [next(source) for _ in range(count)]
    if engine != "hypothesis":
        raise ValueError(f"engine must be random or hypothesis, not {engine!r}")
    from hypothesis import HealthCheck, Phase, given, settings
    from hypothesis import seed as hypothesis_seed

    out: list[bytes] = []

    def keep(datagram: bytes) -> None:
        if len(out) < count:
            out.append(datagram)

    round_ = 0
    while len(out) < count:  # hypothesis may end a run early when it has seen enough of a space
        run = settings(max_examples=count, database=None, deadline=None, phases=[Phase.generate],
                       suppress_health_check=list(HealthCheck))(hypothesis_seed(seed + round_)(given(fuzz_datagrams(seed))(keep)))
        run()
        round_ += 1
    return out


def send_fuzz(station: tuple[str, int], count: int, seed: int = 0, rate_hz: float = 2000.0,
              sources: int = 4, engine: str = "random") -> dict[str, Any]:
    """Make `count` fuzz datagrams (`make_fuzz`), then send them to `station` over UDP at most
    `rate_hz` a second from `sources` sockets of their own; {"datagrams", "by_kind", "engine",
    "seconds", "send_errors", "t_start_ns", "t_end_ns"} (monotonic ns of the first and last send).
    """
    import socket
    import time

    datagrams = make_fuzz(count, seed, engine)
    socks = []
    for _ in range(max(1, sources)):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.bind(("127.0.0.1", 0))
        socks.append(s)
    by_kind = {"v1": 0, "openvr": 0, "other": 0}
    errors = 0
    start_ns = time.monotonic_ns()
    try:
        for i, datagram in enumerate(datagrams):
            try:
                socks[i % len(socks)].sendto(datagram, station)
            except OSError:
                errors += 1  # e.g. a datagram larger than the socket's send buffer
            by_kind[kind_of(datagram)] += 1
            ahead = (i + 1) / rate_hz - (time.monotonic_ns() - start_ns) / 1e9
            if ahead > 0.002:
                time.sleep(ahead)
    finally:
        for s in socks:
            s.close()
    end_ns = time.monotonic_ns()
    return {"datagrams": len(datagrams), "by_kind": by_kind, "engine": engine, "seconds": (end_ns - start_ns) / 1e9,
            "send_errors": errors, "t_start_ns": start_ns, "t_end_ns": end_ns}
