"""The recording of a scene tracked as one array (an ObjectTable) takes no per-object Python work on
the loop thread and writes the same messages: /objects/state packed (its JSON as orjson gives it, and
in files its CBOR as cbor2 gives it), /tf with a transform per shown object, /scene with cubes locked
to the objects' frames."""

from __future__ import annotations

from pathlib import Path

import cbor2
import numpy as np
import orjson
import pytest
from mcap.reader import make_reader

from democollect.bench.kinematic_scene import KinematicScene
from democollect.bench.latency_bench import recipe_with_objects
from democollect.core.tap import RobotSample
from democollect.episodes import channels as ch
from democollect.episodes import foxglove as fox
from democollect.episodes.mcap_tap import FOXGLOVE_MAX_OBJECTS, McapTap
from democollect.episodes.reader import read_episode
from democollect.episodes.recorder import Recorder
from democollect.geometry import Pose
from democollect.streams import object_states


class _ListSink:
    def __init__(self) -> None:
        self.messages: list[tuple[str, dict]] = []

    def log(self, topic: str, message: dict, log_time_ns: int, publish_time_ns: int | None = None) -> None:
        self.messages.append((topic, message))

    def last(self, topic: str) -> dict:
        return [m for t, m in self.messages if t == topic][-1]


def _scene(n: int) -> KinematicScene:
    kin = KinematicScene(np.array([0.3, -0.3, 0.0]), np.array([0.7, 0.3, 0.4]), seed=3)
    kin.spawn(n)
    return kin


def test_packed_states_encode_as_orjson_would_and_follow_a_new_key_list() -> None:
    kin = _scene(2000)  # 104 kB of rows: base64 in several pieces
    msg = object_states(kin.update(0.0))
    plain = orjson.dumps({"keys": msg["keys"], "packed": ch._default(msg["packed"])})
    assert ch.encode_message(msg) == plain
    kin.spawn(2)  # a new key list: the cached keys' JSON must not be reused
    msg2 = object_states(kin.update(0.1))
    decoded = ch.decode_message(ch.encode_message(msg2))
    assert decoded["keys"] == kin.keys and len(ch.object_state_entries(decoded)) == 2002
    ch.validate_message(ch.OBJECT_STATES, msg2)


@pytest.mark.parametrize("n", [0, 1, 5, 2000])  # rows of 0, 52, 260, 104,000 bytes: each CBOR length form
def test_packed_states_record_as_the_cbor_cbor2_writes(n: int) -> None:
    kin = _scene(n)
    msg = object_states(kin.update(0.0))
    encoding, data = ch.encode_record(msg)
    assert encoding == ch.PACKED_ENCODING and data == cbor2.dumps(msg)
    assert ch.decode_record(encoding, data) == msg
    kin.spawn(1)  # a new key list: the cached keys' CBOR must not be reused
    msg2 = object_states(kin.update(0.1))
    assert ch.encode_record(msg2)[1] == cbor2.dumps(msg2)
    assert ch.encode_record({"objects": []}) == (ch.MESSAGE_ENCODING, b'{"objects":[]}')  # the list form stays JSON


def test_a_recorded_table_reads_back_from_its_cbor_channel(tmp_path: Path) -> None:
    kin = _scene(300)
    path = tmp_path / "table.mcap"
    rec = Recorder(path, {"task": "t"})
    tables = []
    for k in range(5):
        table = kin.update(0.01 * k)
        tables.append(table.rows.copy())
        rec.log(ch.OBJECT_STATES, object_states(table), 1_000 + k)
        rec.log(ch.ROBOT_STATE, {"x": k}, 1_000 + k)
    rec.log(ch.OBJECT_STATES, {"objects": []}, 2_000)  # the list form, in the same file: a JSON channel beside it
    summary = rec.close({"label": "success"})
    assert summary.complete and summary.invalid == 0 and summary.topics[ch.OBJECT_STATES] == 6
    with open(path, "rb") as f:
        channels = make_reader(f).get_summary().channels.values()
    states = sorted((c.message_encoding, c.schema_id) for c in channels if c.topic == ch.OBJECT_STATES)
    assert states[0] == (ch.PACKED_ENCODING, 0) and states[1][0] == ch.MESSAGE_ENCODING and states[1][1] != 0
    recorded = read_episode(path, topics=[ch.OBJECT_STATES]).topic(ch.OBJECT_STATES)
    assert [t for t, _ in recorded] == [1_000, 1_001, 1_002, 1_003, 1_004, 2_000]
    for (_, m), rows in zip(recorded, tables):
        entries = ch.object_state_entries(m)
        assert [e["key"] for e in entries] == kin.keys
        assert np.allclose([e["pose"]["position"] for e in entries], rows[:, 0:3], atol=1e-6)
        assert np.allclose([e["velocity"] for e in entries], rows[:, 7:10], atol=1e-6)
    assert recorded[-1][1] == {"objects": []}


