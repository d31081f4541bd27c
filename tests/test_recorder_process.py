"""The recorder whose writing runs in a child process: the same file, the same failures as the thread one."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from democollect.bench.record_bench import sample_tick
from democollect.episodes import channels as ch
from democollect.episodes.reader import read_episode
from democollect.episodes.recorder import Recorder
from democollect.episodes.recorder_process import ProcessRecorder, open_recorder
from democollect.episodes.recover import recover
from tests.test_recorder import DT, START, T0, tiny_tmpfs, wait_until  # noqa: F401 - tiny_tmpfs is a fixture

def _log_ticks(rec, n: int, keys: list[str]) -> None:
    rng = np.random.default_rng(0)
    for i in range(n):
        t = T0 + i * DT
        for topic, msg in sample_tick(i, t):
            rec.log(topic, msg, t)
        rows = rng.random((len(keys), ch.ROW_FLOATS)).astype("<f4")
        rec.log(ch.OBJECT_STATES, {"keys": keys, "packed": rows.tobytes()}, t)


def test_the_process_writes_the_same_messages_as_the_thread(tmp_path: Path) -> None:
    keys = [f"block_{i}" for i in range(300)]
    files = {}
    for writer in ("thread", "process"):
        rec = open_recorder(tmp_path / writer / "ep.mcap", START, writer=writer)
        assert isinstance(rec, ProcessRecorder if writer == "process" else Recorder)
        _log_ticks(rec, 40, keys)
        rec.log(ch.OBJECT_STATES, {"keys": keys[:10], "packed": np.zeros((10, 13), "<f4").tobytes()}, T0 + 40 * DT)
        summary = rec.close({"label": "success", "stop_time_ns": str(T0 + 41 * DT)})
        assert summary.complete and not summary.failed and summary.dropped == 0 and summary.invalid == 0
        assert summary.written == summary.flushed == sum(summary.topics.values())
        files[writer] = summary.path
    a, b = read_episode(files["thread"]), read_episode(files["process"])
    assert b.label == "success" and b.metadata == a.metadata
    assert set(a.messages) == set(b.messages)
    for topic in a.messages:
        assert b.topic(topic) == a.topic(topic), topic
    # the packed states' keys are sent once per key list, and come back as they were logged
    states = b.topic(ch.OBJECT_STATES)
    state_keys = [[e["key"] for e in ch.object_state_entries(m)] for _, m in states if "packed" in m]
    assert state_keys == [keys] * 40 + [keys[:10]]


def test_bad_input_is_refused_or_counted(tmp_path: Path) -> None:
    path = tmp_path / "ep.mcap"
    rec = ProcessRecorder(path, START)
    with pytest.raises(ch.UnknownTopicError):
        rec.log("/not/a/topic", {}, T0)
    rec.log(ch.ROBOT_STATE, {"f": lambda: 0}, T0)  # cannot be pickled: counted here
    rec.log(ch.ROBOT_STATE, {"bad": 1j}, T0 + 1)  # pickles, has no JSON: counted there
    rec.log(ch.HEADSET_GOAL, {"seq": 1}, T0 + 2)
    summary = rec.close()
    assert summary.invalid == 2 and summary.written == 1 and summary.complete and not summary.failed
    assert summary.first_invalid  # the child's encoding error, or this side's pickling one
    with pytest.raises(FileExistsError):  # never overwrite an episode: raised here, from the child
        ProcessRecorder(path, START)
    with pytest.raises(TypeError):
        ProcessRecorder(tmp_path / "meta.mcap", {"seed": 3})  # type: ignore[dict-item]


def test_close_is_idempotent_and_later_logs_are_ignored(tmp_path: Path) -> None:
    rec = ProcessRecorder(tmp_path / "ep.mcap", START)
    rec.log(ch.HEADSET_GOAL, {"seq": 0}, T0)
    first = rec.close()
    rec.log(ch.HEADSET_GOAL, {"seq": 1}, T0 + 1)
    assert rec.close() is first and first.written == 1 and rec.dropped == 0


def test_a_full_queue_drops_never_blocks_and_fails_the_recording(tmp_path: Path) -> None:
    rec = ProcessRecorder(tmp_path / "ep.mcap", START, queue_size=5)
    t0 = time.monotonic()
    for i in range(20_000):
        rec.log(ch.HEADSET_GOAL, {"seq": i, "pad": "x" * 2000}, T0 + i)
    assert time.monotonic() - t0 < 30  # a hang guard only: log never waits for the writer
    assert rec.failed and "queue full" in rec.error and rec.dropped > 0
    summary = rec.close()
    assert summary.failed and summary.complete  # what was queued before is written, the file finished
    seqs = [m["seq"] for _, m in read_episode(summary.path).topic(ch.HEADSET_GOAL)]
    assert seqs == sorted(seqs) and len(seqs) == summary.written == 20_000 - summary.dropped


def test_a_full_filesystem_fails_the_recording_and_recover_gets_what_was_flushed(tiny_tmpfs: Path,
                                                                                 tmp_path: Path) -> None:
    path = tiny_tmpfs / "ep.mcap"
    rec = ProcessRecorder(path, START, flush_interval_s=0.05)
    i = 0
    while not rec.failed:
        assert i < 100_000, "the recorder never reported the full disk"
        for topic, msg in sample_tick(i, T0 + i * DT):
            rec.log(topic, msg, T0 + i * DT)
        i += 1
        time.sleep(0.001)
    assert "No space left on device" in rec.error
    summary = rec.close({"label": "success"})
    assert summary.failed and not summary.complete and summary.flushed > 0
    out = recover(path, tmp_path / "ep.recovered.mcap")
    seqs = [m["seq"] for _, m in read_episode(out.output).topic(ch.HEADSET_GOAL)]
    assert out.messages >= summary.flushed and seqs and seqs == list(range(len(seqs)))


def test_a_writer_process_that_dies_fails_the_recording(tmp_path: Path) -> None:
    rec = ProcessRecorder(tmp_path / "ep.mcap", START, flush_interval_s=0.05)
    _log_ticks(rec, 20, ["a", "b"])
    wait_until(lambda: rec.flushed > 0)
    os.kill(rec._proc.pid, signal.SIGKILL)  # noqa: SLF001 - the test kills the child itself
    wait_until(lambda: rec.failed)
    assert "died" in rec.error and "recover" in rec.error
    _log_ticks(rec, 5, ["a", "b"])  # after the failure: counted as dropped, never blocking
    summary = rec.close({"label": "success"})
    assert summary.failed and not summary.complete and summary.dropped >= 5
    out = recover(summary.path, tmp_path / "ep.recovered.mcap")
    assert out.messages >= 1 and read_episode(out.output).topic(ch.ROBOT_STATE)


_STATION = """
import sys, time
from democollect.episodes import channels as ch
from democollect.episodes.recorder_process import ProcessRecorder
if __name__ == "__main__":
    rec = ProcessRecorder(sys.argv[1], {"task": "t"}, flush_interval_s=0.05)
    for i in range(50):
        rec.log(ch.HEADSET_GOAL, {"seq": i}, 1000 + i)
    while rec.written < 50:  # the child has them (its reports come every 50 ms)
        time.sleep(0.01)
    print("logged", flush=True)
    time.sleep(60)
