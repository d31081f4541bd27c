"""A lossy UDP relay on loopback: a bad network between a headset and the station, made on purpose.

The headset sends to the relay's `address` instead of the station's; the relay forwards
each datagram to the station from a socket of its own (so the station sees the relay as
its headset, and replies there) and each reply back to the headset it last heard. On the
way, both ways, a `FaultModel` drops, duplicates, delays and reorders datagrams, and
blacks the link out now and then (both ways at once, as a Wi-Fi handover does).

Reordering holds a datagram back (`reorder_delay_s`) so the ones after it overtake it;
for v1 datagrams the relay reads the header's session and sequence number and counts how
many it delivered after a newer one of the same session (`DirectionStats.late`): those
are the stale goals the station must drop. `FaultRelay` runs in a thread (`start`, a test
harness); `run_relay_process` runs one in a child process (benchmarks).
"""

from __future__ import annotations

import heapq
import itertools
import math
import random
import select
import socket
import threading
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any

from democollect.link.codec import HEADER, MAGIC, VERSION
from democollect.link.datagrams import Address

_V1_START = MAGIC + bytes([VERSION])
_RECV_SIZE = 65535


@dataclass(frozen=True)
class FaultModel:
    """What the relay does to each datagram (probabilities per datagram, times in seconds)."""

    loss: float = 0.0  # dropped
    duplicate: float = 0.0  # delivered twice (the copy `duplicate_gap_s` later)
    reorder: float = 0.0  # held back `reorder_delay_s`, so that later datagrams overtake it
    delay_s: float = 0.0  # every datagram's one-way delay ...
    jitter_s: float = 0.0  # ... plus uniform 0..jitter_s
    reorder_delay_s: float = 0.03
    duplicate_gap_s: float = 0.002
    outage_every_s: float = 0.0  # mean time between blackouts (0: none)
    outage_s: float = 0.0  # how long each blackout lasts (everything dropped, both ways)

    def __post_init__(self) -> None:
        for name in ("loss", "duplicate", "reorder"):
            p = getattr(self, name)
            if not (math.isfinite(p) and 0.0 <= p < 1.0):
                raise ValueError(f"{name} must be a probability in [0, 1), got {p}")
        for name in ("delay_s", "jitter_s", "reorder_delay_s", "duplicate_gap_s", "outage_every_s", "outage_s"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0.0):
                raise ValueError(f"{name} must be >= 0 seconds, got {v}")
        if self.outage_s > 0 and self.outage_every_s <= self.outage_s:
            raise ValueError("outage_every_s must be longer than outage_s")

    def to_dict(self) -> dict[str, float]:
        """Every field, JSON-ready."""
        return asdict(self)


@dataclass
class DirectionStats:
    """What the relay did to the datagrams going one way."""

    received: int = 0
    delivered: int = 0  # datagrams sent on (duplicates included)
    dropped: int = 0  # by `loss`
    blacked_out: int = 0  # dropped during a blackout
    duplicated: int = 0
    held_back: int = 0  # reordered
    late: int = 0  # v1 datagrams delivered after a newer one of their session (stale on arrival)
    send_errors: int = 0

    def to_dict(self) -> dict[str, int]:
        """Every counter."""
        return asdict(self)


class Blackouts:
    """When the link is blacked out: blackouts of `outage_s` at random intervals averaging `every_s`."""

    def __init__(self, every_s: float, outage_s: float, rng: random.Random, start: float) -> None:
        self.every_s, self.outage_s, self._rng = every_s, outage_s, rng
        self.count = 0
        self._manual_until = -math.inf
        self._next = start + self._gap() if outage_s > 0 else math.inf
        self._counted = -math.inf  # start of the latest random blackout counted

    def _gap(self) -> float:
        # blackouts never overlap: the wait is at least one outage long
        return self.outage_s + self._rng.expovariate(1.0 / (self.every_s - self.outage_s))

    def active(self, now: float) -> bool:
        """Whether `now` falls in a blackout."""
        if now < self._manual_until:
            return True
        while now >= self._next + self.outage_s:
            self._next += self._gap()
        if now >= self._next:
            if self._counted != self._next:
                self._counted = self._next
                self.count += 1
            return True
        return False

    def black_out(self, now: float, seconds: float) -> None:
        """A blackout from now for `seconds`, besides the random ones."""
        self._manual_until = max(self._manual_until, now + seconds)
        self.count += 1


