"""The background MCAP recorder: round trip, never blocking, failing cleanly."""

from __future__ import annotations

import errno
import shutil
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import orjson
import pytest

from democollect.bench.record_bench import sample_tick
from democollect.episodes import channels as ch
from democollect.episodes import foxglove as fox
from democollect.episodes.reader import UnfinishedRecordingError, read_episode
from democollect.episodes.recorder import Recorder
from democollect.episodes.recover import recover
from democollect.geometry import Pose
from democollect.vision.base import ObjectState

T0 = 1_700_000_000_000_000_000
DT = 11_111_111  # 90 Hz
START = {"task": "stack_blocks", "operator": "ana", "seed": "3", "start_time_ns": str(T0)}


def wait_until(cond, timeout_s: float = 20.0) -> None:
    """Poll `cond` (behaviour, not timing: the deadline is only a hang guard)."""
    deadline = time.monotonic() + timeout_s
    while not cond():
        if time.monotonic() > deadline:
            raise AssertionError("condition not reached")
        time.sleep(0.005)


def as_json(message):
    return orjson.loads(ch.encode_message(message))


class FullDisk:
    """A file whose writes fail with ENOSPC once `limit` bytes are written (the part that fits is written)."""

    def __init__(self, path: Path, limit: int) -> None:
        self._f = open(path, "wb")
        self.limit = limit
        self.written = 0

    def write(self, data) -> int:
        room = self.limit - self.written
        if len(data) > room:
            if room > 0:
                self._f.write(bytes(data[:room]))
                self._f.flush()
                self.written += room
            raise OSError(errno.ENOSPC, "No space left on device")
        self._f.write(data)
        self.written += len(data)
        return len(data)

    def tell(self) -> int:
        return self._f.tell()

    def flush(self) -> None:
        self._f.flush()

    def fileno(self) -> int:
        return self._f.fileno()

    def close(self) -> None:
        self._f.close()


class StuckDisk:
    """A file whose writes wait until `release` is set (a stalled disk)."""

    def __init__(self, path: Path) -> None:
        self._f = open(path, "wb")
        self.release = threading.Event()

    def write(self, data) -> int:
        self.release.wait()
        return self._f.write(data)

    def tell(self) -> int:
        return self._f.tell()

    def flush(self) -> None:
        self._f.flush()

    def fileno(self) -> int:
        return self._f.fileno()

    def close(self) -> None:
        self._f.close()


def test_round_trip_every_topic(tmp_path: Path) -> None:
    path = tmp_path / "stack_blocks" / "ep_0000.mcap"  # parent directories are created
    rec = Recorder(path, START)
    sent: dict[str, list[tuple[int, dict]]] = {}
    for i in range(30):
        t = T0 + i * DT
        for topic, msg in sample_tick(i, t):
            rec.log(topic, msg, t)
            sent.setdefault(topic, []).append((t, as_json(msg)))
    extra = [
        (ch.OBJECT_LIFECYCLE, {"event": "create", "key": "block_1", "type": "block", "size": [0.04] * 3,
                               "color": [1, 0, 0, 1], "name": "red block"}),
        (ch.LINK_EVENT, {"event": "connected", "peer": "10.0.0.2:5005", "detail": None}),
        (ch.EPISODE_EVENT, {"event": "start", "index": 0, "label": None, "reason": "operator"}),
        (ch.camera_calibration_topic("front"), fox.camera_calibration(T0, "camera/front", 320, 240, np.eye(3))),
    ]
    for k, (topic, msg) in enumerate(extra):
        rec.log(topic, msg, T0 + k)
        sent.setdefault(topic, []).append((T0 + k, as_json(msg)))
    summary = rec.close({"stop_time_ns": str(T0 + 30 * DT), "label": "success", "operator": "bo"})

    assert summary.complete and not summary.failed and summary.error is None
    assert summary.dropped == 0 and summary.invalid == 0
    assert summary.written == summary.flushed == sum(len(v) for v in sent.values())
    ep = read_episode(path)
    assert ep.metadata["label"] == "success"
    assert ep.metadata["operator"] == "bo"  # the final record wins
    assert ep.metadata["seed"] == "3"  # start fields kept
    assert ep.task == "stack_blocks" and ep.label == "success"
    assert ep.duration_s == pytest.approx(30 * DT / 1e9)
    assert set(ep.messages) == set(sent)
    for topic, msgs in sent.items():
        assert ep.topic(topic) == sorted(msgs, key=lambda m: m[0]), topic
        assert ep.schemas[topic] == ch.schema_name(topic)
    assert ep.recovery is None