"""


def test_when_the_station_dies_the_child_finishes_the_file(tmp_path: Path) -> None:
    path = tmp_path / "ep.mcap"
    proc = subprocess.Popen([sys.executable, "-c", _STATION, str(path)], stdout=subprocess.PIPE, text=True,
                            cwd=Path(__file__).resolve().parents[1])
    try:
        assert proc.stdout.readline().strip() == "logged"
        proc.kill()  # kill -9 of the station's process
        proc.wait(10)
        wait_until(lambda: _complete(path), timeout_s=30)  # the child saw the pipe close and wrote the footer
    finally:
        if proc.poll() is None:
            proc.kill()
    ep = read_episode(path)
    assert [m["seq"] for _, m in ep.topic(ch.HEADSET_GOAL)] == list(range(50))


def _complete(path: Path) -> bool:
    try:
        read_episode(path)
        return True
    except Exception:  # noqa: BLE001 - not finished yet
        return False


def test_record_with_the_process_writer(tmp_path: Path) -> None:
    import json

    from click.testing import CliRunner

    from democollect.cli import main
    from democollect.episodes.inspect import inspect_file

    res = CliRunner().invoke(main, ["record", "--task", "stack_blocks", "--headset", "sim", "--episodes", "1",
                                    "--out", str(tmp_path), "--writer", "process", "--json"])
    assert res.exit_code == 0, res.output
    out = json.loads(res.output)
    assert out["kept"] == 1 and out["error"] is None
    path = Path(out["episodes"][0]["path"])
    info = inspect_file(path)
    assert info["complete"] is True and info["label"] in ("success", "failure")
    seqs = [m["seq"] for _, m in read_episode(path).topic(ch.HEADSET_GOAL)]
    assert seqs and seqs == sorted(set(seqs))  # each goal once, in order
