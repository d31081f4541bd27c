"""Record episodes (real MCAP files, the episode Recorder), export them, load them with LeRobot.

The synthetic recordings (democollect/export/synthetic.py) keep every recorded sample,
so the checks below recompute what each frame must hold from the recorded values
themselves — the command in force, the bracketing state samples, the latest camera
frame — independently of the exporter's code.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("lerobot")
os.environ["HF_HUB_OFFLINE"] = "1"

from democollect import __version__  # noqa: E402
from democollect.episodes.channels import ROBOT_COMMAND, ROBOT_STATE, camera_image_topic, validate_message  # noqa: E402
from democollect.episodes.reader import read_episode  # noqa: E402
from democollect.export import ExportError, SidecarError, Tolerances, export_lerobot, validate_sidecar  # noqa: E402
from democollect.export.features import ACTION, ACTION_NAMES, ENVIRONMENT, STATE, STATE_NAMES  # noqa: E402
from democollect.export.synthetic import SyntheticSpec, SyntheticTruth, write_synthetic_episode  # noqa: E402
from democollect.geometry import quat_angle, slerp  # noqa: E402
from democollect.recipes import load_recipe  # noqa: E402
from democollect.replay.dataset import plan_from_dataset  # noqa: E402

FPS = 30
REPO = "test/export"


def _load(root: Path):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    return LeRobotDataset(REPO, root=root, video_backend="pyav")


def _grid(truth: SyntheticTruth, with_camera: bool = True) -> np.ndarray:
    """The frame times the docs promise: from the latest stream start to the earlier of stop / last state."""
    firsts = [truth.start_ns, truth.state_t[0], truth.command_t[0], truth.objects_t[0]]
    if with_camera and truth.camera_t.size:
        firsts.append(truth.camera_t[0])
    start = int(max(firsts))
    stop = int(min(truth.stop_ns, truth.state_t[-1]))
    n = (stop - start) * FPS // 1_000_000_000 + 1
    return start + np.round(np.arange(n) * 1e9 / FPS).astype(np.int64)


def _same_rotation(a: np.ndarray, b: np.ndarray, tol: float = 2e-3) -> bool:
    return quat_angle(a, b) < tol


def _expected_state(truth: SyntheticTruth, t: int) -> np.ndarray:
    """Linear between the bracketing /robot/state samples, slerp for the orientation."""
    i = int(np.searchsorted(truth.state_t, t, side="right")) - 1
    j = min(i + 1, truth.state_t.size - 1)
    t0, t1 = truth.state_t[i], truth.state_t[j]
    w = 0.0 if t1 == t0 else (t - t0) / (t1 - t0)
    a, b = truth.state[i], truth.state[j]
    out = a + w * (b - a)
    out[3:7] = slerp(a[3:7], b[3:7], w)
    return out


def _expected_action(truth: SyntheticTruth, t: int) -> np.ndarray:
    """The last command at or before t."""
    return truth.command[int(np.searchsorted(truth.command_t, t, side="right")) - 1]


@pytest.fixture(scope="module")
def recorded(tmp_path_factory) -> tuple[Path, list[SyntheticTruth]]:
    """Two success episodes and one failure, each 3 s with a 320x240 camera at 15 Hz."""
    d = tmp_path_factory.mktemp("recordings")
    truths = [
        write_synthetic_episode(d / f"ep{i}.mcap", SyntheticSpec(duration_s=3.0, seed=i, label=label), index=i)
        for i, label in enumerate(["success", "failure", "success"])
    ]
    return d, truths


@pytest.fixture(scope="module")
def exported(recorded, tmp_path_factory):
    """The default export (only success) of `recorded`, and the progress reports."""
    d, truths = recorded
    out = tmp_path_factory.mktemp("out") / "dataset"
    seen = []
    summary = export_lerobot([d], out, repo_id=REPO, fps=FPS, progress=seen.append)
    return out, summary, seen


@pytest.fixture(scope="module")
def small(tmp_path_factory) -> Path:
    """Two short state-only success episodes, for the checks that do not need video."""
    d = tmp_path_factory.mktemp("small")
    for i in range(2):
        write_synthetic_episode(d / f"s{i}.mcap", SyntheticSpec(duration_s=1.0, seed=10 + i, camera_hz=0), index=i)
    return d


def test_synthetic_messages_follow_the_recording_contract(recorded) -> None:
    d, _ = recorded
    ep = read_episode(d / "ep0.mcap")
    for topic, records in ep.messages.items():
        for _t, msg in records[:3]:
            validate_message(topic, msg)
    assert ep.metadata["label"] == "success" and load_recipe("stack_blocks").to_yaml() == ep.metadata["recipe"]


def test_summary_counts_and_skips_failures(exported, recorded) -> None:
    out, summary, seen = exported
    _, truths = recorded
    assert summary.episodes_in == 3 and summary.episodes == 2 and summary.skipped == 1
    assert summary.frames == sum(len(_grid(truths[i])) for i in (0, 2))
    assert summary.skipped_reasons[0].path.endswith("ep1.mcap")
    assert "failure" in summary.skipped_reasons[0].reason and "--only all" in summary.skipped_reasons[0].reason
    assert [e.path.split("/")[-1] for e in summary.exported] == ["ep0.mcap", "ep2.mcap"]
    assert summary.size_bytes > 0 and summary.seconds > 0 and summary.out == str(out)
    d = summary.to_dict()
    assert {"episodes", "frames", "skipped", "out", "episodes_in", "size_bytes", "seconds"} <= d.keys()
    # Progress: once before, then after each recording, ending at the total.
    assert [(p.done, p.total) for p in seen] == [(0, 3), (1, 3), (2, 3), (3, 3)]
    assert [p.exported for p in seen[1:]] == [True, False, True]
    assert seen[-1].frames == summary.frames
    # Nothing left beside the dataset: the staging directory is gone.
    assert sorted(p.name for p in out.parent.iterdir()) == ["dataset"]


def test_lerobot_loads_offline_with_the_right_counts_and_features(exported, recorded) -> None:
    out, summary, _ = exported
    _, truths = recorded
    ds = _load(out)
    assert ds.num_episodes == 2
    assert ds.num_frames == summary.frames == len(ds)
    assert ds.fps == FPS and ds.meta.robot_type == "panda"
    lengths = np.bincount(np.asarray(ds.hf_dataset["episode_index"]))
    assert lengths.tolist() == [len(_grid(truths[0])), len(_grid(truths[2]))]
    f = ds.features
    assert f[STATE]["names"] == list(STATE_NAMES) and f[STATE]["shape"] == (15,)
    assert f[ACTION]["names"] == list(ACTION_NAMES) and f[ACTION]["shape"] == (8,)
    assert f[ENVIRONMENT]["shape"] == (32,) and f[ENVIRONMENT]["names"][:8] == [
        "block_1.x", "block_1.y", "block_1.z", "block_1.qx", "block_1.qy", "block_1.qz", "block_1.qw", "block_1.visible"
    ]
    # The targets follow the objects: what the task's success depends on is in the features.
    assert f[ENVIRONMENT]["names"][16:24] == [f"target_1.{n}" for n in ("x", "y", "z", "qx", "qy", "qz", "qw", "visible")]
    assert f[ENVIRONMENT]["names"][24] == "target_2.x"
    assert f["observation.images.front"]["dtype"] == "video"
    assert f["observation.images.front"]["shape"] == (240, 320, 3)
    for key in (STATE, ACTION, ENVIRONMENT):
        assert len(f[key]["names"]) == f[key]["shape"][0]
    assert ds[0]["task"] == load_recipe("stack_blocks").task


def test_frames_hold_the_recorded_values(exported, recorded) -> None:
    out, _, _ = exported
    _, truths = recorded
    ds = _load(out)
    episode = np.asarray(ds.hf_dataset["episode_index"])
    state = np.asarray(ds.hf_dataset[STATE], dtype=np.float64)
    action = np.asarray(ds.hf_dataset[ACTION], dtype=np.float64)
    env = np.asarray(ds.hf_dataset[ENVIRONMENT], dtype=np.float64)
    for ep, truth in ((0, truths[0]), (1, truths[2])):
        rows = np.flatnonzero(episode == ep)
        grid = _grid(truth)
        assert rows.size == grid.size
        for k in range(0, grid.size, 7):
            t = int(grid[k])
            s, a = state[rows[k]], action[rows[k]]
            want_s, want_a = _expected_state(truth, t), _expected_action(truth, t)
            np.testing.assert_allclose(s[[0, 1, 2, 7, *range(8, 15)]], want_s[[0, 1, 2, 7, *range(8, 15)]], atol=1e-6)
            assert _same_rotation(s[3:7], want_s[3:7], 1e-5)
            np.testing.assert_allclose(a[[0, 1, 2, 7]], want_a[[0, 1, 2, 7]], atol=1e-6)  # held, not interpolated
            assert np.allclose(np.abs(a[3:7]), np.abs(want_a[3:7]), atol=1e-6)  # the same quaternion, up to sign
            # block_2 is hidden from 1.0 to 1.6 s: its visible flag follows the latest object update.
            i = int(np.searchsorted(truth.objects_t, t, side="right")) - 1
            assert env[rows[k], 15] == float(truth.objects[i]["block_2"][1])
        # Orientations keep one sign along the episode, although the recording flips (w >= 0).
        for q in (state[rows, 3:7], action[rows, 3:7], env[rows, 3:7]):
            assert np.all(np.sum(q[1:] * q[:-1], axis=1) > 0.9)
        assert env[rows, 15].min() == 0.0 and env[rows, 15].max() == 1.0
        # Targets: where the recording put them, visible, in every frame.
        for j, key in enumerate(("target_1", "target_2")):
            cols = env[rows, 16 + 8 * j:24 + 8 * j]
            np.testing.assert_allclose(cols[:, 0:3], np.tile(truth.targets[key][:3], (rows.size, 1)), atol=1e-6)
            assert _same_rotation(cols[0, 3:7], truth.targets[key][3:7], 1e-5) and np.all(cols[:, 7] == 1.0)


def test_video_frames_decode_and_are_the_latest_camera_frame(exported, recorded) -> None:
    out, _, _ = exported
    _, truths = recorded
    ds = _load(out)
    grid = _grid(truths[0])
    for k in (0, 1, 17, 40, grid.size - 1):
        item = ds[k]
        img = item["observation.images.front"]
        assert tuple(img.shape) == (3, 240, 320)
        i = int(np.searchsorted(truths[0].camera_t, grid[k], side="right")) - 1
        level = float(img.mean()) * 255
        # Flat grey frames, levels 20 apart: the decoded frame is the latest one at or before t.
        assert abs(level - truths[0].camera_level[i]) < 6, (k, level, truths[0].camera_level[i])


def test_only_all_keeps_failures(recorded, tmp_path) -> None:
    d, _ = recorded
    summary = export_lerobot([d / "ep1.mcap", d / "ep0.mcap"], tmp_path / "all", repo_id=REPO, fps=FPS, only="all")
    assert summary.episodes == 2 and summary.skipped == 0
    assert [e.label for e in summary.exported] == ["failure", "success"]
    assert _load(tmp_path / "all").num_episodes == 2


def test_existing_output_is_refused_then_replaced_with_overwrite(small, tmp_path) -> None:
    out = tmp_path / "ds"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    with pytest.raises(ExportError, match="already exists.*--overwrite"):
        export_lerobot([small], out, repo_id=REPO)
    assert (out / "keep.txt").read_text() == "mine"
    summary = export_lerobot([small], out, repo_id=REPO, overwrite=True)
    assert summary.episodes == 2 and not (out / "keep.txt").exists()
    assert _load(out).num_episodes == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ds"]


def test_failure_part_way_leaves_nothing_behind(small, tmp_path) -> None:
    def boom(p) -> None:
        if p.done == 1:
            raise RuntimeError("disk on fire")

    out = tmp_path / "ds"
    with pytest.raises(ExportError, match="disk on fire"):
        export_lerobot([small], out, repo_id=REPO, progress=boom)
    assert list(tmp_path.iterdir()) == []  # no dataset, no staging directory

    # With --overwrite, a failed export keeps the previous dataset as it was.
    export_lerobot([small / "s0.mcap"], out, repo_id=REPO)
    with pytest.raises(ExportError):
        export_lerobot([small], out, repo_id=REPO, overwrite=True, progress=boom)
    assert _load(out).num_episodes == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ds"]


def test_gappy_episodes_are_skipped_unless_kept(tmp_path) -> None:
    d = tmp_path / "rec"
    write_synthetic_episode(d / "gap.mcap", SyntheticSpec(duration_s=1.5, camera_hz=0, gaps=((ROBOT_STATE, 0.5, 1.0),)))
    with pytest.raises(ExportError, match="no episode to export") as err:
        export_lerobot([d], tmp_path / "a", repo_id=REPO)
    reason = err.value.summary.skipped_reasons[0].reason
    assert "stale" in reason and "state" in reason and "--keep-gappy" in reason
    assert not (tmp_path / "a").exists()
    summary = export_lerobot([d], tmp_path / "b", repo_id=REPO, keep_gappy=True)
    # A 500 ms hole with a 0.1 s tolerance: frames from 0.6 to 0.9 s have no state sample near.
    assert summary.episodes == 1 and 7 <= summary.exported[0].stale_frames <= 10


def test_a_held_command_is_not_a_gap_and_a_pause_is_exempt_from_a_limit(tmp_path) -> None:
    d = tmp_path / "rec"
    truth = write_synthetic_episode(d / "p.mcap", SyntheticSpec(duration_s=3.0, camera_hz=0, pause=(1.0, 2.5)))
    write_synthetic_episode(
        tmp_path / "quiet" / "q.mcap", SyntheticSpec(duration_s=3.0, camera_hz=0, gaps=((ROBOT_COMMAND, 1.0, 2.5),))
    )
    limit = Tolerances(command_s=0.5)
    summary = export_lerobot([d], tmp_path / "ds", repo_id=REPO, tolerances=limit)
    assert summary.episodes == 1 and summary.exported[0].stale_frames == 0  # paused: exempt
    action = np.asarray(_load(tmp_path / "ds").hf_dataset[ACTION], dtype=np.float64)
    grid = _grid(truth, with_camera=False)
    paused = np.flatnonzero((grid >= truth.start_ns + 1_050_000_000) & (grid < truth.start_ns + 2_450_000_000))
    last = _expected_action(truth, int(grid[paused[0]]))
    np.testing.assert_allclose(action[paused][:, :3], np.tile(last[:3], (paused.size, 1)), atol=1e-6)
    # 1.5 s without a new command and no pause: only a set limit flags it (about 1 s of frames).
    quiet = export_lerobot([tmp_path / "quiet"], tmp_path / "q1", repo_id=REPO, tolerances=limit, keep_gappy=True)
    assert 27 <= quiet.exported[0].stale_frames <= 33
    assert export_lerobot([tmp_path / "quiet"], tmp_path / "q2", repo_id=REPO).exported[0].stale_frames == 0


def test_bad_recordings_are_reported_and_bad_messages_dropped(small, tmp_path) -> None:
    d = tmp_path / "rec"
    d.mkdir()
    shutil.copy(small / "s0.mcap", d / "a_good.mcap")
    data = (small / "s1.mcap").read_bytes()
    (d / "b_cut.mcap").write_bytes(data[: len(data) // 2])  # a recorder killed mid-episode
    (d / "c_junk.mcap").write_bytes(b"not an mcap file at all")
    write_synthetic_episode(d / "d_bad_msgs.mcap", SyntheticSpec(duration_s=1.0, camera_hz=0, bad_state_every=5))
    write_synthetic_episode(d / "e_other.mcap", SyntheticSpec(duration_s=1.0, camera_hz=0), load_recipe("pick_place"))
    summary = export_lerobot([d], tmp_path / "ds", repo_id=REPO)
    assert [Path(e.path).name for e in summary.exported] == ["a_good.mcap", "d_bad_msgs.mcap"]
    reasons = {Path(s.path).name: s.reason for s in summary.skipped_reasons}
    assert "democollect recover" in reasons["b_cut.mcap"]
    assert "not an MCAP file" in reasons["c_junk.mcap"]
    assert "differ" in reasons["e_other.mcap"] and "block_1" in reasons["e_other.mcap"]
    bad = summary.exported[1]
    assert bad.dropped[ROBOT_STATE] == 18 and bad.stale_frames == 0  # 91 samples, every 5th malformed


def test_a_camera_stream_that_stops_is_flagged(tmp_path) -> None:
    d = tmp_path / "rec"
    cam = camera_image_topic("front")
    write_synthetic_episode(d / "c.mcap", SyntheticSpec(duration_s=3.0, gaps=((cam, 1.0, 3.1),)))
    summary = export_lerobot([d], tmp_path / "ds", repo_id=REPO, keep_gappy=True)
    # The camera tolerance is camera_s, or four periods of the recipe's camera fps if longer:
    # frames later than 1 s + tolerance are stale.
    fps = load_recipe("stack_blocks").cameras[0].fps
    tol = max(Tolerances().camera_s, 4.0 / fps)
    expected = (3.0 - (1.0 + tol)) * 30
    assert expected - 4 <= summary.exported[0].stale_frames <= expected + 4


def test_clear_errors_before_any_work(small, tmp_path) -> None:
    with pytest.raises(ExportError, match="no such file"):
        export_lerobot([tmp_path / "missing"], tmp_path / "ds")
    (tmp_path / "empty").mkdir()
    with pytest.raises(ExportError, match=r"no recordings \(\*\.mcap\)"):
        export_lerobot([tmp_path / "empty"], tmp_path / "ds")
    with pytest.raises(ExportError, match="whole number"):
        export_lerobot([small], tmp_path / "ds", fps=29.97)
    with pytest.raises(ExportError, match="only must be one of"):
        export_lerobot([small], tmp_path / "ds", only="failure")
    assert not (tmp_path / "ds").exists()


def test_objects_absent_or_never_seen(tmp_path) -> None:
    d = tmp_path / "rec"
    recipe = load_recipe("stack_blocks")
    truth = write_synthetic_episode(
        d / "a.mcap", SyntheticSpec(duration_s=1.5, camera_hz=0, hidden=None, absent=("block_2", 0.5, 1.0))
    )
    write_synthetic_episode(d / "b.mcap", SyntheticSpec(duration_s=1.0, camera_hz=0, absent=("block_2", 0.0, 9.0)), index=1)
    export_lerobot([d], tmp_path / "ds", repo_id=REPO)
    ds = _load(tmp_path / "ds")
    episode = np.asarray(ds.hf_dataset["episode_index"])
    env = np.asarray(ds.hf_dataset[ENVIRONMENT], dtype=np.float64)
    a, b = env[episode == 0], env[episode == 1]
    grid = _grid(truth, with_camera=False)
    latest = np.searchsorted(truth.objects_t, grid, side="right") - 1
    present = np.array(["block_2" in truth.objects[i] for i in latest])
    assert not present.all() and present.any()
    assert np.array_equal(a[:, 15], present.astype(float))  # not visible while left out of the updates
    assert np.allclose(a[:, 8:11], [0.5, -0.12, 0.02], atol=1e-6)  # block_2 rests: pose kept throughout
    # Never reported: the recipe's nominal pose, never visible.
    nominal = recipe.object("block_2").pose.to_pose()
    assert np.allclose(b[:, 8:11], nominal.position) and np.allclose(np.abs(b[:, 11:15]), np.abs(nominal.orientation))
    assert (b[:, 15] == 0).all() and (b[:, 7] == 1).all()


def test_unlabelled_episodes_need_only_all(tmp_path) -> None:
    d = tmp_path / "rec"
    write_synthetic_episode(d / "u.mcap", SyntheticSpec(duration_s=1.0, camera_hz=0, label=None))
    with pytest.raises(ExportError) as err:
        export_lerobot([d], tmp_path / "a", repo_id=REPO)
    assert "label is missing" in err.value.summary.skipped_reasons[0].reason
    summary = export_lerobot([d], tmp_path / "b", repo_id=REPO, only="all", fps=None)  # fps from the recipe
    assert summary.episodes == 1 and summary.exported[0].label is None
    assert summary.fps == load_recipe("stack_blocks").rates.record_fps == _load(tmp_path / "b").fps


def test_missing_lerobot_is_a_clear_error(small, tmp_path, monkeypatch) -> None:
    monkeypatch.setitem(sys.modules, "lerobot.datasets.lerobot_dataset", None)  # import now fails
    with pytest.raises(ExportError, match=r"pip install 'democollect\[lerobot\]'"):
        export_lerobot([small], tmp_path / "ds")
    assert list(tmp_path.iterdir()) == []


# --- meta/democollect.json: what a replay of each episode needs ------------------------------


def _first_visible(truth: SyntheticTruth) -> dict[str, np.ndarray]:
    """Each object's pose in the first update (log-time order) where it is visible."""
    out: dict[str, np.ndarray] = {}
    for row in truth.objects:
        for key, (pose, visible) in row.items():
            if visible:
                out.setdefault(key, pose)
    return out


