"""Several tags per object: the recipe's faces, the sim's printed faces, fusion and occlusion.

Rendered in the sim workcell (TinyRenderer, 640x480) and read by the real detector: each
face's tag gives the object's pose, the tracker fuses the tags it sees and keeps the
object while one of them is hidden.
"""

from __future__ import annotations

import numpy as np
import pytest

from democollect.geometry import Pose, matrix_to_quat, quat_from_euler
from democollect.recipes import TAG_FACES, CameraSpec, RecipeError, load_recipe, parse_recipe
from democollect.sim.workcell import Workcell
from democollect.vision.camera_model import camera_pose, intrinsics
from democollect.vision.detections import ObjectDetection, detect_objects
from democollect.vision.tag_map import face_rotation, tag_map
from democollect.vision.tag_view import tag_pixels
from democollect.vision.tags import TagDetector
from democollect.vision.tracker import TagTracker, fuse

SIDE_TAGS = [{"id": 10, "face": "+x"}, {"id": 11, "face": "-x"}, {"id": 12, "face": "+y"},
             {"id": 13, "face": "-y"}, {"id": 14, "face": "-z"}]
FACE_IDS = {"+z": 0, **{t["face"]: t["id"] for t in SIDE_TAGS}}


def _recipe(tags=SIDE_TAGS, size=(0.04, 0.04, 0.04)):
    data = load_recipe("stack_blocks").model_dump(exclude={"source"})
    data["objects"][0].update(tags=[dict(t) for t in tags], size=list(size))
    data["objects"][0]["pose"]["position"][2] = size[2] / 2
    data["cameras"] = []
    return parse_recipe(data)


@pytest.fixture(scope="module")
def cell():
    c = Workcell(_recipe(), seed=0)
    c.set_object_pose("block_2", Pose([0.5, 0.9, 0.02]))  # out of every view below
    yield c
    c.close()


def _look(eye, centre, name="cam"):
    up = [0.0, 0.0, 1.0] if abs(eye[2] - centre[2]) < 0.95 * np.linalg.norm(np.subtract(eye, centre)) else [1.0, 0.0, 0.0]
    return CameraSpec(name=name, width=640, height=480, fov_deg=60, position=list(eye), look_at=list(centre), up=up)


def _detect(cell, spec, t=0.0):
    recipe = cell.recipe
    return detect_objects(cell.render(spec), spec.name, t, intrinsics(spec), camera_pose(spec), tag_map(recipe), TagDetector())


def test_the_recipe_lists_every_tag_with_its_face_pose():
    tags = tag_map(_recipe())
    assert sorted(tags) == [0, 1, 10, 11, 12, 13, 14]
    e = tags[10]  # +x face: at x = +2 cm, z out along +x, printed top along +z
    assert e.key == "block_1" and e.face == "+x"
    assert np.allclose(e.tag_in_object.position, [0.02, 0, 0])
    assert np.allclose(e.size, 0.03)
    for face in TAG_FACES:  # a right-handed frame whose z is the outward normal
        rot = face_rotation(face)
        assert np.allclose(rot.T @ rot, np.eye(3)) and np.isclose(np.linalg.det(rot), 1.0)


def test_bad_tag_lists_are_refused():
    with pytest.raises(RecipeError, match="one tag per face"):
        _recipe(tags=[{"id": 10, "face": "+x"}, {"id": 11, "face": "+x"}])
    with pytest.raises(RecipeError, match="one tag per face"):
        _recipe(tags=[{"id": 10, "face": "+z"}])  # the top carries apriltag_id
    with pytest.raises(RecipeError, match="unique"):
        _recipe(tags=[{"id": 1, "face": "+x"}])  # block_2's apriltag_id
    with pytest.raises(RecipeError, match="larger than face"):
        _recipe(tags=[{"id": 10, "face": "+x", "size": 0.03}], size=(0.04, 0.04, 0.02))  # a 2 cm high side
    with pytest.raises(RecipeError, match="face"):
        _recipe(tags=[{"id": 10, "face": "front"}])


@pytest.mark.parametrize("face", TAG_FACES)
def test_each_printed_face_gives_the_object_pose(cell, face):
    """Turn the block so that `face` points up, look down at it: that face's tag alone gives the pose."""
    normal = face_rotation(face)[:, 2]
    # a rotation taking the face's normal to world +z, then some yaw
    axis = np.cross(normal, [0.0, 0.0, 1.0])
    if np.linalg.norm(axis) < 1e-9:
        rot = np.eye(3) if normal[2] > 0 else np.diag([1.0, -1.0, -1.0])
    else:
        angle = np.arccos(np.clip(normal[2], -1, 1))
        k = axis / np.linalg.norm(axis)
        kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        rot = np.eye(3) + np.sin(angle) * kx + (1 - np.cos(angle)) * kx @ kx
    yaw = np.array([[np.cos(0.4), -np.sin(0.4), 0], [np.sin(0.4), np.cos(0.4), 0], [0, 0, 1]])
    truth = Pose([0.55, 0.05, 0.02], matrix_to_quat(yaw @ rot))
    cell.set_object_pose("block_1", truth)
    dets = [d for d in _detect(cell, _look([0.75, 0.08, 0.30], [0.55, 0.05, 0.02])) if d.key == "block_1"]
    up_tag = [d for d in dets if d.tag_id == FACE_IDS[face]]
    assert up_tag, f"the {face} tag was not read (saw {[d.tag_id for d in dets]})"
    for d in dets:  # the upward tag and any side tag also in view: every one gives the same object pose
        assert d.pose.distance(truth) < 0.004, (face, d.tag_id, d.pose.position, truth.position)
        assert np.degrees(d.pose.angle_to(truth)) < 3.0, (face, d.tag_id)


