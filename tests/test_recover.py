"""Recover: a killed recording loses at most the last second; a cut or damaged file never crashes."""

from __future__ import annotations

import os
import signal
import struct
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from democollect.bench.record_bench import sample_tick
from democollect.episodes import channels as ch
from democollect.episodes.inspect import inspect_file
from democollect.episodes.reader import NotRecordingError, UnfinishedRecordingError, read_episode, recovered_path
from democollect.episodes.recorder import Recorder
from democollect.episodes.recover import Salvage, recover

ROOT = Path(__file__).resolve().parent.parent
T0 = 1_700_000_000_000_000_000
DT = 11_111_111
START = {"task": "stack_blocks", "task_sentence": "Stack them.", "start_time_ns": str(T0)}

# A recording process: logs the sample mix at ~200 ticks/s with wall-clock log times and
# reports on stdout what it has logged and what the recorder has flushed.
CHILD = textwrap.dedent(
    """
    import sys, time
    from democollect.bench.record_bench import sample_tick
    from democollect.episodes.recorder import Recorder

    rec = Recorder(sys.argv[1], {"task": "stack_blocks", "operator": "kim", "start_time_ns": str(time.time_ns())})
    i = 0
    while True:
        t = time.time_ns()
        for topic, msg in sample_tick(i, t):
            rec.log(topic, msg, t)
        if i % 10 == 0:
            print(i, t, rec.flushed, flush=True)
        i += 1
        time.sleep(0.005)
    """
)


def test_kill_9_then_recover_loses_at_most_the_last_second(tmp_path: Path) -> None:
    path = tmp_path / "ep_0000.mcap"
    script = tmp_path / "child.py"
    script.write_text(CHILD)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen([sys.executable, str(script), str(path)], stdout=subprocess.PIPE, text=True, env=env, cwd=ROOT)
    reports: list[tuple[int, int, int]] = []

    def read_reports() -> None:
        for line in proc.stdout:  # type: ignore[union-attr]
            reports.append(tuple(int(v) for v in line.split()))  # type: ignore[arg-type]

    reader = threading.Thread(target=read_reports, daemon=True)
    reader.start()
    try:
        deadline = time.monotonic() + 60
        # Kill 2.8 s into the recording, at a time unrelated to the flushes: 0.8 s after the
        # second one, so a recorder that flushed less often than every second loses more (and
        # on, however long a loaded machine takes, until the recorder has said it flushed twice).
        while not (reports and reports[-1][1] - reports[0][1] > 2.8e9 and len({r[2] for r in reports} - {0}) >= 2):
            assert proc.poll() is None, "the recording process died"
            assert time.monotonic() < deadline, "the recording process made no progress"
            time.sleep(0.02)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    reader.join(timeout=10)
    last_seq, last_logged_ns, last_flushed = reports[-1]
    assert proc.returncode == -signal.SIGKILL
    assert last_flushed > 0

    with pytest.raises(UnfinishedRecordingError, match="democollect recover"):
        read_episode(path)
    info = inspect_file(path)
    assert info["complete"] is False and "democollect recover" in info["message"]
    assert info["channels"][ch.HEADSET_GOAL]["count"] > 0

    out = recover(path)
    assert out.output == recovered_path(path) and not out.source_complete
    assert out.messages >= last_flushed  # everything flushed before the kill is there
    ep = read_episode(out.output)
    seqs = [m["seq"] for _, m in ep.topic(ch.HEADSET_GOAL)]
    assert seqs == list(range(len(seqs)))  # a gap-free prefix
    assert ep.metadata["operator"] == "kim" and ep.task == "stack_blocks"  # start fields survive
    assert ep.label is None and ep.recovery["source_complete"] == "false"
    last_kept_ns = ep.topic(ch.HEADSET_GOAL)[-1][0]
    lost_s = (last_logged_ns - last_kept_ns) / 1e9
    # Lost: at most what was logged since the last flush, as the recorder reported its flushes in
    # this run (a loaded machine's writer can flush late; then it is later, not more, that counts).
    # The last flush came after the last report that did not show it yet, with everything logged by
    # then (0.5 s for the writer's queue); and the flushes came about every second.
    seen = [(t, flushed) for _i, t, flushed in reports]
    firsts = [k for k in range(1, len(seen)) if seen[k][1] != seen[k - 1][1]]  # reports first showing a flush
    before_last = seen[firsts[-1] - 1][0]
    assert lost_s <= (last_logged_ns - before_last) / 1e9 + 0.5, f"lost {lost_s:.2f} s"
    assert float(np.median(np.diff([seen[k][0] for k in firsts]))) / 1e9 <= 1.5
    assert inspect_file(out.output)["complete"] is True


