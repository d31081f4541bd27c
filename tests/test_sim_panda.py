"""The sim Panda backend: the four commands, joint state, tracking without teleporting, a real grasp."""

import math

import numpy as np
import pytest

from democollect.geometry import Pose
from democollect.operators.motion import top_down
from democollect.recipes import load_recipe
from democollect.robots.base import Arm, Gripper, RobotBackend
from democollect.sim.workcell import Workcell


@pytest.fixture(scope="module")
def workcell():
    wc = Workcell(load_recipe("stack_blocks"), seed=0)
    yield wc
    wc.close()


@pytest.fixture
def cell(workcell):
    workcell.reset(0)
    return workcell


def settle(cell, seconds, rate=90.0):
    for _ in range(int(round(seconds * rate))):
        cell.robot.advance(1.0 / rate)


def test_backend_implements_the_protocols(cell):
    robot = cell.robot
    assert isinstance(robot, RobotBackend)
    assert isinstance(robot.arm, Arm)
    assert isinstance(robot.gripper, Gripper)
    assert robot.name == "sim_panda"
    assert robot.arm.get_joint_positions().shape == (7,)
    assert robot.arm.get_joint_velocities().shape == (7,)
    np.testing.assert_allclose(robot.arm.get_joint_positions(), cell.recipe.robot.home_joints, atol=1e-3)


def test_joints_come_from_the_backend(cell):
    arm = cell.robot.arm
    assert arm.joint_names == cell.recipe.robot.joint_names == tuple(f"panda_joint{i}" for i in range(1, 8))
    np.testing.assert_allclose(arm.joint_limits, cell.recipe.robot.joint_limits, atol=1e-6)  # the URDF's


def test_home_pose_points_the_hand_down(cell):
    pose = cell.robot.arm.get_pose()
    z_axis = pose.transform_points(np.array([[0.0, 0.0, 1.0]]))[0] - pose.position
    assert z_axis[2] == pytest.approx(-1.0, abs=1e-3)  # EE z points down out of the hand
    assert 0.3 < pose.position[2] < 0.6


@pytest.mark.parametrize(
    "position, yaw",
    [([0.55, 0.1, 0.15], 0.0), ([0.7, -0.15, 0.05], 0.6), ([0.45, 0.0, 0.3], -1.2)],
)
def test_arm_reaches_a_goal_within_2mm_and_1deg(cell, position, yaw):
    goal = Pose(position, top_down(yaw))
    cell.robot.arm.go_to_pose(goal)
    settle(cell, 3.0)
    pose = cell.robot.arm.get_pose()
    assert pose.distance(goal) < 0.002
    assert math.degrees(pose.angle_to(goal)) < 1.0
    assert np.abs(cell.robot.arm.get_joint_velocities()).max() < 0.01  # and it stays there


def test_arm_tracks_at_joint_speed_not_by_teleporting(cell):
    arm = cell.robot.arm
    start = arm.get_pose()
    goal = Pose([0.7, 0.2, 0.1], top_down(0.8))
    arm.go_to_pose(goal)
    cell.robot.advance(1.0 / 90.0)
    assert arm.get_pose().distance(start) < 0.03  # one control tick is a small step
    limit = cell.recipe.robot.max_joint_velocity
    peak = 0.0
    for _ in range(270):
        cell.robot.advance(1.0 / 90.0)
        peak = max(peak, float(np.abs(arm.get_joint_velocities()).max()))
    assert peak <= limit * 1.05
    assert peak > 0.2 * limit  # it did move briskly
    assert arm.get_pose().distance(goal) < 0.002


def test_unreachable_goal_keeps_joints_inside_limits(cell):
    arm = cell.robot.arm
    arm.go_to_pose(Pose([1.6, 0.9, 1.2], top_down(0.0)))
    for _ in range(20):
        settle(cell, 0.2)
        q = arm.get_joint_positions()
        assert np.all(q >= arm.lower - 1e-3) and np.all(q <= arm.upper + 1e-3)


def test_hold_makes_the_current_pose_the_goal(cell):
    arm = cell.robot.arm
    arm.go_to_pose(Pose([0.6, 0.0, 0.1], top_down(0.0)))
    settle(cell, 0.3)
    arm.hold()
    held = arm.get_pose()
    settle(cell, 1.0)
    assert arm.get_pose().distance(held) < 0.01


