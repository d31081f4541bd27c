"""The openvr text codec, the datagram budget, protocol detection on one port, and the goal feedback fixes."""

from __future__ import annotations

import numpy as np
import pytest

from democollect.geometry import Pose, quat_from_euler
from democollect.link.codec import CodecError, encode_datagrams
from democollect.link.datagrams import memory_pipe
from democollect.link.endpoint import HeadsetEndpoint
from democollect.link.messages import HeadsetFrame, ObjectCreate, ObjectDescriptor, ObjectUpdate, StationUpdate
from democollect.link.openvr_endpoint import FingerCalibration, OpenVRHeadsetEndpoint
from democollect.link.scene_packer import ScenePacker
from democollect.link.station_link import StationLink, sniff
from democollect.link.text_codec import (
    AppFrame,
    decode_headset_text,
    decode_station_update_text,
    encode_headset_text,
    encode_station_update_text,
    wire_rows,
)
from tests.openvr_reference_client import parse_station_message, robot_to_unity, unity_to_robot


def test_the_headset_text_is_the_apps_and_maps_as_the_reference_station_did() -> None:
    goal = Pose([0.45, -0.12, 0.3], quat_from_euler(3.0, 0.1, -0.4))
    text = encode_headset_text(AppFrame(goal, ["1", "2"], ["7"], half_width=0.025))
    lines = text.decode().split("\n")
    assert lines[0] == "_inventory\t1\t2" and lines[1] == "_unknown\t7" and lines[3] == "0.02500\t"
    pos, rot = lines[2].split("\t")
    assert pos.startswith("(") and ", " in pos and len(pos.split(", ")[0].split(".")[1]) == 5  # F5
    ux, uy, uz = (float(v) for v in pos.strip("()").split(", "))
    assert np.allclose(unity_to_robot((ux, uy, uz)), goal.position, atol=1e-5)  # robot = (z + 0.6, -x, y)
    qx, qy, qz, qw = (float(v) for v in rot.strip("()").split(", "))
    assert abs(abs(np.dot([-qz, qx, -qy, qw], goal.orientation)) - 1) < 1e-4  # robot q = (-z, x, -y, w)
    back = decode_headset_text(text)
    assert back.goal_pose.distance(goal) < 1e-4 and back.half_width == pytest.approx(0.025)
    assert back.known_keys == ["1", "2"] and back.unknown_keys == ["7"] and back.finger_angles is None
    hand = decode_headset_text(b"_inventory\n_unknown\n(0.00000, 0.30000, -0.10000)\t(1.00000, 0.00000, 0.00000, 0.00000)\n"
                               b"1.50000\t0.50000\t3.20000\t1.00000\t2.00000\t")
    assert np.allclose(hand.finger_angles, [1.5, 0.5, 3.2, 1.0, 2.0]) and hand.half_width is None
    assert np.allclose(FingerCalibration().bends(hand.finger_angles), [0.5, 0.0, 1.0, 0.5 / 2.7, 1.5 / 2.7])
    empty = decode_headset_text(b"_inventory\n_unknown\n(0.0, 0.3, -0.1)\t(0.0, 0.0, 0.0, 1.0)\n")
    assert empty.half_width is None and empty.finger_angles is None  # the app's finger line may be empty
    for bad in (b"_inventory\n_unknown\n(0, 0, 0)\n", b"hello", b"_inventory\n_unknown\n(0,0)\t(0,0,0,1)\n0.1\t",
                b"_inventory\n_unknown\n(0,0,0)\t(0,0,0,1)\n0.1\t0.2\t", b"\xff\xfe"):
        with pytest.raises(CodecError):
            decode_headset_text(bad)


