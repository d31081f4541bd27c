"""AprilTags rendered on sim blocks: detected where the camera model says, posed to the millimetre."""

from __future__ import annotations

import numpy as np
import pytest

from democollect.bench.tracker_bench import _scene, bench_tracker
from democollect.geometry import Pose, quat_from_euler
from democollect.recipes import CameraSpec, load_recipe
from democollect.sim.camera import intrinsics, render
from democollect.vision.camera_model import camera_pose
from democollect.vision.tag_map import tag_map
from democollect.vision.tags import TagDetector, estimate_tag_pose, tag_object_points


@pytest.fixture(scope="module")
def recipe():
    return load_recipe("stack_blocks")


def _view(recipe, eye, yaw):
    client, bodies = _scene(recipe)
    block = Pose([0.5, 0.1, 0.02], quat_from_euler(0.0, 0.0, yaw))
    client.resetBasePositionAndOrientation(bodies["block_1"], block.position.tolist(), block.orientation.tolist())
    client.resetBasePositionAndOrientation(bodies["block_2"], [3.0, 3.0, 0.0], [0, 0, 0, 1])
    spec = CameraSpec(name="t", width=640, height=480, fov_deg=60, position=eye, look_at=[0.5, 0.1, 0.02])
    image = render(client, spec)
    client.disconnect()
    return block, spec, image


@pytest.mark.parametrize("yaw", [0.0, 0.7, 2.5])
def test_rendered_tag_corners_match_the_intrinsics(recipe, yaw):
    block, spec, image = _view(recipe, [0.45, -0.05, 0.28], yaw)
    entry = tag_map(recipe)[0]
    dets = TagDetector().detect(image)
    assert [d.tag_id for d in dets] == [0]
    k, cam = intrinsics(spec), camera_pose(spec)
    tag_world = block.compose(entry.tag_in_object)
    pts = cam.inverse().compose(tag_world).transform_points(tag_object_points(entry.size))
    uv = (k @ pts.T).T
    uv = uv[:, :2] / uv[:, 2:]
    # corner order and the pixel-centre convention: each corner within half a pixel
    assert np.max(np.linalg.norm(uv - dets[0].corners, axis=1)) < 0.5
    tp = estimate_tag_pose(dets[0], entry.size, k)
    est = entry.object_pose(cam.compose(tp.pose))
    assert est.distance(block) < 0.002
    assert np.degrees(est.angle_to(block)) < 2.0


def test_nominal_centre_is_off_for_the_renderer(recipe):
    """The renderer's principal point is intrinsics()'s (W/2, H/2), not the textbook ((W-1)/2, (H-1)/2)."""
    block, spec, image = _view(recipe, [0.5, 0.02, 0.2], 0.3)
    dets = TagDetector().detect(image)
    k = intrinsics(spec)
    nominal = k.copy()
    nominal[0, 2], nominal[1, 2] = (spec.width - 1) / 2, (spec.height - 1) / 2
    cam, entry = camera_pose(spec), tag_map(recipe)[0]
    pts = cam.inverse().compose(block.compose(entry.tag_in_object)).transform_points(tag_object_points(entry.size))

    def err(kk):
        uv = (kk @ pts.T).T
        return float(np.mean(np.linalg.norm(uv[:, :2] / uv[:, 2:] - dets[0].corners, axis=1)))

    assert err(k) < 0.4 < err(nominal)


def test_bench_tracker_keys(recipe):
    out = bench_tracker(recipe, frames=6)
    for key in ("detection_rate", "pos_err_mm_median", "pos_err_mm_p95", "rot_err_deg_median",
                "rot_err_deg_p95", "fps_320x240", "fps_640x480", "detector"):
        assert key in out
    assert out["by_resolution"]["640x480"]["tags_in_view"] > 0
    assert out["detection_rate"] > 0.5


def test_apriltag_refinement_offset_matches_cornersubpix(recipe):
    """The half-pixel correction: AprilTag-refined corners agree with cornerSubPix's on a large tag."""
    import cv2

    from democollect.vision import tags as tags_mod

    _, _, image = _view(recipe, [0.5, 0.08, 0.14], 0.2)
    ours = TagDetector().detect(image)[0].corners
    params = cv2.aruco.DetectorParameters()
    params.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_SUBPIX
    grey = cv2.cvtColor(image, cv2.COLOR_RGB2GRAY)
    corners, ids, _ = cv2.aruco.ArucoDetector(tags_mod._dictionary(), params).detectMarkers(grey)
    subpix = corners[0].reshape(4, 2)
    assert np.max(np.abs((ours - subpix).mean(axis=0))) < 0.2


def test_tag_map_of_the_recipe(recipe):
    from democollect.recipes import RecipeError, parse_recipe

    tags = tag_map(recipe)
    assert {i: e.key for i, e in tags.items()} == {0: "block_1", 1: "block_2"}
    assert tags[0].size == pytest.approx(0.03) and tags[0].name == "red block"
    assert np.allclose(tags[0].tag_in_object.position, [0, 0, 0.02])
    data = recipe.model_dump(mode="json", exclude={"source"})
    data["objects"][0]["tag_size"] = 0.05
    with pytest.raises(RecipeError, match="larger than the top face"):
        parse_recipe(data)
    data["objects"][0]["tag_size"] = 0.036
    assert tag_map(parse_recipe(data))[0].size == 0.036
