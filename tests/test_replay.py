"""Replay of recorded episodes into the sim: real recordings (a scripted operator driving the
pybullet workcell, recorded with the episode Recorder), replayed in a fresh workcell.
"""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pybullet")

from democollect.episodes import channels as ch  # noqa: E402
from democollect.episodes.recorder import Recorder  # noqa: E402
from democollect.episodes.reader import iter_messages, read_episode  # noqa: E402
from democollect.geometry import Pose  # noqa: E402
from democollect.recipes import load_recipe, recipe_from_yaml  # noqa: E402
from democollect.replay import ReplayError, replay_dataset, replay_many, replay_mcap, run_plan  # noqa: E402
from democollect.replay.dataset import plan_from_dataset  # noqa: E402
from democollect.replay.mcap_plan import plan_from_mcap  # noqa: E402
from tests.sim_episodes import record_sim_episode  # noqa: E402
from democollect.video import probe, read_frame  # noqa: E402

JSON_KEYS = {"success", "recorded_success", "ee_rms_mm", "ee_max_mm", "object_final_error_mm"}
SEED = 0  # a layout and operator the scripted operator completes (asserted below)


@pytest.fixture(scope="session")
def recipe():
    return load_recipe("stack_blocks")


@pytest.fixture(scope="session")
def episode(tmp_path_factory, recipe) -> Path:
    """One complete stack_blocks episode (about 15 s of sim time), labelled by the recipe."""
    path = tmp_path_factory.mktemp("replay") / "stack" / "episode_0000.mcap"
    label = record_sim_episode(path, recipe, seed=SEED)
    assert label == "success", "the scripted operator should finish this layout"
    return path


@pytest.fixture(scope="session")
def short_episode(tmp_path_factory, recipe) -> Path:
    """A 4 s episode cut short by its time limit (the first block is not yet placed): a failure."""
    path = tmp_path_factory.mktemp("replay_short") / "episode_short.mcap"
    label = record_sim_episode(path, recipe, seed=3, time_limit_s=4.0)
    assert label == "failure"
    return path


@pytest.fixture(scope="session")
def replayed(episode) -> dict:
    return replay_mcap(episode, speed=0)


def test_replay_of_a_success_agrees_with_the_recording(replayed):
    """From the recorded sim snapshot, by physics steps: the recorded run again, exactly."""
    r = replayed
    assert JSON_KEYS <= r.keys()
    json.dumps(r)  # the CLI prints it with --json
    assert r["recorded_success"] is True and r["success"] is True
    assert r["label"] == "success"
    assert r["timing"] == "steps" and r["targets_source"] == "recording"
    assert r["compared_states"] > 1000  # ~15 s of 90 Hz states
    assert r["ee_max_mm"] <= 0.01 and r["gripper_rms_mm"] <= 0.01
    assert set(r["object_final_error_mm"]) == {"block_1", "block_2"}
    assert all(0.0 <= v <= 0.01 for v in r["object_final_error_mm"].values())
    assert r["video"] is None and r["video_frames"] == 0


def test_replay_by_ticks_is_close(episode):
    """The timing of recordings without a snapshot, on the same file: close, not exact."""
    r = replay_mcap(episode, speed=0, timing="ticks")
    assert r["timing"] == "ticks"
    assert r["recorded_success"] is True and r["success"] is True
    assert r["ee_rms_mm"] <= 5.0
    assert r["ee_max_mm"] < 20.0
    assert all(0.0 <= v < 10.0 for v in r["object_final_error_mm"].values())


def test_a_recording_without_snapshot_replays_by_ticks(episode, tmp_path):
    """An older sim recording (no /sim/snapshot, no sim_step): "auto" falls back to ticks; "steps" refuses."""
    path = tmp_path / "old.mcap"
    _rewrite(episode, path, read_episode(episode).metadata, strip_sim=True)
    assert not read_episode(path).topic(ch.SIM_SNAPSHOT)
    r = replay_mcap(path, speed=0)
    assert r["timing"] == "ticks"
    assert r["success"] is True and r["ee_rms_mm"] <= 5.0
    with pytest.raises(ReplayError, match="no usable /sim/snapshot"):
        replay_mcap(path, speed=0, timing="steps")


def test_replay_of_a_failure_is_a_failure(short_episode):
    r = replay_mcap(short_episode, speed=0)
    assert r["recorded_success"] is False and r["success"] is False
    assert r["ee_rms_mm"] <= 5.0


def test_tracking_error_measures_the_replay(short_episode):
    """Commands moved 2 cm sideways: the replay's hand is then ~2 cm off the recorded one."""
    plan = plan_from_mcap(short_episode)
    shift = np.array([0.0, 0.02, 0.0])
    plan.commands = [dataclasses.replace(c, pose=Pose(c.pose.position + shift, c.pose.orientation)) for c in plan.commands]
    r = run_plan(plan).to_dict()
    assert 12.0 < r["ee_rms_mm"] < 30.0


