"""How fast the sim runs: physics steps per second with the arm under control, headless.

The arm is driven as in real use, through the station core on the sim clock: the
scripted operator behind a simulated headset sends goals at the headset rate over the
in-process link, the safety filter and the core command the backend, which runs IK at
the control rate and steps physics at physics_hz, with blocks grasped, carried and
stacked, episode after episode for a wall-clock budget. `steps_per_s` counts physics
steps over the CPU time spent advancing the robot (physics + IK + motors);
`loop_realtime_factor` counts the whole loop (operator, link, safety, tracker too).

Times are this process's CPU time, so other work on the machine (it has 2 cores, shared)
does not distort the figures; the wall-clock real-time factor is reported beside them.
"""

from __future__ import annotations

import time

from democollect.session.manager import EpisodeManager
from democollect.session.runs import sim_run_config
from democollect.recipes import Recipe, load_recipe
from democollect.session.stations import open_sim_station


def bench_sim(task: str | Recipe = "stack_blocks", seconds: float = 5.0, seed: int = 0) -> dict:
    """Run scripted episodes back to back for about `seconds` of wall time and time them.

    Returns {"task", "physics_hz", "ik_hz", "episodes", "sim_seconds", "steps",
    "steps_per_s", "realtime_factor" (= steps_per_s / physics_hz), "loop_realtime_factor",
    "wall_realtime_factor", "cpu_s", "wall_s"}.
    """
    if not seconds > 0:
        raise ValueError(f"seconds must be > 0, got {seconds}")
    recipe = task if isinstance(task, Recipe) else load_recipe(task)
    config = sim_run_config(episodes=None, seed=seed)
    with open_sim_station(recipe, seed=seed) as (station, _headset):
        wall0, cpu0 = time.perf_counter(), time.process_time()
        manager = EpisodeManager(station, config, should_stop=lambda: time.perf_counter() - wall0 >= seconds)
        summary = manager.run()
        cpu_loop, wall_loop = time.process_time() - cpu0, time.perf_counter() - wall0
        stats = station.stats
        ik_hz = station.rig.backend.ik_hz
    physics_hz = recipe.rates.physics_hz
    steps = int(round(stats.robot_time_s * physics_hz))
    steps_per_s = steps / stats.advance_cpu_s if stats.advance_cpu_s > 0 else 0.0
    sim_s = stats.robot_time_s
    return {
        "task": recipe.name,
        "physics_hz": physics_hz,
        "ik_hz": ik_hz,
        "episodes": len(summary.episodes),
        "sim_seconds": round(sim_s, 3),
        "steps": steps,
        "steps_per_s": round(steps_per_s, 1),
        "realtime_factor": round(steps_per_s / physics_hz, 2),
        "loop_realtime_factor": round(sim_s / cpu_loop, 2) if cpu_loop > 0 else 0.0,
        "wall_realtime_factor": round(sim_s / wall_loop, 2) if wall_loop > 0 else 0.0,
        "cpu_s": round(cpu_loop, 3),
        "wall_s": round(wall_loop, 3),
    }
