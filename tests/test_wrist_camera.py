"""A wrist camera (mount: ee): its pose follows the end effector, in the sim and on hardware.

Sim: the camera rides on the simulated Panda's hand, is rendered in the detector process
from the replica's hand pose and tracks the blocks from above; moving the arm moves the
view, not the estimate. The sim camera is read through the `Camera` protocol (SimCamera).
Hardware: an `opencv` wrist camera on a video rendered from the hand, its frames placed
with the end-effector poses the loop samples (PoseHistory through the rig's tracker).
"""

from __future__ import annotations

import time
from pathlib import Path

import cv2
import numpy as np
import pytest

from democollect.geometry import Pose
from democollect.recipes import RecipeError, load_recipe, parse_recipe
from democollect.rig import make_rig
from democollect.robots.registry import register_backend, unregister_backend
from democollect.sim.sim_camera import SimCamera
from democollect.sim.vision_tracker import SimVisionTracker
from democollect.sim.workcell import Workcell
from democollect.vision.camera_model import camera_in_world, camera_pose
from democollect.vision.cameras.base import CameraError
from democollect.vision.detections import DetectionCounts, frame_detections
from democollect.vision.hardware import HardwareVision
from democollect.vision.pose_history import EePoseSampler, PoseHistory
from democollect.vision.tag_map import tag_map
from democollect.vision.tag_view import can_read_tags, detection_cameras
from democollect.vision.tags import TagDetector
from tests.test_backend_registry import SixAxisBackend, SixAxisSettings

# beside the hand, behind the fingertips (the EE frame's z points out of the hand, the fingers open
# along y), tilted 37 degrees from the hand's axis: a tag seen head-on has an ambiguous tilt (docs/vision.md)
WRIST = {"name": "wrist", "kind": "sim", "mount": "ee", "detect": True, "width": 640, "height": 480, "fov_deg": 60,
         "fps": 10, "position": [0.10, 0.0, -0.08], "look_at": [-0.15, 0.0, 0.25], "up": [1.0, 0.0, 0.0],
         "record": False}
ABOVE_1 = [0.58, 0.10, 0.28]  # hand positions from which the camera sees both blocks
ABOVE_2 = [0.55, 0.12, 0.25]


def _recipe(**robot):
    data = load_recipe("stack_blocks").model_dump(exclude={"source"})
    data["cameras"] = [dict(WRIST)]
    if robot:
        data["robot"] = robot
    return parse_recipe(data)


def _move_hand(cell: Workcell, position) -> Pose:
    down = cell.robot.arm.get_pose().orientation  # home: the hand points at the table
    cell.robot.arm.go_to_pose(Pose(position, down))
    cell.robot.advance(2.5)
    return cell.robot.arm.get_pose()


@pytest.fixture(scope="module")
def cell():
    c = Workcell(_recipe(), seed=0)
    c.set_object_pose("block_1", Pose([0.50, 0.12, 0.02]))
    c.set_object_pose("block_2", Pose([0.45, 0.06, 0.02]))
    yield c
    c.close()


def test_a_wrist_camera_is_placed_by_the_hand(cell):
    spec = cell.recipe.cameras[0]
    assert spec.mount == "ee" and can_read_tags(spec, cell.recipe)  # detect: true
    with pytest.raises(ValueError, match="end effector"):
        camera_in_world(spec)
    ee = _move_hand(cell, ABOVE_1)
    assert cell.camera_in_world(spec).distance(ee.compose(camera_pose(spec))) < 1e-9
    off = dict(WRIST, detect=None)
    assert detection_cameras(parse_recipe({**_recipe().model_dump(exclude={"source"}), "cameras": [off]})) == []


def test_the_sim_camera_reads_through_the_camera_protocol(cell):
    spec = cell.recipe.cameras[0]
    ee = _move_hand(cell, ABOVE_1)
    cam = SimCamera(spec, cell, clock_ns=lambda: 123_000_000)
    with pytest.raises(CameraError, match="not connected"):
        cam.read()
    cam.connect()
    try:
        frame = cam.read()
        assert frame.image.shape == (480, 640, 3) and frame.t_ns == 123_000_000 and frame.camera == "wrist"
        assert frame.mount.link == "ee" and np.allclose(frame.dist_coeffs, 0.0)
        counts = DetectionCounts()
        dets = frame_detections(frame, tag_map(cell.recipe), TagDetector(), links=cell, counts=counts)
        truth = cell.object_poses()
        assert {d.key for d in dets} == {"block_1", "block_2"}
        for d in dets:
            assert d.pose.distance(truth[d.key]) < 0.005, (d.key, d.pose.position, truth[d.key].position)
        assert frame_detections(frame, tag_map(cell.recipe), TagDetector(), links=None, counts=counts) == []
        assert counts.unplaced == 1  # a wrist frame without the hand's pose is not searched
        assert np.array_equal(cam.async_read(2000).image, frame.image)  # nothing moved: the same view
    finally:
        cam.disconnect()
    assert not cam.is_connected
    assert ee.distance(cell.robot.arm.get_pose()) < 1e-9  # rendering moved nothing


