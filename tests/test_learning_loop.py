"""The whole learning loop in small: scripted demos -> export -> `lerobot-train` -> `democollect eval`.

Two scripted pick_place demos (`democollect sim --out`), exported, train a tiny ACT for a
few steps with LeRobot's own `lerobot-train` (offline, CPU, no pretrained backbone,
the environment state normalised); `democollect eval` loads the checkpoint with LeRobot's
loading API and runs it in the env with the export's features, on seeds the demos did not
use. A policy that drifts from the export (another feature, another name) is refused.
The eval can fail (an untrained policy scores 0) and can succeed (a policy replaying a
demo's exported actions on that demo's seed scores 1).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

pytest.importorskip("lerobot")

from democollect.cli import main  # noqa: E402
from democollect.export.features import ACTION, ENVIRONMENT  # noqa: E402
from democollect.learning.checkpoint import CheckpointError, check_features, load_checkpoint  # noqa: E402
from democollect.learning.env import LeRobotEnv  # noqa: E402
from democollect.learning.evaluate import evaluate  # noqa: E402
from democollect.recipes import load_recipe  # noqa: E402

TINY_ACT = [
    "--policy.type=act", "--policy.device=cpu", "--policy.push_to_hub=false",
    "--policy.pretrained_backbone_weights=null",
    '--policy.normalization_mapping={"VISUAL": "MEAN_STD", "STATE": "MEAN_STD", "ENV": "MEAN_STD", "ACTION": "MEAN_STD"}',
    "--policy.dim_model=32", "--policy.n_heads=2", "--policy.dim_feedforward=64", "--policy.n_encoder_layers=1",
    "--policy.n_decoder_layers=1", "--policy.latent_dim=8", "--policy.chunk_size=10", "--policy.n_action_steps=10",
]


def _cli(*args: str) -> str:
    result = CliRunner().invoke(main, list(args), catch_exceptions=False)
    assert result.exit_code == 0, result.output
    return result.output


@pytest.fixture(scope="module")
def loop(tmp_path_factory: pytest.TempPathFactory) -> dict:
    root = tmp_path_factory.mktemp("loop")
    sim = json.loads(_cli("sim", "--task", "pick_place", "--objects", "truth", "--episodes", "2", "--seed", "0",
                          "--out", str(root / "rec"), "--json"))
    assert sim["successes"] == 2
    _cli("export", "--format", "lerobot", "--in", str(root / "rec"), "--out", str(root / "ds"), "--json")
    train = Path(sys.executable).with_name("lerobot-train")
    cmd = [str(train), "--dataset.repo_id=democollect/ds", f"--dataset.root={root / 'ds'}", *TINY_ACT,
           "--steps=3", "--batch_size=4", "--save_freq=3", "--log_freq=1", "--num_workers=0",
           "--trackio.enable=false", f"--output_dir={root / 'train'}"]
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "HF_DATASETS_OFFLINE": "1"}
    done = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-3000:]
    return {"root": root, "train": root / "train", "dataset": root / "ds"}


def test_a_trained_checkpoint_runs_in_the_eval_on_unseen_seeds(loop) -> None:
    out = _cli("eval", "--policy", str(loop["train"]), "--task", "pick_place", "--episodes", "2",
               "--time-limit", "1.5", "--json")
    result = json.loads(out)
    assert {"success_rate", "episodes", "successes", "mean_steps"} <= set(result)
    assert result["episodes"] == 2 and len(result["results"]) == 2
    assert result["seeds"] == [2, 3] and result["seen_seeds"] == [] and result["training_seeds"] == 2
    assert 0 < result["mean_steps"] <= 45
    assert all(r["steps"] <= 45 and r["wall_hits"] >= 0 for r in result["results"])
    assert 0.0 <= result["success_rate"] <= 1.0


def test_the_checkpoint_reads_exactly_the_env_features_and_its_normalisation(loop) -> None:
    loaded = load_checkpoint(loop["train"])
    env = LeRobotEnv("pick_place")
    try:
        shapes = {k: tuple(s.shape) for k, s in env.observation_space.spaces.items()}
        check_features(loaded, shapes, tuple(env.action_space.shape), env.feature_names)
        assert loaded.dataset_names[ENVIRONMENT] == env.feature_names[ENVIRONMENT]
        # Drift is refused: a name the env does not give, a shape it does not have.
        renamed = dict(env.feature_names, **{ENVIRONMENT: [*env.feature_names[ENVIRONMENT][:-1], "target.seen"]})
        with pytest.raises(CheckpointError, match="names differ"):
            check_features(loaded, shapes, tuple(env.action_space.shape), renamed)
        with pytest.raises(CheckpointError, match="does not give"):
            check_features(loaded, {k: v for k, v in shapes.items() if k != ENVIRONMENT}, (8,), env.feature_names)
        # The environment state is normalised with the training dataset's statistics, from the checkpoint.
        obs, _ = env.reset(seed=5)
        batch = loaded.preprocessor({k: __import__("torch").from_numpy(v) for k, v in obs.items()})
        stats = json.loads((loop["dataset"] / "meta" / "stats.json").read_text())[ENVIRONMENT]
        mean, std = np.asarray(stats["mean"]), np.asarray(stats["std"])
        got = batch[ENVIRONMENT].numpy().reshape(-1)
        assert std.min() >= 1e-3  # the export's floors: no column divides by ~eps (export/stats_floor.py)
        want = (obs[ENVIRONMENT] - mean) / (std + 1e-8)
        np.testing.assert_allclose(got, want, rtol=1e-3, atol=1e-3)
    finally:
        env.close()


def test_an_untrained_policy_fails(loop, tmp_path: Path) -> None:
    import torch
    from lerobot.policies.act.modeling_act import ACTPolicy

    trained = load_checkpoint(loop["train"])
    torch.manual_seed(1)
    untrained = ACTPolicy(trained.policy.config)  # random init, the same config and processors
    folder = tmp_path / "untrained"
    untrained.save_pretrained(folder)
    trained.preprocessor.save_pretrained(folder)
    trained.postprocessor.save_pretrained(folder)
    result = json.loads(_cli("eval", "--policy", str(folder), "--task", "pick_place", "--episodes", "2",
                             "--seed", "100", "--time-limit", "3", "--json"))
    assert result["seeds"] == [100, 101]
    assert result["successes"] == 0 and result["success_rate"] == 0.0


class _Replay:
    """A 'policy' that plays back one exported demo's actions, frame by frame."""

    def __init__(self, actions: np.ndarray) -> None:
        self.actions = actions
        self.k = 0

    def reset(self) -> None:
        self.k = 0

    def act(self, observation: dict[str, np.ndarray]) -> np.ndarray:
        a = self.actions[min(self.k, len(self.actions) - 1)]
        self.k += 1
        return a