@pytest.mark.parametrize("width", [0.0, 0.025, 0.05, 0.08])
def test_gripper_reaches_a_width_within_1mm(cell, width):
    cell.robot.gripper.goto_gripper(width)
    settle(cell, 1.5)
    assert cell.robot.gripper.get_gripper_width() == pytest.approx(width, abs=0.001)


def test_gripper_clips_its_range_and_refuses_nan(cell):
    g = cell.robot.gripper
    g.goto_gripper(0.5)
    assert g.goal == pytest.approx(g.max_width)
    g.goto_gripper(-1.0)
    assert g.goal == 0.0
    with pytest.raises(ValueError):
        g.goto_gripper(float("nan"))
    with pytest.raises(ValueError):
        cell.robot.arm.go_to_pose(Pose([float("nan"), 0.0, 0.1]))
    with pytest.raises(ValueError):
        cell.robot.advance(-0.1)


def test_advance_steps_whole_physics_steps_and_carries_the_rest(cell):
    robot = cell.robot
    before = robot.steps
    for _ in range(90):
        robot.advance(1.0 / 90.0)  # 1/90 s is 2.67 physics steps at 240 Hz
    assert robot.steps - before == 240
    assert robot.time == pytest.approx(robot.steps / 240.0)


def test_sim_step_counts_physics_steps_since_the_clock_started(cell):
    robot = cell.robot
    assert robot.sim_step == 0  # the reset ends with reset_clock
    robot.advance(0.1)
    robot.step()
    assert robot.sim_step == robot.steps == 25
    robot.reset_clock()
    assert robot.sim_step == 0


def test_a_snapshot_puts_back_the_python_side_state(cell):
    robot = cell.robot
    robot.arm.go_to_pose(Pose([0.6, 0.1, 0.2], top_down(0.3)))
    robot.gripper.goto_gripper(0.03)
    settle(cell, 0.2)

    def state():
        return (robot.arm.snapshot_state(), robot.gripper.goal, robot.sim_step, robot.time,
                robot.arm.get_joint_positions().tolist(), {k: p.to_list() for k, p in cell.poses().items()})

    before = state()
    data = robot.sim_snapshot()
    assert state() == before  # taking it changes nothing that can be seen
    robot.arm.go_to_pose(Pose([0.4, -0.1, 0.3], top_down(0.0)))
    robot.gripper.goto_gripper(0.08)
    settle(cell, 0.2)
    assert state() != before
    robot.restore_snapshot(data)
    assert state() == before


def test_a_grasped_block_lifts_and_stays_in_the_gripper(cell):
    robot = cell.robot
    block = cell.object_poses()["block_1"]
    yaw = 2.0 * math.atan2(block.orientation[2], block.orientation[3])
    down = top_down(yaw)
    robot.gripper.goto_gripper(0.08)
    robot.arm.go_to_pose(Pose(block.position + [0, 0, 0.1], down))
    settle(cell, 2.0)
    robot.arm.go_to_pose(Pose(block.position + [0, 0, 0.002], down))
    settle(cell, 1.5)
    robot.gripper.goto_gripper(0.0)
    settle(cell, 1.0)
    assert robot.gripper.get_gripper_width() == pytest.approx(0.04, abs=0.005)  # closed on the 4 cm block
    # lift, then carry fast (0.4 m/s and more) and turn: the block must come along
    for goal in ([0.0, 0.0, 0.2], [0.15, -0.2, 0.2], [0.15, -0.2, 0.15]):
        robot.arm.go_to_pose(Pose(block.position + goal, down))
        settle(cell, 1.5)
    ee = robot.arm.get_pose()
    lifted = cell.object_poses()["block_1"]
    assert lifted.position[2] > 0.12
    assert np.linalg.norm(lifted.position - ee.position) < 0.02
    # and opening drops it onto the table
    robot.gripper.goto_gripper(0.08)
    settle(cell, 1.5)
    assert cell.object_poses()["block_1"].position[2] == pytest.approx(0.02, abs=0.003)
