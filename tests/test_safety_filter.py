"""SafetyFilter scenarios: engagement, walls in both modes, limits, jumps, deadman, pause, records."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from democollect.geometry import Pose, quat_from_euler
from democollect.recipes import SafetySpec, WorkspaceSpec, load_recipe
from democollect.safety import OUTCOMES, STATES, SafetyDecision, SafetyFilter

DOWN = quat_from_euler(math.pi, 0.0, 0.0)
BOX = WorkspaceSpec.model_validate({"box": {"min": [0.35, -0.25, 0.0], "max": [0.85, 0.25, 0.92]}})
START = Pose([0.6, 0.0, 0.3], DOWN)


def at(x: float, y: float = 0.0, z: float = 0.3, yaw: float = 0.0) -> Pose:
    return Pose([x, y, z], quat_from_euler(math.pi, 0.0, yaw))


def engaged(mode: str = "reject", pose: Pose = START, **safety: float) -> SafetyFilter:
    f = SafetyFilter(BOX, SafetySpec(mode=mode, **safety), gripper_max_width=0.08)
    f.reset(pose, 0.04, 0.0)
    d = f.on_goal(pose, 0.04, 0.001, 0)
    assert d.outcome == "reengaged" and f.state == "engaged"
    return f


def test_reset_waits_for_a_goal_near_the_held_pose() -> None:
    f = SafetyFilter(BOX, SafetySpec(), 0.08)
    with pytest.raises(RuntimeError, match="reset"):
        f.on_goal(START, 0.04, 0.0, 0)
    d = f.reset(START, 0.04, 0.0)
    assert d.outcome == "reset" and f.state == "waiting_reengage" and f.command[0] is START
    d = f.on_goal(at(0.7), 0.04, 0.01, 1)
    assert d.outcome == "rejected_jump" and f.state == "waiting_reengage" and "100 mm" in d.reason
    assert np.allclose(f.command[0].position, START.position)
    d = f.on_goal(at(0.62), 0.04, 0.02, 2)  # 2 cm away: re-engage and follow
    assert d.outcome == "reengaged" and f.state == "engaged"
    assert f.on_goal(at(0.63), 0.04, 0.03, 3).outcome == "accepted"
    f.tick(0.1)
    assert np.allclose(f.command[0].position, [0.63, 0, 0.3])


def test_reengage_needs_the_orientation_too() -> None:
    f = SafetyFilter(BOX, SafetySpec(), 0.08)
    f.reset(START, 0.04, 0.0)
    assert f.on_goal(at(0.6, yaw=math.radians(45)), 0.04, 0.01, 1).outcome == "rejected_jump"
    assert f.on_goal(at(0.6, yaw=math.radians(20)), 0.04, 0.02, 2).outcome == "reengaged"


def test_reject_keeps_the_last_safe_goal_and_records_the_violation() -> None:
    f = engaged("reject")
    f.on_goal(at(0.70), 0.04, 0.1, 1)
    f.on_goal(at(0.75), 0.04, 0.2, 2)
    d = f.on_goal(at(0.84), 0.04, 0.3, 3)  # hand's +x corners at 0.872 > 0.85
    assert d.outcome == "rejected_wall" and d.violated_walls == [1]
    # the +x hand corners (x 0.872) and the +x fingertip points (0.851); pointing down, EE x = world x
    assert d.vertex_indices == [2, 3, 6, 7, 10, 11]
    assert np.allclose(np.array(d.violating_vertices)[:, 0], [0.872] * 4 + [0.851] * 2)
    assert "box.x_max" in d.reason
    assert np.allclose(f.command[0].position, [0.75, 0, 0.3]) and np.allclose(f.target[0].position, [0.75, 0, 0.3])


def test_clamp_stops_at_the_wall_and_slides_along_it() -> None:
    f = engaged("clamp")
    f.on_goal(at(0.70, -0.05), 0.04, 0.1, 1)
    f.on_goal(at(0.78, -0.05), 0.04, 0.2, 2)
    d = f.on_goal(at(0.84, -0.03), 0.04, 0.3, 3)
    assert d.outcome == "clamped" and d.violated_walls == [1]
    tx, ty = f.target[0].position[:2]
    assert 0.818 - 1e-3 < tx <= 0.818 and ty == pytest.approx(-0.03)  # on the wall, sideways motion kept
    f.on_goal(at(0.86, 0.0), 0.04, 0.4, 4)  # keep pushing into the wall while moving sideways
    assert f.target[0].position[1] == pytest.approx(0.0) and f.target[0].position[0] <= 0.818


def test_speed_limits_rate_limit_a_far_goal() -> None:
    f = engaged(max_linear_speed=0.5)
    d = f.on_goal(at(0.7), 0.04, 0.011, 1)  # 10 cm step in 10 ms
    assert d.outcome == "limited"
    assert d.command_pose.position[0] == pytest.approx(0.6 + 0.5 * 0.01)
    t, x = 0.011, d.command_pose.position[0]
    while t < 0.5:
        t += 0.004
        f.tick(t)
        nx = f.command[0].position[0]
        assert nx - x <= 0.5 * 0.004 + 1e-12
        x = nx
    assert x == pytest.approx(0.7)


def test_gripper_speed_limited_and_width_clipped() -> None:
    f = engaged(max_gripper_speed=0.1)
    d = f.on_goal(START, 0.0805, 0.101, 1)  # half a millimetre beyond the gripper's 8 cm: clipped
    assert d.goal_width == 0.0805 and d.target_width == 0.08
    assert d.command_width == pytest.approx(0.04 + 0.1 * 0.1)  # 0.1 s at 0.1 m/s (dt capped at 0.1 s)
    assert d.outcome == "limited"


def test_jump_holds_until_reengaged() -> None:
    f = engaged()
    f.on_goal(at(0.62), 0.04, 0.1, 1)
    d = f.on_goal(at(0.8), 0.04, 0.11, 2)  # 18 cm in one frame: a tracking glitch
    assert d.outcome == "rejected_jump" and f.state == "waiting_reengage"
    held = f.command[0].position.copy()
    for i in range(5):
        assert f.on_goal(at(0.8), 0.04, 0.12 + 0.01 * i, 3 + i).outcome == "rejected_jump"
        f.tick(0.125 + 0.01 * i)
    assert np.array_equal(f.command[0].position, held)
    assert f.on_goal(Pose(held + [0.01, 0, 0], DOWN), 0.04, 0.2, 9).outcome == "reengaged"


@pytest.mark.parametrize("mode", ["reject", "clamp"])
def test_a_goal_far_from_the_command_is_not_followed(mode: str) -> None:
    """The hand walks out through the wall in small steps and comes back in 40 cm away: the
    robot, held at the wall, does not race there - it waits to be re-engaged."""
    f = engaged(mode, jump_threshold=0.15)
    t, seq, decisions = 0.001, 0, []
    for x in np.arange(0.61, 1.0, 0.01):  # out through x_max (the hand stops at x 0.818)
        t, seq = t + 0.011, seq + 1
        decisions.append(f.on_goal(at(float(x)), 0.04, t, seq))
    first = next(d for d in decisions if d.outcome == "rejected_jump")
    assert "mm from the command" in first.reason and first.goal_pose.position[0] > 0.95
    assert f.state == "waiting_reengage"
    held = f.command[0].position.copy()
    assert held[0] <= 0.818
    for y in np.arange(0.0, 0.2, 0.01):  # back inside, far from the robot
        t, seq = t + 0.011, seq + 1
        assert f.on_goal(at(0.6, y=float(y)), 0.04, t, seq).outcome == "rejected_jump"
        f.tick(t + 0.005)
    assert np.array_equal(f.command[0].position, held)


def test_deadman_holds_and_resumes_only_near() -> None:
    f = engaged(link_timeout=0.25)
    f.on_goal(at(0.65), 0.04, 0.1, 1)
    assert f.tick(0.30) is None
    d = f.tick(0.36)  # 0.26 s since the last goal
    assert d is not None and d.outcome == "held_link_lost" and f.state == "link_lost"
    assert f.tick(0.5) is None and f.tick(1.0) is None  # once per silence
    held = f.command[0].position.copy()
    d = f.on_goal(at(0.8), 0.04, 1.1, 2)  # the operator moved on while the link was down
    assert d.outcome == "rejected_jump" and f.state == "waiting_reengage"
    assert np.array_equal(f.command[0].position, held)
    d = f.on_goal(Pose(held, DOWN), 0.04, 1.2, 3)
    assert d.outcome == "reengaged" and f.state == "engaged"


def test_link_loss_is_caught_even_without_ticks() -> None:
    f = engaged(link_timeout=0.25)
    f.on_goal(at(0.62), 0.04, 0.1, 1)
    d = f.on_goal(at(0.64), 0.04, 0.6, 2)  # 0.5 s silence, no tick in between; 2 cm is no "jump"
    assert d.outcome == "reengaged" and "silent for 0.500 s" in d.reason
    d = f.on_goal(at(0.76), 0.04, 1.2, 3)
    assert d.outcome == "rejected_jump" and "silent" in d.reason and f.state == "waiting_reengage"


def test_pause_freezes_and_unpause_waits_for_reengagement() -> None:
    f = engaged()
    d = f.set_paused(True, 0.1)
    assert d is not None and d.outcome == "held_paused" and f.state == "paused"
    assert f.set_paused(True, 0.11) is None
    for i in range(3):
        assert f.on_goal(at(0.7 + 0.02 * i), 0.0, 0.12 + 0.01 * i, 1 + i).outcome == "held_paused"
    assert np.allclose(f.command[0].position, START.position) and f.command[1] == 0.04
    d = f.set_paused(False, 0.2)
    assert d is not None and d.outcome == "unpaused" and f.state == "waiting_reengage"
    assert f.on_goal(at(0.74), 0.0, 0.21, 5).outcome == "rejected_jump"
    assert f.on_goal(at(0.61), 0.0, 0.22, 6).outcome == "reengaged"


def test_deadman_while_paused_is_reported_and_unpause_needs_a_near_goal() -> None:
    f = engaged()
    f.set_paused(True, 0.1)
    d = f.tick(0.5)
    assert d is not None and d.outcome == "held_link_lost" and f.state == "paused"
    assert f.set_paused(False, 0.6).outcome == "unpaused" and f.state == "link_lost"
    assert f.on_goal(START, 0.04, 0.7, 1).outcome == "reengaged"


def test_invalid_goal_is_dropped_and_does_not_feed_the_deadman() -> None:
    f = engaged(link_timeout=0.25)
    d = f.on_goal(Pose([math.nan, 0, 0.3], DOWN), 0.04, 0.1, 1)
    assert d.outcome == "rejected_invalid" and f.state == "engaged"
    assert f.on_goal(START, math.inf, 0.2, 2).outcome == "rejected_invalid"
    assert f.tick(0.3).outcome == "held_link_lost"
    json.dumps(d.to_dict(), allow_nan=False)


@pytest.mark.parametrize("mode", ["reject", "clamp"])
def test_rotation_through_a_wall_on_the_way_is_caught(mode: str) -> None:
    """5 cm from a wall the hand fits across it (yaw 0 or 170 deg) but not turned in between:
    a fast turn whose end goal fits is still stopped where the hand would touch the wall."""
    f = engaged(mode, pose=at(0.80, yaw=0.0))
    yaws = [58, 116, 172, 175]  # fast, but each step under the 60 deg jump angle
    assert [f.guard.check(at(0.80, yaw=math.radians(y)), 0.04).safe for y in yaws] == [False, False, True, True]
    outcomes, t = [], 0.001
    for i, y in enumerate(yaws):
        t += 0.011
        outcomes.append(f.on_goal(at(0.80, yaw=math.radians(y)), 0.04, t, 1 + i).outcome)
    for _ in range(200):
        t += 0.01
        d = f.tick(t)
        if d is not None:
            outcomes.append(d.outcome)
        pose, width = f.command
        assert f.workspace.contains(f.polytope.vertices_world(pose, width))
    assert outcomes[:2] == (["rejected_wall"] * 2 if mode == "reject" else ["clamped"] * 2)
    assert "clamped" in outcomes[2:]  # the approach to the 172/175 deg goal is stopped at the wall
    assert f.command[0].angle_to(at(0.80)) < math.radians(12)


def test_reset_outside_the_walls_only_moves_back_in() -> None:
    """The sim's home pose (EE at x = 0.307) is outside the reference box (x >= 0.35)."""
    home = Pose([0.307, 0.0, 0.487], DOWN)
    f = SafetyFilter(BOX, SafetySpec(max_linear_speed=0.2), 0.08)
    d = f.reset(home, 0.08, 0.0)
    assert d.violated_walls == [0] and "outside walls box.x_min" in d.reason and not f.command_inside
    assert f.on_goal(Pose([0.317, 0.0, 0.487], DOWN), 0.08, 0.01, 1).outcome == "reengaged"
    outcomes = []
    t = 0.01
    excess = f.guard.wall_excess(f._cmd)  # noqa: SLF001 - the internal command config
    for i in range(40):  # the operator pulls the gripper in, 1 cm per frame
        t += 0.05
        outcomes.append(f.on_goal(Pose([0.327 + 0.01 * i, 0.0, 0.487], DOWN), 0.08, t, 2 + i).outcome)
        f.tick(t + 0.02)
        new = f.guard.wall_excess(f._cmd)  # noqa: SLF001
        assert np.all(new <= excess + 1e-12)  # never further out
        excess = new
    assert outcomes[0] == "rejected_wall" and outcomes[-1] in ("accepted", "limited")
    assert f.command_inside and f.guard.is_safe(f._cmd)  # noqa: SLF001


