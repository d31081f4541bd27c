"""`democollect bench faults`: scripted episodes recorded through a lossy network, then each file checked.

The station runs here on the wall clock (as `record` does, objects from the simulator and
the recipe's cameras left out), the simulated headset with the scripted operator in a
process of its own, and between them a fault relay in a third
(link/fault_relay.py): loss, reordering, duplicates, delay and blackouts, both ways. Each
recorded episode is then read back and checked (episodes/link_check.py): no stale goal
applied, no command step above the safety limits, no command while the link was held,
the file complete.
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any

from democollect.bench.headset_child import HeadsetProcess
from democollect.bench.latency_bench import pairing_code
from democollect.episodes.link_check import check_link_faults
from democollect.link.fault_relay import FaultModel, RelayProcess
from democollect.recipes import Recipe, load_recipe, parse_recipe


def bench_faults(model: FaultModel, episodes: int = 10, task: str | Recipe = "stack_blocks", seed: int = 0,
                 out_dir: Path | None = None, time_limit_s: float | None = None,
                 station_options: dict[str, Any] | None = None,
                 headset_options: dict[str, Any] | None = None) -> dict[str, Any]:
    """Record `episodes` scripted episodes of `task` through a relay with `model`; the figures and each file's check.

    `out_dir`: keep the recordings there (default: a temporary folder, removed after).
    `station_options` go to `session.open_station`, `headset_options` to the SimulatedHeadset
    (e.g. a pairing), so a paired and an insecure station run the same bench.
    """
    if episodes < 1:
        raise ValueError(f"--episodes must be >= 1, got {episodes}")
    recipe = _without_cameras(load_recipe(task) if isinstance(task, str) else task)
    if out_dir is None:
        with tempfile.TemporaryDirectory(prefix="democollect-faults-") as tmp:
            return _run(model, episodes, recipe, seed, Path(tmp), time_limit_s, station_options, headset_options)
    return _run(model, episodes, recipe, seed, Path(out_dir), time_limit_s, station_options, headset_options)


def _without_cameras(recipe: Recipe) -> Recipe:
    """The recipe without its cameras: the bench is about the link, and rendering costs a core's third."""
    data = recipe.model_dump(mode="json", exclude={"source"})
    data["cameras"] = []
    return parse_recipe(data, source=f"<{recipe.name} without cameras>")


def _run(model: FaultModel, episodes: int, recipe: Recipe, seed: int, out_dir: Path, time_limit_s: float | None,
         station_options: dict[str, Any] | None, headset_options: dict[str, Any] | None) -> dict[str, Any]:
    from democollect.session import open_station
    from democollect.session.manager import EpisodeManager, SessionConfig

    with open_station(recipe, seed=seed, host="127.0.0.1", port=0, **(station_options or {})) as station:
        headset_options = {"pairing": pairing_code(station), **(headset_options or {})}  # None: insecure
        port = station.transport.address[1]
        relay = RelayProcess(("127.0.0.1", port), model, seed=seed)
        headset = HeadsetProcess(recipe, relay.address, operator="scripted", seed=seed, options=headset_options)
        config = SessionConfig(out_dir=out_dir, episodes=episodes, operator="scripted", seed=seed, headset="sim",
                               auto_start=True, time_limit_s=time_limit_s, record=True)
        try:
            summary = EpisodeManager(station, config).run()
        finally:
            headset_report = headset.stop()
            relay_stats = relay.close()
        link = station.transport.stats.to_dict()
    checks = [check_link_faults(e.path, recipe.safety) for e in summary.episodes if e.path is not None]
    kept = summary.kept
    successes = sum(1 for e in kept if e.label == "success")
    return {
        "task": recipe.name,
        "faults": model.to_dict(),
        "episodes": len(kept),
        "successes": successes,
        "success_rate": successes / len(kept) if kept else 0.0,
        "files": len(checks),
        "files_complete": sum(c.complete for c in checks),
        "stale_goals_applied": sum(c.stale_goals_applied for c in checks),
        "stale_goals_recorded": sum(c.stale_goals_recorded for c in checks),
        "steps_over_limit": sum(c.steps_over_limit for c in checks),
        "max_step_ratio": max((c.max_step_ratio for c in checks), default=0.0),
        "max_speed_ratio": max((c.max_speed_ratio for c in checks), default=0.0),
        "max_step_m": max((c.max_step_m for c in checks), default=0.0),
        "holds": sum(c.holds for c in checks),
        "resumes": sum(c.resumes for c in checks),
        "moved_while_held": sum(c.moved_while_held for c in checks),
        "longest_gap_s": max((c.longest_gap_s for c in checks), default=0.0),
        "station_dropped_stale": link["stale"],
        "station_dropped_duplicate": link["duplicate"],
        "station_dropped_malformed": link["malformed"],
        "relay_late_upstream": relay_stats.get("upstream", {}).get("late", 0),
        "relay": relay_stats,
        "link": link,
        "headset": {k: v for k, v in headset_report.items() if k not in ("send_times_ns", "rtts_ns")},
        "results": [{"episode": e.index, "label": str(e.label), "duration_s": round(e.duration_s, 2), "reason": e.reason}
                    for e in summary.episodes],
        "checks": [c.to_dict() for c in checks],
    }
