"""`democollect bench latency`: the station against a simulated headset over loopback.

The headset runs in its own process (as a real one is its own device); the station runs
here with a sim rig tracking N objects. Every figure the machine's own stalls can move is
reported beside the same figure for the headset's sending in the same run: the station
answers each goal at once, so its update intervals can only be as steady as the goals it
is sent.
"""

from __future__ import annotations

import multiprocessing as mp
import time
from contextlib import ExitStack, contextmanager
from typing import Any, Iterator

import numpy as np

from democollect.core.realtime import realtime_priority
from democollect.link.messages import EpisodeState, EpisodeStatus
from democollect.recipes import Recipe, load_recipe, parse_recipe


GRID_SPACING = 0.068  # m between block centres: two footprint radii plus the layout's clearance


def recipe_with_objects(n: int, base: str = "pick_place") -> Recipe:
    """The base recipe with n tagged 4 cm blocks on a grid inside the walls, no targets, no cameras."""
    data = load_recipe(base).model_dump(mode="json", exclude={"source"})
    box = data["workspace"]["box"]
    margin = 0.03  # keeps each block's footprint inside the walls
    xs = np.arange(box["min"][0] + margin, box["max"][0] - margin + 1e-9, GRID_SPACING)
    ys = np.arange(box["min"][1] + margin, box["max"][1] - margin + 1e-9, GRID_SPACING)
    capacity = xs.size * ys.size
    if not 1 <= n <= capacity:
        raise ValueError(f"--objects must be within 1..{capacity}: that many 4 cm blocks fit apart on the table")
    cells = [(x, y) for x in xs for y in ys][:n]
    objects = [
        {
            "key": f"block_{i}", "size": [0.04, 0.04, 0.04], "color": [0.2 + 0.6 * (i % 3) / 2, 0.3, 0.8, 1.0],
            "apriltag_id": i, "pose": {"position": [float(x), float(y), 0.02]},
        }
        for i, (x, y) in enumerate(cells)
    ]
    data.update(name=f"objects_{n}", objects=objects, targets=[], cameras=[], success=[])
    return parse_recipe(data, source=f"<{n} objects>")


def pairing_code(station: Any) -> str | None:
    """The code a headset process pairs with (None: the station's link is insecure)."""
    pairing = getattr(station.transport, "pairing", None)
    return None if pairing is None else pairing.code


def headset_process(recipe_yaml: str, station_port: int, rate_hz: float, duration_s: float, flood: bool, out: Any,
                    code: str | None = None) -> None:
    """Child process body: a wandering simulated headset, paired by `code`; puts its report on `out`."""
    from democollect.operators.sim_headset import SimulatedHeadset
    from democollect.recipes import recipe_from_yaml

    recipe = recipe_from_yaml(recipe_yaml, "<bench>")
    headset = SimulatedHeadset(recipe, ("127.0.0.1", station_port), operator="wander", rate_hz=rate_hz, flood=flood,
                               pairing=code)
    report = headset.run(duration_s=duration_s)
    out.put({
        "goals_sent": report.goals_sent,
        "send_times_ns": report.send_times_ns,
        "rtts_ns": report.rtts_ns,
        "updates_received": report.updates_received,
    })


def rate_figures(times_ns: list[int] | np.ndarray) -> tuple[float, float]:
    """(mean rate, 1% low = 1 / 99th-percentile interval) of event times."""
    t = np.asarray(times_ns, dtype=np.int64)
    if t.size < 3:
        return 0.0, 0.0
    gaps = np.diff(t) / 1e9
    return float((t.size - 1) / ((t[-1] - t[0]) / 1e9)), float(1.0 / np.percentile(gaps, 99))


def rate_comparison(station_ns: list[int] | np.ndarray, headset_ns: list[int] | np.ndarray) -> dict[str, float]:
    """The station's update rate beside the headset's send rate in the same run: means, 1% lows, their ratios."""
    rate_mean, rate_low = rate_figures(station_ns)
    h_mean, h_low = rate_figures(headset_ns)
    return {
        "rate_hz_mean": rate_mean,
        "rate_hz_p1_low": rate_low,
        "headset_rate_hz_mean": h_mean,
        "headset_rate_hz_p1_low": h_low,
        "rate_mean_ratio": rate_mean / h_mean if h_mean else 0.0,
        "rate_p1_low_ratio": rate_low / h_low if h_low else 0.0,
    }


