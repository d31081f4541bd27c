"""inspect: per-file task, label, duration and per-topic count / rate / largest gap; directories."""

from __future__ import annotations

import json
import shutil
import struct
import time
from pathlib import Path

import pytest

from democollect.episodes import channels as ch
from democollect.episodes.inspect import inspect_dir, inspect_file, inspect_path
from democollect.episodes.reader import NotRecordingError, read_episode
from democollect.episodes.recorder import Recorder
from democollect.episodes.recover import recover
from democollect.link.stats import RECORDED_COUNTERS

T0 = 1_700_000_000_000_000_000
MS = 1_000_000


def _goal(seq: int) -> dict:
    pose = {"position": [0.5, 0.0, 0.3], "orientation": [0.0, 0.0, 0.0, 1.0]}
    return {"session_id": 1, "seq": seq, "headset_time_ns": T0, "goal_pose": pose, "gripper_width": 0.04,
            "controller_pose": None, "finger_bends": None, "known_keys": [], "unknown_keys": [],
            "buttons": {"pause": False, "start_stop": False, "success": False, "failure": False, "discard": False}}


def _stats(i: int) -> dict:
    return dict.fromkeys(RECORDED_COUNTERS, i)


def record(path: Path, label: str | None, task: str = "stack_blocks", close: bool = True) -> Recorder:
    """Goals at 100 Hz for 2 s with one 250 ms hole, link stats at 1 Hz; episode 3 s long."""
    rec = Recorder(path, {"task": task, "start_time_ns": str(T0)}, flush_interval_s=0.05)
    times = [T0 + k * 10 * MS for k in range(201) if not 100 < k < 125]
    for seq, t in enumerate(times):
        rec.log(ch.HEADSET_GOAL, _goal(seq), t)
    for i in range(3):
        rec.log(ch.LINK_STATS, _stats(i), T0 + i * 1000 * MS)
    if close:
        final = {"stop_time_ns": str(T0 + 3000 * MS)} | ({"label": label} if label else {})
        rec.close(final)
    return rec


def test_complete_file(tmp_path: Path) -> None:
    path = tmp_path / "ep.mcap"
    record(path, "success")
    info = inspect_file(path)
    json.dumps(info)  # the --json output
    assert info["task"] == "stack_blocks" and info["label"] == "success"
    assert info["complete"] is True and info["message"] is None and info["recovered"] is False
    assert info["duration_s"] == pytest.approx(3.0)  # from start/stop metadata
    goals = info["channels"][ch.HEADSET_GOAL]
    assert goals["count"] == 201 - 24
    assert goals["max_gap_s"] == pytest.approx(0.25)
    assert goals["rate_hz"] == pytest.approx((177 - 1) / 2.0)
    assert info["channels"][ch.LINK_STATS] == {"count": 3, "rate_hz": 1.0, "max_gap_s": 1.0}
    assert set(info["channels"]) == {ch.HEADSET_GOAL, ch.LINK_STATS}
    assert info["schemas"][ch.HEADSET_GOAL] == "democollect.HeadsetGoal"
    assert info["messages"] == 180


def killed_copy(path: Path, live: Path) -> None:
    """At `path`, the file a recording killed after its last flush leaves."""
    rec = record(live, None, close=False)
    deadline = time.monotonic() + 60  # a hang guard only: we wait for the behaviour
    while rec.flushed < 180:
        assert time.monotonic() < deadline, "the recorder never flushed"
        time.sleep(0.005)
    shutil.copyfile(live, path)
    rec.close()
    live.unlink()


def test_unfinished_file_is_counted_and_points_to_recover(tmp_path: Path) -> None:
    path = tmp_path / "killed.mcap"
    killed_copy(path, tmp_path / "live.mcap")
    info = inspect_file(path)
    json.dumps(info)
    assert info["complete"] is False
    assert "unfinished" in info["message"] and f"democollect recover {path}" in info["message"]
    assert info["task"] == "stack_blocks" and info["label"] is None
    assert info["channels"][ch.HEADSET_GOAL]["count"] == 177
    assert info["channels"][ch.HEADSET_GOAL]["max_gap_s"] == pytest.approx(0.25)
    assert info["duration_s"] == pytest.approx(2.0)  # no stop time: the span of the messages
    out = recover(path)
    fixed = inspect_file(out.output)
    assert fixed["complete"] is True and fixed["recovered"] is True
    assert fixed["channels"] == info["channels"]