def test_the_station_text_is_the_apps_format_in_the_reference_frame() -> None:
    obj = ObjectUpdate("3", Pose([0.5, 0.1, 0.02], quat_from_euler(0, 0, 0.7)), np.array([0.1, 0.2, 0.0]), np.array([0, 0, 1.0]))
    m = StationUpdate(hand_pose=Pose([0.6, 0.0, 0.3], [1, 0, 0, 0]), gripper_width=0.07, objects=[obj],
                      creates=[ObjectCreate("3", ObjectDescriptor("block", (0.04, 0.04, 0.04), (1.0, 0.0, 0.2, 1.0)))],
                      deletes=["9"])
    text = encode_station_update_text(m, 12)
    lines = text.decode().split("\n")
    assert lines[:3] == ["12", "_deleteItem\t9", "_newItem\tblock\t3\t0.04,0.04,0.04\t255,0,51,1"]
    key, pos, vel, rot, avel = lines[3].split("\t")
    assert key == "3" and np.allclose([float(v) for v in pos.split(",")], robot_to_unity((0.5, 0.1, 0.02)))
    assert np.allclose([float(v) for v in vel.split(",")], [-0.2, 0.0, 0.1])  # (-vy, vz, vx)
    q = obj.pose.orientation
    assert np.allclose([float(v) for v in rot.split(",")], [q[1], -q[2], -q[0], q[3]], atol=1e-6)
    assert np.allclose([float(v) for v in avel.split(",")], [0.0, -1.0, 0.0])  # (wy, -wz, -wx)
    assert lines[4] == "_hand\t0,0.3,0\t0,0,-1,0\t0.07"  # no -0 anywhere
    assert "-0," not in text.decode() and ",-0\t" not in text.decode()
    parsed = parse_station_message(text)  # the independent client reads it
    assert parsed.index == 12 and set(parsed.objects) == {"3"} and parsed.hand[2] == pytest.approx(0.07)
    index, back = decode_station_update_text(text)
    assert index == 12 and back.deletes == ["9"] and back.creates[0].descriptor.color == pytest.approx((1.0, 0.0, 0.2, 1.0))
    assert back.objects[0].pose.distance(obj.pose) < 1e-5 and np.allclose(back.objects[0].angular_velocity, [0, 0, 1])
    # keys that cannot travel are left out rather than breaking the message
    bad = StationUpdate(objects=[ObjectUpdate("_x", Pose()), ObjectUpdate("a\tb", Pose()), ObjectUpdate("ok", Pose())])
    assert [ln.split("\t")[0] for ln in encode_station_update_text(bad, 1).decode().split("\n")[1:]] == ["ok", "_hand"]


def _update(n: int, seed: int = 0) -> StationUpdate:
    rng = np.random.default_rng(seed)
    objs = [ObjectUpdate(f"object_{i:04d}", Pose(rng.uniform(0.3, 0.8, 3), rng.normal(size=4)), np.zeros(3), np.zeros(3))
            for i in range(n)]
    return StationUpdate(hand_pose=Pose([0.5, 0.0, 0.2]), objects=objs,
                         creates=[ObjectCreate(o.key, ObjectDescriptor()) for o in objs])


def test_an_update_too_big_for_one_datagram_goes_out_in_parts_and_everyone_comes_round() -> None:
    packer = ScenePacker()
    m = _update(1000)
    seen: dict[str, int] = {}
    for index in range(1, 7):
        packed = packer.pack(index, m, wire_rows(m))
        assert len(packed.data) <= 65507 and packed.objects_left_out > 0
        msg = parse_station_message(packed.data)
        assert set(msg.creates) == set(msg.objects)  # a create travels with its update
        for k in msg.objects:
            seen[k] = seen.get(k, 0) + 1
    assert len(seen) == 1000 and max(seen.values()) - min(seen.values()) <= 2  # fair turns
    small = _update(10)
    packed = packer.pack(7, small, wire_rows(small))
    assert packed.objects_left_out == 0 and packed.data == encode_station_update_text(small, 7)


