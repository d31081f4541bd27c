"""Issue 5 end to end: episodes recorded through the station, exported, loaded by LeRobot itself."""

from pathlib import Path

import numpy as np

from democollect.episodes import channels as ch
from democollect.episodes.reader import read_episode
from democollect.export.lerobot_export import export_lerobot

REPO = "democollect/e2e"


def _held(times: np.ndarray, values: np.ndarray, t: int) -> np.ndarray:
    i = int(np.searchsorted(times, t, side="right")) - 1
    return values[max(i, 0)]


def _interp(times: np.ndarray, values: np.ndarray, t: int) -> np.ndarray:
    return np.array([np.interp(t, times, values[:, j]) for j in range(values.shape[1])])


def test_recorded_episodes_export_and_load_in_lerobot(stack_blocks_recordings: list[Path], tmp_path: Path) -> None:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    out = tmp_path / "dataset"
    # keep_gappy: a shared machine's stalls can leave a few stale frames in a real-time recording;
    # this test is about the values, the gap rule has its own tests
    summary = export_lerobot(stack_blocks_recordings, out, repo_id=REPO, fps=30, only="all", keep_gappy=True)
    assert summary.episodes == 3, summary.skipped_reasons
    ds = LeRobotDataset(REPO, root=out, video_backend="pyav")
    assert ds.num_episodes == 3 and ds.num_frames == summary.frames
    assert ds.meta.robot_type == "panda" and ds.fps == 30
    names = ds.meta.features["observation.state"]["names"]
    assert len(names) == 15 and len(ds.meta.features["action"]["names"]) == 8

    rng = np.random.default_rng(0)
    offset = 0
    for exported in sorted(summary.exported, key=lambda e: e.index):
        ep = read_episode(Path(exported.path))
        cmd = ep.topic(ch.ROBOT_COMMAND)
        ct = np.array([t for t, _ in cmd], dtype=np.int64)
        cv = np.array([m["pose"]["position"] + [m["gripper_width"]] for _, m in cmd])
        st = ep.topic(ch.ROBOT_STATE)
        stt = np.array([t for t, _ in st], dtype=np.int64)
        sv = np.array([m["ee_pose"]["position"] + [m["gripper_width"]] + m["joint_positions"] for _, m in st])
        first = offset
        n = exported.frames
        # the grid's first frame, by the rule of docs/export.md: every stream has begun
        firsts = [stt[0], ct[0], ep.topic(ch.OBJECT_STATES)[0][0], ep.topic(ch.camera_image_topic("front"))[0][0]]
        start_ns = max(max(firsts), ep.start_time_ns or 0)
        for k in rng.choice(n, size=6, replace=False):
            item = ds[first + int(k)]
            t = int(start_ns + round(float(item["timestamp"]) * 1e9))
            action = item["action"].numpy()
            state = item["observation.state"].numpy()
            expected_cmd = _held(ct, cv, t)
            assert np.allclose(action[[0, 1, 2, 7]], expected_cmd, atol=1e-5), (k, action, expected_cmd)
            expected_state = _interp(stt, sv, t)
            assert np.allclose(state[[0, 1, 2, 7, *range(8, 15)]], expected_state, atol=1e-4), k
        image = ds[first]["observation.images.front"]
        assert tuple(image.shape) == (3, 240, 320) and float(image.float().std()) > 0.01
        offset += n


def test_success_only_by_default(stack_blocks_recordings: list[Path], tmp_path: Path) -> None:
    labels = [read_episode(p).label for p in stack_blocks_recordings]
    successes = labels.count("success")
    if successes == 0:
        return  # nothing to export by default; the synthetic tests cover the refusal
    summary = export_lerobot(stack_blocks_recordings, tmp_path / "ok", repo_id=REPO, fps=30, keep_gappy=True)
    assert summary.episodes == successes
    assert summary.skipped == len(labels) - successes
