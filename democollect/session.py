"""Assemble a station (rig, link, safety, loop) and run a teleop or recording session.

With `headset="sim"` a simulated headset runs in a thread of this process and talks to
the station only through UDP on loopback, as a real headset would.
"""

from __future__ import annotations

import sys
import threading
from contextlib import ExitStack, contextmanager
from pathlib import Path
from typing import Callable, Iterator

from democollect.episodes.manager import EpisodeManager, SessionConfig, SessionSummary
from democollect.link.endpoint import StationEndpoint
from democollect.recipes import Recipe
from democollect.rig import make_rig
from democollect.teleop import TeleopStation


@contextmanager
def open_station(recipe: Recipe, seed: int = 0, host: str = "0.0.0.0", port: int = 8001) -> Iterator[TeleopStation]:
    """A ready station on a bound UDP endpoint; closes everything on exit.

    The port is bound first: a port in use fails at once, before hardware is set up.
    """
    with ExitStack() as stack:
        endpoint = StationEndpoint(host=host, port=port)
        stack.callback(endpoint.close)
        rig = make_rig(recipe, seed=seed)
        stack.callback(rig.close)
        yield TeleopStation(rig, endpoint)


@contextmanager
def sim_headset_thread(recipe: Recipe, station: TeleopStation, operator: str, seed: int,
                       rate_hz: float | None = None) -> Iterator[object]:
    """Run a simulated headset against `station` in a background thread."""
    from democollect.operators.sim_headset import SimulatedHeadset

    # The headset thread shares the GIL with the loop: switch often so its frames go out on time.
    previous = sys.getswitchinterval()
    sys.setswitchinterval(0.0005)
    port = station.endpoint.address[1]
    headset = SimulatedHeadset(recipe, ("127.0.0.1", port), operator=operator, rate_hz=rate_hz, seed=seed)
    thread = threading.Thread(target=headset.run, name="sim-headset", daemon=True)
    thread.start()
    try:
        yield headset
    finally:
        headset.stop()
        thread.join(timeout=5.0)
        sys.setswitchinterval(previous)


def _session(
    recipe: Recipe,
    config: SessionConfig,
    host: str,
    port: int,
    on_event: Callable[[str], None] | None = None,
    on_status: Callable[[dict], None] | None = None,
    on_manager: Callable[[EpisodeManager], None] | None = None,
    should_stop: Callable[[], bool] | None = None,
    on_listening: Callable[[tuple[str, int]], None] | None = None,
) -> tuple[SessionSummary, dict]:
    """Run a session as `config` says (its headset: "sim" or "udp"); the summary and loop figures.

    `on_listening` is called with the bound (host, port) once the station waits for a real headset.
    """
    sim_headset = config.headset == "sim"
    if sim_headset:
        host, port = "127.0.0.1", 0  # loopback, any free port: nothing to configure
    with open_station(recipe, seed=config.seed, host=host, port=port) as station:
        if on_listening is not None and not sim_headset:
            on_listening(station.endpoint.address)
        manager = EpisodeManager(station, config, on_event=on_event, should_stop=should_stop, on_status=on_status)
        if on_manager is not None:
            on_manager(manager)
        if sim_headset:
            with sim_headset_thread(recipe, station, config.operator, config.seed) as sim:
                summary = manager.run()
                headset_report = sim.report().to_dict()
        else:
            summary = manager.run()
            headset_report = {}
        stats = station.stats
        loop = {
            "goals_received": stats.goals_received,
            "goals_applied": stats.goals_applied,
            "updates_sent": stats.updates_sent,
            "wall_hits": stats.wall_hits,
            "link": station.endpoint.stats.to_dict(),
            "headset": headset_report,
        }
    return summary, loop


def run_record(
    recipe: Recipe,
    headset: str = "udp",
    operator: str = "human",
    seed: int = 0,
    host: str = "0.0.0.0",
    port: int = 8001,
    episodes: int | None = None,
    out_dir: Path = Path("recordings"),
    time_limit_s: float | None = None,
    reset_time_s: float | None = None,
    on_event: Callable[[str], None] | None = None,
    on_status: Callable[[dict], None] | None = None,
    on_manager: Callable[[EpisodeManager], None] | None = None,
    on_listening: Callable[[tuple[str, int]], None] | None = None,
) -> SessionSummary:
    """Record episodes to MCAP files in out_dir/<task>/."""
    config = SessionConfig(
        out_dir=Path(out_dir), episodes=episodes, operator=operator, seed=seed, headset=headset,
        auto_start=headset == "sim", time_limit_s=time_limit_s, reset_time_s=reset_time_s, record=True,
    )
    summary, _loop = _session(recipe, config, host, port, on_event, on_status, on_manager, on_listening=on_listening)
    return summary


def run_teleop(
    recipe: Recipe,
    headset: str = "udp",
    operator: str = "scripted",
    seed: int = 0,
    host: str = "0.0.0.0",
    port: int = 8001,
    duration_s: float | None = None,
    episodes: int | None = None,
    on_event: Callable[[str], None] | None = None,
    on_listening: Callable[[tuple[str, int]], None] | None = None,
) -> dict:
    """Run the loop without recording; with a simulated headset, count episode successes."""
    import time

    end = None if duration_s is None else time.monotonic() + duration_s
    config = SessionConfig(
        out_dir=Path("."), episodes=episodes, operator=operator, seed=seed, headset=headset,
        auto_start=headset == "sim", record=False,
    )
    should_stop = (lambda: time.monotonic() >= end) if end is not None else None
    summary, loop = _session(recipe, config, host, port, on_event, should_stop=should_stop, on_listening=on_listening)
    kept = summary.kept
    successes = sum(1 for e in kept if e.label == "success")
    return {
        "episodes": len(kept),
        "successes": successes,
        "success_rate": successes / len(kept) if kept else 0.0,
        "results": [{"episode": e.index, "label": e.label, "duration_s": round(e.duration_s, 2), "reason": e.reason} for e in kept],
        **{k: v for k, v in loop.items()},
    }
