"""Issue 7 end to end: a headset pushes through a wall and back, through the real station.

The recorded commands stay inside, the recorded safety decisions say which goals hit the
wall, and the sim arm itself never crosses it. The station runs on a sim clock (the
in-process link), so what the arm does is the same on a loaded machine as on a quiet one:
on the wall clock a machine stall let the arm overshoot by up to 4 mm, because the speed
limit counts wall time while the sim caps the robot time a stalled tick may run.
"""

from pathlib import Path

import numpy as np
import pytest

from democollect.episodes import channels as ch
from democollect.episodes.reader import read_episode
from democollect.episodes.mcap_tap import McapTap
from democollect.episodes.recorder import Recorder
from democollect.geometry import Pose
from democollect.recipes import load_recipe, parse_recipe
from democollect.safety.ee_polytope import EEPolytope
from democollect.safety.workspace import Workspace
from tests.loop_harness import engage, offset, sim_station_and_driver

WALL_X = 0.85  # the recipe's x max
TRACKING_SLACK = 0.002  # m the sim arm may overshoot a command while braking


def _recipe(mode: str):
    data = load_recipe("pick_place").model_dump(mode="json", exclude={"source"})
    data["safety"]["mode"] = mode
    return parse_recipe(data, f"<pick_place, {mode}>")


@pytest.mark.parametrize("mode", ["reject", "clamp"])
def test_push_through_the_wall_and_back(tmp_path: Path, mode: str) -> None:
    recipe = _recipe(mode)
    space = Workspace.from_spec(recipe.workspace)
    hull = EEPolytope.from_spec(recipe.workspace)
    path = tmp_path / "wall.mcap"
    with sim_station_and_driver(recipe) as (station, driver):
        hand = engage(driver)
        start = offset(hand, dz=-0.2)  # low over the table, x = 0.5
        driver.run(1.5, lambda t, last: (start.interpolate(hand, max(0.0, 1 - t)), 0.06))
        recorder = Recorder(path, {"task": recipe.name, "recipe": recipe.to_yaml()})
        station.begin_recording(McapTap(recorder, recipe))
        # out at 0.25 m/s to 8 cm beyond the wall (less than the jump threshold), then back in
        span = WALL_X + 0.08 - start.position[0]
        out_s = span / 0.25

        def push(t: float, last) -> tuple[Pose, float]:
            x = span * (t / out_s if t < out_s else max(0.0, 2 - t / out_s))
            return offset(start, dx=x), 0.06

        samples = []

        def measured(t: float, last):
            arm = station.rig.backend.arm
            samples.append(hull.vertices_world(arm.get_pose(), station.rig.backend.gripper.get_gripper_width()))
            return push(t, last)

        driver.run(2 * out_s + 0.8, measured)
        station.end_recording()
        summary = recorder.close({"label": "test"})
    assert summary.complete and not summary.failed

    episode = read_episode(path)
    commands = [m for _t, m in episode.topic(ch.ROBOT_COMMAND)]
    decisions = [m for _t, m in episode.topic(ch.SAFETY_DECISION)]
    assert len(commands) > 50 and len(decisions) > 100
    # every command inside: no polytope vertex beyond any wall
    for m in commands:
        pose = Pose(m["pose"]["position"], m["pose"]["orientation"])
        assert space.contains(hull.vertices_world(pose, m["gripper_width"])), m
    # the hand reached the wall (within 1 mm in clamp mode; reject stops at the last safe goal)
    reach = max(hull.vertices_world(Pose(m["pose"]["position"], m["pose"]["orientation"]),
                                    m["gripper_width"])[:, 0].max() for m in commands)
    assert reach <= WALL_X + 1e-9
    assert reach >= WALL_X - (0.001 if mode == "clamp" else 0.01)
    # the decisions name the wall for the goals that crossed it, and only for those
    outcomes = [d["outcome"] for d in decisions]
    blocked = "clamped" if mode == "clamp" else "rejected_wall"
    hits = [d for d in decisions if d["violated_walls"]]
    assert hits and {h["outcome"] for h in hits} == {blocked}, {(h["outcome"], h["reason"]) for h in hits if h["outcome"] != blocked}
    names = station.safety.wall_names
    assert all(any("x_max" in names[w] for w in h["violated_walls"]) for h in hits)
    for h in hits:
        assert np.asarray(h["violating_vertices"]).reshape(-1, 3)[:, 0].min() > WALL_X - 1e-9
    assert outcomes.count("accepted") + outcomes.count("limited") > len(hits) / 4  # it came back in
    # the sim arm itself never crossed the wall
    worst = max(v[:, 0].max() for v in samples)
    assert worst <= WALL_X + TRACKING_SLACK, f"arm reached x = {worst:.4f}"
    # and it came back inside, following the goal
    last_cmd = commands[-1]["pose"]["position"]
    assert abs(last_cmd[0] - start.position[0]) < 0.02
