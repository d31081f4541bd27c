"""Run an operator straight on the sim (no headset link, no safety layer): the quickest
end-to-end check that the workcell, the backend and the operator work together.

The loop runs at the headset rate in simulated time, as fast as the machine allows.
"""

from __future__ import annotations

import time

from democollect.operators import OperatorObservation, make_operator
from democollect.recipes import Recipe, load_recipe
from democollect.sim.workcell import Workcell
from democollect.vision.sim_tracker import SimObjectTracker

HOLD_AFTER_DONE_S = 1.0  # the scene settles this long after the operator says it is done


def run_episode(workcell: Workcell, operator, seed: int, rate_hz: float) -> dict:
    """One episode from reset(seed) until the operator is done (plus settling) or the time limit."""
    recipe = workcell.recipe
    workcell.reset(seed)
    operator.reset(seed)
    tracker = SimObjectTracker(workcell, include_targets=True)
    robot = workcell.robot
    dt = 1.0 / rate_hz
    done_at: float | None = None
    ticks = 0
    while workcell.time < recipe.episode.time_limit_s:
        t = workcell.time
        seen = {s.key: s.pose for s in tracker.update(t) if s.visible}
        obs = OperatorObservation(t, robot.arm.get_pose(), robot.gripper.get_gripper_width(), seen)
        action = operator.act(obs)
        robot.arm.go_to_pose(action.goal)
        robot.gripper.goto_gripper(action.gripper_width)
        robot.advance(dt)
        ticks += 1
        if action.done and done_at is None:
            done_at = workcell.time
        if done_at is not None and workcell.time - done_at >= HOLD_AFTER_DONE_S:
            break
    return {
        "seed": seed,
        "success": workcell.is_success(),
        "operator_done": done_at is not None,
        "duration_s": round(done_at if done_at is not None else workcell.time, 3),
        "retries": int(getattr(operator, "retries", 0)),
        "ticks": ticks,
        "conditions": workcell.success_details(),
    }


def run_operator_in_sim(
    task: str | Recipe, operator_name: str = "scripted", episodes: int = 20, seed: int = 0, rate_hz: float | None = None
) -> dict:
    """Run `episodes` episodes (seeds seed, seed+1, ...) of an operator on the sim.

    Returns {"episodes": n, "successes": k, "success_rate": k / n, "results": [per episode],
    "wall_s": ..., "sim_s": ...}.
    """
    if episodes < 1:
        raise ValueError(f"episodes must be >= 1, got {episodes}")
    recipe = task if isinstance(task, Recipe) else load_recipe(task)
    rate = float(rate_hz if rate_hz is not None else recipe.rates.headset_hz)
    if rate <= 0:
        raise ValueError(f"rate_hz must be > 0, got {rate}")
    workcell = Workcell(recipe, seed=seed)
    operator = make_operator(operator_name, recipe, seed)
    results = []
    start = time.perf_counter()
    try:
        for i in range(episodes):
            results.append({"episode": i, **run_episode(workcell, operator, seed + i, rate)})
    finally:
        workcell.close()
    successes = sum(r["success"] for r in results)
    return {
        "task": recipe.name,
        "operator": operator_name,
        "rate_hz": rate,
        "episodes": episodes,
        "successes": successes,
        "success_rate": successes / episodes,
        "results": results,
        "sim_s": round(sum(r["ticks"] for r in results) / rate, 3),
        "wall_s": round(time.perf_counter() - start, 3),
    }