def test_sidecar_holds_what_each_episode_recorded(exported, recorded) -> None:
    out, summary, _ = exported
    d, truths = recorded
    data = json.loads((out / "meta" / "democollect.json").read_text())
    validate_sidecar(data)
    assert data["format"] == "democollect.dataset/1" and data["democollect_version"] == __version__
    assert sorted(data["episodes"]) == ["0", "1"]  # the exported ones: ep0 and ep2 (ep1 is a failure)
    recipe_text = read_episode(d / "ep0.mcap").metadata["recipe"]
    for index, truth, seed in (("0", truths[0], 0), ("1", truths[2], 2)):
        e = data["episodes"][index]
        assert e["source"] == str(truth.path.resolve()) == str(Path(summary.exported[int(index)].path).resolve())
        assert e["label"] == "success" and e["seed"] == seed and e["recipe"] == recipe_text
        # Targets: the recorded static objects (not the recipe's nominal poses, 1 cm away).
        assert set(e["targets"]) == {"target_1", "target_2"}
        for key, pose in truth.targets.items():
            np.testing.assert_allclose(e["targets"][key], pose, atol=1e-12)
        nominal = load_recipe("stack_blocks").targets[0].pose.to_pose().position
        assert np.linalg.norm(np.asarray(e["targets"]["target_1"][:3]) - nominal) > 0.009
        # Objects: the first visible recorded pose of each (targets kept apart).
        first = _first_visible(truth)
        assert set(e["objects"]) == {"block_1", "block_2"}
        for key in e["objects"]:
            np.testing.assert_allclose(e["objects"][key], first[key], atol=1e-12)
        np.testing.assert_allclose(e["joints"], truth.state[0, 8:15], atol=1e-12)
        assert e["joints_time_ns"] == int(truth.state_t[0])
        assert e["frame_0_time_ns"] == int(_grid(truth)[0])
    # LeRobot still loads the dataset with the extra file in meta/.
    assert _load(out).num_episodes == 2