def test_a_low_camera_sees_two_faces_and_the_fusion_is_on_the_truth(cell):
    truth = Pose([0.55, 0.0, 0.02], quat_from_euler(0.0, 0.0, 0.3))
    cell.set_object_pose("block_1", truth)
    dets = [d for d in _detect(cell, _look([0.80, 0.04, 0.16], [0.55, 0.0, 0.02])) if d.key == "block_1"]
    assert {d.tag_id for d in dets} == {0, 10}  # the top and the +x side
    fused = fuse(dets, 0.03)
    assert fused.distance(truth) < 0.003 and np.degrees(fused.angle_to(truth)) < 2.0


def test_tracking_goes_on_when_the_top_tag_is_hidden(cell):
    """A plate over the block hides its top tag (as a gripper would): the side tag keeps the object."""
    truth = Pose([0.55, 0.0, 0.02], quat_from_euler(0.0, 0.0, 0.2))
    cell.set_object_pose("block_1", truth)
    spec = _look([0.80, 0.03, 0.16], [0.55, 0.0, 0.02])
    tracker = TagTracker(["block_1"], enter_after=2, leave_after_s=0.3)
    t = 0.0
    for _ in range(3):
        tracker.observe(_detect(cell, spec, t))
        states = {s.key: s for s in tracker.update(t)}
        t += 0.1
    assert "block_1" in states and tracker.counts.enters == 1
    c = cell.client
    plate = c.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=-1, basePosition=[0.55, 0.0, 0.048],
                              baseVisualShapeIndex=c.createVisualShape(c.GEOM_BOX, halfExtents=[0.035, 0.035, 0.002],
                                                                       rgbaColor=[0.3, 0.3, 0.3, 1.0]))
    try:
        seen_ids = set()
        for _ in range(6):  # 0.6 s: twice leave_after_s
            dets = _detect(cell, spec, t)
            seen_ids |= {d.tag_id for d in dets if d.key == "block_1"}
            tracker.observe(dets)
            states = {s.key: s for s in tracker.update(t)}
            t += 0.1
            assert "block_1" in states
            assert states["block_1"].pose.distance(truth) < 0.004
    finally:
        c.removeBody(plate)
    assert seen_ids == {10}  # only the side tag was read: the top one was hidden
    assert tracker.counts.leaves == 0 and tracker.counts.enters == 1


def test_a_camera_that_sees_only_a_side_tag_detects():
    """tag_view counts an object as seen through any of its tags (here the +x one, level with the camera)."""
    recipe = _recipe()
    spec = _look([0.75, 0.0, 0.02], [0.5, 0.0, 0.02])
    px = tag_pixels(spec, recipe)
    assert px["block_1"] > 12.0


def _det(pos, corners, dist=0.4, err=0.2):
    return ObjectDetection("cam", 0.0, 0, "a", Pose(pos), np.asarray(corners, dtype=float), err, dist)


def test_fusion_weights_the_tag_seen_larger():
    square = [[100, 100], [140, 100], [140, 140], [100, 140]]  # 40 px across, facing the camera
    sliver = [[200, 100], [240, 100], [240, 104], [200, 104]]  # the same tag at a grazing angle
    fused = fuse([_det([0.50, 0, 0], square), _det([0.51, 0, 0], sliver)], 0.03)
    assert 0.50 < fused.position[0] < 0.501
    # two estimates that disagree: the better one is kept, not their mean
    fused = fuse([_det([0.50, 0, 0], square), _det([0.56, 0, 0], sliver)], 0.03)
    assert np.allclose(fused.position, [0.50, 0, 0])


def test_the_sim_tracker_follows_a_block_by_its_side_tag():
    """Through the detector process: a camera level with the blocks sees no top tag, only block_1's +x one."""
    from democollect.sim.vision_tracker import SimVisionTracker

    data = _recipe().model_dump(exclude={"source"})
    data["cameras"] = [{"name": "level", "kind": "sim", "width": 640, "height": 480, "fov_deg": 60, "fps": 10,
                        "position": [0.78, 0.12, 0.025], "look_at": [0.5, 0.12, 0.02], "detect": True}]
    recipe = parse_recipe(data)
    cell = Workcell(recipe, seed=0)
    vt = SimVisionTracker(cell, recipe, lockstep=True, enter_after=2, leave_after_s=0.5)
    try:
        truth = Pose([0.50, 0.12, 0.02], quat_from_euler(0.0, 0.0, 0.25))
        cell.set_object_pose("block_1", truth)
        t, states, ids = 0.0, {}, set()
        while t < 0.6:
            states = {s.key: s for s in vt.update(t)}
            ids |= {d.tag_id for d in vt.recent_detections if d.key == "block_1"}
            t += 0.05
        assert "block_1" in states and states["block_1"].pose.distance(truth) < 0.004
        assert np.degrees(states["block_1"].pose.angle_to(truth)) < 3.0
        assert 10 in ids and ids <= {10, 12, 13}  # the +x tag (and maybe a grazing side one), never the top
    finally:
        vt.close()
        cell.close()