@dataclass
class _Direction:
    model: FaultModel
    stats: DirectionStats = field(default_factory=DirectionStats)
    highest: dict[int, int] = field(default_factory=dict)  # v1 session -> highest seq delivered

    def note_delivery(self, data: bytes) -> None:
        if len(data) < HEADER.size or not data.startswith(_V1_START):
            return
        fields = HEADER.unpack_from(data)
        session, seq = fields[3], fields[4]
        top = self.highest.get(session, 0)
        if seq < top:
            self.stats.late += 1
        else:
            self.highest[session] = seq


class FaultRelay:
    """Relays datagrams between a headset and `station` through a FaultModel (see the module docstring).

    `upstream` applies to headset -> station, `downstream` to station -> headset (both
    `model` unless given). `seed` makes the faults repeatable for the same traffic.
    """

    def __init__(
        self,
        station: Address,
        model: FaultModel = FaultModel(),
        *,
        downstream: FaultModel | None = None,
        seed: int = 0,
        host: str = "127.0.0.1",
        port: int = 0,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.station = (station[0], int(station[1]))
        self._clock = clock
        self._rng = random.Random(seed)
        self._up = _Direction(model)
        self._down = _Direction(downstream if downstream is not None else model)
        self.blackouts = Blackouts(model.outage_every_s, model.outage_s, random.Random(seed + 1), clock())
        self._front = self._socket(host, port)  # the headset's side: it sends here
        self._back = self._socket(host, 0)  # the station's side: the station's "headset"
        self.headset: Address | None = None
        self._queue: list[tuple[float, int, socket.socket, bytes, Address, _Direction]] = []
        self._order = itertools.count()
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    @staticmethod
    def _socket(host: str, port: int) -> socket.socket:
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 20)
        s.setblocking(False)
        s.bind((host, port))
        return s

    # --- what a test or a benchmark uses -------------------------------------------------

    @property
    def address(self) -> Address:
        """Where the headset sends (the relay's front socket)."""
        host, port = self._front.getsockname()[:2]
        return host, port

    @property
    def station_side(self) -> Address:
        """The address the station sees its headset at (the relay's back socket)."""
        host, port = self._back.getsockname()[:2]
        return host, port

    def black_out(self, seconds: float) -> None:
        """Drop everything both ways for the next `seconds` (thread-safe)."""
        with self._lock:
            self.blackouts.black_out(self._clock(), seconds)

    def stats(self) -> dict[str, Any]:
        """{"upstream": headset -> station counters, "downstream": the other way, "blackouts": n, "faults": model}."""
        with self._lock:
            return {
                "upstream": self._up.stats.to_dict(),
                "downstream": self._down.stats.to_dict(),
                "blackouts": self.blackouts.count,
                "faults": self._up.model.to_dict(),
            }

    def start(self) -> "FaultRelay":
        """Relay in a background thread until `close`."""
        self._thread = threading.Thread(target=self.run, name="fault-relay", daemon=True)
        self._thread.start()
        return self

    def close(self) -> None:
        """Stop relaying and close both sockets."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5.0)
        self._front.close()
        self._back.close()

    def __enter__(self) -> "FaultRelay":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- the relay -----------------------------------------------------------------------

    def run(self, stop: Any = None) -> None:
        """Relay until `close` (or until `stop`, an Event, is set)."""
        stop = stop or self._stop
        sockets = [self._front, self._back]
        while not stop.is_set() and not self._stop.is_set():
            timeout = 0.05
            if self._queue:
                timeout = min(timeout, max(0.0, self._queue[0][0] - self._clock()))
            try:
                readable = select.select(sockets, [], [], timeout)[0]
            except (OSError, ValueError):
                return  # closed under us
            for sock in readable:
                self._drain(sock)
            self._release_due()

    def _drain(self, sock: socket.socket) -> None:
        while True:
            try:
                data, addr = sock.recvfrom(_RECV_SIZE)
            except BlockingIOError:
                return
            except (ConnectionRefusedError, ConnectionResetError):
                continue  # an ICMP error reported for an earlier send: skip it
            except OSError:
                return
            now = self._clock()
            with self._lock:
                if sock is self._front:
                    self.headset = (addr[0], addr[1])
                    self._admit(data, now, self._back, self.station, self._up)
                elif self.headset is not None:
                    self._admit(data, now, self._front, self.headset, self._down)

    def _admit(self, data: bytes, now: float, out: socket.socket, dest: Address, d: _Direction) -> None:
        m, st, rng = d.model, d.stats, self._rng
        st.received += 1
        if self.blackouts.active(now):
            st.blacked_out += 1
            return
        if m.loss and rng.random() < m.loss:
            st.dropped += 1
            return
        t = now + m.delay_s + (rng.uniform(0.0, m.jitter_s) if m.jitter_s else 0.0)
        if m.reorder and rng.random() < m.reorder:
            st.held_back += 1
            t += m.reorder_delay_s
        self._push(t, out, data, dest, d)
        if m.duplicate and rng.random() < m.duplicate:
            st.duplicated += 1
            self._push(t + m.duplicate_gap_s, out, data, dest, d)

    def _push(self, t: float, out: socket.socket, data: bytes, dest: Address, d: _Direction) -> None:
        heapq.heappush(self._queue, (t, next(self._order), out, data, dest, d))

    def _release_due(self) -> None:
        now = self._clock()
        with self._lock:
            while self._queue and self._queue[0][0] <= now:
                _, _, out, data, dest, d = heapq.heappop(self._queue)
                try:
                    out.sendto(data, dest)
                except OSError:
                    d.stats.send_errors += 1
                    continue
                d.stats.delivered += 1
                d.note_delivery(data)


def _relay_child(station: Address, model: FaultModel, seed: int, conn: Any, stop: Any) -> None:
    """Child process body: relay until `stop` is set; send the address first and the stats last on `conn`."""
    relay = FaultRelay(station, model, seed=seed)
    conn.send(relay.address)
    try:
        relay.run(stop)
    finally:
        conn.send(relay.stats())
        relay.close()


class RelayProcess:
    """A FaultRelay in a child process (so its timing does not share a GIL with the station)."""

    def __init__(self, station: Address, model: FaultModel, seed: int = 0) -> None:
        import multiprocessing as mp

        ctx = mp.get_context("spawn")
        self._conn, child = ctx.Pipe()
        self._stop = ctx.Event()
        self._proc = ctx.Process(target=_relay_child, args=(station, model, seed, child, self._stop),
                                 name="fault-relay", daemon=True)
        self._proc.start()
        if not self._conn.poll(30.0):
            self._proc.kill()
            raise RuntimeError("the fault relay process did not start")
        self.address: Address = tuple(self._conn.recv())  # type: ignore[assignment]
        self._stats: dict[str, Any] | None = None

    def close(self) -> dict[str, Any]:
        """Stop the relay; its stats (FaultRelay.stats)."""
        if self._stats is None:
            self._stop.set()
            self._stats = self._conn.recv() if self._conn.poll(10.0) else {}
            self._proc.join(timeout=5.0)
            if self._proc.is_alive():
                self._proc.kill()
        return self._stats

    def __enter__(self) -> "RelayProcess":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
