"""`democollect bench fuzz`: bad datagrams of both protocols at a running station, beside a real headset.

The station runs here on the wall clock over UDP, driven by a wandering simulated headset
in its own process; once that headset is live a fuzzer process (link/fuzz.py, hypothesis)
sends `count` random and mutated datagrams to the same port. Measured in the one run:

- `crashes`: exceptions out of the station's loop (each is caught here, counted, and the
  loop goes on, so one crash does not hide the next);
- `commands_from_fuzz`: goals from any sender but the headset that the safety filter
  applied (a counting tap sees every goal and decision; a frame is the headset's when it
  carries the headset's session id); `frames_from_fuzz`: frames of another sender that
  reached the core at all;
- `rate_p1_low_ratio`: the station's 1% low update rate over the fuzzing against the
  headset's own send rate over the same span, as `bench latency` measures it;
- `reasons`: the station's link counters for what it dropped over the fuzzing (malformed,
  foreign, stale, duplicate, fragments_incomplete), and `unaccounted`: datagrams it read
  that were neither delivered (`station_accepted`) nor dropped with a reason (a fragment
  still waiting for the rest of its message; `fragments_incomplete` counts messages);
- `headset_sessions`: headset sessions the station adopted (1: the headset kept the link).
"""

from __future__ import annotations

import multiprocessing as mp
import time
import traceback
from typing import Any

from democollect.bench.headset_child import HeadsetProcess
from democollect.bench.latency_bench import pairing_code, rate_comparison, recipe_with_objects
from democollect.core.station import APPLIED_OUTCOMES
from democollect.core.tap import RecordingStart, RobotSample
from democollect.geometry import Pose
from democollect.link.messages import EpisodeState, EpisodeStatus, HeadsetFrame
from democollect.safety.filter import SafetyDecision

REASONS = ("malformed", "foreign", "stale", "duplicate", "fragments_incomplete", "unauthenticated", "bad_tag", "replayed")


class SenderTap:
    """A RecordingTap that attributes every goal, decision and command to its sender (headset or not)."""

    def __init__(self, headset_session: int | None) -> None:
        self.headset_session = headset_session
        self.goals_from_fuzz = 0
        self.commands_from_fuzz = 0
        self.goals_from_headset = 0
        self._fuzz_goal = False  # the goal being decided is not the headset's

    def started(self, start: RecordingStart, t_ns: int) -> None:
        """Nothing to write."""

    def goal(self, frame: HeadsetFrame, t_ns: int) -> None:
        """A goal reached the core: whose?"""
        self._fuzz_goal = frame.session_id != self.headset_session
        if self._fuzz_goal:
            self.goals_from_fuzz += 1
        else:
            self.goals_from_headset += 1

    def decision(self, decision: SafetyDecision, t_ns: int) -> None:
        """A goal not the headset's that the filter applied is a robot command from fuzz."""
        if self._fuzz_goal and decision.outcome in APPLIED_OUTCOMES:
            self.commands_from_fuzz += 1
        self._fuzz_goal = False

    def command(self, goal_seq: int, pose: Pose, width: float, safety_state: str, sim_step: int | None, t_ns: int) -> None:
        """(Attributed by its decision.)"""
        self._fuzz_goal = False

    def hand_command(self, goal_seq: int, bends: Any, t_ns: int) -> None:
        """Not used (no hand)."""

    def tick(self, now: float, t_ns: int, robot: RobotSample, objects: list, link_counters: dict) -> None:
        """A decision after a tick is the deadman's, nobody's goal."""
        self._fuzz_goal = False

    def detections(self, detections: list, t_ns: int) -> None:
        """Not used."""

    def link_event(self, event: str, peer: str | None, detail: str, t_ns: int) -> None:
        """Not used."""

    def episode_event(self, event: str, index: int, t_ns: int) -> None:
        """Not used."""


def _fuzz_child(station: tuple[str, int], count: int, seed: int, rate_hz: float, engine: str, out: Any) -> None:
    from democollect.link.fuzz import send_fuzz

    try:
        out.put(send_fuzz(station, count, seed=seed, rate_hz=rate_hz, engine=engine))
    except Exception:  # noqa: BLE001 - said to the parent, which reports it
        out.put({"error": traceback.format_exc()})