def test_the_eval_counts_a_success(loop) -> None:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset("democollect/ds", root=loop["dataset"])
    episodes = np.asarray(ds.hf_dataset["episode_index"])
    actions = np.asarray(ds.hf_dataset[ACTION], dtype=np.float32)[episodes == 1]
    summary = evaluate(_Replay(actions), load_recipe("pick_place"), seeds=[1])  # demo 1 was seed 1
    assert summary.to_dict()["success_rate"] == 1.0
    assert summary.results[0].steps < len(actions) + 1


def test_eval_refuses_a_folder_without_a_checkpoint(tmp_path: Path) -> None:
    result = CliRunner().invoke(main, ["eval", "--policy", str(tmp_path), "--task", "pick_place", "--episodes", "1"])
    assert result.exit_code == 1
    assert "no LeRobot checkpoint here" in result.output


def test_eval_seeds_are_past_the_recorded_ones_unless_given() -> None:
    from democollect.learning.evaluate import UNSEEN_START, eval_seeds

    assert eval_seeds(3, recorded=[0, 1, 2, 7]) == [8, 9, 10]
    assert eval_seeds(2) == [UNSEEN_START, UNSEEN_START + 1]
    assert eval_seeds(2, recorded=[0, 1], start=0) == [0, 1]  # --seed says otherwise
    with pytest.raises(ValueError):
        eval_seeds(0)