def test_encodes_numpy_dataclasses_and_bytes(tmp_path: Path) -> None:
    path = tmp_path / "a.mcap"
    rec = Recorder(path, START)
    pose = Pose([0.5, 0.1, 0.2], [0, 0, 0.3826834, 0.9238795])
    state = ObjectState("block_1", pose, np.array([0.1, 0, 0]), np.arange(3.0)[::-1], True)  # a non-contiguous view
    rec.log(ch.OBJECT_STATES, {"objects": [state]}, T0)
    rec.log(ch.ROBOT_STATE, {"ee_pose": pose, "gripper_width": np.float32(0.04),
                             "joint_positions": np.zeros(7), "joint_velocities": np.ones(7)[::1]}, T0 + 1)
    jpeg = bytes(range(256)) * 10
    rec.log(ch.camera_image_topic("wrist"), fox.compressed_image(T0, "camera/wrist", jpeg), T0 + 2, publish_time_ns=T0 - 5)
    assert rec.close().complete
    ep = read_episode(path)
    (t, objs), = ep.topic(ch.OBJECT_STATES)
    o = objs["objects"][0]
    assert o["key"] == "block_1" and o["visible"] is True
    assert o["pose"]["position"] == pytest.approx([0.5, 0.1, 0.2])
    assert o["angular_velocity"] == [2.0, 1.0, 0.0]
    (_, st), = ep.topic(ch.ROBOT_STATE)
    assert st["gripper_width"] == pytest.approx(0.04) and st["joint_velocities"] == [1.0] * 7
    (_, img), = ep.topic("/camera/wrist/image")
    assert isinstance(img["data"], str)  # base64, as Foxglove reads bytes fields in JSON
    assert fox.image_data(img) == jpeg
    ch.validate_message("/camera/wrist/image", img)


def test_bad_input_is_refused_or_counted(tmp_path: Path) -> None:
    with pytest.raises(TypeError, match="seed"):
        Recorder(tmp_path / "x.mcap", {"seed": 3})  # type: ignore[dict-item]
    rec = Recorder(tmp_path / "a.mcap", START)
    with pytest.raises(ch.UnknownTopicError, match="/robot/sate"):
        rec.log("/robot/sate", {}, T0)
    rec.log(ch.LINK_EVENT, {"event": "lost", "peer": None, "detail": object()}, T0)  # not JSON
    rec.log(ch.LINK_EVENT, {"event": "lost", "peer": None, "detail": None}, -1)  # negative time
    rec.log(ch.LINK_EVENT, {"event": "lost", "peer": None, "detail": None}, "now")  # not an int
    rec.log(ch.LINK_EVENT, {"event": "resumed", "peer": None, "detail": None}, np.int64(T0 + 1))
    with pytest.raises(TypeError, match="label"):
        rec.close({"label": None})  # type: ignore[dict-item]
    summary = rec.close({"label": "failure"})  # still open after the refused close
    assert summary.complete and not summary.failed
    assert summary.invalid == 3 and summary.written == 1
    assert "object" in (summary.first_invalid or "")
    assert [m["event"] for _, m in read_episode(tmp_path / "a.mcap").topic(ch.LINK_EVENT)] == ["resumed"]
    with pytest.raises(FileExistsError):
        Recorder(tmp_path / "a.mcap", START)  # an episode file is never overwritten


def test_close_is_idempotent_and_later_logs_are_ignored(tmp_path: Path) -> None:
    rec = Recorder(tmp_path / "a.mcap", START)
    rec.log(ch.EPISODE_EVENT, {"event": "start", "index": 0, "label": None, "reason": None}, T0)
    first = rec.close({"label": ""})
    rec.log(ch.EPISODE_EVENT, {"event": "stop", "index": 0, "label": None, "reason": None}, T0 + 1)
    assert rec.close() is first
    assert first.written == 1 and first.dropped == 0
    assert len(read_episode(tmp_path / "a.mcap").topic(ch.EPISODE_EVENT)) == 1


def test_flushed_messages_are_in_the_file_while_recording(tmp_path: Path) -> None:
    path = tmp_path / "live.mcap"
    rec = Recorder(path, START, flush_interval_s=0.05)
    n = 0
    for i in range(20):
        for topic, msg in sample_tick(i, T0 + i * DT):
            rec.log(topic, msg, T0 + i * DT)
            n += 1
    wait_until(lambda: rec.flushed == n)
    copy = tmp_path / "copy.mcap"
    shutil.copyfile(path, copy)  # the file as a crash would leave it
    with pytest.raises(UnfinishedRecordingError):
        read_episode(copy)
    out = recover(copy)
    assert out.messages == n
    assert out.metadata["task"] == "stack_blocks"
    rec.close()


