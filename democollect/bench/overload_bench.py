"""`democollect bench overload`: the reference paper's overload test, through the real link.

The paper added a random block four times a second (random colour, location, velocity
and angular velocity), let the blocks move, and counted objects until the system failed:
240 on average, 219 at worst, when one text datagram per update overflowed. Here the
station runs on the wall clock and a UDP link (v1 or the reference app's text protocol),
its objects a kinematic scene (bench/kinematic_scene.py) that grows at `spawn_rate`
blocks a second; the simulated headset runs in its own process, as a real one is its own
device, and notes how stale its scene is. At each count of `MILESTONES` (and at `--max`)
spawning pauses for `hold_s` and the figures of that count are taken in the second part
of the hold: the station's update rate beside the headset's own frame rate in the same
span, the share of objects each update refreshed, the bytes a second sent, the age of the
headset's object states (all, and the 10 nearest the hand) and the share of goals sent
that the station applied. An exception anywhere, a send error or a datagram the headset
cannot read is an error; the run stops at the first exception.
"""

from __future__ import annotations

import multiprocessing as mp
import threading
import time
from contextlib import nullcontext
from pathlib import Path
from dataclasses import dataclass
from typing import Any

import numpy as np

from democollect.bench.kinematic_scene import KinematicScene
from democollect.bench.latency_bench import pairing_code, rate_figures, recipe_with_objects
from democollect.core.realtime import realtime_priority
from democollect.episodes.mcap_tap import McapTap
from democollect.episodes.recorder import Recorder
from democollect.link.messages import EpisodeState, EpisodeStatus

MILESTONES = (10, 30, 100, 240, 300, 1000, 3000, 10000)
SETTLE_S = 0.5  # of each hold, before measuring: the updates catch up with the last spawns
AGES_EVERY_S = 0.25  # how often the headset notes its scene's ages
IN_FLIGHT_S = 0.2  # goals sent this close to a window's end may still be on their way


def headset_process(recipe_yaml: str, station_port: int, rate_hz: float, protocol: str, stop: Any, out: Any,
                    realtime: bool = False, code: str | None = None) -> None:
    """Child process body: a wandering simulated headset until `stop` is set; puts its report on `out`.
    `realtime`: its thread runs at real-time priority (a headset is a device of its own); `code`:
    the station's pairing code (v1)."""
    from democollect.operators.sim_headset import SimulatedHeadset
    from democollect.recipes import recipe_from_yaml

    recipe = recipe_from_yaml(recipe_yaml, "<bench>")
    headset = SimulatedHeadset(recipe, ("127.0.0.1", station_port), operator="wander", rate_hz=rate_hz,
                               protocol=protocol, ages_every_s=AGES_EVERY_S, pairing=code)
    threading.Thread(target=lambda: (stop.wait(), headset.stop()), daemon=True).start()
    with realtime_priority() if realtime else nullcontext():
        report = headset.run()
    out.put({
        "send_times_ns": report.send_times_ns,
        "sent_seqs": report.sent_seqs,
        "ages": [(t, a.objects, a.p50_ms, a.p99_ms, a.near_hand_ms) for t, a in report.ages],
        "stats": report.stats,
    })


class _AppliedGoals:
    """A recording tap that notes the seq of every goal the safety filter applied and counts the
    control ticks, and hands every event on to `inner` (the recording's McapTap, if any)."""

    def __init__(self, inner: Any = None) -> None:
        from democollect.core.station import APPLIED_OUTCOMES

        self._applied_outcomes = APPLIED_OUTCOMES
        self.seqs: set[int] = set()
        self.ticks = 0
        self.inner = inner

    def decision(self, decision: Any, t_ns: int) -> None:
        if decision.outcome in self._applied_outcomes:
            self.seqs.add(decision.seq)
        if self.inner is not None:
            self.inner.decision(decision, t_ns)

    def tick(self, *a: Any) -> None:
        self.ticks += 1
        if self.inner is not None:
            self.inner.tick(*a)

    def __getattr__(self, name: str) -> Any:  # started, goal, command, ...: the recording's, or nothing
        inner = self.__dict__.get("inner")
        return getattr(inner, name) if inner is not None else (lambda *a: None)