def _chunked_file(tmp_path: Path, ticks: int = 40) -> tuple[Path, int]:
    """A complete file with many small chunks (chunk_size forces one every ~2 KB)."""
    path = tmp_path / "src.mcap"
    rec = Recorder(path, START, chunk_size=2000)
    n = 0
    for i in range(ticks):
        for topic, msg in sample_tick(i, T0 + i * DT):
            if topic.startswith("/camera"):
                continue  # keep the file small
            rec.log(topic, msg, T0 + i * DT)
            n += 1
    summary = rec.close({"label": "success", "stop_time_ns": str(T0 + ticks * DT)})
    assert summary.complete and summary.written == n
    return path, n


def test_cut_anywhere_recovers_a_prefix(tmp_path: Path) -> None:
    src, n = _chunked_file(tmp_path)
    data = src.read_bytes()
    cut_file = tmp_path / "cut.mcap"
    counts = []
    for cut in list(range(0, len(data), max(1, len(data) // 120))) + [len(data) - 1]:
        cut_file.write_bytes(data[:cut])
        out = recover(cut_file, tmp_path / "out.mcap", overwrite=True)
        ep = read_episode(out.output)
        seqs = [m["seq"] for _, m in ep.topic(ch.HEADSET_GOAL)]
        assert seqs == list(range(len(seqs))), cut
        assert not out.source_complete and out.stop_reason
        assert out.bytes_kept + out.bytes_dropped == cut
        counts.append(out.messages)
    assert counts == sorted(counts)  # more file, never fewer messages
    assert counts[0] == 0 and counts[-1] == n  # only the footer missing: everything kept
    assert len(set(counts)) > 10  # many chunks, recovered one by one


def _chunk_offsets(data: bytes) -> list[tuple[int, int]]:
    """(offset, length) of every chunk record, by walking the record framing."""
    out, pos = [], 8
    while pos + 9 <= len(data):
        opcode, length = struct.unpack_from("<BQ", data, pos)
        if opcode == 0x06:
            out.append((pos, 9 + length))
        if opcode == 0x02:
            break
        pos += 9 + length
    return out


def test_a_damaged_chunk_stops_recovery_before_it(tmp_path: Path) -> None:
    src, n = _chunked_file(tmp_path)
    data = bytearray(src.read_bytes())
    chunks = _chunk_offsets(bytes(data))
    assert len(chunks) > 5
    offset, length = chunks[3]
    data[offset + length - 10] ^= 0xFF  # inside the 4th chunk's compressed records
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(bytes(data))
    out = recover(bad)
    assert "damaged chunk record" in (out.stop_reason or "")
    before = tmp_path / "before.mcap"
    before.write_bytes(bytes(data[:offset]))  # the same file, cut just before that chunk
    assert out.messages == recover(before).messages > 0
    seqs = [m["seq"] for _, m in read_episode(out.output).topic(ch.HEADSET_GOAL)]
    assert seqs == list(range(len(seqs)))


def test_recover_a_complete_file_copies_it(tmp_path: Path) -> None:
    src, n = _chunked_file(tmp_path)
    out = recover(src)
    assert out.source_complete and out.stop_reason is None and out.bytes_dropped == 0
    assert out.messages == n
    a, b = read_episode(src), read_episode(out.output)
    assert a.messages == b.messages
    assert b.metadata == a.metadata and b.label == "success"
    assert b.recovery["source_complete"] == "true"


def test_output_paths_and_bad_sources(tmp_path: Path) -> None:
    src, _ = _chunked_file(tmp_path)
    assert recover(src).output == tmp_path / "src.recovered.mcap"
    with pytest.raises(FileExistsError):
        recover(src)
    assert recover(src, overwrite=True).messages > 0
    with pytest.raises(ValueError, match="overwrite its source"):
        recover(src, src)
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"not an mcap file at all")
    with pytest.raises(NotRecordingError):
        recover(junk)
    empty = tmp_path / "empty.mcap"
    empty.write_bytes(b"")  # killed before the first write
    out = recover(empty)
    assert out.messages == 0 and read_episode(out.output).messages == {}
    assert not list(tmp_path.glob("*.partial"))


def test_salvage_reports_where_it_stopped(tmp_path: Path) -> None:
    src, _ = _chunked_file(tmp_path)
    data = src.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: len(data) // 3])
    s = Salvage(cut)
    records = list(s.records())
    assert records and not s.complete
    assert "cut short" in s.stop_reason
    assert s.good_bytes < s.file_bytes == len(data) // 3