def _track(vt: SimVisionTracker, t0: float, seconds: float, dt: float = 0.05):
    out, t = [], t0
    while t < t0 + seconds:
        out = vt.update(t)
        t += dt
    return {s.key: s for s in out}, t


def test_the_sim_tracker_follows_the_blocks_from_a_moving_hand(cell):
    _move_hand(cell, ABOVE_1)
    vt = SimVisionTracker(cell, cell.recipe, lockstep=True, enter_after=2, leave_after_s=0.5)
    try:
        assert vt.names == ["wrist"]
        states, t = _track(vt, 0.0, 0.6)
        truth = cell.object_poses()
        for key in ("block_1", "block_2"):
            assert key in states and states[key].pose.distance(truth[key]) < 0.005, key
        first = cell.recipe.cameras[0]
        view_1 = cell.camera_in_world(first)
        _move_hand(cell, ABOVE_2)  # the view moves; the blocks do not
        assert cell.camera_in_world(first).distance(view_1) > 0.04
        truth = cell.object_poses()
        states, _ = _track(vt, t, 0.6)
        for key in ("block_1", "block_2"):
            assert states[key].pose.distance(truth[key]) < 0.005, key
        assert vt.tracker.counts.leaves == 0
    finally:
        vt.close()


def test_a_head_on_wrist_tag_takes_the_pose_the_static_camera_agrees_with(cell):
    """Straight above the blocks a tag's two IPPE poses fit about equally (here block_2's better-fitting one
    is tilted tens of degrees); fused with a static camera's view, the right one is taken."""
    from democollect.recipes import SimCameraSpec
    from democollect.vision.tracker import TagTracker, fuse

    head_on = SimCameraSpec(**{**WRIST, "name": "head_on", "position": [0.06, 0.0, -0.10], "look_at": [0.0, 0.0, 0.25]})
    static = next(c for c in load_recipe("stack_blocks").cameras if c.name == "tags")
    _move_hand(cell, [0.50, 0.12, 0.30])
    truth = cell.object_poses()["block_2"]
    tags, detector = tag_map(cell.recipe), TagDetector()
    dets = []
    for spec in (head_on, static):
        cam = SimCamera(spec, cell, clock_ns=lambda: 0)
        cam.connect()
        dets += [d for d in frame_detections(cam.read(), tags, detector, links=cell) if d.key == "block_2"]
        cam.disconnect()
    wrist = next(d for d in dets if d.camera == "head_on")
    assert wrist.alternative is not None and np.degrees(wrist.pose.angle_to(truth)) > 20.0  # the ambiguity is real
    tracker = TagTracker(["block_2"], enter_after=1)
    tracker.observe(dets)
    fused = {s.key: s for s in tracker.update(0.0)}["block_2"].pose
    assert tracker.counts.flipped == 1
    assert np.degrees(fused.angle_to(truth)) < 3.0 and fused.distance(truth) < 0.004
    assert np.degrees(fuse(dets, 0.03).angle_to(truth)) > np.degrees(fused.angle_to(truth))  # unresolved: worse


# --- hardware -------------------------------------------------------------------------------


@pytest.fixture
def six_axis():
    register_backend("six_axis", SixAxisSettings, SixAxisBackend)
    yield
    unregister_backend("six_axis")