@dataclass
class _Snapshot:
    """The station's counters at one instant."""

    t: float
    bytes_out: int
    records: int
    objects: int
    ticks: int  # control ticks so far
    writer_cpu_s: float | None  # CPU time of the recording's writer thread so far (None: not recording)

    @classmethod
    def take(cls, station: Any, ticks: int, recorder: Recorder | None = None) -> "_Snapshot":
        totals = station.sync.totals
        return cls(time.monotonic(), station.transport.stats.bytes_out, totals.records, totals.objects, ticks,
                   recorder.writer_cpu_s if recorder is not None else None)


def _milestones(max_objects: int) -> list[int]:
    return sorted({m for m in MILESTONES if m < max_objects} | {max_objects})


def milestones_time_s(max_objects: int, spawn_rate: float, hold_s: float) -> float:
    """About how long a run takes: the spawning plus the holds."""
    return max_objects / spawn_rate + len(_milestones(max_objects)) * hold_s


def bench_overload(protocol: str = "v1", max_objects: int = 10_000, spawn_rate: float = 4.0, rate_hz: float = 90.0,
                   bandwidth_bits: float | None = None, hold_s: float = 3.0, seed: int = 0,
                   realtime: bool = False, record_dir: str | Path | None = None) -> dict[str, Any]:
    """Grow the scene to `max_objects` at `spawn_rate` blocks/s against a headset process; the figures per count.

    `realtime`: the station's loop and the headset run at real-time priority (core/realtime.py), so
    that other work on the machine does not stall them. `record_dir`: record the run (a real
    McapTap and Recorder, every object's /objects/state each control tick) into a file there."""
    with realtime_priority() if realtime else nullcontext() as granted:
        out = _bench_overload(protocol, max_objects, spawn_rate, rate_hz, bandwidth_bits, hold_s, seed, realtime,
                              record_dir)
    out["realtime"] = granted
    return out