def test_the_packer_measures_its_longest_object_line_and_the_link_prices_lines_at_it() -> None:
    station_wire, headset_wire = memory_pipe()
    link = StationLink(wire=station_wire, protocol="openvr")
    default = link.scene_budget().record_bytes
    text = OpenVRHeadsetEndpoint(station_wire.address, wire=headset_wire)
    text.send(HeadsetFrame(goal_pose=Pose([0.5, 0, 0.3])))
    assert len(link.poll()) == 1 and link.endpoint.packer.line_bytes_besides_key is None
    m = _update(20)
    assert link.send(m) > 0
    data, _ = headset_wire.recv()
    object_lines = [ln for ln in data.decode().split("\n")[1:-1] if not ln.startswith("_")]
    assert len(object_lines) == 20
    longest = max(len(ln) - len(ln.split("\t")[0]) for ln in object_lines) + 1  # the newline too
    assert link.endpoint.packer.line_bytes_besides_key == longest  # the keys here are all as long
    assert link.scene_budget().record_bytes == longest != default


def test_the_station_tells_the_protocol_from_the_first_datagram_on_one_port() -> None:
    station_wire, headset_wire = memory_pipe()
    notices: list[str] = []
    now = [0.0]
    link = StationLink(wire=station_wire, clock=lambda: now[0], on_notice=notices.append)
    assert link.protocol is None and link.poll() == []
    headset_wire.send(b"junk", station_wire.address)
    assert link.poll() == [] and link.stats.malformed == 1
    text = OpenVRHeadsetEndpoint(station_wire.address, wire=headset_wire, clock=lambda: now[0])
    text.send(HeadsetFrame(goal_pose=Pose([0.5, 0, 0.3]), gripper_width=0.04))
    frames = link.poll()
    assert len(frames) == 1 and link.protocol == "openvr" and frames[0].gripper_width == pytest.approx(0.04)
    assert frames[0].goal_pose.distance(Pose([0.5, 0, 0.3])) < 1e-5 and "openvr" in notices[-1]
    assert link.send(StationUpdate(hand_pose=Pose([0.5, 0, 0.3]))) > 0 and len(text.poll()) == 1
    # a v1 headset while the text one is live: not heard
    v1 = HeadsetEndpoint(station_wire.address, wire=headset_wire, clock=lambda: now[0])
    v1.send(HeadsetFrame(goal_pose=Pose([0.4, 0, 0.3])))
    assert link.poll() == [] and link.protocol == "openvr"
    # ... after the text headset went silent for the takeover time, it takes over
    now[0] = 1.0
    v1.send(HeadsetFrame(goal_pose=Pose([0.4, 0, 0.3])))
    frames = link.poll()
    assert len(frames) == 1 and link.protocol == "v1" and "v1" in notices[-1]
    assert sniff(encode_datagrams(HeadsetFrame())[0]) == "v1" and sniff(b"_inventory\n") == "openvr" and sniff(b"x") is None


def test_a_fixed_protocol_hears_only_that_one_and_says_so_once() -> None:
    station_wire, headset_wire = memory_pipe()
    notices: list[str] = []
    link = StationLink(wire=station_wire, protocol="v1", on_notice=notices.append)
    text = OpenVRHeadsetEndpoint(station_wire.address, wire=headset_wire)
    for _ in range(3):
        text.send(HeadsetFrame(goal_pose=Pose([0.5, 0, 0.3])))
    assert link.poll() == [] and link.stats.malformed == 3
    assert len(notices) == 1 and "--protocol v1" in notices[0]


def test_a_reengage_outside_the_walls_is_not_reported_accepted() -> None:
    from democollect.core.station import goal_feedback_for
    from democollect.link.messages import BlockReason, GoalStatus
    from democollect.recipes import load_recipe
    from democollect.safety.filter import Outcome, SafetyFilter
    from democollect.safety.path import Config

    recipe = load_recipe("stack_blocks")
    f = SafetyFilter(recipe.workspace, recipe.safety, recipe.robot.gripper_max_width)
    down = [1.0, 0.0, 0.0, 0.0]
    # the lowest height (hand pointing down) still inside the walls: the floor is the table
    z = next(z for z in np.arange(0.005, 0.2, 0.005) if f.guard.check_config(Config.from_pose(Pose([0.5, 0, z], down), 0.04)).safe)
    held = Pose([0.5, 0.0, z + 0.005], down)
    f.reset(held, 0.04, 0.0)
    # waiting to re-engage: a goal within 3 cm of the held pose, but pushing the fingers into the table
    goal = Pose([0.5, 0.0, z - 0.015], down)
    d = f.on_goal(goal, 0.04, 0.01, 1)
    assert d.outcome == Outcome.REENGAGED and d.violated_walls and d.wall_outcome == Outcome.REJECTED_WALL
    assert goal_feedback_for(d) == (GoalStatus.BLOCKED, BlockReason.WORKSPACE)
    ok = f.on_goal(held, 0.04, 0.02, 2)
    assert goal_feedback_for(ok)[0] == GoalStatus.ACCEPTED


