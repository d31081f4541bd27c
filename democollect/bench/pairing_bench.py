"""`democollect bench pairing`: what checking the pairing tag costs the station's receive path.

One run feeds the same stream of HeadsetFrame datagrams to three receivers - without
pairing, with pairing (every datagram tagged), and with pairing but every datagram untagged
(what a sender without the key gets: dropped before decoding) - in interleaved rounds, and
reports each one's best time per datagram and their ratios to the unpaired one.
"""

from __future__ import annotations

import time
from typing import Any

from democollect.geometry import Pose
from democollect.link.codec import TYPE_HEADSET_FRAME, encode_datagrams
from democollect.link.messages import HeadsetFrame
from democollect.link.pairing import Pairing
from democollect.link.receiver import Receiver
from democollect.link.stats import LinkStats


def _datagrams(n: int, pairing: Pairing | None) -> list[bytes]:
    out = []
    for seq in range(1, n + 1):
        f = HeadsetFrame(goal_pose=Pose([0.5, 0.0, 0.3]), gripper_width=0.04, known_keys=["block_1", "target_1"])
        f.session_id, f.seq, f.sent_ns = 7, seq, seq
        (d,) = encode_datagrams(f)
        out.append(d if pairing is None else pairing.seal(d))
    return out


def bench_pairing(datagrams: int = 20000, rounds: int = 3) -> dict[str, Any]:
    """us per datagram (best of `rounds`) for plain, paired and unkeyed streams, and their ratios."""
    if datagrams < 1 or rounds < 1:
        raise ValueError("datagrams and rounds must be >= 1")
    t = time.perf_counter()
    pairing = Pairing.new()
    derive_s = time.perf_counter() - t
    streams = {"plain": (None, _datagrams(datagrams, None)), "paired": (pairing, _datagrams(datagrams, pairing)),
               "unkeyed": (pairing, _datagrams(datagrams, None))}
    best: dict[str, float] = {}
    for _ in range(rounds):
        for name, (p, stream) in streams.items():
            stats = LinkStats()
            r = Receiver(TYPE_HEADSET_FRAME, stats, pairing=p)
            start = time.perf_counter()
            for d in stream:
                r.feed(d, 0.0)
            us = (time.perf_counter() - start) / datagrams * 1e6
            best[name] = min(best.get(name, us), us)
            expected = 0 if name == "unkeyed" else datagrams
            if stats.accepted != expected:
                raise RuntimeError(f"{name}: {stats.accepted} of {datagrams} datagrams accepted, expected {expected}")
    return {
        "datagrams": datagrams,
        "rounds": rounds,
        "us_per_datagram_plain": best["plain"],
        "us_per_datagram_paired": best["paired"],
        "us_per_datagram_unkeyed": best["unkeyed"],
        "paired_over_plain": best["paired"] / best["plain"],
        "unkeyed_over_plain": best["unkeyed"] / best["plain"],
        "key_derivation_s": derive_s,
    }
