"""A recorder whose encoding and writing run in a child process: `ProcessRecorder`.

The thread `Recorder` (episodes/recorder.py) encodes every message to JSON and builds the
MCAP chunks in the station's process. That work holds the interpreter lock: at 10,000 tracked
objects (0.75 MB of JSON a control tick) it held it a third of the time, and the control loop,
which waits for the lock after every system call, fell from 90 to 55-63 ticks a second
(docs/benchmarks.md). `ProcessRecorder` runs an ordinary `Recorder` in a child process, so
that work takes the child's interpreter lock; the station's process only pickles each message
(a scene's 10,000 keys are sent once per key list, not every tick) and writes it to a pipe.

It keeps `Recorder`'s contract: `log` never blocks (a bounded queue; full means dropped,
counted, and the recording failed), `failed`, `error` and `dropped` are cheap to poll, and
`close(final_metadata, timeout_s)` returns the child recorder's `RecordingSummary`, with what
the station's side dropped or could not pickle added. The file's crash safety is the child
recorder's (flush every second, fsync, `democollect recover`). If the station's process dies,
the child sees the pipe close and finishes the file (footer included, without the stop
metadata). If the child dies, the recording fails with its exit code.
"""

from __future__ import annotations

import multiprocessing
import pickle
import queue
import signal
import threading
import time
from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

from democollect.episodes.recorder import QueuedLog, Recorder, RecordingSummary, check_metadata

WRITERS = ("thread", "process")
STATUS_INTERVAL_S = 0.05  # how often the child reports its recorder's state
START_TIMEOUT_S = 60.0  # a spawned child imports numpy, orjson and mcap first
_BATCH = 64  # messages pickled and sent per pipe write
_STOP = object()
_SAME_KEYS = "__same_keys__"  # in a packed /objects/state: the keys of the last one sent


def open_recorder(path: str | Path, metadata: Mapping[str, str], writer: str = "thread", **options: Any) -> Any:
    """A `Recorder` ("thread": in this process) or a `ProcessRecorder` ("process"); same options."""
    if writer == "thread":
        return Recorder(path, metadata, **options)
    if writer == "process":
        return ProcessRecorder(path, metadata, **options)
    raise ValueError(f"writer must be one of {', '.join(WRITERS)}, not {writer!r}")