def test_results_do_not_depend_on_speed(short_episode):
    fast = replay_mcap(short_episode, speed=0)
    paced = replay_mcap(short_episode, speed=25.0)  # 4 s of episode in about 0.16 s of wall time, at least
    for key in ("success", "ee_rms_mm", "ee_max_mm", "object_final_error_mm", "gripper_rms_mm"):
        assert fast[key] == paced[key], key
    with pytest.raises(ReplayError, match="speed"):
        replay_mcap(short_episode, speed=-1)


def _rewrite(src: Path, dst: Path, metadata: dict[str, str], strip_sim: bool = False) -> None:
    """Copy a recording with its metadata replaced (every message kept, same log times).

    strip_sim: leave out what only a sim recording has (the snapshot, each message's sim_step).
    """
    rec = Recorder(dst, metadata, fsync_interval_s=None)
    for m in iter_messages(src):  # log-time order, ties in file order
        if strip_sim and m.topic == ch.SIM_SNAPSHOT:
            continue
        message = {k: v for k, v in m.message.items() if k != "sim_step"} if strip_sim else m.message
        rec.log(m.topic, message, m.log_time_ns, m.publish_time_ns)
    assert rec.close().complete


def test_hardware_recording_replays_on_log_times(episode, tmp_path):
    """A recipe whose backend is not the sim: commands take effect at their own log times."""
    meta = read_episode(episode).metadata
    text = meta["recipe"].replace("backend: sim_panda", "backend: frankapy")
    assert recipe_from_yaml(text).robot.backend == "frankapy"
    path = tmp_path / "hardware.mcap"
    _rewrite(episode, path, {**meta, "recipe": text, "backend": "frankapy"}, strip_sim=True)
    r = replay_mcap(path, speed=0)
    assert r["timing"] == "log"
    assert r["success"] is True and r["recorded_success"] is True
    assert r["ee_rms_mm"] <= 5.0


def test_replay_video(short_episode, tmp_path):
    out = tmp_path / "replay.mp4"
    r = replay_mcap(short_episode, speed=0, video=out, video_fps=5.0)
    expected = int(np.floor(r["duration_s"] * 5.0 + 1e-9)) + 1
    info = probe(out)
    assert info.frames == expected == r["video_frames"]
    assert (info.width, info.height) == (480, 360)  # the replay's own view of the whole arm
    assert info.codec in ("h264", "mpeg4")
    assert info.bytes > 5_000
    assert not out.with_name(out.name + ".partial").exists()
    first, last = read_frame(out, 0), read_frame(out, expected - 1)
    assert first.std() > 10  # not blank
    assert np.abs(first.astype(int) - last.astype(int)).mean() > 0.5  # the arm moved
    assert r["timing"] == "steps" and r["ee_max_mm"] <= 0.01  # rendering leaves the physics alone


def test_video_with_unknown_camera_fails_before_writing(short_episode, tmp_path):
    out = tmp_path / "x.mp4"
    with pytest.raises(ReplayError, match="no camera 'nope'"):
        replay_mcap(short_episode, speed=0, video=out, camera="nope")
    assert not out.exists()


