"""Issue 4 end to end: unattended recording through the simulated headset, crashes, full disks."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from democollect.episodes import channels as ch
from democollect.episodes.inspect import inspect_file
from democollect.session.manager import EpisodeManager, SessionConfig
from democollect.episodes.reader import read_episode
from democollect.episodes.recover import recover
from democollect.recipes import load_recipe
from democollect.session import open_station, run_record, sim_headset_thread

ALWAYS = [
    ch.HEADSET_GOAL, ch.ROBOT_COMMAND, ch.ROBOT_STATE, ch.OBJECT_STATES, ch.OBJECT_LIFECYCLE,
    ch.SAFETY_DECISION, ch.LINK_EVENT, ch.LINK_STATS, ch.EPISODE_EVENT, ch.TF, ch.SCENE,
]


def _record(task: str, episodes: int, out: Path, seed: int = 0):
    recipe = load_recipe(task)
    config = SessionConfig(out_dir=out, episodes=episodes, operator="scripted", seed=seed, headset="sim", auto_start=True)
    with open_station(recipe, seed=seed, host="127.0.0.1", port=0) as station:
        manager = EpisodeManager(station, config)
        with sim_headset_thread(recipe, station, "scripted", seed) as headset:
            summary = manager.run()
            report = headset.report()
    return recipe, summary, report


def test_unattended_episodes_hold_every_stream_and_every_goal_once(tmp_path: Path) -> None:
    recipe, summary, report = _record("pick_place", 2, tmp_path)
    assert summary.error is None and len(summary.kept) == 2
    files = sorted((tmp_path / "pick_place").glob("*.mcap"))
    assert [e.path for e in summary.kept] == files
    per_file: list[list[int]] = []
    for f in files:
        info = inspect_file(f)
        assert info["complete"] is True and info["task"] == "pick_place"
        assert info["label"] in ("success", "failure")
        for topic in ALWAYS:
            assert info["channels"].get(topic, {}).get("count", 0) > 0, topic
        # (that every goal sent is recorded once is checked below, by sequence number, not by rate)
        # robot state sampled on the control tick: with the objects' state at each tick, in robot time's
        # order, never more often than the control rate (how many ticks a second a shared machine
        # manages is the benchmarks' figure, not a behaviour)
        channels = info["channels"]
        assert channels[ch.ROBOT_STATE]["count"] == channels[ch.OBJECT_STATES]["count"]
        assert channels[ch.ROBOT_STATE]["count"] <= recipe.rates.control_hz * info["duration_s"] + 2
        ep = read_episode(f)
        steps = [m["sim_step"] for _t, m in ep.topic(ch.ROBOT_STATE)]
        assert steps == sorted(steps) and steps[-1] > steps[0]
        meta = ep.metadata
        for key in ("recipe", "task_sentence", "operator", "seed", "democollect_version", "backend", "start_time_ns", "stop_time_ns", "label"):
            assert meta.get(key), key
        assert meta["task_sentence"] == recipe.task and meta["backend"] == "sim_panda"
        events = [m["event"] for _t, m in ep.topic(ch.EPISODE_EVENT)]
        assert events[0] == "start" and events[-1] == "stop" and "label" in events
        seqs = [m["seq"] for _t, m in ep.topic(ch.HEADSET_GOAL)]
        assert seqs == sorted(set(seqs))  # each goal once, in order
        per_file.append(seqs)
    # every goal the headset sent while an episode recorded is in its file, exactly once
    sent = report.sent_seqs
    for seqs in per_file:
        assert [s for s in sent if seqs[0] <= s <= seqs[-1]] == seqs
    everything = [s for seqs in per_file for s in seqs]
    assert len(everything) == len(set(everything))


def test_camera_frames_and_calibration_are_recorded(tmp_path: Path) -> None:
    recipe, summary, _report = _record("stack_blocks", 1, tmp_path)
    assert len(summary.kept) == 1
    info = inspect_file(summary.kept[0].path)
    cam = recipe.cameras[0]
    images = info["channels"][ch.camera_image_topic(cam.name)]
    # rendered aside (a busy machine skips some: how many is its load's, not a behaviour), never more
    # often than the camera's rate, and all through the episode
    assert 2 <= images["count"] <= cam.fps * info["duration_s"] + 2
    assert info["channels"][ch.camera_calibration_topic(cam.name)]["count"] >= 1
    from democollect.episodes.foxglove import image_data
    from democollect.vision.camera_model import decode_jpeg

    ep = read_episode(summary.kept[0].path, topics=[ch.camera_image_topic(cam.name), ch.ROBOT_STATE])
    frames = ep.topic(ch.camera_image_topic(cam.name))
    stamps = [t for t, _m in frames]
    assert stamps == sorted(set(stamps))
    # each frame shows the scene of a control tick: it lines up with that tick's robot state
    assert set(stamps) <= {t for t, _m in ep.topic(ch.ROBOT_STATE)}
    image = decode_jpeg(image_data(frames[-1][1]))
    assert image.shape == (cam.height, cam.width, 3) and image.std() > 5


def test_a_full_disk_ends_the_episode_cleanly_and_keeps_the_file(tmp_path: Path) -> None:
    mnt = tmp_path / "small"
    mnt.mkdir()
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=600k", "tmpfs", str(mnt)]).returncode:
        pytest.skip("needs root to mount a small tmpfs")
    try:
        events: list[str] = []
        summary = run_record(load_recipe("stack_blocks"), headset="sim", operator="scripted", episodes=2, out_dir=mnt, on_event=events.append)
        assert summary.error is not None and "recording failed" in summary.error
        assert "No space left" in summary.error or "ENOSPC" in summary.error or "space" in summary.error.lower()
        failed = summary.episodes[-1]
        assert failed.label == "error" and failed.path is not None and failed.path.exists()
        # what was written is readable (recover finishes the file the full disk cut short)
        out = tmp_path / "recovered.mcap"
        kept = recover(failed.path, out)
        assert kept.messages > 100
        ep = read_episode(out)
        assert ep.topic(ch.HEADSET_GOAL) and ep.metadata["task"] == "stack_blocks"
    finally:
        subprocess.run(["umount", str(mnt)])


def test_kill_9_mid_episode_loses_at_most_the_last_second(tmp_path: Path) -> None:
    cmd = [sys.executable, "-m", "democollect.cli", "record", "--task", "pick_place", "--headset", "sim",
           "--episodes", "1", "--out", str(tmp_path), "--json"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        files: list[Path] = []
        while time.monotonic() < deadline and not files:
            files = list((tmp_path / "pick_place").glob("*.mcap")) if (tmp_path / "pick_place").exists() else []
            time.sleep(0.1)
        assert files, "no recording started"
        # the file grows as the recorder writes (each flush, every second); watched until it has grown
        # three times and 3.3 s have passed: mid-episode, at no particular moment relative to the flushes
        started, grown, size = time.monotonic(), [], files[0].stat().st_size
        while len(grown) < 3 or time.monotonic() < started + 3.3:
            assert time.monotonic() < started + 120, f"the recording grew {len(grown)} times in 120 s"
            now_ns, new = time.time_ns(), files[0].stat().st_size
            if new > size:
                grown.append(now_ns)
                size = new
            time.sleep(0.01)
        killed_ns = time.time_ns()
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
    info = inspect_file(files[0])
    assert info["complete"] is False and "recover" in info["message"]
    summary = recover(files[0])
    ep = read_episode(summary.output)
    # Lost: at most what came since the file's last growths. What was written by the time the file was
    # seen to grow the second-to-last time is back (a write came after that look, and held everything
    # logged until shortly before it); measured against this run's own flushes, not a fixed second,
    # which a stalled machine's writer can take longer over. And the flushes come about every second.
    lost_s = (killed_ns - ep.last_log_time_ns) / 1e9
    since_s = (killed_ns - grown[-2]) / 1e9
    assert lost_s <= since_s + 0.5, f"lost {lost_s:.2f} s; the file had grown {since_s:.2f} s before the kill"
    gaps = np.diff(grown) / 1e9
    assert float(np.median(gaps)) <= 1.5, gaps
    assert len(ep.topic(ch.HEADSET_GOAL)) >= 10  # the seconds before (however few goals a loaded machine sent)
