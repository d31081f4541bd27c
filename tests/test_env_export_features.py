"""The gym env with LeRobot features speaks the export's features: what a policy sees is what it gets.

A scripted pick_place demo (`democollect sim --out`, seed SEED) is exported; the env is
reset to the same seed and driven with the exported actions at the dataset's fps. The
env's own episode is recorded and exported too, and every frame of that export equals the
env's observation and the action it applied, feature by feature. The demo's targets,
seed and layout are those of the env's reset; its actions, replayed open-loop through the
env's safety filter, succeed once the block is released.
"""

from __future__ import annotations

from pathlib import Path

import gymnasium
import numpy as np
import pytest

pytest.importorskip("lerobot")

from democollect.export import export_lerobot, read_sidecar  # noqa: E402
from democollect.export.features import ACTION, ENVIRONMENT, QUAT_REFERENCE, STATE, ExportLayout  # noqa: E402
from democollect.learning.env import LeRobotEnv  # noqa: E402
from democollect.recipes import load_recipe  # noqa: E402
from democollect.sim.workcell import Workcell  # noqa: E402
from democollect.tasks import Task  # noqa: E402
from tests.sim_episodes import record_sim_episode  # noqa: E402

SEED = 7
ATOL = 2e-6  # float32 rounding of values up to ~1 (m, rad)


def _frames(dataset: Path) -> dict[str, np.ndarray]:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset("test/env", root=dataset)
    return {k: np.asarray(ds.hf_dataset[k], dtype=np.float64) for k in (STATE, ENVIRONMENT, ACTION)}


@pytest.fixture(scope="module")
def demo(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, np.ndarray]]:
    """A scripted pick_place episode of seed SEED, exported."""
    root = tmp_path_factory.mktemp("demo")
    label = record_sim_episode(root / "rec" / "demo.mcap", load_recipe("pick_place"), SEED)
    assert label == "success"
    export_lerobot([root / "rec"], root / "ds", repo_id="test/env", fps=30)
    return root / "ds", _frames(root / "ds")


@pytest.fixture(scope="module")
def replayed(demo, tmp_path_factory: pytest.TempPathFactory):
    """The demo's actions through the env (recorded), and the env's observations, applied actions and infos."""
    _, frames = demo
    out = tmp_path_factory.mktemp("env")
    env = LeRobotEnv("pick_place", record_dir=out / "rec")
    obs, info = env.reset(seed=SEED)
    observations, applied, infos = [obs], [], [info]
    for action in frames[ACTION]:
        obs, _, terminated, truncated, info = env.step(action)
        observations.append(obs)
        applied.append(info["action"])
        infos.append(info)
        if terminated or truncated:
            break
    env.close()
    export_lerobot([out / "rec"], out / "ds", repo_id="test/env", fps=30, only="all")
    return env, observations, applied, infos, _frames(out / "ds")


def test_the_env_offers_exactly_the_export_features() -> None:
    recipe = load_recipe("pick_place")
    features = ExportLayout.from_recipe(recipe).features()
    env = gymnasium.make("democollect/PickPlace-v0", features="lerobot")
    try:
        inner = env.unwrapped
        assert set(inner.observation_space.spaces) == {STATE, ENVIRONMENT}
        for key in (STATE, ENVIRONMENT, ACTION):
            assert inner.feature_names[key] == features[key]["names"]
        assert inner.observation_space[STATE].shape == features[STATE]["shape"]
        assert inner.observation_space[ENVIRONMENT].shape == features[ENVIRONMENT]["shape"]
        assert inner.action_space.shape == features[ACTION]["shape"]
        # The target is part of the environment state: what success depends on is observed.
        assert features[ENVIRONMENT]["names"][8:] == [f"target.{n}" for n in ("x", "y", "z", "qx", "qy", "qz", "qw", "visible")]
        assert inner.fps == 30 and inner.ticks_per_frame == 3
    finally:
        env.close()


def test_env_observations_and_applied_actions_equal_its_export_frame_by_frame(replayed) -> None:
    _, observations, applied, _, exported = replayed
    n = exported[STATE].shape[0]
    assert n == len(observations), (n, len(observations))  # frame 0 .. the last step's frame
    for k in range(n):
        for key in (STATE, ENVIRONMENT):
            np.testing.assert_allclose(observations[k][key], exported[key][k], atol=ATOL, err_msg=f"{key} frame {k}")
    for k, action in enumerate(applied):
        np.testing.assert_allclose(action, exported[ACTION][k], atol=ATOL, err_msg=f"action frame {k}")