def bench_fuzz(count: int = 100_000, seed: int = 0, rate_hz: float = 2000.0, objects: int = 4,
               protocol: str = "v1", engine: str = "random", station_options: dict[str, Any] | None = None,
               headset_options: dict[str, Any] | None = None, insecure: bool = False) -> dict[str, Any]:
    """Fuzz a running station with `count` datagrams (at most `rate_hz` a second); the figures above.

    `protocol`: what the real headset speaks ("v1", or "openvr": then the station's text
    decoder reads every datagram first). `engine`: link.fuzz.send_fuzz's. `station_options`
    go to `session.open_station` and `headset_options` to the SimulatedHeadset, so the same
    run checks a paired and an insecure station. The station pairs (its headset with it) unless
    `insecure`: then every fuzzed v1 datagram reaches the decoder and the sequence window.
    """
    if count < 1:
        raise ValueError(f"--count must be >= 1, got {count}")
    if protocol not in ("v1", "openvr"):
        raise ValueError(f"--protocol must be v1 or openvr, not {protocol!r}")
    headset_options = {"protocol": protocol, **(headset_options or {})}
    from democollect.session import open_station

    recipe = recipe_with_objects(objects)
    ctx = mp.get_context("spawn")
    crashes: list[str] = []
    station_options = {"insecure": insecure, **(station_options or {})}
    with open_station(recipe, seed=seed, host="127.0.0.1", port=0, **station_options) as station:
        headset_options = {"pairing": pairing_code(station), **headset_options}

        def step(until: float) -> None:
            try:
                station.step(until)
            except Exception:  # noqa: BLE001 - a crash of the loop: counted, and the loop goes on
                crashes.append(traceback.format_exc(limit=8))

        station.publish_episode(EpisodeStatus(state=EpisodeState.RECORDING, index=1))  # the operator acts
        port = station.transport.address[1]
        headset = HeadsetProcess(recipe, ("127.0.0.1", port), operator="wander", seed=seed, options=headset_options)
        link = station.transport.stats
        deadline = time.monotonic() + 30.0
        while link.peer_session is None and time.monotonic() < deadline:  # the headset is live before fuzzing
            step(time.monotonic() + 0.05)
        tap = SenderTap(link.peer_session)  # the headset's session as the station adopted it
        station.begin_recording(tap)
        for _ in range(45):  # half a second of the headset alone
            step(time.monotonic() + 0.011)
        before = link.copy()
        out = ctx.Queue()
        fuzzer = ctx.Process(target=_fuzz_child, args=(("127.0.0.1", port), count, seed, rate_hz, engine, out),
                             name="fuzzer", daemon=True)
        fuzzer.start()
        fuzz: dict[str, Any] | None = None
        while fuzz is None:
            step(time.monotonic() + 0.05)
            if not out.empty():
                fuzz = out.get()
            elif not fuzzer.is_alive():
                fuzz = out.get(timeout=2.0) if not out.empty() else {"error": "the fuzzer process died"}
        end = time.monotonic() + 0.5  # what is still in flight
        while time.monotonic() < end:
            step(end)
        fuzzer.join(timeout=5.0)
        station.end_recording()
        report = headset.stop()
        after = link.copy()
    if "error" in fuzz:
        raise RuntimeError(f"the fuzzer failed: {fuzz['error']}")
    t0_ns, t1_ns = fuzz["t_start_ns"], fuzz["t_end_ns"]  # the span of the sending (after making them)
    headset_frames = report.get("goals_sent", 0)
    sends = [t for t in report.get("send_times_ns", []) if t0_ns <= t <= t1_ns]
    updates = [t for t in station.stats.update_times_ns if t0_ns <= t <= t1_ns + 50_000_000]
    reasons = {k: getattr(after, k) - getattr(before, k) for k in REASONS}
    received = after.received - before.received  # the headset's and the fuzzer's
    accepted = after.accepted - before.accepted
    return {
        "datagrams": fuzz["datagrams"],
        "protocol": protocol,
        "engine": engine,
        "by_kind": fuzz["by_kind"],
        "fuzz_seconds": fuzz["seconds"],
        "crashes": len(crashes),
        "crash_tracebacks": crashes[:3],
        "commands_from_fuzz": tap.commands_from_fuzz,
        "frames_from_fuzz": tap.goals_from_fuzz,
        "headset_sessions": after.sessions,
        "station_paired": station_options["insecure"] is False,
        **rate_comparison(updates, sends),
        "headset_goals_sent": headset_frames,
        "headset_goals_applied": station.stats.goals_applied,
        "reasons": reasons,
        "station_received": received,
        "station_accepted": accepted,
        "unaccounted": received - accepted - sum(reasons.values()),
        "send_errors": fuzz["send_errors"],
    }
