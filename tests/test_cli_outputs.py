"""What commands print for people: recover's summary, --fps, no pybullet banner."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from democollect.recipes import load_recipe

ROOT = Path(__file__).resolve().parents[1]
CLI = [sys.executable, "-m", "democollect.cli"]
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "HF_HUB_OFFLINE": "1"}


def _run(*args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([*CLI, *args], capture_output=True, text=True, timeout=timeout, env=ENV)


def test_no_pybullet_banner(tmp_path: Path) -> None:
    result = _run("sim", "--task", "pick_place", "--episodes", "1", "--out", str(tmp_path))
    assert result.returncode == 0, result.stderr
    assert "pybullet build time" not in result.stdout + result.stderr


def test_fps_takes_whole_numbers_only(tmp_path: Path) -> None:
    result = _run("export", "--in", str(tmp_path), "--out", str(tmp_path / "ds"), "--fps", "12.5")
    assert result.returncode == 2 and "12.5" in result.stderr and "is not a valid integer" in result.stderr
    assert "whole number" in _run("export", "--help").stdout


def test_recover_prints_a_short_summary(tmp_path: Path) -> None:
    from tests.sim_episodes import record_sim_episode

    path = tmp_path / "ep.mcap"
    record_sim_episode(path, load_recipe("pick_place"), seed=1, time_limit_s=2.0)
    cut = tmp_path / "cut.mcap"
    data = path.read_bytes()
    cut.write_bytes(data[: len(data) * 2 // 3])
    result = _run("recover", str(cut))
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert out.startswith(f"recovered {cut} -> ") and "task pick_place" in out
    assert "  kept     " in out and " UTC (" in out and "messages on" in out
    assert "  lost     " in out and "bytes after the last intact record" in out
    assert "\\n" not in out and "{" not in out  # no escaped recipe, no dict
    again = _run("recover", str(cut))
    assert again.returncode == 1 and "--overwrite" in again.stderr