def test_sidecar_validation_names_the_field(exported) -> None:
    out, _, _ = exported
    good = json.loads((out / "meta" / "democollect.json").read_text())
    bad_cases = [
        ({**good, "format": "democollect.dataset/9"}, "format"),
        ({**good, "episodes": {"x": good["episodes"]["0"]}}, "episodes.x"),
        ({**good, "episodes": {"0": {**good["episodes"]["0"], "seed": "3"}}}, "episodes.0.seed"),
        ({**good, "episodes": {"0": {**good["episodes"]["0"], "targets": {"target_1": [0.5, 0, 0.02]}}}},
         "episodes.0.targets.target_1"),
        ({**good, "episodes": {"0": {k: v for k, v in good["episodes"]["0"].items() if k != "recipe"}}}, "recipe"),
    ]
    for data, where in bad_cases:
        with pytest.raises(SidecarError, match=re.escape(where)):
            validate_sidecar(data)


def test_sidecar_gives_replay_an_object_unseen_in_the_frames(tmp_path) -> None:
    """Commands start 1 s late, block_2 is hidden from 0.5 s: the frames never show it, the recording did."""
    d = tmp_path / "rec"
    spec = SyntheticSpec(duration_s=2.0, camera_hz=0, seed=7, hidden=("block_2", 0.5, 9.0),
                         gaps=((ROBOT_COMMAND, 0.0, 1.0),))
    truth = write_synthetic_episode(d / "late.mcap", spec)
    export_lerobot([d], tmp_path / "ds", repo_id=REPO)
    env = np.asarray(_load(tmp_path / "ds").hf_dataset[ENVIRONMENT], dtype=np.float64)
    assert (env[:, 15] == 0).all()  # block_2 not visible in any frame
    plan = plan_from_dataset(tmp_path / "ds", 0)
    first = _first_visible(truth)["block_2"]
    np.testing.assert_allclose(plan.objects["block_2"].position, first[:3], atol=1e-12)
    assert any("block_2" in n and "first recorded pose" in n for n in plan.notes)
    assert plan.targets_source == "dataset" and plan.seed == 7 and plan.label == "success"
    np.testing.assert_allclose(plan.targets["target_2"].position, truth.targets["target_2"][:3], atol=1e-12)


