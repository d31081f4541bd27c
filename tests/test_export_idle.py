"""export --trim-idle: the operator's pauses cut to their first frames, everything else kept as it was."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from democollect.export.idle import IdleCut, kept_rows, still_frames

FPS = 30
TOP_DOWN = [1.0, 0.0, 0.0, 0.0]  # x, y, z, w


def _rows(x: np.ndarray, width: np.ndarray) -> np.ndarray:
    """(n, 8) state/action rows: the hand at x along the x axis, top down, gripper `width`."""
    n = x.shape[0]
    rows = np.zeros((n, 8))
    rows[:, 0] = x
    rows[:, 2] = 0.3
    rows[:, 3:7] = TOP_DOWN
    rows[:, 7] = width
    return rows


def test_a_pause_is_cut_and_moves_and_gripper_action_are_kept() -> None:
    t = np.arange(90) / FPS
    # 1 s moving at 0.2 m/s, 1 s at rest with a 1 mm tremor, 1 s at rest while the gripper closes
    x = np.where(t < 1.0, 0.2 * t, 0.2) + np.where((t >= 1.0) & (t < 2.0), 0.001 * np.sin(2 * np.pi * t), 0.0)
    width = np.where(t < 2.0, 0.08, np.maximum(0.08 - 0.1 * (t - 2.0), 0.04))
    state = _rows(x, width)
    still = still_frames(state, state, FPS)
    assert not still[:29].any()  # moving
    assert still[31:59].all()  # the pause (its edges are where the speed crosses the threshold)
    assert not still[60:72].any()  # the gripper closing at 0.1 m/s is not a pause
    rows, cuts = kept_rows(still, keep=2)
    assert rows[0] == 0 and len(rows) + sum(c.count for c in cuts) == 90
    first_cut = cuts[0]
    assert first_cut.count >= 26 and 28 <= rows[first_cut.after] <= 32
    assert set(range(60, 72)) <= set(rows.tolist())  # the closing gripper, every frame
    # a still run is kept up to `keep` frames: never more than 2 still frames in a row remain
    run = longest = 0
    for k in rows:
        run = run + 1 if still[k] else 0
        longest = max(longest, run)
    assert longest == 2


def test_the_goal_moving_while_the_hand_is_held_is_not_a_pause() -> None:
    x = np.full(40, 0.5)
    state = _rows(x, np.full(40, 0.08))
    action = _rows(x + np.linspace(0.0, 0.2, 40), np.full(40, 0.08))  # the operator moves, the arm does not follow
    assert not still_frames(state, action, FPS)[:-1].any()
    assert still_frames(state, state, FPS).all()


def test_a_five_finger_hands_bends_count_as_motion() -> None:
    state = _rows(np.full(30, 0.5), np.zeros(30))
    action = np.hstack([state, np.linspace(0.0, 1.0, 30)[:, None].repeat(5, axis=1)])
    assert not still_frames(state, action, FPS)[:-1].any()


def test_cuts_name_where_frames_were_left_out() -> None:
    still = np.array([0, 1, 1, 1, 1, 0, 0, 1, 1, 1], dtype=bool)
    rows, cuts = kept_rows(still, keep=1)
    assert rows.tolist() == [0, 1, 5, 6, 7]
    assert cuts == [IdleCut(after=1, count=3), IdleCut(after=4, count=2)]
    with pytest.raises(ValueError, match="keep"):
        kept_rows(still, keep=0)


@pytest.fixture(scope="module")
def pick_place_recording(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The first 12 s of a scripted pick_place episode on the sim clock (approach, pause, grasp)."""
    from democollect.recipes import load_recipe
    from tests.sim_episodes import record_sim_episode

    path = tmp_path_factory.mktemp("idle") / "episode.mcap"
    record_sim_episode(path, load_recipe("pick_place"), seed=0, time_limit_s=12.0)
    return path


def test_trimmed_export_is_the_full_export_without_the_cut_frames(pick_place_recording: Path, tmp_path: Path) -> None:
    pytest.importorskip("lerobot")
    import pandas as pd

    from democollect.export import export_lerobot
    from democollect.export.lerobot_export import ExportError

    full = export_lerobot([pick_place_recording], tmp_path / "full", fps=FPS, only="all")
    trimmed = export_lerobot([pick_place_recording], tmp_path / "trimmed", fps=FPS, only="all", trim_idle=2)
    (cut,) = [e.idle_frames_dropped for e in trimmed.exported]
    assert cut > 0 and trimmed.frames == full.frames - cut

    def table(root: Path) -> pd.DataFrame:
        return pd.concat([pd.read_parquet(p) for p in sorted((root / "data").rglob("*.parquet"))])

    a, b = table(tmp_path / "full"), table(tmp_path / "trimmed")
    cuts = json.loads((tmp_path / "trimmed" / "meta" / "democollect.json").read_text())["episodes"]["0"]["idle_cuts"]
    assert sum(count for _after, count in cuts) == cut
    # rebuild which full-export frames were kept from the cuts: they are the trimmed export's rows
    skip = {after: count for after, count in cuts}
    kept, k = [], 0
    for i in range(trimmed.frames):
        kept.append(k)
        k += 1 + skip.get(i, 0)
    for column in ("observation.state", "action", "observation.environment_state"):
        np.testing.assert_array_equal(np.stack(b[column].to_numpy()), np.stack(a[column].to_numpy())[kept])
    assert b["frame_index"].tolist() == list(range(trimmed.frames))  # a contiguous episode for LeRobot
    with pytest.raises(ExportError, match="trim_idle"):
        export_lerobot([pick_place_recording], tmp_path / "bad", fps=FPS, only="all", trim_idle=0)


def test_cli_trim_idle_reports_the_frames_cut(pick_place_recording: Path, tmp_path: Path) -> None:
    pytest.importorskip("lerobot")
    from click.testing import CliRunner

    from democollect.cli import main

    args = ["export", "--in", str(pick_place_recording), "--only", "all", "--fps", "30", "--out", str(tmp_path / "ds")]
    result = CliRunner().invoke(main, [*args, "--trim-idle", "--json"])
    assert result.exit_code == 0, result.output
    (episode,) = json.loads(result.output)["exported"]
    assert episode["idle_frames_dropped"] > 0
    result = CliRunner().invoke(main, [*args[:-1], str(tmp_path / "ds2"), "--trim-idle"])
    assert result.exit_code == 0 and "pause frames cut" in result.output, result.output
