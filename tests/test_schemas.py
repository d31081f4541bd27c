"""The MCAP channel schemas, and every message the helpers build validating against them."""

from __future__ import annotations

import json

import jsonschema
import numpy as np
import pytest

from democollect.bench.record_bench import sample_tick
from democollect.episodes import channels as ch
from democollect.episodes import foxglove as fox
from democollect.geometry import Pose
from democollect.vision.base import ObjectState

T = 1_700_000_000_123_456_789


def test_every_schema_file_is_a_valid_json_schema_named_after_itself() -> None:
    files = sorted(ch.SCHEMA_DIR.glob("*.json"))
    assert {f.stem for f in files} == set(ch.schema_names())
    for f in files:
        schema = json.loads(f.read_text())
        assert schema["title"] == f.stem
        jsonschema.validators.validator_for(schema, default=jsonschema.Draft202012Validator).check_schema(schema)
        assert "$ref" not in f.read_text()  # self-contained: each MCAP Schema record carries one file


def test_topics_map_to_schemas() -> None:
    assert ch.schema_name("/robot/state") == "democollect.RobotState"
    assert ch.schema_name(ch.camera_image_topic("front")) == "foxglove.CompressedImage"
    assert ch.schema_name("/camera/wrist_1/calibration") == "foxglove.CameraCalibration"
    for bad in ["/camera/a b/image", "/camera/x/depth", "/robot", ""]:
        with pytest.raises(ch.UnknownTopicError):
            ch.schema_name(bad)
    with pytest.raises(ValueError):
        ch.camera_image_topic("../etc")


def test_foxglove_schemas_are_the_upstream_ones() -> None:
    img = ch.load_schema("foxglove.CompressedImage")
    assert img["properties"]["data"]["contentEncoding"] == "base64"
    assert set(img["required"]) == {"timestamp", "frame_id", "data", "format"}
    entity = ch.load_schema("foxglove.SceneUpdate")["properties"]["entities"]["items"]
    assert {"cubes", "frame_locked", "lifetime", "metadata"} <= set(entity["required"])
    tf = ch.load_schema("foxglove.FrameTransforms")["properties"]["transforms"]["items"]
    assert set(tf["required"]) == {"timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"}
    assert ch.load_schema("foxglove.CameraCalibration")["properties"]["P"]["minItems"] == 12


def test_sample_mix_validates() -> None:
    seen = set()
    for i in range(91):
        for topic, msg in sample_tick(i, T + i):
            ch.validate_message(topic, msg)
            seen.add(topic)
    assert len(seen) == 9


def test_foxglove_helpers_validate() -> None:
    pose = Pose([0.5, 0.1, 0.2], [0, 0, 0.3826834, 0.9238795])
    states = [ObjectState("block_1", pose), ObjectState("block_2", Pose([0.6, 0, 0.02]), visible=False)]
    cams = {"front": [1.2, 0, 0.5, 0, 0, 0, 1]}
    for objects in (states, {"block_1": pose}, [{"key": "block_1", "pose": {"position": [0, 0, 0], "orientation": [0, 0, 0, 1]}}]):
        ch.validate_message(ch.TF, fox.frame_transforms(T, pose, objects, cams))
    cubes = [{"key": "block_1", "pose": pose, "size": [0.04] * 3, "color": [0.85, 0.1, 0.1, 1.0], "name": "red block"},
             {"key": "target_1", "pose": pose.to_list(), "size": np.array([0.04] * 3), "color": (0.1, 0.2, 0.85, 0.3)}]
    ch.validate_message(ch.SCENE, fox.scene_update(T, cubes, deleted_keys=["block_9"], gripper_width=0.03))
    ch.validate_message(ch.SCENE, fox.scene_update(T))
    ch.validate_message("/camera/front/image", fox.compressed_image(T, fox.camera_frame("front"), b"\xff\xd8jpeg"))
    K = np.array([[300.0, 0, 160], [0, 300, 120], [0, 0, 1]])
    ch.validate_message("/camera/front/calibration", fox.camera_calibration(T, "camera/front", 320, 240, K, [0.0] * 5))


