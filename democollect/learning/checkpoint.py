"""A policy trained by `lerobot-train`, loaded with LeRobot's own API and run on the env's observations.

`load_checkpoint(DIR)` takes the training's output directory, one of its
`checkpoints/<step>` (or `last`) or the `pretrained_model` folder itself, and loads:

- the policy (`get_policy_class(config.type).from_pretrained`),
- its pre- and post-processors (`make_pre_post_processors(config, pretrained_path=...)`):
  the normalisation statistics the training used travel in the checkpoint, so the eval
  normalises exactly as the training did;
- the training's `train_config.json`, for the dataset it trained on (its recorded seeds,
  its feature names), when that dataset is still where the training found it.

`check_features(loaded, env)` refuses a policy whose inputs or output the env does not
offer with the same shapes (and names, when the training's dataset is found).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from democollect.errors import DemocollectError
from democollect.export.features import IMAGE_PREFIX

PRETRAINED_DIR = "pretrained_model"  # lerobot.utils.constants.PRETRAINED_MODEL_DIR
TRAIN_CONFIG = "train_config.json"  # lerobot.utils.constants.TRAIN_CONFIG_NAME


class CheckpointError(DemocollectError, ValueError):
    """The checkpoint cannot be loaded, or does not fit the env."""


def pretrained_dir(path: str | Path) -> Path:
    """The `pretrained_model` folder of a training output, a checkpoint, or that folder itself."""
    path = Path(path)
    for candidate in (path, path / PRETRAINED_DIR, path / "checkpoints" / "last" / PRETRAINED_DIR):
        if (candidate / "config.json").is_file():
            return candidate
    raise CheckpointError(f"{path}: no LeRobot checkpoint here (no config.json in it, in {PRETRAINED_DIR}/ "
                          f"or in checkpoints/last/{PRETRAINED_DIR}/); pass a `lerobot-train` output directory")


@dataclass
class LoadedPolicy:
    """A LeRobot policy with its processors; `act` turns one env observation into one env action."""

    path: Path
    policy: Any  # lerobot PreTrainedPolicy
    preprocessor: Any
    postprocessor: Any
    input_shapes: dict[str, tuple[int, ...]]
    action_shape: tuple[int, ...]
    dataset_root: Path | None = None
    dataset_names: dict[str, list[str]] = field(default_factory=dict)  # feature -> element names, from the dataset

    def reset(self) -> None:
        """A new episode: empty the action queue, reset the processors."""
        self.policy.reset()
        self.preprocessor.reset()
        self.postprocessor.reset()

    def act(self, observation: dict[str, np.ndarray]) -> np.ndarray:
        """One frame: observation -> preprocessor (batch, device, normalise) -> select_action -> postprocessor."""
        import torch

        batch = {}
        for key in self.input_shapes:
            value = observation[key]
            if key.startswith(IMAGE_PREFIX):  # HxWx3 uint8 -> 3xHxW float in [0, 1], as the dataset loader gives
                batch[key] = torch.from_numpy(np.ascontiguousarray(value)).permute(2, 0, 1).float() / 255.0
            else:
                batch[key] = torch.from_numpy(np.asarray(value, dtype=np.float32))
        batch = self.preprocessor(batch)
        with torch.inference_mode():
            action = self.policy.select_action(batch)
        action = self.postprocessor(action)
        return action.squeeze(0).to("cpu").numpy().astype(np.float32)


def load_checkpoint(path: str | Path, device: str = "cpu") -> LoadedPolicy:
    """Load a `lerobot-train` checkpoint (policy, processors, training dataset) through LeRobot's public API."""
    try:
        from lerobot.configs.policies import PreTrainedConfig
        from lerobot.configs.types import FeatureType
        from lerobot.policies.factory import get_policy_class, make_pre_post_processors
    except ImportError as e:
        raise CheckpointError(f"democollect eval needs LeRobot: pip install 'democollect[lerobot]' ({e})") from None
    folder = pretrained_dir(path)
    try:
        config = PreTrainedConfig.from_pretrained(folder)
        config.device = device
        policy = get_policy_class(config.type).from_pretrained(folder, config=config)
        pre, post = make_pre_post_processors(config, pretrained_path=folder,
                                             preprocessor_overrides={"device_processor": {"device": device}})
    except (OSError, ValueError, KeyError) as e:
        raise CheckpointError(f"{folder}: the checkpoint does not load: {e}") from None
    policy.eval()
    inputs = {k: tuple(f.shape) for k, f in config.input_features.items()}
    actions = [f for f in config.output_features.values() if f.type is FeatureType.ACTION]
    if len(actions) != 1:
        raise CheckpointError(f"{folder}: the policy has {len(actions)} action outputs, the env takes one")
    root, names = _training_dataset(folder)
    return LoadedPolicy(folder, policy, pre, post, inputs, tuple(actions[0].shape), root, names)


def _training_dataset(folder: Path) -> tuple[Path | None, dict[str, list[str]]]:
    """The dataset the training read (its `dataset.root`), and its feature names; (None, {}) if not found."""
    try:
        train = json.loads((folder / TRAIN_CONFIG).read_text())
        root = Path(train["dataset"]["root"])
        info = json.loads((root / "meta" / "info.json").read_text())
    except (OSError, KeyError, TypeError, ValueError):
        return None, {}
    names = {k: list(f["names"]) for k, f in info.get("features", {}).items()
             if isinstance(f, dict) and isinstance(f.get("names"), list)}
    return root, names


def recorded_seeds(loaded: LoadedPolicy) -> list[int]:
    """The layout seeds of the episodes the policy was trained on (from the dataset's meta/democollect.json)."""
    if loaded.dataset_root is None:
        return []
    from democollect.export import read_sidecar

    try:
        sidecar = read_sidecar(loaded.dataset_root)
    except (OSError, ValueError):
        return []
    if sidecar is None:
        return []
    return sorted({int(e["seed"]) for e in sidecar["episodes"].values() if e.get("seed") is not None})


def check_features(loaded: LoadedPolicy, observation_shapes: dict[str, tuple[int, ...]],
                   action_shape: tuple[int, ...], names: dict[str, list[str]]) -> None:
    """Raise CheckpointError unless the env gives every policy input (same shape, same names) and takes its action."""
    for key, shape in loaded.input_shapes.items():
        if key not in observation_shapes:
            offered = ", ".join(sorted(observation_shapes))
            hint = " (images: pass --images)" if key.startswith(IMAGE_PREFIX) else ""
            raise CheckpointError(f"the policy reads {key}, which the env does not give (it gives {offered}){hint}")
        want = observation_shapes[key]
        if key.startswith(IMAGE_PREFIX):
            want = (want[2], want[0], want[1])  # HWC in the env, CHW in the policy
        if tuple(shape) != tuple(want):
            raise CheckpointError(f"{key}: the policy takes shape {tuple(shape)}, the env gives {tuple(want)}")
    if tuple(loaded.action_shape) != tuple(action_shape):
        raise CheckpointError(f"action: the policy outputs shape {loaded.action_shape}, the env takes {action_shape}")
    for key, trained in loaded.dataset_names.items():
        if key in names and trained != names[key]:
            raise CheckpointError(f"{key}: the training dataset's names differ from the env's: {trained} vs {names[key]}")
