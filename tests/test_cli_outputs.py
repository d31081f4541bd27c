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


def test_a_benchmark_shows_a_progress_bar_on_a_terminal(tmp_path: Path) -> None:
    from tests.pty_session import PtySession

    s = PtySession(["bench", "sim", "--task", "pick_place", "--seconds", "3"], cwd=tmp_path)
    try:
        s.expect(r"bench sim .*━")  # the bar, while it measures
        assert s.wait(timeout=120) == 0
    finally:
        s.close()
    assert "steps_per_s" in s.text or "real" in s.text


def test_sim_counts_episodes_as_record_numbers_files() -> None:
    from democollect.session import run_sim

    result = run_sim(load_recipe("pick_place"), episodes=2, seed=5, time_limit_s=1.0)
    assert [r["episode"] for r in result["results"]] == [1, 2]
    assert [r["seed"] for r in result["results"]] == [5, 6]