def test_directory_rows_and_totals(tmp_path: Path) -> None:
    (tmp_path / "stack_blocks").mkdir()
    (tmp_path / "pick_place").mkdir()
    record(tmp_path / "stack_blocks" / "ep_0000.mcap", "success")
    record(tmp_path / "stack_blocks" / "ep_0001.mcap", "failure")
    record(tmp_path / "pick_place" / "ep_0000.mcap", None, task="pick_place")
    killed_copy(tmp_path / "stack_blocks" / "ep_0002.mcap", tmp_path / "live.mcap")
    (tmp_path / "pick_place" / "notes.mcap").write_text("not a recording")
    result = inspect_path(tmp_path)
    json.dumps(result)
    rows = {r["path"]: r for r in result["episodes"]}
    assert set(rows) == {"pick_place/ep_0000.mcap", "pick_place/notes.mcap", "stack_blocks/ep_0000.mcap",
                         "stack_blocks/ep_0001.mcap", "stack_blocks/ep_0002.mcap"}
    assert rows["stack_blocks/ep_0000.mcap"]["label"] == "success"
    assert rows["stack_blocks/ep_0000.mcap"]["messages"] == 180
    assert rows["stack_blocks/ep_0000.mcap"]["duration_s"] == pytest.approx(3.0)
    cut = rows["stack_blocks/ep_0002.mcap"]
    assert cut["complete"] is False and "democollect recover" in cut["message"] and cut["recovered_copy"] is None
    assert rows["pick_place/notes.mcap"]["message"].startswith("cannot read")
    totals = result["totals"]
    assert totals["files"] == 5 and totals["complete"] == 3
    assert totals["unfinished"] == 1 and totals["unreadable"] == 1
    assert totals["labels"] == {"success": 1, "failure": 1, "unlabelled": 3}
    assert totals["tasks"]["stack_blocks"] == 3 and totals["tasks"]["pick_place"] == 1
    assert totals["messages"] == 3 * 180 + cut["messages"]
    recover(tmp_path / "stack_blocks" / "ep_0002.mcap")
    again = {r["path"]: r for r in inspect_dir(tmp_path)["episodes"]}
    assert again["stack_blocks/ep_0002.mcap"]["recovered_copy"] == "stack_blocks/ep_0002.recovered.mcap"
    assert again["stack_blocks/ep_0002.recovered.mcap"]["recovered"] is True


def test_not_a_recording(tmp_path: Path) -> None:
    bad = tmp_path / "x.mcap"
    bad.write_text("hello")
    with pytest.raises(NotRecordingError):
        inspect_file(bad)
    with pytest.raises(NotADirectoryError):
        inspect_dir(bad)


def test_damaged_complete_file_is_reported_not_crashed(tmp_path: Path) -> None:
    path = tmp_path / "ep.mcap"
    rec = Recorder(path, {"task": "stack_blocks"}, chunk_size=1500)  # many chunks
    for seq in range(300):
        rec.log(ch.HEADSET_GOAL, _goal(seq), T0 + seq * 10 * MS)
    rec.close({"label": "success"})
    data = bytearray(path.read_bytes())
    chunks, pos = [], 8  # walk the record framing: opcode (1 byte), length (8 bytes), body
    while data[pos] != 0x0F:  # up to DataEnd
        opcode, length = struct.unpack_from("<BQ", data, pos)
        if opcode == 0x06:
            chunks.append((pos, length))
        pos += 9 + length
    offset, length = chunks[len(chunks) // 2]
    data[offset + 9 + length - 10] ^= 0xFF  # inside a middle chunk's compressed records
    path.write_bytes(bytes(data))
    info = inspect_file(path)
    assert info["complete"] is True and "damaged" in info["message"] and "democollect recover" in info["message"]
    assert 0 < info["channels"][ch.HEADSET_GOAL]["count"] < 300
    with pytest.raises(NotRecordingError, match="damaged"):
        read_episode(path)
    out = recover(path)
    assert out.messages == info["channels"][ch.HEADSET_GOAL]["count"]