class ProcessRecorder(QueuedLog):
    """Record one episode to an MCAP file, encoded and written by a child process.

    Arguments as `Recorder`'s (`stream` excepted: the child opens the file). Raises, as
    `Recorder` does, when the file exists or cannot be created. Messages must not be
    mutated after `log` (they are pickled later, in a sender thread).
    """

    def __init__(self, path: str | Path, metadata: Mapping[str, str], queue_size: int = 20_000, **options: Any) -> None:
        if queue_size < 1:
            raise ValueError(f"queue_size must be >= 1, got {queue_size}")  # before a child is started
        if "stream" in options:
            raise ValueError("a ProcessRecorder writes its own file: no stream")
        self.path = Path(path)
        start = check_metadata(metadata, "metadata")
        ctx = multiprocessing.get_context("spawn")  # no fork of a process with threads
        data_in, self._data = ctx.Pipe(duplex=False)
        self._status, status_out = ctx.Pipe(duplex=False)
        self._proc = ctx.Process(target=_child, args=(data_in, status_out, str(self.path), start, queue_size, options),
                                 name=f"recorder:{self.path.name}", daemon=True)
        self._proc.start()
        data_in.close()
        status_out.close()
        try:
            reply = self._status.recv() if self._status.poll(START_TIMEOUT_S) else ("error", TimeoutError(
                f"the recorder process for {self.path} did not start within {START_TIMEOUT_S:.0f} s"))
        except (EOFError, OSError):
            self._proc.join(5.0)
            reply = ("error", RuntimeError(f"the recorder process for {self.path} exited at start "
                                           f"(exit code {self._proc.exitcode})"))
        if reply[0] != "ready":
            if self._proc.is_alive():
                self._proc.kill()
            self._proc.join(5.0)
            raise reply[1]
        self._start_queue(queue_size)
        self._summary: RecordingSummary | None = None
        self._child_summary: RecordingSummary | None = None
        self._last_keys: object = None
        # Status, read by any thread: this side's drops and pickling failures plus the child's.
        self._local_dropped = 0
        self._local_invalid = 0
        self._first_invalid: str | None = None
        self._child = {"dropped": 0, "written": 0, "flushed": 0, "invalid": 0, "pending": 0}
        self._sender = threading.Thread(target=self._send_loop, name=f"recorder-sender:{self.path.name}", daemon=True)
        self._listener = threading.Thread(target=self._status_loop, name=f"recorder-status:{self.path.name}",
                                          daemon=True)
        self._sender.start()
        self._listener.start()

    # ----------------------------------------------------------------- caller side

    @property
    def dropped(self) -> int:
        """Messages never written: dropped on this side (queue full, after a failure) or by the child."""
        return self._local_dropped + self._child["dropped"]

    @property
    def written(self) -> int:
        """Messages the child handed to the MCAP writer (as of its last report)."""
        return self._child["written"]

    @property
    def flushed(self) -> int:
        """Messages known to have reached the file (as of the child's last report)."""
        return self._child["flushed"]

    @property
    def invalid(self) -> int:
        """Messages that could not be pickled here or encoded there (counted and dropped)."""
        return self._local_invalid + self._child["invalid"]

    @property
    def pending(self) -> int:
        """Messages queued here or in the child and not yet written."""
        return self._queue.qsize() + self._child["pending"]

    def close(self, final_metadata: Mapping[str, str] | None = None, timeout_s: float | None = None) -> RecordingSummary:
        """Send what is queued, then have the child write the final metadata and the footer; as `Recorder.close`."""
        if self._summary is not None:
            return self._summary
        final = check_metadata(final_metadata or {}, "final_metadata")
        self._accepting = False
        self._closed = True
        deadline = None if timeout_s is None else time.monotonic() + timeout_s
        while self._sender.is_alive():
            try:
                self._queue.put((_STOP, final, timeout_s), timeout=0.1)
                break
            except queue.Full:
                if deadline is not None and time.monotonic() > deadline:
                    break
        self._listener.join(None if deadline is None else max(0.0, deadline - time.monotonic()) + 5.0)
        if self._child_summary is None:
            self._fail(f"the writer of {self.path} did not finish" + (f" within {timeout_s} s" if timeout_s else ""))
            self._proc.kill()
        self._proc.join(5.0)
        self._sender.join(1.0)
        self._data.close()
        base = self._child_summary or RecordingSummary(
            path=self.path, complete=False, written=self.written, flushed=self.flushed, dropped=self._child["dropped"],
            invalid=self._child["invalid"], failed=True, error=self.error, bytes=_size(self.path))
        self._summary = replace(
            base,
            dropped=base.dropped + self._local_dropped,
            invalid=base.invalid + self._local_invalid,
            failed=base.failed or self.failed,
            error=base.error or self.error,
            first_invalid=base.first_invalid or self._first_invalid,
        )
        return self._summary

    def _count_dropped(self, n: int) -> None:
        with self._lock:
            self._local_dropped += n

    # ----------------------------------------------------------------- sender thread

    def _send_loop(self) -> None:
        broken = False
        while True:
            item = self._queue.get()
            batch = []
            stop = None
            while True:
                if type(item) is tuple and item and item[0] is _STOP:
                    stop = item
                    break
                batch.append(item)
                if len(batch) >= _BATCH:
                    break
                try:
                    item = self._queue.get_nowait()
                except queue.Empty:
                    break
            if broken:
                self._count_dropped(len(batch))
            elif batch:
                broken = not self._send(batch)
            if stop is not None:
                if not broken:
                    try:
                        self._data.send(("close", stop[1], stop[2]))
                    except OSError:
                        pass  # the child is gone: the status thread says so
                return

    def _send(self, batch: list[tuple[str, Any, int, int | None]]) -> bool:
        """Pickle and send `batch`; False when the pipe broke (the child died)."""
        pieces = []
        for topic, message, log_t, pub_t in batch:
            message = self._shared_keys(message)
            try:
                pieces.append(pickle.dumps((topic, message, log_t, pub_t), protocol=pickle.HIGHEST_PROTOCOL))
            except Exception as e:  # noqa: BLE001 - an unpicklable message is counted, as an unencodable one is
                with self._lock:
                    self._local_invalid += 1
                    if self._first_invalid is None:
                        self._first_invalid = f"{topic}: cannot send to the writer process: {e}"
        try:
            self._data.send(("log", pieces))
            return True
        except OSError:
            self._count_dropped(len(pieces))
            return False

    def _shared_keys(self, message: Any) -> Any:
        """A packed /objects/state whose key list is the last one sent: the keys are not sent again."""
        if type(message) is dict and len(message) == 2 and type(message.get("keys")) is list and "packed" in message:
            if message["keys"] is self._last_keys:
                return {"keys": _SAME_KEYS, "packed": message["packed"]}
            self._last_keys = message["keys"]
        return message

    # ----------------------------------------------------------------- status thread

    def _status_loop(self) -> None:
        while True:
            try:
                reply = self._status.recv()
            except (EOFError, OSError):
                if self._child_summary is None:
                    self._proc.join(1.0)
                    self._fail(f"the recorder process for {self.path} died (exit code {self._proc.exitcode}); "
                               f"run `democollect recover {self.path}` to get a complete copy")
                return
            kind = reply[0]
            if kind == "status":
                state = reply[1]
                self._child = state
                if state["failed"]:
                    self._fail(state["error"])
            elif kind == "closed":
                self._child_summary = reply[1]
                if reply[1].failed:
                    self._fail(reply[1].error or "the recording failed")
                return