def _bench_overload(protocol: str, max_objects: int, spawn_rate: float, rate_hz: float, bandwidth_bits: float | None,
                    hold_s: float, seed: int, realtime: bool, record_dir: str | Path | None) -> dict[str, Any]:
    from democollect.session import open_station

    if protocol not in ("v1", "openvr"):
        raise ValueError(f"--protocol must be v1 or openvr, not {protocol!r}")
    if max_objects < 1 or spawn_rate <= 0 or rate_hz <= 0 or hold_s <= SETTLE_S:
        raise ValueError(f"--max must be >= 1, --spawn-rate and --rate > 0, the hold > {SETTLE_S} s")
    recipe = recipe_with_objects(1)
    box = recipe.workspace.box
    ctx = mp.get_context("spawn")
    results, stop = ctx.Queue(), ctx.Event()
    counts: list[dict[str, Any]] = []
    windows: list[tuple[int, _Snapshot, _Snapshot]] = []
    errors, error = 0, None
    t0 = time.monotonic()
    with open_station(recipe, seed=seed, host="127.0.0.1", port=0, protocol=protocol,
                      bandwidth_bits=bandwidth_bits) as station:
        scene = KinematicScene(np.asarray(box.min) + 0.02, np.asarray(box.max) - 0.02, seed=seed)
        station.rig.tracker = scene
        station.sync.descriptors = scene.descriptors  # shared: every spawned block is described
        recorder = Recorder(Path(record_dir) / time.strftime(f"overload_{protocol}_{max_objects}_%Y%m%d_%H%M%S.mcap"),
                            {"task": recipe.name}) if record_dir else None
        applied = _AppliedGoals(McapTap(recorder, recipe, descriptors=scene.descriptors) if recorder is not None else None)
        station.begin_recording(applied)  # type: ignore[arg-type]
        station.publish_episode(EpisodeStatus(state=EpisodeState.RECORDING, index=1))
        port = station.transport.address[1]
        proc = ctx.Process(target=headset_process, args=(recipe.to_yaml(), port, rate_hz, protocol, stop, results, realtime,
                                                          pairing_code(station)),
                           daemon=True)
        proc.start()
        report = None
        try:
            while station.peer is None and proc.is_alive() and time.monotonic() - t0 < 60.0:
                station.step(time.monotonic() + 0.05)
            if station.peer is None:
                raise RuntimeError("the simulated headset was never heard")
            for target in _milestones(max_objects):
                phase_t, phase_n = time.monotonic(), len(scene)
                while len(scene) < target:  # grow at the spawn rate
                    due = phase_n + int((time.monotonic() - phase_t) * spawn_rate) + 1
                    if due > len(scene):
                        scene.spawn(min(due, target) - len(scene))
                    station.step(time.monotonic() + 0.005)
                    if not proc.is_alive():
                        raise RuntimeError("the simulated headset process died")
                hold_end = time.monotonic() + hold_s
                settle_end = hold_end - hold_s + SETTLE_S
                while time.monotonic() < settle_end:
                    station.step(settle_end)
                first = _Snapshot.take(station, applied.ticks, recorder)
                while time.monotonic() < hold_end:
                    station.step(hold_end)
                windows.append((target, first, _Snapshot.take(station, applied.ticks, recorder)))
        except Exception as e:  # noqa: BLE001 - the test counts any failure and reports it
            errors += 1
            error = f"{type(e).__name__}: {e}"
        finally:
            stop.set()
            deadline = time.monotonic() + 30.0
            while time.monotonic() < deadline:
                station.step(time.monotonic() + 0.02)  # keep answering while the headset winds down
                if not results.empty():
                    report = results.get()
                    break
                if not proc.is_alive() and results.empty():
                    break
            proc.join(timeout=5.0)
        station.end_recording()
        recording = _recording_figures(recorder.close({"label": "bench"}), applied.ticks, windows) if recorder else None
        st = station.stats
        link = station.transport.stats
        update_times = np.asarray(st.update_times_ns, dtype=np.int64)
    if report is None:
        raise RuntimeError(f"the simulated headset process gave no report{f' ({error})' if error else ''}")
    errors += link.send_errors + report["stats"].get("send_errors", 0) + report["stats"].get("malformed", 0)
    send_times = np.asarray(report["send_times_ns"], dtype=np.int64)
    sent_seqs = np.asarray(report["sent_seqs"], dtype=np.int64)
    ages = report["ages"]
    for target, a, b in windows:
        counts.append(_count_figures(target, a, b, update_times, send_times, sent_seqs, applied.seqs, ages))
    reached = max((c["objects"] for c in counts), default=0)
    at_max = counts[-1] if counts and counts[-1]["objects"] == max_objects else None
    at_240 = next((c for c in counts if c["objects"] == 240), None)
    goals_sent = int(sent_seqs.size)
    out: dict[str, Any] = {
        "protocol": protocol,
        "max_objects": max_objects,
        "spawn_rate": spawn_rate,
        "rate_hz_target": rate_hz,
        "bandwidth_bits": bandwidth_bits,
        "hold_s": hold_s,
        "max_objects_reached": reached,
        "errors": errors,
        "error": error,
        "rate_p1_low_ratio_at_240": at_240["rate_p1_low_ratio"] if at_240 else None,
        "rate_hz_mean_at_max": at_max["rate_hz_mean"] if at_max else None,
        "bytes_per_s_at_max": at_max["bytes_per_s"] if at_max else None,
        "pose_age_ms_p99_near_hand_at_max": at_max["pose_age_ms_p99_near_hand"] if at_max else None,
        "pose_age_ms_p99_all_at_max": at_max["pose_age_ms_p99"] if at_max else None,
        "goals_applied_ratio_at_max": at_max["goals_applied_ratio"] if at_max else None,
        "control_ticks_per_s_at_max": at_max["control_ticks_per_s"] if at_max else None,
        "goals_applied_ratio": len(applied.seqs & set(sent_seqs.tolist())) / goals_sent if goals_sent else 0.0,
        "bytes_per_s_highest": max((c["bytes_per_s"] for c in counts), default=0.0),
        "send_errors": link.send_errors,
        "headset_send_errors": report["stats"].get("send_errors", 0),
        "headset_malformed": report["stats"].get("malformed", 0),
        "duration_s": time.monotonic() - t0,
        "counts": counts,
    }
    if recording is not None:
        out["recording"] = recording
        out["recorder_capacity_ticks_per_s_at_max"] = at_max.get("recorder_capacity_ticks_per_s") if at_max else None
        errors += int(recording["dropped"] > 0 or recording["failed"])
        out["errors"] = errors
    if bandwidth_bits:
        out["under_cap_at_every_count"] = all(c["bytes_per_s"] * 8 <= bandwidth_bits for c in counts)
    return out


