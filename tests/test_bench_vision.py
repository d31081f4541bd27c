"""bench latency with vision objects: the station runs on tracked tags, detection beside the loop."""

from __future__ import annotations

import pytest

from democollect.bench.latency_bench import bench_latency, recipe_with_objects, with_vision_camera
from democollect.sim.workcell import Workcell
from democollect.vision.tags import TagDetector


def test_the_vision_camera_sees_every_block():
    recipe = with_vision_camera(recipe_with_objects(4))
    cell = Workcell(recipe, seed=0)
    try:
        ids = {d.tag_id for d in TagDetector().detect(cell.render(recipe.cameras[0]))}
    finally:
        cell.close()
    assert ids == {o.apriltag_id for o in recipe.objects}


def test_bench_latency_with_vision_objects():
    # the bench first runs the station until the tag tracker has entered every block (it raises if
    # the camera never shows them), then measures; a stall near the end may let an object leave
    # (unseen too long), so entering is what is checked
    out = bench_latency(objects=3, rate_hz=90.0, duration_s=5.0, objects_source="vision")
    assert out["objects_source"] == "vision"
    assert out["object_enters"] >= 3 and out["detections"] >= 9
    assert out["goals_applied"] == out["goals_received"] > 0


def test_bench_latency_refuses_an_unknown_source():
    with pytest.raises(ValueError, match="truth or vision"):
        bench_latency(objects_source="psychic")