def _size(path: Path) -> int:
    try:
        return path.stat().st_size
    except OSError:
        return 0


# --------------------------------------------------------------------- the child process


def _child(data: Any, status: Any, path: str, metadata: dict[str, str], queue_size: int, options: dict) -> None:
    """Run a Recorder on `path`, fed from `data`; report its state on `status` until closed."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the station's to handle: it closes this recorder
    try:
        rec = Recorder(path, metadata, queue_size=queue_size, **options)
    except BaseException as e:  # noqa: BLE001 - handed to the constructor in the parent
        status.send(("error", e))
        return
    status.send(("ready",))
    keys: Any = None
    last_report = 0.0
    final: dict[str, str] | None = None
    timeout_s: float | None = None
    while True:
        try:
            ready = data.poll(STATUS_INTERVAL_S)
            msg = data.recv() if ready else None
        except (EOFError, OSError):
            break  # the station's process is gone: finish the file with what came
        if msg is not None and msg[0] == "close":
            final, timeout_s = msg[1], msg[2]
            break
        if msg is not None:
            for piece in msg[1]:
                topic, message, log_t, pub_t = pickle.loads(piece)
                if type(message) is dict and "packed" in message:
                    if message["keys"] == _SAME_KEYS:
                        message["keys"] = keys  # the same list object: its JSON is reused (channels)
                    else:
                        keys = message["keys"]
                rec.log(topic, message, log_t, pub_t)
        now = time.monotonic()
        if now - last_report >= STATUS_INTERVAL_S or rec.failed:
            last_report = now
            status.send(("status", _state(rec)))
    summary = rec.close(final, timeout_s)
    try:
        status.send(("closed", summary))
    except OSError:
        pass  # nobody is listening any more


def _state(rec: Recorder) -> dict[str, Any]:
    return {"dropped": rec.dropped, "written": rec.written, "flushed": rec.flushed, "invalid": rec.invalid,
            "pending": rec.pending, "failed": rec.failed, "error": rec.error}