def _pct_ms(values_ns, q: float) -> float | None:
    v = np.asarray(values_ns, dtype=float)
    return float(np.percentile(v, q) / 1e6) if v.size else None


# A static 640x480 camera this far behind and above the blocks' centre decodes their tags.
VISION_CAMERA_OFFSET = (0.25, 0.0, 0.4)


VISION_WARMUP_TIMEOUT_S = 180.0


def with_vision_camera(recipe: Recipe) -> Recipe:
    """The recipe with one static camera looking down at its blocks from the front, as its only camera."""
    centre = np.mean([o.pose.position for o in recipe.objects], axis=0)
    data = recipe.model_dump(mode="json", exclude={"source"})
    data["cameras"] = [{"name": "static", "kind": "sim", "width": 640, "height": 480, "fov_deg": 60, "fps": 10,
                        "position": (centre + VISION_CAMERA_OFFSET).tolist(), "look_at": centre.tolist()}]
    return parse_recipe(data, source=f"<{recipe.name} + static camera>")


@contextmanager
def _vision_station(recipe: Recipe, port: int) -> Iterator[Any]:
    """A wall-clock UDP station whose objects come from the tag tracker on rendered images.

    Assembled here rather than by `session.open_station(objects="vision")`: the bench needs no recording cameras.
    """
    from democollect.core.clock import WallClock
    from democollect.core.station import StationCore
    from democollect.link.endpoint import StationEndpoint
    from democollect.rig import make_rig
    from democollect.session.stations import station_pairing

    with ExitStack() as stack:
        endpoint = StationEndpoint(host="127.0.0.1", port=port, pairing=station_pairing(insecure=False))
        stack.callback(endpoint.close)
        rig = make_rig(recipe, seed=0, cameras=False, objects="vision")
        stack.callback(rig.close)
        yield StationCore(rig, endpoint, WallClock())


def _busy(stop: Any) -> None:
    """Child process body: spin until told to stop (machine load, as a camera driver or encoder makes)."""
    x = 0
    while not stop.is_set():
        for _ in range(100_000):
            x += 1


@contextmanager
def _load(n: int) -> Iterator[None]:
    """n busy processes for the duration of the block."""
    ctx = mp.get_context("spawn")
    stop = ctx.Event()
    procs = [ctx.Process(target=_busy, args=(stop,), name=f"bench-load-{i}", daemon=True) for i in range(n)]
    for p in procs:
        p.start()
    try:
        yield
    finally:
        stop.set()
        for p in procs:
            p.join(timeout=5.0)
            if p.is_alive():
                p.kill()


def bench_latency(objects: int = 4, rate_hz: float = 90.0, duration_s: float = 20.0, flood: bool = False,
                  objects_source: str = "truth", load: int = 0, realtime: bool = False) -> dict[str, Any]:
    """Run the station against a headset process; the figures of issue 3.

    `objects_source` "vision": the objects come from the tag tracker on a static camera's
    rendered images (detection in its own process), not from the simulator. `load`: that
    many busy processes run beside the station and the headset for the whole run.
    `realtime`: the station's loop thread runs at real-time priority (core/realtime.py).
    """
    if load < 0:
        raise ValueError(f"--load must be >= 0, got {load}")
    with ExitStack() as stack:
        stack.enter_context(_load(load))
        granted = stack.enter_context(realtime_priority()) if realtime else None
        out = _bench_latency(objects, rate_hz, duration_s, flood, objects_source)
    out.update(load_processes=load, realtime=granted)
    return out