@pytest.fixture(scope="module")
def wrist_video(tmp_path_factory):
    """An MJPG video of what the wrist camera sees with the hand over block_1; the hand's pose, the truth."""
    c = Workcell(_recipe(), seed=0)
    try:
        c.set_object_pose("block_1", Pose([0.50, 0.12, 0.02]))
        c.set_object_pose("block_2", Pose([0.45, 0.06, 0.02]))
        ee = _move_hand(c, ABOVE_1)
        image = c.render(c.recipe.cameras[0])
        truth = {k: p.position.copy() for k, p in c.object_poses().items()}
    finally:
        c.close()
    path = tmp_path_factory.mktemp("wrist") / "wrist.avi"
    out = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 10.0, (640, 480))
    for _ in range(80):
        out.write(cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
    out.release()
    return path, ee, truth


def _hardware_recipe(video: Path):
    data = _recipe().model_dump(exclude={"source"})
    data["robot"] = {"backend": "six_axis"}
    data["cameras"] = [{**WRIST, "kind": "opencv", "device": str(video)}]
    return parse_recipe(data)


def test_a_hardware_wrist_camera_is_placed_with_the_sampled_hand(six_axis, wrist_video):
    video, ee, truth = wrist_video
    rig = make_rig(_hardware_recipe(video), objects="auto")  # detect: true makes it a detection camera
    try:
        assert isinstance(rig.tracker, EePoseSampler)
        rig.backend.arm.pose = ee  # the hand stands where the video was taken
        seen = {}
        deadline = time.monotonic() + 60.0  # a hang guard: it stops once every block was seen
        while time.monotonic() < deadline and set(seen) != set(truth):
            for s in rig.tracker.update(time.monotonic()):  # as the loop does each control tick
                seen[s.key] = s.pose.position
            time.sleep(0.01)
    finally:
        rig.close()
    assert set(seen) == set(truth)
    for key, position in truth.items():
        assert np.linalg.norm(seen[key] - position) < 0.006, (key, seen[key], position)


def test_a_hardware_wrist_frame_without_the_hand_pose_is_not_searched(six_axis, wrist_video):
    video, _, _ = wrist_video
    recipe = _hardware_recipe(video)
    vision = HardwareVision(recipe, [], recipe.cameras, links=PoseHistory())  # nothing sampled
    try:
        deadline = time.monotonic() + 60.0  # a hang guard: it stops at the third frame
        while time.monotonic() < deadline and vision.stats["wrist"].counts.unplaced < 3:
            time.sleep(0.05)
        assert vision.poll() == [] and vision.stats["wrist"].counts.unplaced >= 3
    finally:
        vision.close()


def test_pose_history_interpolates_and_refuses_what_it_cannot_know():
    h = PoseHistory(keep_s=1.0, max_extrapolation_s=0.05)
    assert h.link_pose("ee", 0) is None
    h.add(1_000_000_000, Pose([0.0, 0.0, 0.0]))
    h.add(1_100_000_000, Pose([0.1, 0.0, 0.0]))
    assert np.allclose(h.link_pose("ee", 1_025_000_000).position, [0.025, 0, 0])
    assert np.allclose(h.link_pose("ee", 1_140_000_000).position, [0.1, 0, 0])  # held a little past the last
    assert h.link_pose("ee", 1_200_000_000) is None  # too far past the last sample
    assert h.link_pose("ee", 900_000_000) is None  # before the first
    assert h.link_pose("wrist_link", 1_050_000_000) is None  # only the end effector is sampled
    h.add(2_500_000_000, Pose([0.2, 0.0, 0.0]))  # drops what is older than keep_s
    assert h.link_pose("ee", 1_050_000_000) is None


def test_a_bad_mount_is_refused():
    with pytest.raises(RecipeError, match="mount"):
        parse_recipe({**_recipe().model_dump(exclude={"source"}), "cameras": [dict(WRIST, mount="elbow")]})


def test_the_recorded_tf_follows_the_hand():
    from democollect.core.tap import RobotSample
    from democollect.episodes import channels as ch
    from democollect.episodes.mcap_tap import McapTap

    recipe = _recipe()
    spec = recipe.cameras[0]

    class Cameras:  # the recording asks for frames; none arrive (this test looks at /tf only)
        specs = {spec.name: spec}

        def capture(self, t_ns, names):
            return True

        def frames(self):
            return []

    logged = []

    class Sink:
        def log(self, topic, message, log_time_ns, publish_time_ns=None):
            logged.append((topic, message))

    tap = McapTap(Sink(), recipe, Cameras())
    ee = Pose([0.5, 0.1, 0.3], [1.0, 0.0, 0.0, 0.0])
    tap.tick(0.0, 1, RobotSample(ee, 0.08, np.zeros(7), np.zeros(7)), [], {})
    tf = next(m for topic, m in logged if topic == ch.TF)
    cam = next(t for t in tf["transforms"] if t["child_frame_id"].endswith("wrist"))
    expected = ee.compose(camera_pose(spec)).position
    assert np.allclose([cam["translation"][k] for k in "xyz"], expected)
