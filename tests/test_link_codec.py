"""The binary codec of link protocol v1: round trips, frames on the wire, malformed input, JSON form."""

from __future__ import annotations

import functools
import json
import math
import re
import struct
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from democollect.geometry import (
    Pose,
    quat_angle,
    quat_from_euler,
    world_angular_to_unity,
    world_to_unity,
    world_vector_to_unity,
)
from democollect.link import codec
from democollect.link.codec import (
    HEADER,
    HEADER_SIZE,
    CodecError,
    decode_datagram,
    decode_header,
    decode_headset_frame,
    decode_payload,
    decode_station_update,
    encode_datagrams,
    encode_headset_frame,
    encode_station_update,
)
from democollect.link.messages import (
    BUTTON_NAMES,
    BlockReason,
    Buttons,
    EpisodeLabel,
    EpisodeState,
    EpisodeStatus,
    GoalFeedback,
    GoalStatus,
    HeadsetFrame,
    LinkState,
    ObjectCreate,
    ObjectDescriptor,
    ObjectUpdate,
    StationUpdate,
)

ROOT = Path(__file__).resolve().parent.parent

# Values that float32 holds exactly, so positions and scalars round-trip bit for bit.
f32 = st.floats(-5.0, 5.0, allow_nan=False, width=32)
unit32 = st.floats(0.0, 1.0, width=32)
vec3 = st.lists(f32, min_size=3, max_size=3).map(np.array)
quat = st.lists(st.floats(-1, 1), min_size=4, max_size=4).filter(lambda q: np.linalg.norm(q) > 0.2)
poses = st.builds(Pose, vec3, quat)
keys = st.text(max_size=12)
u32 = st.integers(0, 2**32 - 1)
i64 = st.integers(-(2**63), 2**63 - 1)

buttons = st.builds(
    Buttons,
    st.booleans(), st.booleans(), st.booleans(), st.booleans(), st.booleans(),
    st.tuples(*[st.integers(0, 255)] * 5),
)
headset_frames = st.builds(
    HeadsetFrame,
    goal_pose=poses,
    gripper_width=unit32,
    controller_pose=poses,
    buttons=buttons,
    finger_bends=st.none() | st.lists(unit32, min_size=5, max_size=5).map(np.array),
    known_keys=st.lists(keys, max_size=12),
    unknown_keys=st.lists(keys, max_size=4),
    station_seq_ack=u32,
)
descriptors = st.builds(
    ObjectDescriptor,
    st.sampled_from(["block", "sphere", "cylinder"]),
    st.tuples(unit32, unit32, unit32),
    st.tuples(unit32, unit32, unit32, unit32),
    st.text(max_size=20),
)
station_updates = st.builds(
    StationUpdate,
    hand_pose=poses,
    gripper_width=unit32,
    goal=st.builds(GoalFeedback, st.sampled_from(GoalStatus), st.sampled_from(BlockReason), st.text(max_size=60), u32, i64),
    objects=st.lists(st.builds(ObjectUpdate, keys, poses, vec3, vec3), max_size=40),
    creates=st.lists(st.builds(ObjectCreate, keys, descriptors), max_size=5),
    deletes=st.lists(keys, max_size=5),
    episode=st.builds(
        EpisodeStatus,
        st.sampled_from(EpisodeState), u32, u32, st.floats(0, 1e4, width=32),
        st.sampled_from(EpisodeLabel), st.booleans(), st.sampled_from(LinkState),
    ),
)