def test_full_queue_drops_never_blocks_and_fails_the_recording(tmp_path: Path) -> None:
    path = tmp_path / "stuck.mcap"
    disk = StuckDisk(path)
    rec = Recorder(path, START, queue_size=5, stream=disk)
    for i in range(100):  # the writer is stuck on its first write: only 5 fit
        rec.log(ch.EPISODE_EVENT, {"event": "pause", "index": i, "label": None, "reason": None}, T0 + i)
    assert rec.failed
    assert "queue full" in (rec.error or "")
    assert rec.dropped == 95
    disk.release.set()
    summary = rec.close({"label": "failure"})
    disk.close()
    assert summary.failed and summary.complete  # the file is finished normally
    assert summary.written == 5 and summary.dropped == 95
    ep = read_episode(path)
    assert [m["index"] for _, m in ep.topic(ch.EPISODE_EVENT)] == [0, 1, 2, 3, 4]


def _log_until_failed(rec: Recorder, max_ticks: int = 100_000) -> int:
    i = 0
    while not rec.failed:
        assert i < max_ticks, "the recorder never reported the full disk"
        for topic, msg in sample_tick(i, T0 + i * DT):
            rec.log(topic, msg, T0 + i * DT)
        i += 1
        time.sleep(0.001)
    return i


def test_full_disk_ends_cleanly_and_stays_readable(tmp_path: Path) -> None:
    path = tmp_path / "full.mcap"
    disk = FullDisk(path, limit=400_000)
    rec = Recorder(path, START, flush_interval_s=0.05, stream=disk)
    ticks = _log_until_failed(rec)
    assert "No space left on device" in rec.error and "democollect recover" in rec.error
    for topic, msg in sample_tick(ticks, T0):  # logging after the failure: counted, never raises
        rec.log(topic, msg, T0)
    summary = rec.close({"label": "success"})
    disk.close()
    assert summary.failed and not summary.complete
    assert 0 < summary.flushed <= summary.written
    assert summary.dropped > 0
    with pytest.raises(UnfinishedRecordingError, match="democollect recover"):
        read_episode(path)
    out = recover(path)
    assert out.messages >= summary.flushed
    assert out.messages <= summary.written
    ep = read_episode(out.output)
    seqs = [m["seq"] for _, m in ep.topic(ch.HEADSET_GOAL)]
    assert seqs == list(range(len(seqs)))  # a gap-free prefix of what was logged
    assert ep.metadata["task"] == "stack_blocks"  # start fields survive
    assert ep.label is None  # the final record never made it
    assert ep.recovery is not None and ep.recovery["source_complete"] == "false"


@pytest.fixture
def tiny_tmpfs(tmp_path: Path):
    mnt = tmp_path / "tmpfs"
    mnt.mkdir()
    res = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(mnt)], capture_output=True)
    if res.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {res.stderr.decode().strip()}")
    try:
        yield mnt
    finally:
        subprocess.run(["umount", str(mnt)], check=True)


def test_real_full_filesystem(tiny_tmpfs: Path, tmp_path: Path) -> None:
    path = tiny_tmpfs / "ep.mcap"
    rec = Recorder(path, START, flush_interval_s=0.05)
    _log_until_failed(rec)
    assert "No space left on device" in rec.error
    summary = rec.close({"label": "success"})
    assert summary.failed and not summary.complete and summary.flushed > 0
    out = recover(path, tmp_path / "ep.recovered.mcap")  # the full disk has no room for the copy
    assert out.messages >= summary.flushed
    ep = read_episode(out.output)
    seqs = [m["seq"] for _, m in ep.topic(ch.HEADSET_GOAL)]
    assert seqs == list(range(len(seqs))) and seqs


def test_an_open_recorder_shortens_the_switch_interval_until_the_last_one_closes(tmp_path: Path) -> None:
    import sys

    from democollect.episodes.recorder import SWITCH_INTERVAL_S

    before = sys.getswitchinterval()
    assert before > SWITCH_INTERVAL_S  # Python's default, 5 ms
    a = Recorder(tmp_path / "a.mcap", {"task": "t"})
    b = Recorder(tmp_path / "b.mcap", {"task": "t"})
    assert sys.getswitchinterval() == pytest.approx(SWITCH_INTERVAL_S)
    a.close()
    a.close()  # a second close changes nothing
    assert sys.getswitchinterval() == pytest.approx(SWITCH_INTERVAL_S)  # b is still open
    b.close()
    assert sys.getswitchinterval() == pytest.approx(before)


def test_the_writer_threads_cpu_time_is_read_while_it_runs_and_kept_at_close(tmp_path: Path) -> None:
    rec = Recorder(tmp_path / "cpu.mcap", START)
    payload = {"topic": "x", "data": list(range(20_000))}  # JSON work the writer thread does
    for i in range(50):
        rec.log(ch.LINK_STATS, payload, T0 + i)
    wait_until(lambda: rec.written == 50)
    running = rec.writer_cpu_s
    assert running > 0.0  # the writer's own clock, read from the caller's thread
    assert running < time.process_time()  # one thread's share of the process's time
    summary = rec.close()
    assert summary.writer_cpu_s >= running and rec.writer_cpu_s == summary.writer_cpu_s  # frozen once it ended
