"""The export's floor under each column's spread: noise of a constant column is not amplified."""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest

from democollect.export.stats_floor import DEFAULT_FLOOR, FLAG_FLOOR, column_floor, floor_stats


def _dataset(root: Path, names: list[str], values: np.ndarray) -> None:
    (root / "meta").mkdir(parents=True)
    info = {"features": {"observation.state": {"dtype": "float32", "shape": [len(names)], "names": names}}}
    (root / "meta" / "info.json").write_text(json.dumps(info))
    stats = {"observation.state": {"mean": values.mean(0).tolist(), "std": values.std(0).tolist(),
                                   "min": values.min(0).tolist(), "max": values.max(0).tolist()},
             "timestamp": {"mean": [1.0], "std": [0.0]}}
    (root / "meta" / "stats.json").write_text(json.dumps(stats))


def test_only_columns_below_their_floor_are_raised_and_the_measured_values_are_kept(tmp_path: Path) -> None:
    rng = np.random.default_rng(0)
    n = 500
    values = np.stack([0.5 + 0.05 * rng.standard_normal(n),  # ee.x: a real spread, untouched
                       5e-5 * rng.standard_normal(n),  # ee.qz: the controller's wobble
                       np.ones(n),  # block.visible: constant flag
                       np.full(n, 0.001)], axis=1)  # target.z: constant
    names = ["ee.x", "ee.qz", "block.visible", "target.z"]
    _dataset(tmp_path, names, values)
    floored = floor_stats(tmp_path)["observation.state"]
    assert set(floored) == {"ee.qz", "block.visible", "target.z"}
    assert floored["ee.qz"]["std"] == pytest.approx(values[:, 1].std())
    s = json.loads((tmp_path / "meta" / "stats.json").read_text())["observation.state"]
    assert s["std"][0] == pytest.approx(values[:, 0].std()) and s["min"][0] == pytest.approx(values[:, 0].min())
    assert s["std"][1:] == [DEFAULT_FLOOR, FLAG_FLOOR, DEFAULT_FLOOR]
    assert s["max"][2] - s["min"][2] == pytest.approx(2 * FLAG_FLOOR) and s["min"][2] + FLAG_FLOOR == pytest.approx(1.0)
    assert s["mean"] == pytest.approx(values.mean(0).tolist())  # the means, and the data, are what they were
    # What the floor is for: a 1e-4 wobble of ee.qz normalises to 0.1, not to two standard deviations.
    assert 1e-4 / (s["std"][1] + 1e-8) == pytest.approx(0.1, rel=1e-4)
    saved = json.loads((tmp_path / "meta" / "democollect_stats_floor.json").read_text())
    assert saved["columns"]["observation.state"]["target.z"]["std"] == pytest.approx(0.0, abs=1e-12)
    assert json.loads((tmp_path / "meta" / "stats.json").read_text())["timestamp"]["std"] == [0.0]  # not a feature column
    assert floor_stats(tmp_path / "missing") == {}
    assert column_floor("joint_3.pos") == DEFAULT_FLOOR and column_floor("block_2.visible") == FLAG_FLOOR


def test_an_export_floors_the_tool_tilt_and_the_constant_target_columns(tmp_path: Path) -> None:
    pytest.importorskip("lerobot")
    os.environ["HF_HUB_OFFLINE"] = "1"
    from democollect.export import export_lerobot
    from democollect.export.synthetic import SyntheticSpec, write_synthetic_episode

    write_synthetic_episode(tmp_path / "rec" / "ep.mcap", SyntheticSpec(duration_s=1.5, camera_hz=0))
    export_lerobot([tmp_path / "rec"], tmp_path / "ds", repo_id="test/floor", fps=30)
    info = json.loads((tmp_path / "ds" / "meta" / "info.json").read_text())
    stats = json.loads((tmp_path / "ds" / "meta" / "stats.json").read_text())
    for key in ("observation.state", "observation.environment_state", "action"):
        names = info["features"][key]["names"]
        for name, std in zip(names, stats[key]["std"]):
            assert std >= column_floor(name) - 1e-12, (key, name, std)
    floored = json.loads((tmp_path / "ds" / "meta" / "democollect_stats_floor.json").read_text())["columns"]
    env_names = info["features"]["observation.environment_state"]["names"]
    constant = [n for n in env_names if n.startswith("target") and n.endswith((".qx", ".qy", ".qz"))]
    assert constant and set(constant) <= set(floored["observation.environment_state"])