def test_decisions_are_plain_json() -> None:
    f = engaged("clamp")
    decisions: list[SafetyDecision] = [f.on_goal(at(0.95), 0.04, 0.05, 1), f.tick(0.6), f.set_paused(True, 0.7)]
    for d in decisions:
        assert d is not None and d.outcome in OUTCOMES and d.state in STATES
        data = json.loads(json.dumps(d.to_dict(), allow_nan=False))
        keys = {"t_s", "seq", "outcome", "reason", "goal_pose", "command_pose", "violating_vertices", "violated_walls"}
        assert set(data) >= keys
        assert len(data["command_pose"]["position"]) == 3 and len(data["command_pose"]["orientation"]) == 4
    assert decisions[0].to_dict()["violated_walls"] == [1]


def test_recipe_round_trip() -> None:
    r = load_recipe("pick_place")
    f = SafetyFilter(r.workspace, r.safety, r.robot.gripper_max_width)
    f.reset(START, 0.0, 0.0)
    assert f.wall_names[0] == "box.x_min" and f.polytope.n == 12 and f.mode == "reject"


@pytest.mark.parametrize("width", [-1.0, -0.0011, 0.0815, 10.0])
def test_an_out_of_range_gripper_width_is_rejected_not_reinterpreted(width: float) -> None:
    f = engaged()
    before = f.command
    d = f.on_goal(START, width, 1.0, seq=5)
    assert d.outcome == "rejected_invalid" and "outside 0..0.08" in d.reason
    assert f.command[1] == before[1]  # the gripper keeps its command: -1 does not close it, 10 does not open it
    assert f.command[0].distance(before[0]) < 1e-9


@pytest.mark.parametrize("width, taken", [(-0.0005, 0.0), (0.0805, 0.08), (0.03, 0.03)])
def test_a_width_just_past_the_range_is_rounding_and_is_clipped(width: float, taken: float) -> None:
    f = engaged()
    d = f.on_goal(START, width, 1.0, seq=5)
    assert d.outcome != "rejected_invalid"
    for i in range(1, 40):  # the gripper's approach at its speed limit
        f.tick(1.0 + 0.1 * i)
    assert f.command[1] == pytest.approx(taken)
