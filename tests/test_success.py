"""The recipe's success conditions on plain poses (no simulator), judged by its Task."""

import math

import pytest

from democollect.geometry import Pose, quat_from_euler
from democollect.recipes import load_recipe
from democollect.tasks import Task, half_height


def evaluate_conditions(recipe, poses):
    return Task(recipe).evaluate(poses)


def is_success(recipe, poses):
    return Task(recipe).is_success(poses)


@pytest.fixture(scope="module")
def stack():
    return load_recipe("stack_blocks")


@pytest.fixture(scope="module")
def pick():
    return load_recipe("pick_place")


def stacked(dx=0.0, dz=0.0, first=(0.68, 0.0)):
    x, y = first
    return {
        "block_1": Pose([x, y, 0.02]),
        "block_2": Pose([x + dx, y, 0.06 + dz]),
        "target_1": Pose([x, y, 0.02]),
        "target_2": Pose([x, y, 0.06]),
    }


def test_stacked_blocks_succeed(stack):
    assert is_success(stack, stacked())
    assert all(r.ok for r in evaluate_conditions(stack, stacked()))


def test_near_uses_the_tolerance(pick):
    target = Pose([0.65, -0.1, 0.001])
    inside = {"block": Pose([0.65 + 0.03, -0.1, 0.02]), "target": target}  # 3.6 cm away, tolerance 4 cm
    outside = {"block": Pose([0.65 + 0.036, -0.1, 0.02]), "target": target}  # 4.1 cm
    assert is_success(pick, inside)
    assert not is_success(pick, outside)


def test_on_top_needs_the_block_over_its_base(stack):
    # 1.5 cm sideways is still over a 4 cm block (and near target_2); 2.5 cm is off its edge
    assert is_success(stack, stacked(dx=0.015))
    result = evaluate_conditions(stack, stacked(dx=0.025))
    assert [r.ok for r in result] == [True, True, False]
    assert "not over" in result[2].detail


def test_on_top_needs_the_right_height(stack):
    assert is_success(stack, stacked(dz=0.015))
    assert not is_success(stack, stacked(dz=0.03))  # floating 3 cm above: more than 2 cm off
    assert not is_success(stack, stacked(dz=-0.04))  # beside it at table height


def test_missing_objects_fail_with_a_reason(stack):
    poses = stacked()
    del poses["block_2"]
    results = evaluate_conditions(stack, poses)
    assert not is_success(stack, poses)
    assert results[0].ok
    assert "not seen: block_2" in results[1].detail


def test_half_height_grows_when_tilted():
    size = [0.04, 0.04, 0.04]
    assert half_height(size, Pose()) == pytest.approx(0.02)
    tilted = Pose([0, 0, 0], quat_from_euler(math.pi / 4, 0.0, 0.0))
    assert half_height(size, tilted) == pytest.approx(0.02 * math.sqrt(2))
    assert half_height(size, Pose([0, 0, 0], quat_from_euler(0.0, 0.0, 0.7))) == pytest.approx(0.02)
