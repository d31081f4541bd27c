"""The gymnasium environments: registration, the env checker, actions as absolute goals, seeding."""

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import democollect.sim  # noqa: F401  (registers the ids)
from democollect.sim.registration import ENVS


@pytest.fixture(params=sorted(ENVS))
def env(request):
    e = gym.make(request.param, render_mode="rgb_array")
    yield e
    e.close()


def test_both_ids_are_registered():
    assert {"democollect/StackBlocks-v0", "democollect/PickPlace-v0"} <= set(gym.registry)


def test_env_checker_passes(env):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped, skip_render_check=False)
    # the one advice left is that absolute poses are not a [-1, 1] box: that is the point
    others = [str(w.message) for w in caught if "symmetric and normalized" not in str(w.message)]
    assert others == []


def top_down_action(xyz, width):
    return np.array([*xyz, 1.0, 0.0, 0.0, 0.0, width], dtype=np.float32)


def test_the_action_is_an_absolute_goal_pose_and_width(env):
    obs, info = env.reset(seed=2)
    assert set(obs) >= {"ee_pose", "gripper_width", "joint_positions", "joint_velocities", "object_poses"}
    assert info["is_success"] is False
    action = top_down_action([0.6, 0.05, 0.2], 0.03)
    for _ in range(180):  # 2 s at 90 Hz
        obs, reward, terminated, truncated, info = env.step(action)
    np.testing.assert_allclose(obs["ee_pose"][:3], [0.6, 0.05, 0.2], atol=0.002)
    assert abs(abs(obs["ee_pose"][3]) - 1.0) < 1e-3  # pointing down
    assert obs["gripper_width"][0] == pytest.approx(0.03, abs=0.001)
    assert reward == 0.0 and not terminated and not truncated
    assert info["time"] == pytest.approx(2.0, abs=0.01)


def test_bad_actions_are_refused_or_clipped(env):
    env.reset(seed=0)
    with pytest.raises(ValueError):
        env.step(np.full(8, np.nan, dtype=np.float32))
    with pytest.raises(ValueError):
        env.step(np.zeros(5, dtype=np.float32))
    # a zero quaternion keeps the orientation; a position outside the box is clipped to it
    obs, *_ = env.step(np.array([5.0, 0.0, 0.3, 0.0, 0.0, 0.0, 0.0, 0.08], dtype=np.float32))
    assert env.unwrapped.workcell.robot.arm.goal.position[0] == pytest.approx(env.action_space.high[0])


def test_success_terminates_with_reward(env):
    env.reset(seed=1)
    wc = env.unwrapped.workcell
    targets = wc.target_poses()
    recipe = env.unwrapped.recipe
    if recipe.name == "stack_blocks":
        wc.set_object_pose("block_1", targets["target_1"])
        wc.set_object_pose("block_2", targets["target_2"])
    else:
        from democollect.geometry import Pose

        wc.set_object_pose("block", Pose(targets["target"].position + [0, 0, 0.02]))
    obs, reward, terminated, truncated, info = env.step(top_down_action([0.5, 0.0, 0.4], 0.08))
    assert info["is_success"] and terminated and reward == 1.0


def test_same_seed_same_trajectory(env):
    rng = np.random.default_rng(0)
    actions = [top_down_action([0.55 + 0.1 * rng.random(), 0.1 * rng.random(), 0.1], 0.08 * rng.random()) for _ in range(60)]

    def rollout(seed):
        obs, _ = env.reset(seed=seed)
        trace = [obs["object_poses"].copy()]
        for a in actions:
            obs, *_ = env.step(a)
            trace.append(np.concatenate([obs["ee_pose"], obs["joint_positions"], obs["gripper_width"]]))
        return trace

    a, b, c = rollout(7), rollout(8), rollout(7)
    assert all(np.array_equal(x, y) for x, y in zip(a, c))
    assert not np.array_equal(a[0], b[0])


def test_render_returns_the_recipe_camera_image(env):
    env.reset(seed=0)
    img = env.render()
    cam = env.unwrapped.camera
    assert img.shape == (cam.height, cam.width, 3) and img.dtype == np.uint8
