"""Run a teleop, recording or sim session: a station (stations.py) under the episode manager.

Every session runs the one station core (core/station.py) under the episode manager;
what differs is its clock and its transport:

- `record` / `teleop`: wall clock, UDP. With `headset="sim"` a simulated headset runs in
  a thread of this process and talks to the station only through UDP on loopback, as a
  real headset would. With `headset="web"` the link is the browser headset's secure
  WebSocket (democollect/web), the page served on the same port.
- `sim` (`run_sim`): sim clock, the link over an in-process pipe, the simulated headset
  driven by the clock: the same loop, as fast as the machine allows, deterministic.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager, nullcontext
from pathlib import Path
from typing import TYPE_CHECKING, Callable, ContextManager

from democollect.core.realtime import realtime_priority
from democollect.core.station import StationCore
from democollect.link.endpoint import STATION_PORT
from democollect.link.messages import EpisodeStatus
from democollect.link.pairing import Pairing
from democollect.recipes import Recipe
from democollect.streams import RecordSink
from democollect.session.manager import EpisodeManager, SessionConfig, SessionSummary
from democollect.session.stations import open_sim_station, open_station, sim_headset_thread

if TYPE_CHECKING:
    from democollect.web.station import WebHeadsetAccess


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
    protocol: str = "auto",
    objects: str = "truth",
    insecure: bool = False,
    on_pairing: Callable[[Pairing, tuple[str, int]], None] | None = None,
    web_port: int | None = None,
    on_web: Callable[[WebHeadsetAccess], None] | None = None,
) -> tuple[SessionSummary, dict]:
    """Run a session as `config` says (its headset: "sim", "udp" or "web"); the summary and loop figures.

    `on_listening` is called with the bound (host, port) once the station waits for a real
    headset, and `on_pairing` with the link's pairing (its code to show) and that address.
    `protocol` is what the station hears ("auto", "v1", "openvr"); a simulated
    headset speaks openvr when it is "openvr", else v1 (paired as a real one). Which
    protocol a headset speaks is told to `on_event` when it is first heard; who may drive
    (docs/security.md) at start. `insecure`: no pairing, openvr not bound to one address.
    `web_port`, `on_web`: a web headset's page (`headset="web"`): its port, and what to tell of
    its URLs, pairing code and certificate.
    """
    sim_headset = config.headset == "sim"
    if sim_headset:
        host, port = "127.0.0.1", 0  # loopback, any free port: nothing to configure
    with open_station(recipe, seed=config.seed, host=host, port=port, protocol=protocol, on_notice=on_event,
                      objects=objects, insecure=insecure, headset=config.headset, web_port=web_port) as station:
        link = station.transport
        if config.headset == "web":
            if on_web is not None:
                on_web(link.access)  # type: ignore[attr-defined]
        else:
            if on_event is not None:
                for line in link.security_lines():
                    on_event(line)
            if on_listening is not None and not sim_headset:
                on_listening(link.address)
            if on_pairing is not None and not sim_headset and link.pairing is not None and protocol != "openvr":
                on_pairing(link.pairing, link.address)
        manager = EpisodeManager(station, config, on_event=on_event, should_stop=should_stop, on_status=on_status)
        if on_manager is not None:
            on_manager(manager)
        if sim_headset:
            headset_protocol = "openvr" if protocol == "openvr" else "v1"
            with sim_headset_thread(recipe, station, config.operator, config.seed, protocol=headset_protocol,
                                    terminal=ManagerTerminal(manager)) as sim:
                with _loop_priority(config, on_event):
                    summary = manager.run()
                headset_report = sim.report().to_dict()
        else:
            with _loop_priority(config, on_event):
                summary = manager.run()
            headset_report = {}
        loop = _loop_figures(station, headset_report)
    return summary, loop


def _loop_priority(config: SessionConfig, on_event: Callable[[str], None] | None) -> ContextManager:
    """Real-time priority for this (the loop's) thread when the config asks; threads started later stay normal."""
    if not config.realtime:
        return nullcontext()

    @contextmanager
    def raised() -> Iterator[None]:
        with realtime_priority() as granted:
            if on_event is not None:
                on_event(f"loop thread at {granted}")
            yield

    return raised()


class ManagerTerminal:
    """The terminal as a simulated operator uses it: the episode the status view shows, and
    the control keys (for a headset protocol with neither buttons nor episode status)."""

    def __init__(self, manager: EpisodeManager) -> None:
        self.manager = manager

    def episode(self) -> EpisodeStatus:
        """The manager's episode state and index (as the status view shows them)."""
        m = self.manager
        return EpisodeStatus(state=m.state, index=m.index, count=m.config.episodes or 0)

    def press(self, command: str) -> None:
        """A key press: the same as the terminal's."""
        self.manager.submit(command)


def _loop_figures(station: StationCore, headset_report: dict) -> dict:
    stats = station.stats
    return {
        "goals_received": stats.goals_received,
        "goals_applied": stats.goals_applied,
        "updates_sent": stats.updates_sent,
        "wall_hits": stats.wall_hits,
        "objects_source": station.rig.objects_source,  # truth or vision (what `--objects auto` chose)
        "link": station.transport.stats.to_dict(),
        "headset": headset_report,
        **({"web": station.transport.counters()} if hasattr(station.transport, "access") else {}),
    }


def run_record(
    recipe: Recipe,
    headset: str = "udp",
    operator: str = "human",
    seed: int = 0,
    host: str = "0.0.0.0",
    port: int = STATION_PORT,
    episodes: int | None = None,
    out_dir: Path = Path("recordings"),
    time_limit_s: float | None = None,
    reset_time_s: float | None = None,
    on_event: Callable[[str], None] | None = None,
    on_status: Callable[[dict], None] | None = None,
    on_manager: Callable[[EpisodeManager], None] | None = None,
    on_listening: Callable[[tuple[str, int]], None] | None = None,
    protocol: str = "auto",
    objects: str = "truth",
    live: RecordSink | None = None,
    realtime: bool = False,
    insecure: bool = False,
    on_pairing: Callable[[Pairing, tuple[str, int]], None] | None = None,
    web_port: int | None = None,
    on_web: Callable[[WebHeadsetAccess], None] | None = None,
) -> SessionSummary:
    """Record episodes to MCAP files in out_dir/<task>/.

    `protocol`: what the headset speaks; `objects`: "truth" or "vision" (sim); `live`: also serve every
    recorded message there; `realtime`: the loop thread at real-time priority; `insecure`: no pairing
    (docs/security.md); `on_pairing`: shows the pairing code to the person with the headset.
    `web_port`, `on_web`: the web headset's port and what to tell of its page (`headset="web"`).
    """
    config = SessionConfig(
        out_dir=Path(out_dir), episodes=episodes, operator=operator, seed=seed, headset=headset,
        auto_start=headset == "sim", time_limit_s=time_limit_s, reset_time_s=reset_time_s, record=True, live=live,
        realtime=realtime,
    )
    summary, _loop = _session(recipe, config, host, port, on_event, on_status, on_manager, on_listening=on_listening,
                              protocol=protocol, objects=objects, insecure=insecure, on_pairing=on_pairing,
                              web_port=web_port, on_web=on_web)
    return summary


def run_teleop(
    recipe: Recipe,
    headset: str = "udp",
    operator: str = "scripted",
    seed: int = 0,
    host: str = "0.0.0.0",
    port: int = STATION_PORT,
    duration_s: float | None = None,
    episodes: int | None = None,
    on_event: Callable[[str], None] | None = None,
    on_listening: Callable[[tuple[str, int]], None] | None = None,
    protocol: str = "auto",
    objects: str = "truth",
    realtime: bool = False,
    insecure: bool = False,
    on_pairing: Callable[[Pairing, tuple[str, int]], None] | None = None,
    web_port: int | None = None,
    on_web: Callable[[WebHeadsetAccess], None] | None = None,
) -> dict:
    """Run the loop without recording; with a simulated headset, count episode successes.

    `insecure` and `on_pairing` as for `run_record`."""
    import time

    end = None if duration_s is None else time.monotonic() + duration_s
    config = SessionConfig(
        out_dir=Path("."), episodes=episodes, operator=operator, seed=seed, headset=headset,
        auto_start=headset == "sim", record=False, realtime=realtime,
    )
    should_stop = (lambda: time.monotonic() >= end) if end is not None else None
    summary, loop = _session(recipe, config, host, port, on_event, should_stop=should_stop, on_listening=on_listening,
                             protocol=protocol, objects=objects, insecure=insecure, on_pairing=on_pairing,
                             web_port=web_port, on_web=on_web)
    kept = summary.kept
    successes = sum(1 for e in kept if e.label == "success")
    return {
        "episodes": len(kept),
        "successes": successes,
        "success_rate": successes / len(kept) if kept else 0.0,
        "results": [{"episode": e.index, "label": e.label, "duration_s": round(e.duration_s, 2), "reason": e.reason} for e in kept],
        "interrupted": summary.interrupted,
        **{k: v for k, v in loop.items()},
    }


def sim_run_config(episodes: int | None, seed: int, operator: str = "scripted", out_dir: Path | None = None,
                   time_limit_s: float | None = None) -> SessionConfig:
    """A session on the sim clock: the simulated headset starts each episode, no reset wait
    (no person needs one), recorded to `out_dir` when given."""
    return SessionConfig(out_dir=Path(out_dir or "."), episodes=episodes, operator=operator, seed=seed, headset="sim",
                         auto_start=True, reset_time_s=0.0, time_limit_s=time_limit_s, record=out_dir is not None)


def run_sim(
    recipe: Recipe,
    operator: str = "scripted",
    episodes: int = 20,
    seed: int = 0,
    rate_hz: float | None = None,
    on_event: Callable[[str], None] | None = None,
    out_dir: Path | None = None,
    time_limit_s: float | None = None,
    protocol: str = "v1",
    objects: str = "truth",
) -> dict:
    """Run `episodes` operator episodes (layouts seed, seed+1, ...) on the sim clock.

    The same core, safety filter, link and episode manager as `record`, on an in-process
    link: as fast as the machine allows, and deterministic. With `out_dir` each episode is
    recorded to out_dir/<task>/ as `record` would (log times are sim time from a fixed
    epoch; the recipe's cameras are rendered). Returns {"task", "operator", "rate_hz",
    "episodes", "successes", "success_rate", "results": [per episode, with "path" when
    recorded], "sim_s", "wall_s", ...}. `protocol`: what the simulated headset speaks (v1, openvr).
    """
    import time

    if episodes < 1:
        raise ValueError(f"episodes must be >= 1, got {episodes}")
    rate = float(rate_hz if rate_hz is not None else recipe.rates.headset_hz)
    if rate <= 0:
        raise ValueError(f"rate_hz must be > 0, got {rate}")
    record = out_dir is not None
    config = sim_run_config(episodes, seed, operator, out_dir, time_limit_s)
    started = time.perf_counter()
    with open_sim_station(recipe, seed=seed, operator=operator, rate_hz=rate, cameras=record,
                          protocol=protocol, objects=objects) as (station, headset):
        manager = EpisodeManager(station, config, on_event=on_event)
        headset.terminal = ManagerTerminal(manager)  # an openvr headset works the episode from the terminal
        summary = manager.run()
        sim_s = station.clock.now()
        loop = _loop_figures(station, headset.report().to_dict())
    results = [
        {
            "episode": e.index,  # the file's number (1, 2, ...), as `record` counts
            "seed": e.seed,
            "success": e.label == "success",
            "operator_done": e.reason.startswith("stopped by the operator"),
            "duration_s": round(e.duration_s, 3),
            "conditions": e.success_details,
            **({"path": str(e.path)} if e.path is not None else {}),
        }
        for e in summary.kept
    ]
    successes = sum(r["success"] for r in results)
    return {
        "task": recipe.name,
        "operator": operator,
        "rate_hz": rate,
        "episodes": len(results),
        "successes": successes,
        "success_rate": successes / len(results) if results else 0.0,
        "results": results,
        "sim_s": round(sim_s, 3),
        "wall_s": round(time.perf_counter() - started, 3),
        **loop,
    }