def test_validation_can_fail() -> None:
    _, goal = sample_tick(1, T)[0]
    for broken, where in [
        ({k: v for k, v in goal.items() if k != "seq"}, "seq"),
        (goal | {"gripper_width": "wide"}, "gripper_width"),
        (goal | {"extra": 1}, "extra"),
        (goal | {"finger_bends": [0.1, 0.2]}, "finger_bends"),
        (goal | {"buttons": {"pause": True}}, "buttons"),
    ]:
        with pytest.raises(ValueError, match="headset/goal"):
            ch.validate_message(ch.HEADSET_GOAL, broken)
    with pytest.raises(ValueError, match="label"):
        ch.validate_message(ch.EPISODE_EVENT, {"event": "label", "index": 0, "label": "great", "reason": None})
    scene = fox.scene_update(T, [{"key": "a", "pose": Pose(), "size": [1, 1, 1], "color": [1, 1, 1, 1]}])
    del scene["entities"][0]["spheres"]
    with pytest.raises(ValueError, match="spheres"):
        ch.validate_message(ch.SCENE, scene)


def test_frame_transforms_and_scene_content() -> None:
    pose = Pose([0.5, 0.1, 0.2], [0, 0, 0.3826834, 0.9238795])
    tf = fox.frame_transforms(T, pose, [ObjectState("block_1", Pose([0.6, 0.0, 0.02]))])["transforms"]
    assert [(t["parent_frame_id"], t["child_frame_id"]) for t in tf] == [("world", "ee"), ("world", "object/block_1")]
    assert tf[0]["timestamp"] == {"sec": 1_700_000_000, "nsec": 123_456_789}
    assert tf[0]["translation"] == {"x": 0.5, "y": 0.1, "z": 0.2}
    assert tf[0]["rotation"]["w"] == pytest.approx(0.9238795)
    assert tf[1]["translation"]["x"] == pytest.approx(0.6)
    scene = fox.scene_update(T, [{"key": "b", "pose": pose, "size": [0.04, 0.05, 0.06], "color": [1, 0, 0, 0.5]}],
                             deleted_keys=["gone"], gripper_width=0.05)
    cube_entity, gripper = scene["entities"]
    assert cube_entity["id"] == "object/b" and cube_entity["frame_id"] == "world"
    assert cube_entity["cubes"][0]["size"] == {"x": 0.04, "y": 0.05, "z": 0.06}
    assert cube_entity["cubes"][0]["color"] == {"r": 1.0, "g": 0.0, "b": 0.0, "a": 0.5}
    assert scene["deletions"] == [{"timestamp": fox.time_msg(T), "type": 0, "id": "object/gone"}]
    assert gripper["frame_id"] == "ee" and gripper["frame_locked"] is True
    ys = sorted(c["pose"]["position"]["y"] for c in gripper["cubes"])
    assert ys[1] - ys[0] == pytest.approx(0.05 + 0.012)  # fingers apart by the width plus one finger
    with pytest.raises(ValueError):
        fox.time_msg(-1)
    with pytest.raises(ValueError):
        fox.pose_parts([1, 2, 3])


def test_the_loop_message_builders_validate() -> None:
    """The lead's builders in democollect/streams.py produce what the schemas describe."""
    streams = pytest.importorskip("democollect.streams")
    pose = Pose([0.5, 0.1, 0.2])
    ch.validate_message(ch.ROBOT_COMMAND, streams.robot_command(3, pose, 0.04, "accepted"))
    ch.validate_message(ch.ROBOT_STATE, streams.robot_state(pose, 0.04, np.zeros(7), np.zeros(7)))
    ch.validate_message(ch.OBJECT_STATES, streams.object_states([ObjectState("b", pose)]))
    ch.validate_message(ch.OBJECT_LIFECYCLE, streams.object_lifecycle("create", "b", "block", (0.04,) * 3, (1, 0, 0, 1), "b"))
    ch.validate_message(ch.OBJECT_LIFECYCLE, streams.object_lifecycle("delete", "b"))
    ch.validate_message(ch.LINK_EVENT, streams.link_event("lost", None, "timeout"))
    ch.validate_message(ch.EPISODE_EVENT, streams.episode_event("label", 2, "success", "operator"))
