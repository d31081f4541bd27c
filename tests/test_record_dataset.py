"""`record --dataset`: kept episodes appended to a LeRobot dataset as they are labelled, resumed
by a second session; the export summary's load line; the `lerobot` extra's commands."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("lerobot")

ROOT = Path(__file__).resolve().parents[1]
CLI = [sys.executable, "-m", "democollect.cli"]
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "HF_HUB_OFFLINE": "1", "HF_DATASETS_OFFLINE": "1"}


def _run(*args: str, cwd: Path, timeout: float = 400) -> subprocess.CompletedProcess:
    return subprocess.run([*CLI, *args], capture_output=True, text=True, timeout=timeout, cwd=cwd, env=ENV)


def _load(snippet: str, cwd: Path) -> dict:
    code = snippet + "\nimport json; print(json.dumps({'episodes': ds.num_episodes, 'frames': ds.num_frames}))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, cwd=cwd, env=ENV)
    assert out.returncode == 0, out.stderr[-2000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


def _snippet(stdout: str) -> str:
    lines = stdout.splitlines()
    return lines[lines.index("load it with:") + 1].strip()


def test_two_record_sessions_append_to_one_dataset(tmp_path: Path) -> None:
    args = ["record", "--task", "stack_blocks", "--headset", "sim", "--episodes", "1", "--time-limit", "4",
            "--reset-time", "0", "--out", "rec", "--dataset", "ds"]
    first = _run(*args, cwd=tmp_path)
    assert first.returncode == 0, first.stderr[-3000:]
    assert "appended as episode 0" in first.stdout
    snippet = _snippet(first.stdout)
    assert _load(snippet, tmp_path)["episodes"] == 1
    second = _run(*args, cwd=tmp_path)  # the next session resumes the dataset
    assert second.returncode == 0, second.stderr[-3000:]
    assert "appended as episode 1" in second.stdout
    assert _load(snippet, tmp_path)["episodes"] == 2
    # file numbers and dataset indexes correspond: episode_0002 is dataset episode 1
    sidecar = json.loads((tmp_path / "ds" / "meta" / "democollect.json").read_text())
    assert [Path(sidecar["episodes"][str(i)]["source"]).name[:12] for i in (0, 1)] == ["episode_0001", "episode_0002"]

    # the export of the same recordings says how to load what it wrote
    shutil.rmtree(tmp_path / "ds")
    exported = _run("export", "--in", "rec", "--out", "ds2", "--only", "all", "--keep-gappy", "--fps", "15", cwd=tmp_path)
    assert exported.returncode == 0, exported.stderr[-3000:]
    assert "democollect/ds2" in exported.stdout and str((tmp_path / "ds2").resolve()) in exported.stdout
    assert _load(_snippet(exported.stdout), tmp_path)["episodes"] == 2


def test_dataset_into_a_folder_that_is_not_one_is_refused(tmp_path: Path) -> None:
    (tmp_path / "ds").mkdir()
    (tmp_path / "ds" / "notes.txt").write_text("mine")
    result = _run("record", "--headset", "sim", "--episodes", "1", "--out", "rec", "--dataset", "ds", cwd=tmp_path,
                  timeout=120)
    assert result.returncode == 1 and "holds no LeRobot dataset" in result.stderr
    assert not (tmp_path / "rec").exists()  # refused before anything was recorded


@pytest.mark.parametrize("command", ["lerobot-train", "lerobot-dataset-viz"])
def test_the_lerobot_commands_run_in_this_environment(command: str) -> None:
    exe = Path(sys.executable).parent / command
    out = subprocess.run([str(exe), "--help"], capture_output=True, text=True, timeout=300, env=ENV)
    assert out.returncode == 0, out.stderr[-2000:]


@pytest.mark.parametrize("module", ["accelerate", "rerun"])
def test_the_lerobot_extra_brings_what_those_commands_run_on(module: str) -> None:
    # lerobot-train needs accelerate to train, lerobot-dataset-viz rerun to show: the extra's
    # `training` and `dataset-viz` bring them (pyproject.toml)
    mod = pytest.importorskip(module, reason=f"{module} comes with democollect[lerobot]; this environment predates it")
    if module == "accelerate":
        assert mod.Accelerator(cpu=True).device.type == "cpu"
    else:
        mod.init("democollect-test", spawn=False)  # what lerobot-dataset-viz starts with, no viewer


def test_ctrl_c_keeps_the_episode_in_the_dataset_too(tmp_path: Path) -> None:
    import time

    from tests.pty_session import PtySession

    s = PtySession(["record", "--task", "stack_blocks", "--headset", "sim", "--episodes", "3", "--out", "rec",
                    "--dataset", "ds"], cwd=tmp_path)
    try:
        s.expect(r"episode 1: recording to")
        time.sleep(2.0)
        s.ctrl_c()
        code = s.wait(timeout=300)  # the dataset's child finishes the episode it was given first
    finally:
        s.close()
    assert code == 130
    assert "Traceback" not in s.text and "KeyboardInterrupt" not in s.text
    assert "appended as episode 0" in s.text
    assert _load(_snippet(s.text.replace("\r", "")), tmp_path)["episodes"] == 1
