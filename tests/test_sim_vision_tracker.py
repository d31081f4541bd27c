"""The tag tracker on rendered sim images, detection in its own process, against ground truth."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from democollect.geometry import Pose, quat_from_euler
from democollect.recipes import load_recipe, parse_recipe
from democollect.sim.vision_tracker import SimVisionTracker
from democollect.sim.workcell import Workcell


def _recipe_with_top_camera():
    data = load_recipe("stack_blocks").model_dump(exclude={"source"})
    data["cameras"] = [{"name": "top", "kind": "sim", "width": 640, "height": 480, "fov_deg": 60, "fps": 10,
                        "position": [0.85, 0.0, 0.45], "look_at": [0.5, 0.0, 0.0]}]
    return parse_recipe(data)


@pytest.fixture(scope="module")
def scene():
    recipe = _recipe_with_top_camera()
    cell = Workcell(recipe, seed=3)
    vt = SimVisionTracker(cell, recipe, lockstep=True, enter_after=2, leave_after_s=0.5)
    yield cell, vt
    vt.close()
    cell.close()


def _run(vt, t0, seconds, dt=0.05):
    out, t = [], t0
    while t < t0 + seconds:
        out = vt.update(t)
        t += dt
    return {s.key: s for s in out}, t


def test_blocks_enter_and_match_ground_truth(scene):
    cell, vt = scene
    states, _ = _run(vt, 0.0, 0.6)
    truth = cell.object_poses()
    for key in ("block_1", "block_2"):
        assert key in states, f"{key} not tracked"
        assert states[key].pose.distance(truth[key]) < 0.004
        assert np.degrees(states[key].pose.angle_to(truth[key])) < 3.0
    assert {"target_1", "target_2"} <= set(states)  # targets come from the task
    assert vt.tracker.counts.detections > 0


def test_a_moved_block_is_followed_and_a_hidden_one_leaves(scene):
    cell, vt = scene
    _run(vt, 1.0, 0.4)
    moved = Pose([0.58, 0.05, 0.02], quat_from_euler(0.0, 0.0, 0.4))
    cell.set_object_pose("block_1", moved)
    states, t = _run(vt, 1.4, 0.6)
    assert states["block_1"].pose.distance(moved) < 0.004
    cell.set_object_pose("block_2", Pose([0.5, 0.9, 0.02]))  # out of the camera's view
    states, _ = _run(vt, t, 1.0)
    assert "block_2" not in states and "block_1" in states
    assert vt.tracker.counts.leaves >= 1


def test_rig_with_vision_objects():
    from democollect.recipes import RecipeError
    from democollect.rig import make_rig

    rig = make_rig(_recipe_with_top_camera(), seed=1, cameras=False, lockstep_cameras=True, objects="vision")
    try:
        t, states = 0.0, []
        while t < 0.6:
            states = rig.tracker.update(t)
            t += 0.05
        assert {"block_1", "block_2"} <= {s.key for s in states}
        rig.reset(2)
        assert "block_1" not in {s.key for s in rig.tracker.update(t)}  # forgotten: must enter again
    finally:
        rig.close()
    with pytest.raises(RecipeError, match="objects must be one of"):
        make_rig(_recipe_with_top_camera(), objects="magic")
    no_cams = load_recipe("pick_place")
    with pytest.raises(RecipeError, match="no sim camera that can read its tags"):
        make_rig(no_cams, objects="vision")


def test_vision_is_the_default_when_a_recipe_camera_can_read_the_tags():
    from democollect.rig import make_rig
    from democollect.sim.tracker import SimObjectTracker
    from democollect.vision.tag_view import MIN_TAG_PX, default_object_source, detection_cameras, tag_pixels

    recipe = load_recipe("stack_blocks")
    front, tags = (next(c for c in recipe.cameras if c.name == n) for n in ("front", "tags"))
    assert max(tag_pixels(front, recipe).values()) < MIN_TAG_PX <= min(tag_pixels(tags, recipe).values())
    assert [c.name for c in detection_cameras(recipe)] == ["tags"] and default_object_source(recipe) == "vision"
    assert default_object_source(load_recipe("pick_place")) == "truth"  # no camera
    rig = make_rig(recipe, seed=1, objects="auto")
    try:
        assert isinstance(rig.tracker, SimVisionTracker) and rig.tracker.names == ["tags"]
        assert rig.objects_source == "vision"
        assert list(rig.cameras.specs) == ["front"]  # `tags` (record: false) is not recorded
    finally:
        rig.close()
    rig = make_rig(recipe, seed=1, cameras=False, objects="truth")
    try:
        assert isinstance(rig.tracker, SimObjectTracker) and rig.detections is None and rig.objects_source == "truth"
    finally:
        rig.close()


def test_objects_vision_reaches_the_rig_from_the_command_line() -> None:
    """`--objects vision` is passed down to the rig: a recipe with no camera is refused with a clear error."""
    import os
    import subprocess
    import sys

    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1])}
    out = subprocess.run([sys.executable, "-m", "democollect.cli", "sim", "--task", "pick_place", "--objects", "vision",
                          "--episodes", "1", "--json"], capture_output=True, text=True, timeout=120, env=env)
    assert out.returncode == 1, out.stderr
    assert "--objects vision" in out.stderr and "no sim camera" in out.stderr and "Traceback" not in out.stderr