def test_a_new_headset_session_does_not_get_the_old_sessions_goal_echoed() -> None:
    from democollect.core.clock import SimClock
    from democollect.core.station import StationCore
    from democollect.link.endpoint import StationEndpoint
    from democollect.recipes import load_recipe
    from democollect.rig import make_rig

    recipe = load_recipe("stack_blocks")
    clock = SimClock()
    station_wire, headset_wire = memory_pipe()
    station = StationEndpoint(wire=station_wire, clock=clock.now, time_ns=clock.time_ns)
    rig = make_rig(recipe, cameras=False)
    try:
        core = StationCore(rig, station, clock)

        def run(seconds: float) -> None:
            end = clock.now() + seconds
            while clock.now() < end:
                core.step(end)

        old = HeadsetEndpoint(station_wire.address, wire=headset_wire, clock=clock.now, time_ns=clock.time_ns)
        old.send(HeadsetFrame(goal_valid=False))
        run(0.02)
        hand = old.poll()[-1].hand_pose
        for _ in range(5):
            old.send(HeadsetFrame(goal_pose=hand, gripper_width=0.04))
            run(0.02)
        assert old.poll()[-1].goal.seq == 6
        run(1.0)  # the old headset goes silent; a restarted app says hello
        new = HeadsetEndpoint(station_wire.address, wire=headset_wire, clock=clock.now, time_ns=clock.time_ns)
        old.poll()
        new.send(HeadsetFrame(goal_valid=False))
        run(0.005)
        first = new.poll()[0]
        assert first.goal.seq == 0 and first.goal.sent_ns == 0
    finally:
        rig.close()


def _doc_example(marker: str) -> bytes:
    from pathlib import Path

    text = (Path(__file__).resolve().parent.parent / "docs" / "protocol.md").read_text()
    block = text.split(f"<!-- {marker} -->", 1)[1].split("```text\n", 1)[1].split("\n```", 1)[0]
    return block.replace("\\t", "\t").replace("\\n", "\n").encode()


def test_the_examples_in_docs_protocol_md_are_what_the_codec_writes() -> None:
    down = [1.0, 0.0, 0.0, 0.0]
    app = AppFrame(Pose([0.55, 0.0, 0.25], down), ["block_1", "target_1"], ["block_2"], half_width=0.02)
    assert _doc_example("openvr-headset-example") == encode_headset_text(app)
    m = StationUpdate(
        hand_pose=Pose([0.55, 0.0, 0.25], down), gripper_width=0.08,
        objects=[ObjectUpdate("block_1", Pose([0.5, 0.12, 0.02], [0, 0, 0.258819, 0.965926]), np.array([0.05, 0, 0]), np.zeros(3)),
                 ObjectUpdate("target_1", Pose([0.68, 0, 0.02]))],
        creates=[ObjectCreate("block_1", ObjectDescriptor("block", (0.04, 0.04, 0.04), (0.85, 0.1, 0.1, 1.0)))],
        deletes=["block_9"],
    )
    assert _doc_example("openvr-station-example") == encode_station_update_text(m, 7)


def test_the_station_names_every_address_it_listens_on() -> None:
    from democollect.link.addresses import listening_addresses

    assert listening_addresses("192.168.7.7") == ["192.168.7.7"]
    every = listening_addresses("0.0.0.0")
    assert "127.0.0.1" in every and every[-1].startswith("127.")  # loopback last: point a headset at the others