def test_one_seed_is_one_layout_everywhere(demo, replayed) -> None:
    dataset, frames = demo
    env, observations, _, _, _ = replayed
    recipe = load_recipe("pick_place")
    sidecar = read_sidecar(dataset)["episodes"]["0"]
    assert sidecar["seed"] == SEED
    layout = Task(recipe).layout(SEED)
    cell = Workcell(recipe, seed=SEED)
    try:
        target = cell.target_poses()["target"]
    finally:
        cell.close()
    assert np.allclose(target.position, layout.targets["target"].position)
    assert np.allclose(sidecar["targets"]["target"][:3], target.position, atol=1e-6)
    # The target's columns: in the demo's export, in the env's frame 0, and the layout of the seed.
    for env_state in (frames[ENVIRONMENT][0], observations[0][ENVIRONMENT]):
        np.testing.assert_allclose(env_state[8:11], target.position, atol=ATOL)
        assert env_state[15] == 1.0
    # The block starts where the seed puts it, in both (settled on the table).
    np.testing.assert_allclose(observations[0][ENVIRONMENT][:3], frames[ENVIRONMENT][0][:3], atol=1e-4)
    np.testing.assert_allclose(observations[0][ENVIRONMENT][:2], layout.objects["block"].position[:2], atol=1e-3)


def test_frame_0_of_the_env_is_frame_0_of_a_recording(demo, replayed) -> None:
    _, frames = demo
    _, observations, _, _, _ = replayed
    env0, demo0 = observations[0][STATE], frames[STATE][0]
    # The pre-roll (the recipe's reset time, robot at rest) brings the env where a recording starts.
    assert np.abs(env0[0:3] - demo0[0:3]).max() < 1e-3, (env0, demo0)
    assert np.abs(env0[8:] - demo0[8:]).max() < 5e-3
    np.testing.assert_allclose(env0[3:7], demo0[3:7], atol=1e-3)  # the same hemisphere: same numbers


def test_quaternions_follow_one_rule_in_the_export_and_the_env(demo, replayed) -> None:
    _, frames = demo
    _, observations, applied, _, _ = replayed
    ref = np.asarray(QUAT_REFERENCE)
    env_states = np.stack([o[STATE] for o in observations])
    for q in (frames[STATE][:, 3:7], frames[ACTION][:, 3:7], env_states[:, 3:7], np.stack(applied)[:, 3:7]):
        assert np.all(q @ ref >= 0.0)
    identity = np.array([0.0, 0.0, 0.0, 1.0])  # the block's and the target's nominal orientation
    for q in (frames[ENVIRONMENT][:, 3:7], frames[ENVIRONMENT][:, 11:15]):
        assert np.all(q @ identity >= 0.0)


def test_demo_actions_replayed_open_loop_succeed_after_release(replayed) -> None:
    _, _, applied, infos, _ = replayed
    assert infos[-1]["is_success"], infos[-1]
    first_hold = next(i for i, info in enumerate(infos) if info["conditions_hold"])
    first_success = next(i for i, info in enumerate(infos) if info["is_success"])
    # The block reaches the target held, and counts only once the gripper has let it go.
    assert first_hold < first_success
    assert applied[first_success - 1][7] > 0.04  # the gripper commanded open
    assert infos[-1]["wall_hits"] == 0


def test_a_policy_goal_goes_through_the_safety_filter() -> None:
    env = LeRobotEnv("pick_place")
    x_max = load_recipe("pick_place").workspace.box.max[0]
    try:
        obs, _ = env.reset(seed=1)
        goal = obs[STATE][:8].astype(float).copy()
        info = env.step(goal)[4]  # at the robot's pose: the filter engages
        assert info["goals_applied"] == 1 and info["wall_hits"] == 0
        while goal[0] < x_max + 0.1:  # walk the goal out through the x wall, 3 cm a frame
            goal[0] += 0.03
            info = env.step(goal)[4]
            assert info["action"][0] <= x_max + 1e-6  # reject mode: the command never crosses it
        assert info["wall_hits"] > 0
        far = info["action"].astype(float).copy()
        far[2] += 0.4  # a jump from the last goal (threshold 0.15 m): refused, the command stays
        before = env.core.safety.command[0].position.copy()
        info = env.step(far)[4]
        assert abs(float(info["action"][2]) - before[2]) < 0.02
        with pytest.raises(ValueError):
            env.step(np.full(8, np.nan))
    finally:
        env.close()


def test_reset_seed_is_the_workcell_seed_and_steps_hold_the_action_a_frame() -> None:
    env = LeRobotEnv("pick_place")
    try:
        _, info = env.reset(seed=3)
        t0 = env.clock.now()
        _, _, _, _, info = env.step(env._observation()[STATE][:8])
        assert info["seed"] == 3 and info["frame"] == 1
        assert env.clock.now() - t0 == pytest.approx(1 / 30, abs=1e-9)
        _, info = env.reset()
        assert info["seed"] == 4  # without a seed: the next one, as recordings count
    finally:
        env.close()


def test_images_are_the_recipe_cameras_at_the_export_shape() -> None:
    recipe = load_recipe("stack_blocks")
    cams = [c for c in recipe.cameras if c.record]
    env = LeRobotEnv(recipe, images=True)
    try:
        obs, _ = env.reset(seed=0)
        for cam in cams:
            img = obs[f"observation.images.{cam.name}"]
            assert img.shape == (cam.height, cam.width, 3) and img.dtype == np.uint8
            assert img.std() > 5  # a rendered scene, not a blank frame
        assert set(obs) == {STATE, ENVIRONMENT, *(f"observation.images.{c.name}" for c in cams)}
        assert obs[ENVIRONMENT].shape == (32,)  # two blocks, two targets
    finally:
        env.close()