def _recording_figures(summary: Any, ticks: int, windows: list) -> dict[str, Any]:
    """What the recording of the run kept: every control tick's /objects/state, or how many it lost."""
    from democollect.episodes.channels import OBJECT_STATES

    span_s = (summary.last_log_time_ns - summary.first_log_time_ns) / 1e9 if summary.first_log_time_ns else 0.0
    return {
        "path": str(summary.path),
        "control_ticks": ticks,
        "objects_state_written": summary.topics.get(OBJECT_STATES, 0),
        "written": summary.written,
        "dropped": summary.dropped,
        "failed": summary.failed,
        "bytes": summary.bytes,
        "mb_per_s": summary.bytes / 1e6 / span_s if span_s else 0.0,
    }


def _count_figures(target: int, a: _Snapshot, b: _Snapshot, update_times: np.ndarray, send_times: np.ndarray,
                   sent_seqs: np.ndarray, applied: set[int], ages: list) -> dict[str, Any]:
    """The figures of one count, over the span between snapshots `a` and `b`."""
    lo, hi = int(a.t * 1e9), int(b.t * 1e9)
    ups = update_times[(update_times >= lo) & (update_times <= hi)]
    mine = (send_times >= lo) & (send_times <= hi)
    rate_mean, rate_low = rate_figures(ups)
    h_mean, h_low = rate_figures(send_times[mine])
    sent = sent_seqs[mine & (send_times <= hi - int(IN_FLIGHT_S * 1e9))]
    window = [x for x in ages if lo <= x[0] <= hi]
    near = [v for x in window for v in x[4]]
    dt = max(b.t - a.t, 1e-9)
    offered = b.objects - a.objects
    ticks = b.ticks - a.ticks
    recorder: dict[str, Any] = {}
    if a.writer_cpu_s is not None and b.writer_cpu_s is not None:
        cpu = b.writer_cpu_s - a.writer_cpu_s
        # the writer's CPU per control tick it wrote: how many ticks a second one core could write
        recorder = {"recorder_cpu_share": cpu / dt, "recorder_capacity_ticks_per_s": ticks / cpu if cpu > 0 else None}
    return {
        "objects": target,
        "rate_hz_mean": rate_mean,
        "control_ticks_per_s": ticks / dt,
        "rate_hz_p1_low": rate_low,
        "headset_rate_hz_mean": h_mean,
        "headset_rate_hz_p1_low": h_low,
        "rate_mean_ratio": rate_mean / h_mean if h_mean else 0.0,
        "rate_p1_low_ratio": rate_low / h_low if h_low else 0.0,
        "refreshed_share": (b.records - a.records) / offered if offered else 0.0,
        "bytes_per_s": (b.bytes_out - a.bytes_out) / dt,
        "headset_objects": window[-1][1] if window else 0,
        "pose_age_ms_p50": float(np.median([x[2] for x in window])) if window else None,
        "pose_age_ms_p99": float(np.percentile([x[3] for x in window], 99)) if window else None,
        "pose_age_ms_p99_near_hand": float(np.percentile(near, 99)) if near else None,
        "goals_applied_ratio": sum(1 for s in sent.tolist() if s in applied) / sent.size if sent.size else 0.0,
        **recorder,
    }