def test_bad_inputs_are_clear_errors(episode, tmp_path):
    cut = tmp_path / "cut.mcap"
    data = episode.read_bytes()
    cut.write_bytes(data[: len(data) // 2])
    with pytest.raises(ReplayError, match="recover"):
        replay_mcap(cut, speed=0)
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"not an mcap file at all")
    with pytest.raises(ReplayError, match="not an MCAP"):
        replay_mcap(junk, speed=0)
    no_recipe = tmp_path / "no_recipe.mcap"
    meta = {k: v for k, v in read_episode(episode).metadata.items() if k != "recipe"}
    _rewrite(episode, no_recipe, meta)
    with pytest.raises(ReplayError, match="no recipe"):
        replay_mcap(no_recipe, speed=0)
    with pytest.raises(ReplayError, match="timing"):
        replay_mcap(episode, speed=0, timing="sometimes")


def test_replay_many(short_episode, tmp_path):
    d = tmp_path / "many"
    (d / "sub").mkdir(parents=True)
    shutil.copy(short_episode, d / "a.mcap")
    shutil.copy(short_episode, d / "sub" / "b.mcap")
    (d / "c.mcap").write_bytes(b"broken")
    s = replay_many(d)
    assert s["episodes"] == 2 and s["errors"] == 1
    assert s["error_details"][0]["path"].endswith("c.mcap")
    assert s["agree"] == 2 and s["agree_rate"] == 1.0
    assert s["success"] == 0 and s["recorded_success"] == 0
    assert s["ee_rms_within_limit"] == 2
    json.dumps(s)


# --- from an exported LeRobot dataset ---------------------------------------------------------


@pytest.fixture(scope="session")
def dataset(tmp_path_factory, episode) -> Path:
    pytest.importorskip("lerobot")
    os.environ["HF_HUB_OFFLINE"] = "1"
    from democollect.export import export_lerobot

    out = tmp_path_factory.mktemp("replay_ds") / "ds"
    summary = export_lerobot([episode], out, fps=30, only="all")
    assert summary.episodes == 1
    return out


def _sidecar(ds: Path) -> dict:
    return json.loads((ds / "meta" / "democollect.json").read_text())


def test_replay_from_dataset(dataset, episode, replayed):
    """Through the exported meta/democollect.json: recipe, seed and the recorded targets, nothing guessed."""
    entry = _sidecar(dataset)["episodes"]["0"]
    mcap = plan_from_mcap(episode)
    assert entry["seed"] == SEED and entry["label"] == "success" and entry["source"] == str(episode.resolve())
    assert entry["recipe"] == read_episode(episode).metadata["recipe"]
    assert set(entry["targets"]) == set(mcap.targets) == {"target_1", "target_2"}
    for key, pose in mcap.targets.items():  # the same recorded poses the MCAP replay starts from
        np.testing.assert_allclose(entry["targets"][key], [*pose.position, *pose.orientation], atol=1e-12)
    for key, pose in mcap.objects.items():
        np.testing.assert_allclose(entry["objects"][key], [*pose.position, *pose.orientation], atol=1e-12)
    np.testing.assert_allclose(entry["joints"], mcap.start_joints, atol=1e-12)

    r = replay_dataset(dataset, 0, speed=0)
    assert JSON_KEYS <= r.keys()
    json.dumps(r)
    assert r["timing"] == "frames"
    assert r["targets_source"] == "dataset" and r["seed"] == SEED and r["label"] == "success"
    assert r["success"] is True and r["recorded_success"] is True
    assert r["compared_states"] > 400  # ~15 s at 30 fps
    # actions sampled and held at 30 fps lag the 90 Hz commands: looser than the MCAP replay
    assert r["ee_rms_mm"] <= 10.0
    assert all(v < 20.0 for v in r["object_final_error_mm"].values())


def test_dataset_without_the_sidecar_finds_the_layout_seed(dataset, tmp_path, recipe):
    """Without meta/democollect.json the targets come from the sim layout its start poses match."""
    ds = tmp_path / "ds"
    shutil.copytree(dataset, ds)
    recorded = _sidecar(ds)["episodes"]["0"]["targets"]
    (ds / "meta" / "democollect.json").unlink()
    plan = plan_from_dataset(ds, 0)  # the recipe from the task sentence, as before
    assert plan.recipe.name == recipe.name
    assert plan.targets_source.startswith(f"layout of seed {SEED}") and plan.seed == SEED
    for key, pose in plan.targets.items():
        np.testing.assert_allclose(pose.position, recorded[key][:3], atol=1e-6)
    assert plan.label is None


def _edit_sidecar(src: Path, dst: Path, **entry) -> None:
    shutil.copytree(src, dst)
    data = _sidecar(dst)
    data["episodes"]["0"].update(entry)
    (dst / "meta" / "democollect.json").write_text(json.dumps(data))


def test_dataset_sidecar_targets_win(dataset, tmp_path, recipe):
    """The exported file's targets are what the replay uses (here moved far away: no success)."""
    far = {t.key: [0.8, 0.2, 0.02 + 0.04 * i, 0.0, 0.0, 0.0, 1.0] for i, t in enumerate(recipe.targets)}
    _edit_sidecar(dataset, tmp_path / "ds", targets=far)
    r = replay_dataset(tmp_path / "ds", 0, speed=0)
    assert r["targets_source"] == "dataset"
    assert r["success"] is False and r["recorded_success"] is False


def test_dataset_without_recorded_targets_uses_the_recorded_seed(dataset, tmp_path):
    """A recording without targets (hardware, say): the workcell's layout of the recorded seed, no search."""
    _edit_sidecar(dataset, tmp_path / "ds", targets={})
    r = replay_dataset(tmp_path / "ds", 0, speed=0, max_seed=-1)  # a search would find nothing
    assert r["targets_source"] == f"layout of seed {SEED}"
    assert r["success"] is True and r["recorded_success"] is True


def test_dataset_errors(dataset, tmp_path):
    with pytest.raises(ReplayError, match="no episode 5"):
        replay_dataset(dataset, 5, speed=0)
    with pytest.raises(ReplayError, match="not a LeRobot dataset"):
        replay_dataset(tmp_path, 0, speed=0)
    _edit_sidecar(dataset, tmp_path / "bad", seed="zero")
    with pytest.raises(ReplayError, match=r"democollect\.json: episodes\.0\.seed: must be an integer"):
        plan_from_dataset(tmp_path / "bad", 0)