def _wait_until_tracked(station: Any, objects: int, timeout_s: float = VISION_WARMUP_TIMEOUT_S) -> None:
    """Run the station until the tag tracker has entered every block, before the measured run.

    The figures are of the steady state: on a loaded machine the first detections can take
    many seconds (each render and detection waits for a core), which is not the loop's latency.
    """
    counts = station.rig.tracker.tracker.counts
    deadline = time.monotonic() + timeout_s
    while counts.enters < objects:
        if time.monotonic() > deadline:
            raise RuntimeError(f"the tag tracker entered {counts.enters} of {objects} blocks in {timeout_s:.0f} s: "
                               "the vision camera sees too little (or the machine is far too loaded)")
        station.step(time.monotonic() + 0.05)


def _bench_latency(objects: int, rate_hz: float, duration_s: float, flood: bool, objects_source: str) -> dict[str, Any]:
    from democollect.session import open_station

    recipe = recipe_with_objects(objects)
    if objects_source == "vision":
        recipe = with_vision_camera(recipe)
        opened = _vision_station(recipe, port=0)
    elif objects_source == "truth":
        opened = open_station(recipe, seed=0, host="127.0.0.1", port=0)
    else:
        raise ValueError(f"objects source must be truth or vision, not {objects_source!r}")
    ctx = mp.get_context("spawn")
    results = ctx.Queue()
    with opened as station:
        if objects_source == "vision":
            _wait_until_tracked(station, objects)
        station.publish_episode(EpisodeStatus(state=EpisodeState.RECORDING, index=1))  # the headset's operator acts
        port = station.transport.address[1]
        proc = ctx.Process(target=headset_process, args=(recipe.to_yaml(), port, rate_hz, duration_s, flood, results,
                                                         pairing_code(station)), daemon=True)
        proc.start()
        report = None
        deadline = time.monotonic() + duration_s + 60.0
        while time.monotonic() < deadline:
            station.step(time.monotonic() + 0.05)
            if not proc.is_alive() or not results.empty():
                try:
                    report = results.get(timeout=0.5)
                except Exception:  # noqa: BLE001 - queue.Empty: the child may still be flushing
                    if not proc.is_alive():
                        break
                    continue
                break
        proc.join(timeout=5.0)
        if report is None:
            raise RuntimeError("the simulated headset process gave no report")
        # Drain what is still in flight so every datagram sent is accounted for.
        for _ in range(5):
            station.step(time.monotonic() + 0.01)
        st = station.stats
        send_times = report["send_times_ns"]
        window = (send_times[0], send_times[-1]) if send_times else (0, 0)
        updates = [t for t in st.update_times_ns if window[0] <= t <= window[1] + 50_000_000]
        goals_sent = report["goals_sent"]
        link = station.transport.stats
        out: dict[str, Any] = {
            "objects": objects,
            "objects_source": objects_source,
            "objects_tracked_at_end": sum(1 for s in station.rig.tracker.update(time.monotonic())
                                          if s.key.startswith("block_")),
            "rate_hz_target": rate_hz,
            "duration_s": duration_s,
            "goals_sent": goals_sent,
            "goals_received": st.goals_received,
            "goals_applied": st.goals_applied,
            "goals_applied_ratio": st.goals_applied / goals_sent if goals_sent else 0.0,
            **rate_comparison(updates, send_times),
            "goal_to_command_ms_p50": _pct_ms(st.goal_to_command_ns, 50),
            "goal_to_command_ms_p99": _pct_ms(st.goal_to_command_ns, 99),
            "rtt_ms_p50": _pct_ms(report["rtts_ns"], 50),
            "rtt_ms_p99": _pct_ms(report["rtts_ns"], 99),
            "lost": max(0, goals_sent - link.accepted),
            "stale": link.stale,
            "duplicate": link.duplicate,
            "malformed": link.malformed,
        }
        if objects_source == "vision":
            counts = station.rig.tracker.tracker.counts
            out.update(detections=counts.detections, object_enters=counts.enters, object_leaves=counts.leaves,
                       detector_skipped=station.rig.tracker.process.skipped)
        if flood:
            span = (window[1] - window[0]) / 1e9 if send_times else 0.0
            out["flood_updates_per_s"] = len(updates) / span if span else 0.0
        return out