def assert_same(a: object, b: object, path: str = "") -> None:
    """Deep comparison of to_dict() forms; quaternions up to sign, floats to float32 precision."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), path
        for k in a:
            if k == "orientation":
                assert quat_angle(np.array(a[k]), np.array(b[k])) < 1e-5, f"{path}.{k}"
            else:
                assert_same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{path}[{i}]")
    elif isinstance(a, float):
        assert math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-6), f"{path}: {a} != {b}"
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"


@settings(max_examples=100, deadline=None)
@given(headset_frames, st.integers(1, 2**32 - 1), u32, i64)
def test_headset_frame_round_trip(m: HeadsetFrame, session: int, seq: int, sent: int) -> None:
    m.session_id, m.seq, m.sent_ns = session, max(seq, 1), sent
    (datagram,) = encode_datagrams(m)  # a headset frame with a dozen keys fits one datagram
    back = decode_datagram(datagram)
    assert isinstance(back, HeadsetFrame)
    assert_same(m.to_dict(), back.to_dict())
    # float32-exact values come back exactly, through both frame changes
    assert np.array_equal(back.goal_pose.position, m.goal_pose.position)
    assert back.gripper_width == m.gripper_width


@settings(max_examples=60, deadline=None)
@given(station_updates)
def test_station_update_round_trip(m: StationUpdate) -> None:
    back = decode_station_update(encode_station_update(m))
    assert_same(m.to_dict(), back.to_dict())
    for a, b in zip(m.objects, back.objects):
        assert np.array_equal(a.pose.position, b.pose.position)
        assert np.array_equal(a.velocity, b.velocity) and np.array_equal(a.angular_velocity, b.angular_velocity)


def test_decoded_poses_are_ordinary_poses() -> None:
    # The codec builds Poses without re-running Pose.__post_init__; they must be indistinguishable.
    p = Pose([0.4, -0.1, 0.3], quat_from_euler(0.3, -0.2, 2.0))
    back = decode_headset_frame(encode_headset_frame(HeadsetFrame(goal_pose=p))).goal_pose
    ref = Pose(back.position, back.orientation)
    assert type(back) is Pose and np.array_equal(ref.orientation, back.orientation)
    assert np.array_equal(ref.position, back.position)
    assert back.compose(back.inverse()).distance(Pose()) < 1e-9
    assert np.linalg.norm(back.orientation) == pytest.approx(1.0) and back.orientation[3] >= 0


def test_wire_carries_unity_frame() -> None:
    goal = Pose([0.55, 0.12, 0.31], quat_from_euler(0.2, -0.5, 1.1))
    ctrl = Pose([0.3, -0.2, 0.9], quat_from_euler(-0.4, 0.1, -2.0))
    payload = encode_headset_frame(HeadsetFrame(goal_pose=goal, controller_pose=ctrl, gripper_width=0.05))
    v = struct.unpack_from("<15f", payload)
    for wire, pose in ((v[0:7], goal), (v[8:15], ctrl)):
        u = world_to_unity(pose)
        assert np.allclose(wire[0:3], u.position, atol=1e-6)
        assert quat_angle(np.array(wire[3:7]), u.orientation) < 1e-5
    assert v[7] == pytest.approx(0.05)

    obj = ObjectUpdate("b", goal, np.array([0.1, 0.2, 0.3]), np.array([-0.3, 0.5, 0.7]))
    payload = encode_station_update(StationUpdate(hand_pose=ctrl, objects=[obj]))
    hand = struct.unpack_from("<7f", payload)
    u = world_to_unity(ctrl)
    assert np.allclose(hand[0:3], u.position, atol=1e-6) and quat_angle(np.array(hand[3:7]), u.orientation) < 1e-5
    # after the fixed part (62 bytes), the empty reason text (1), the key count (2) and key "b" (2)
    rec = struct.unpack_from("<13f", payload, 62 + 1 + 2 + 2)
    u = world_to_unity(goal)
    assert np.allclose(rec[0:3], u.position, atol=1e-6) and quat_angle(np.array(rec[3:7]), u.orientation) < 1e-5
    assert np.allclose(rec[7:10], world_vector_to_unity(obj.velocity), atol=1e-6)
    assert np.allclose(rec[10:13], world_angular_to_unity(obj.angular_velocity), atol=1e-6)


def test_fixed_sizes_match_the_spec() -> None:
    assert HEADER_SIZE == 28
    assert len(encode_headset_frame(HeadsetFrame())) == 91 + 2 + 2
    assert len(encode_station_update(StationUpdate())) == 62 + 1 + 2 + 2 + 2 + 16  # ... + deletes + drops


# ---------------------------------------------------------------- malformed input


def _headset_datagram(**kw: object) -> bytes:
    m = HeadsetFrame(known_keys=["block_1", "block_2"], finger_bends=np.full(5, 0.5), **kw)  # type: ignore[arg-type]
    m.session_id, m.seq, m.sent_ns = 7, 1, 1000
    return encode_datagrams(m)[0]


def _station_payload() -> bytes:
    return encode_station_update(
        StationUpdate(
            objects=[ObjectUpdate("a", Pose([0.1, 0.2, 0.3]))],
            creates=[ObjectCreate("c", ObjectDescriptor())],
            deletes=["d"],
            goal=GoalFeedback(GoalStatus.BLOCKED, BlockReason.WORKSPACE, "wall"),
        )
    )


def test_every_truncation_is_a_codec_error() -> None:
    hp = encode_headset_frame(HeadsetFrame(known_keys=["ab", "cd"], unknown_keys=["e"]))
    sp = _station_payload()
    for payload, decode in ((hp, decode_headset_frame), (sp, decode_station_update)):
        for cut in range(len(payload)):
            with pytest.raises(CodecError):
                decode(payload[:cut])
        with pytest.raises(CodecError, match="unexpected bytes"):
            decode(payload + b"\x00")


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=400), st.sampled_from([1, 2]))
def test_random_bytes_never_crash(data: bytes, msg_type: int) -> None:
    try:
        decode_payload(msg_type, data)
    except CodecError:
        pass


@settings(max_examples=200, deadline=None)
@given(st.data())
def test_corrupted_datagrams_never_crash(data: st.DataObject) -> None:
    d = bytearray(_headset_datagram())
    for _ in range(data.draw(st.integers(1, 4))):
        d[data.draw(st.integers(0, len(d) - 1))] = data.draw(st.integers(0, 255))
    try:
        decode_datagram(bytes(d))
    except CodecError:
        pass


@pytest.mark.parametrize(
    "field, value, match",
    [
        (0, b"XX", "magic"),
        (1, 2, "version"),
        (2, 9, "message type"),
        (4, 0, "sequence number 0"),
        (6, 5, "fragment 5 of 1"),
        (7, 0, "fragment 0 of 0"),
        (8, 3, "payload bytes"),
    ],
)
def test_bad_headers(field: int, value: object, match: str) -> None:
    d = _headset_datagram()
    h = list(HEADER.unpack_from(d))
    h[field] = value
    with pytest.raises(CodecError, match=match):
        decode_header(HEADER.pack(*h) + d[HEADER_SIZE:])
    with pytest.raises(CodecError, match="shorter"):
        decode_header(d[:10])


def test_non_finite_and_zero_values_are_refused() -> None:
    good = encode_headset_frame(HeadsetFrame(finger_bends=np.zeros(5)))
    nan = struct.pack("<f", float("nan"))
    for offset in (0, 12, 24, 28, 32, 56, 91 - 4):  # goal x, goal qx, goal qw, width, controller x, ..., last bend
        bad = good[:offset] + nan + good[offset + 4 :]
        with pytest.raises(CodecError, match="non-finite"):
            decode_headset_frame(bad)
    zero_quat = good[:12] + bytes(16) + good[28:]
    with pytest.raises(CodecError, match="zero quaternion"):
        decode_headset_frame(zero_quat)
    # a NaN bend with the bends flag clear is ignored (the bends are not there)
    no_bends = encode_headset_frame(HeadsetFrame())
    assert decode_headset_frame(no_bends[:71] + nan + no_bends[75:]).finger_bends is None


def test_bad_enums_bits_and_utf8() -> None:
    sp = bytearray(_station_payload())
    for offset in (32, 33, 46, 47, 49):  # status, reason, episode state, label, link state
        bad = bytearray(sp)
        bad[offset] = 200
        with pytest.raises(CodecError, match="undefined enum"):
            decode_station_update(bytes(bad))
    hp = bytearray(encode_headset_frame(HeadsetFrame(known_keys=["ab"])))
    bad = bytearray(hp)
    bad[60] = 0x20  # a sixth button
    with pytest.raises(CodecError, match="bitmask"):
        decode_headset_frame(bytes(bad))
    bad = bytearray(hp)
    bad[-4] = 0xFF  # first byte of key "ab"
    with pytest.raises(CodecError, match="UTF-8"):
        decode_headset_frame(bytes(bad))


def test_encode_refuses_what_the_wire_cannot_carry() -> None:
    with pytest.raises(ValueError, match="255"):
        encode_headset_frame(HeadsetFrame(known_keys=["k" * 256]))
    with pytest.raises(ValueError, match="out of range"):
        encode_headset_frame(HeadsetFrame(station_seq_ack=2**32))
    m = HeadsetFrame()
    m.session_id, m.seq = 2**32, 1
    with pytest.raises(ValueError, match="header field"):
        encode_datagrams(m)
    with pytest.raises(ValueError, match="badly shaped"):
        encode_station_update(StationUpdate(objects=[ObjectUpdate("a", Pose(), np.zeros(2))]))
    # free text is cut at a character boundary, not refused
    text = "é" * 200  # 400 bytes in UTF-8
    back = decode_station_update(encode_station_update(StationUpdate(goal=GoalFeedback(text=text))))
    assert back.goal.text == "é" * 127


def test_fragmented_datagram_needs_reassembly() -> None:
    m = StationUpdate(objects=[ObjectUpdate(f"object_{i}", Pose()) for i in range(100)])
    m.session_id, m.seq = 1, 1
    datagrams = encode_datagrams(m)
    assert len(datagrams) > 1 and all(len(d) <= HEADER_SIZE + 1200 for d in datagrams)
    with pytest.raises(CodecError, match="reassemble"):
        decode_datagram(datagrams[0])
    payload = b"".join(d[HEADER_SIZE:] for d in datagrams)
    assert len(decode_payload(2, payload).objects) == 100  # type: ignore[union-attr]


# ---------------------------------------------------------------- buttons


def test_press_counters_survive_lost_frames() -> None:
    b0 = Buttons()
    b = b0.press("success").press("discard").press("success")
    assert b.presses_since(b0) == {"pause": 0, "start_stop": 0, "success": 2, "failure": 0, "discard": 1}
    assert b.presses_since(None) == dict.fromkeys(BUTTON_NAMES, 0)  # first frame of a session: the baseline
    # wrap-around at 256
    many = b0
    for _ in range(300):
        many = many.press("pause")
    assert many.count("pause") == 300 % 256
    since = many.presses_since(Buttons(presses=(250, 0, 0, 0, 0)))
    assert since == dict.fromkeys(BUTTON_NAMES, 0) | {"pause": 300 % 256 - 250 + 256}
    assert Buttons(pause=True, discard=True).levels == 0b10001
    assert Buttons.from_levels(0b10001).held("discard")
    with pytest.raises(ValueError, match="unknown button"):
        b.press("eject")


# ---------------------------------------------------------------- JSON form


@functools.cache
def _validator(name: str) -> jsonschema.Draft202012Validator:
    schema = json.loads((ROOT / "schemas" / "link" / f"{name}.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


@settings(max_examples=30, deadline=None)
@given(headset_frames, station_updates)
def test_json_form_matches_schemas_and_round_trips(h: HeadsetFrame, s: StationUpdate) -> None:
    hd, sd = h.to_dict(), s.to_dict()
    _validator("headset_frame").validate(hd)
    _validator("station_update").validate(sd)
    assert_same(hd, HeadsetFrame.from_dict(json.loads(json.dumps(hd))).to_dict())
    assert_same(sd, StationUpdate.from_dict(json.loads(json.dumps(sd))).to_dict())


def test_schemas_are_strict() -> None:
    d = HeadsetFrame().to_dict()
    d["extra"] = 1
    with pytest.raises(jsonschema.ValidationError):
        _validator("headset_frame").validate(d)
    d = StationUpdate().to_dict()
    d["goal"]["status"] = "maybe"
    with pytest.raises(jsonschema.ValidationError):
        _validator("station_update").validate(d)


# ---------------------------------------------------------------- the worked example in docs/protocol.md


def example_headset_frame() -> HeadsetFrame:
    """The message of the worked example in docs/protocol.md."""
    m = HeadsetFrame(
        goal_pose=Pose([0.5, 0.0, 0.25], [1.0, 0.0, 0.0, 0.0]),  # hand pointing down
        gripper_width=0.04,
        controller_pose=Pose([0.5, 0.0, 0.25], [0.0, 0.0, 0.0, 1.0]),
        buttons=Buttons(success=True, presses=(0, 1, 1, 0, 0)),
        known_keys=["b1"],
        station_seq_ack=41,
    )
    m.session_id, m.seq, m.sent_ns = 0x01020304, 42, 1_700_000_000_000_000_000
    return m


def test_docs_hex_example_is_what_the_codec_sends() -> None:
    text = (ROOT / "docs" / "protocol.md").read_text()
    block = re.search(r"<!-- hex-example -->\s*```text\n(.*?)```", text, re.S)
    assert block, "docs/protocol.md lost its worked hex example"
    hexdigits = "".join(re.sub(r"^\s*[0-9a-f]{4}:", "", line).split("|")[0] for line in block.group(1).splitlines())
    assert bytes.fromhex(hexdigits) == encode_datagrams(example_headset_frame())[0]


def test_codec_module_is_the_only_frame_change() -> None:
    # "converted at the link, in one place": no other link module imports the frame helpers.
    for f in (ROOT / "democollect" / "link").glob("*.py"):
        if f.name != "codec.py":
            assert "unity" not in f.read_text().replace("Unity", ""), f.name
    assert codec._TO_UNITY_T.shape == (13, 13)
