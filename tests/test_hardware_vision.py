"""A hardware station with real camera kinds: tracked objects from AprilTags, sent and recorded.

The camera is the `opencv` kind on a video file of rendered stack_blocks tags, read through
the real cv2.VideoCapture; the robot is the six-axis test backend (tests/test_backend_registry.py),
so make_rig builds the hardware rig: HardwareVision threads, the TagTracker, the recording.
RealSense: the same rig over the pyrealsense2 fake (tests/fake_pyrealsense2.py).
"""

from __future__ import annotations

import copy
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from democollect import streams
from democollect.episodes import channels as ch
from democollect.episodes.mcap_tap import McapTap
from democollect.episodes.recorder import Recorder
from democollect.recipes import RECIPES_DIR, RecipeError, camera_kinds, parse_recipe
from democollect.rig import make_rig
from democollect.robots.registry import register_backend, unregister_backend
from democollect.vision.tracker import TagTracker
from tests import fake_pyrealsense2
from tests.loop_harness import station_and_driver
from tests.test_backend_registry import SixAxisBackend, SixAxisSettings
from tests.test_recording_schemas import invalid_messages

FPS = 10.0


@pytest.fixture
def six_axis():
    register_backend("six_axis", SixAxisSettings, SixAxisBackend)
    yield
    unregister_backend("six_axis")


def _base() -> dict:
    return yaml.safe_load((RECIPES_DIR / "stack_blocks.yaml").read_text())


def _tags_camera(data: dict) -> dict:
    return next(c for c in data["cameras"] if c["name"] == "tags")


