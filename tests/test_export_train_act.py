"""A LeRobot policy trains on an export: a few optimisation steps of ACT (tiny, CPU only).

ACT reads `observation.state` and `observation.environment_state` and predicts chunks
of `action`, with LeRobot's own dataset loader (delta_timestamps), normaliser and
optimiser preset — the path `lerobot-train` takes.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import pytest

pytest.importorskip("lerobot")
os.environ["HF_HUB_OFFLINE"] = "1"

import torch  # noqa: E402

from democollect.export import export_lerobot  # noqa: E402
from democollect.export.features import ACTION, ENVIRONMENT, STATE  # noqa: E402
from democollect.export.synthetic import SyntheticSpec, write_synthetic_episode  # noqa: E402


def test_act_trains_on_exported_state_and_environment(tmp_path: Path) -> None:
    from lerobot.configs.types import FeatureType
    from lerobot.datasets.lerobot_dataset import LeRobotDataset
    from lerobot.policies.act.configuration_act import ACTConfig
    from lerobot.policies.act.modeling_act import ACTPolicy
    from lerobot.policies.factory import make_pre_post_processors
    from lerobot.utils.feature_utils import dataset_to_policy_features

    recordings = tmp_path / "recordings"
    for i in range(2):
        write_synthetic_episode(recordings / f"ep{i}.mcap", SyntheticSpec(duration_s=2.0, camera_hz=0, seed=i), index=i)
    out = tmp_path / "dataset"
    summary = export_lerobot([recordings], out, repo_id="test/act", fps=30)
    assert summary.episodes == 2

    torch.manual_seed(0)
    ds_meta = LeRobotDataset("test/act", root=out).meta
    features = dataset_to_policy_features(ds_meta.features)
    cfg = ACTConfig(
        input_features={k: features[k] for k in (STATE, ENVIRONMENT)},
        output_features={k: f for k, f in features.items() if f.type is FeatureType.ACTION},
        device="cpu",
        chunk_size=8,
        n_action_steps=8,
        dim_model=32,
        n_heads=2,
        dim_feedforward=64,
        n_encoder_layers=1,
        n_decoder_layers=1,
        n_vae_encoder_layers=1,
        latent_dim=8,
        pretrained_backbone_weights=None,
    )
    assert set(cfg.output_features) == {ACTION}
    policy = ACTPolicy(cfg)
    policy.train()
    preprocessor, _ = make_pre_post_processors(cfg, dataset_stats=ds_meta.stats)
    dataset = LeRobotDataset(
        "test/act", root=out, delta_timestamps={ACTION: [i / ds_meta.fps for i in cfg.action_delta_indices]}
    )
    loader = torch.utils.data.DataLoader(dataset, batch_size=8, shuffle=True, num_workers=0)
    optimizer = cfg.get_optimizer_preset().build(policy.parameters())
    before = [p.detach().clone() for p in policy.parameters()]

    losses = []
    for step, batch in enumerate(loader):
        batch = preprocessor(batch)
        loss, _ = policy.forward(batch)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        losses.append(loss.detach().item())
        if step == 2:
            break

    assert len(losses) == 3 and all(math.isfinite(v) for v in losses)
    assert any(not torch.equal(b, p.detach()) for b, p in zip(before, policy.parameters()))