def _robot() -> RobotSample:
    return RobotSample(Pose.trusted(np.array([0.5, 0.0, 0.3]), np.array([0.0, 0.0, 0.0, 1.0])), 0.04,
                       np.zeros(7), np.zeros(7))


def test_tf_and_scene_of_a_table_match_the_per_object_path_and_validate() -> None:
    kin = _scene(FOXGLOVE_MAX_OBJECTS + 20)
    recipe = recipe_with_objects(1)
    table = kin.update(0.0)
    fast, slow = _ListSink(), _ListSink()
    for sink, objects in ((fast, table), (slow, list(table))):  # a list of ObjectState takes the per-object path
        tap = McapTap(sink, recipe, descriptors=kin.descriptors)  # every block described, as in the bench
        tap.tick(1.0, 1_000_000_000, _robot(), objects, {})
    tf_fast = ch.decode_message(ch.encode_message(fast.last(ch.TF)))["transforms"]  # built when encoded
    tf_slow = ch.decode_message(ch.encode_message(slow.last(ch.TF)))["transforms"]
    assert [t["child_frame_id"] for t in tf_fast] == [t["child_frame_id"] for t in tf_slow]
    assert len(tf_fast) == FOXGLOVE_MAX_OBJECTS + 1  # ee and the first objects
    for a, b in zip(tf_fast, tf_slow):
        assert a["parent_frame_id"] == b["parent_frame_id"] and a["timestamp"] == b["timestamp"]
        assert np.allclose(list(a["translation"].values()), list(b["translation"].values()))
        assert np.allclose(list(a["rotation"].values()), list(b["rotation"].values()))
    scene_fast = ch.decode_message(ch.encode_message(fast.last(ch.SCENE)))  # the cubes' JSON spliced in when encoded
    assert scene_fast["entities"][-1] == slow.last(ch.SCENE)["entities"][-1]  # the gripper, last
    cubes = [e for e in scene_fast["entities"] if e["id"].startswith("object/")]
    world = {e["id"]: e for e in slow.last(ch.SCENE)["entities"]}
    assert [e["id"] for e in cubes] == [fox.object_entity_id(k) for k in table.keys[:FOXGLOVE_MAX_OBJECTS]]
    for e in cubes:  # drawn in the object's own frame, which /tf moves
        assert e["frame_locked"] and e["frame_id"] == e["id"]
        assert e["cubes"][0]["size"] == world[e["id"]]["cubes"][0]["size"]
        assert e["cubes"][0]["color"] == world[e["id"]]["cubes"][0]["color"]
    for topic in (ch.TF, ch.SCENE, ch.OBJECT_STATES):
        ch.validate_message(topic, fast.last(topic))


def test_table_transforms_json_escapes_keys_and_matches_frame_transform() -> None:
    keys = ["a%b", 'q"uote', "\u00fc", "o7ps"]  # a % in the byte template, a quote and non-ASCII in JSON
    rows = np.array([[0.1, -0.2, 0.3, 0.0, 0.0, 0.0, 1.0], [1e-9, 2.5, -3.0, 0.5, 0.5, 0.5, 0.5],
                     [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0], [7.0, 8.0, 9.0, 0.0, 1.0, 0.0, 0.0]])
    ee = Pose.trusted(np.array([0.5, 0.0, 0.3]), np.array([0.0, 0.0, 0.0, 1.0]))
    for n in (4, 0, 4):  # the template again after another key list
        got = orjson.loads(ch.encode_message(fox.TableFrameTransforms(123_000_000_456, ee, keys[:n], rows[:n])))
        want = fox.frame_transforms(123_000_000_456, ee, dict(zip(keys[:n], rows[:n])))
        assert got == orjson.loads(orjson.dumps(want))
        ch.validate_message(ch.TF, got)


def test_a_deleted_object_leaves_the_table_scene() -> None:
    kin = _scene(5)
    sink = _ListSink()
    tap = McapTap(sink, recipe_with_objects(1), descriptors=kin.descriptors)
    table = kin.update(0.0)
    tap.tick(1.0, 1_000_000_000, _robot(), table, {})
    smaller = type(table)(table.keys[1:], table.rows[1:])
    tap.tick(2.0, 2_000_000_000, _robot(), smaller, {})
    scene = ch.decode_message(ch.encode_message(sink.last(ch.SCENE)))
    assert [d["id"] for d in scene["deletions"]] == [fox.object_entity_id(table.keys[0])]
    assert fox.object_entity_id(table.keys[0]) not in {e["id"] for e in scene["entities"]}