@pytest.fixture(scope="module")
def tag_video(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, np.ndarray]]:
    """An MJPG video of the stack_blocks blocks seen by the recipe's `tags` camera; the blocks' true positions."""
    from democollect.sim.workcell import Workcell

    recipe = parse_recipe(_base())
    cell = Workcell(recipe, seed=3)
    try:
        spec = next(c for c in recipe.cameras if c.name == "tags")
        image = cell.render(spec)
        truth = {k: p.position.copy() for k, p in cell.poses().items() if k.startswith("block")}
    finally:
        cell.close()
    path = tmp_path_factory.mktemp("video") / "tags.avi"
    out = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), FPS, (spec.width, spec.height))
    for _ in range(int(FPS * 12)):  # 12 s at the recipe's rate
        out.write(cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
    out.release()
    return path, truth


def _hardware_recipe(video: Path, **camera) -> dict:
    data = _base()
    data["robot"] = {"backend": "six_axis"}
    cam = {**_tags_camera(data), "kind": "opencv", "device": str(video), "fps": FPS, "record": True, **camera}
    data["cameras"] = [cam]
    return data


def test_opencv_and_realsense_are_recipe_camera_kinds() -> None:
    assert camera_kinds() == ["opencv", "realsense", "sim"]
    data = _base()
    data["cameras"] = [{**_tags_camera(data), "kind": "opencv"}]
    with pytest.raises(RecipeError, match="device"):  # an OpenCV camera needs its device
        parse_recipe(data)
    data["cameras"][0].update(device=0, camera_matrix=[[500, 0, 320], [0, 500, 240]])
    with pytest.raises(RecipeError, match="3x3"):
        parse_recipe(data)
    data["cameras"][0]["camera_matrix"] = [[500, 0, 319.5], [0, 500, 239.5], [0, 0, 1]]
    cam = parse_recipe(data).cameras[0]
    assert cam.kind == "opencv" and cam.device == 0
    rs = parse_recipe({**data, "cameras": [{**_tags_camera(_base()), "kind": "realsense", "serial_number": "123"}]})
    assert rs.cameras[0].serial_number == "123" and rs.cameras[0].kind == "realsense"


def test_a_hardware_session_sends_and_records_tracked_objects(six_axis, tag_video, tmp_path: Path) -> None:
    video, truth = tag_video
    recipe = parse_recipe(_hardware_recipe(video))
    path = tmp_path / "hw.mcap"
    with station_and_driver(recipe, objects="auto") as (station, driver):  # auto: vision, the camera sees the tags
        assert isinstance(station.rig.tracker, TagTracker)
        recorder = Recorder(path, {"task": recipe.name, "recipe": recipe.to_yaml(), "start_time_ns": str(time.time_ns())})
        recorder.log(ch.EPISODE_EVENT, streams.episode_event("start", 1), time.time_ns())
        station.begin_recording(McapTap(recorder, recipe, station.rig.cameras))
        driver.send(None)  # hello: the station sends the scene from now on
        seen: dict[str, np.ndarray] = {}
        deadline = time.monotonic() + 60.0  # a hang guard: it stops once every block was tracked
        while time.monotonic() < deadline and set(seen) != set(truth):
            driver.run(0.2)
            for obj in station.objects():
                if obj.visible:
                    seen[obj.key] = obj.pose.position
        driver.run(0.5)
        station.end_recording()
        t_ns = time.time_ns()
        recorder.log(ch.EPISODE_EVENT, streams.episode_event("stop", 1, "failure", "test"), t_ns)
        recorder.close({"stop_time_ns": str(t_ns), "label": "failure"})
        sent = set(driver.scene.known_keys)
        stats = station.rig.cameras.stats["tags"]
    assert set(seen) == set(truth), f"tracked {sorted(seen)}; camera {stats}"
    for key, position in truth.items():
        assert np.linalg.norm(seen[key] - position) < 0.005, (key, seen[key], position)
    assert set(truth) <= sent  # the headset was sent the tracked blocks
    problems, counts, _ = invalid_messages(path)
    assert not problems, problems[:5]
    assert counts[ch.OBJECT_DETECTIONS] > 0 and counts[ch.camera_image_topic("tags")] > 0
    assert counts[ch.camera_calibration_topic("tags")] == 1


def test_a_hardware_rig_refuses_vision_without_a_camera_that_reads_the_tags(six_axis, tag_video) -> None:
    video, _ = tag_video
    far = parse_recipe(_hardware_recipe(video, fov_deg=150))  # so wide the tags are ~3 px: unreadable
    with pytest.raises(RecipeError, match="no opencv or realsense camera sees"):
        make_rig(far, objects="vision")
    rig = make_rig(far, objects="auto")  # auto falls back: no objects, the frames still recorded
    try:
        assert not isinstance(rig.tracker, TagTracker) and rig.cameras is not None and rig.tracker.update(0.0) == []
    finally:
        rig.close()


def test_a_hardware_rig_over_a_realsense(six_axis, monkeypatch) -> None:
    """The realsense kind through the fake SDK: frames flow into the recording source."""
    monkeypatch.setitem(sys.modules, "pyrealsense2", fake_pyrealsense2)
    data = _base()
    data["robot"] = {"backend": "six_axis"}
    data["cameras"] = [{**_tags_camera(data), "kind": "realsense", "fps": 30, "record": True}]
    monkeypatch.setattr(fake_pyrealsense2, "DEVICES", [fake_pyrealsense2.FakeDevice("123456")])
    rig = make_rig(parse_recipe(copy.deepcopy(data)), objects="truth")
    try:
        rig.cameras.capture(time.time_ns(), ["tags"])
        deadline, frames = time.monotonic() + 60.0, []  # a hang guard
        while not frames and time.monotonic() < deadline:
            time.sleep(0.05)
            frames = rig.cameras.frames()
        assert frames and frames[0].camera == "tags" and frames[0].jpeg[:2] == b"\xff\xd8"
    finally:
        rig.close()


def test_a_camera_that_stops_ends_its_thread_and_says_why(tag_video, tmp_path: Path) -> None:
    """The end of a video (as an unplugged camera): counted, the thread ends, the rest goes on."""
    from democollect.vision.hardware import HardwareVision

    video, _ = tag_video
    src, short = cv2.VideoCapture(str(video)), tmp_path / "short.avi"
    out = cv2.VideoWriter(str(short), cv2.VideoWriter_fourcc(*"MJPG"), FPS, (640, 480))
    for _ in range(5):
        ok, bgr = src.read()
        assert ok
        out.write(bgr)
    out.release()
    src.release()
    recipe = parse_recipe({**_hardware_recipe(short), "robot": _base()["robot"]})  # the specs only: no rig
    spec = recipe.cameras[0]
    vision = HardwareVision(recipe, record=[spec], detect=[spec])
    try:
        deadline = time.monotonic() + 60.0  # a hang guard: it stops at the error
        while vision.stats["tags"].error is None and time.monotonic() < deadline:
            time.sleep(0.05)
        stats = vision.stats["tags"]
        assert stats.frames == 5 and "no frame" in (stats.error or "")
        found = vision.poll()
        assert {d.key for d in found} == {"block_1", "block_2"} and stats.detections == len(found) == 10
        assert vision.recent_detections == found and vision.poll() == []
    finally:
        vision.close()