def test_recordings_without_targets_leave_them_to_the_recorded_seed(tmp_path) -> None:
    d = tmp_path / "rec"
    write_synthetic_episode(d / "n.mcap", SyntheticSpec(duration_s=1.0, camera_hz=0, seed=5, targets=False))
    export_lerobot([d], tmp_path / "ds", repo_id=REPO)
    side = json.loads((tmp_path / "ds" / "meta" / "democollect.json").read_text())
    assert side["episodes"]["0"]["targets"] == {}
    plan = plan_from_dataset(tmp_path / "ds", 0)
    # No layout search: the workcell places the targets by the recorded seed, as an MCAP replay does.
    assert plan.targets == {} and plan.targets_source == "layout of seed 5" and plan.seed == 5


def test_a_failure_writing_the_sidecar_leaves_nothing(small, tmp_path, monkeypatch) -> None:
    """The file is written in the staging directory after LeRobot's finalize: failing there still cleans up."""
    import democollect.export.lerobot_export as le

    def full_disk(root, records):
        (Path(root) / "meta" / "democollect.json").write_text("{")  # a torn write
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(le, "write_sidecar", full_disk)
    with pytest.raises(ExportError, match="No space left"):
        export_lerobot([small], tmp_path / "ds", repo_id=REPO)
    assert list(tmp_path.iterdir()) == []
