"""How fast the sim runs: physics steps per second with the arm under control, headless.

The arm is driven as in real use: the scripted operator sends goals at the headset rate
while the backend runs IK at the control rate and steps physics at physics_hz, with
blocks grasped, carried and stacked, episode after episode for a wall-clock budget
(resets are not timed). `steps_per_s` counts physics steps over the time spent inside
`robot.advance` (physics + IK + motors); `loop_realtime_factor` counts the whole
`sim --operator` loop (operator and object tracker too).

Times are this process's CPU time, so other work on the machine (it has 2 cores, shared)
does not distort the figures; the wall-clock real-time factor is reported beside them.
"""

from __future__ import annotations

import time

from democollect.operators import OperatorObservation, make_operator
from democollect.recipes import Recipe, load_recipe
from democollect.sim.workcell import Workcell
from democollect.vision.sim_tracker import SimObjectTracker


def bench_sim(task: str | Recipe = "stack_blocks", seconds: float = 5.0, seed: int = 0) -> dict:
    """Run scripted episodes back to back for about `seconds` of wall time and time them.

    Returns {"task", "physics_hz", "ik_hz", "episodes", "sim_seconds", "steps",
    "steps_per_s", "realtime_factor" (= steps_per_s / physics_hz), "loop_realtime_factor",
    "wall_realtime_factor", "cpu_s", "wall_s"}.
    """
    if not seconds > 0:
        raise ValueError(f"seconds must be > 0, got {seconds}")
    recipe = task if isinstance(task, Recipe) else load_recipe(task)
    workcell = Workcell(recipe, seed=seed)
    operator = make_operator("scripted", recipe, seed)
    tracker = SimObjectTracker(workcell, include_targets=True)
    robot = workcell.robot
    dt = 1.0 / recipe.rates.headset_hz
    steps, episode = 0, 0
    sim_s = cpu_advance = cpu_loop = wall_loop = 0.0
    try:
        while wall_loop < seconds:
            workcell.reset(seed + episode)
            operator.reset(seed + episode)
            episode += 1
            first_step = robot.steps
            cpu0, wall0 = time.process_time(), time.perf_counter()
            while workcell.time < recipe.episode.time_limit_s and wall_loop + time.perf_counter() - wall0 < seconds:
                t = workcell.time
                seen = {s.key: s.pose for s in tracker.update(t)}
                obs = OperatorObservation(t, robot.arm.get_pose(), robot.gripper.get_gripper_width(), seen)
                action = operator.act(obs)
                robot.arm.go_to_pose(action.goal)
                robot.gripper.goto_gripper(action.gripper_width)
                c0 = time.process_time()
                robot.advance(dt)
                cpu_advance += time.process_time() - c0
                if action.done:
                    break
            cpu_loop += time.process_time() - cpu0
            wall_loop += time.perf_counter() - wall0
            steps += robot.steps - first_step
            sim_s += workcell.time
    finally:
        workcell.close()
    steps_per_s = steps / cpu_advance if cpu_advance > 0 else 0.0
    return {
        "task": recipe.name,
        "physics_hz": recipe.rates.physics_hz,
        "ik_hz": robot.ik_hz,
        "episodes": episode,
        "sim_seconds": round(sim_s, 3),
        "steps": steps,
        "steps_per_s": round(steps_per_s, 1),
        "realtime_factor": round(steps_per_s / recipe.rates.physics_hz, 2),
        "loop_realtime_factor": round(sim_s / cpu_loop, 2) if cpu_loop > 0 else 0.0,
        "wall_realtime_factor": round(sim_s / wall_loop, 2) if wall_loop > 0 else 0.0,
        "cpu_s": round(cpu_loop, 3),
        "wall_s": round(wall_loop, 3),
    }
