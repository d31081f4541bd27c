"""The background MCAP recorder: one file per episode, never blocking the loop.

`Recorder.log` only enqueues (a bounded queue, `put_nowait`); a writer thread encodes
the messages to JSON and writes them with the `mcap` library. Crash safety: every
`flush_interval_s` the writer finalises the open chunk and flushes the file, and
fsyncs every `fsync_interval_s`, so after a kill -9 everything logged up to the last
flush is in the file and `democollect recover` (episodes/recover.py) gets it back.

Failures end the recording, never the loop:
- queue full (the writer cannot keep up): the message is counted in `dropped`, the
  recording is marked failed and further messages are dropped; what was queued is
  still written and the file is finished normally at `close`;
- write error (disk full, I/O error): writing stops at once, `error` says what
  happened; the file keeps every flushed chunk and `recover` makes it complete.
The caller polls `failed` (cheap) and ends the episode / holds the robot.

The writer thread shares the interpreter lock with the station's loop. Python hands the lock
to a waiting thread only every "switch interval" (5 ms by default), so a busy writer (a
10,000-object scene was 0.75 MB of base64 JSON a tick; its packed /objects/state is now CBOR)
made the loop wait up to 5 ms after each of its system calls (select, sendto, recvfrom): at
10,000 objects it fell from 90 to under 60 ticks a second. While any Recorder is open the switch interval is at most
`SWITCH_INTERVAL_S` (docs/recording.md has the figures), and it is restored when the last
one closes.
"""

from __future__ import annotations

import io
import operator
import os
import queue
import threading
import time
from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

from mcap.writer import LIBRARY_IDENTIFIER, CompressionType, Writer

from democollect import __version__
from democollect.switch_interval import hold_switch_interval
from democollect.episodes.channels import (
    EPISODE_METADATA,
    MESSAGE_ENCODING,
    PROFILE,
    SCHEMA_ENCODING,
    encode_record,
    schema_bytes,
    schema_name,
    schema_names,
)

_STOP = object()
_MAX_TIME_NS = 2**63 - 1
_COMPRESSION = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}
_BATCH = 256  # messages taken from the queue per wake-up
SWITCH_INTERVAL_S = 0.001  # the interpreter's thread switch interval while recording (Python's default: 0.005)


@dataclass(frozen=True)
class RecordingSummary:
    """What a closed recording holds and how it ended."""

    path: Path
    complete: bool  # the MCAP footer was written: the file opens anywhere as it is
    written: int  # messages handed to the MCAP writer
    flushed: int  # messages known to have reached the file (flushed to the OS)
    dropped: int  # messages never written (queue full, or after a write error)
    invalid: int  # messages that could not be encoded (counted and dropped)
    failed: bool
    error: str | None
    bytes: int  # file size at close (0 if unknown)
    topics: dict[str, int] = field(default_factory=dict)  # messages written per topic
    first_log_time_ns: int | None = None
    last_log_time_ns: int | None = None
    first_invalid: str | None = None  # the first encoding problem, if any
    writer_cpu_s: float = 0.0  # CPU time the writer thread used (encoding, compression, writing)


def _check_metadata(metadata: Mapping[str, str], what: str) -> dict[str, str]:
    out = {}
    for k, v in metadata.items():
        if not isinstance(k, str) or not isinstance(v, str):
            raise TypeError(
                f"{what}: MCAP metadata is string -> string; {k!r} has a {type(v).__name__} value {v!r} (use str(...))"
            )
        out[k] = v
    return out


class Recorder:
    """Record one episode to an MCAP file from any thread, without blocking.

    `metadata` holds the fields known at start (see channels.START_FIELDS); they are
    written at once, so they survive a crash. `close(final_metadata)` writes a final
    record with start and stop fields; readers merge the two, the later wins.
    The file at `path` (parent directories are created) must not exist yet. Options:
    `fsync_interval_s` (None: fsync only at close), `chunked` and `compression`
    ("zstd", "lz4", "none"; see docs/recording.md for the measured trade-off), `chunk_size`
    (bytes; a chunk is also closed at every flush), and `stream`, which replaces the file
    opened at `path` (used to inject faults in tests).
    Messages must not be mutated after `log` (they are encoded later, in the writer thread).
    """

    def __init__(
        self,
        path: str | Path,
        metadata: Mapping[str, str],
        queue_size: int = 20_000,
        flush_interval_s: float = 1.0,
        *,
        fsync_interval_s: float | None = 1.0,
        chunked: bool = True,
        compression: str = "zstd",
        chunk_size: int = 1024 * 1024,
        stream: IO[bytes] | None = None,
    ) -> None:
        if queue_size < 1:
            raise ValueError(f"queue_size must be >= 1, got {queue_size}")
        if not flush_interval_s > 0:
            raise ValueError(f"flush_interval_s must be > 0, got {flush_interval_s}")
        if compression not in _COMPRESSION:
            raise ValueError(f"compression must be one of {sorted(_COMPRESSION)}, got {compression!r}")
        self.path = Path(path)
        self._start_metadata = _check_metadata(metadata, "metadata")
        for name in schema_names():
            schema_bytes(name)  # a missing schema file fails here, not mid-episode as a "disk error"
        self._flush_interval_s = float(flush_interval_s)
        self._fsync_interval_s = fsync_interval_s
        self._queue: queue.Queue[Any] = queue.Queue(maxsize=queue_size)
        self._queue_size = queue_size
        if stream is None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._stream: IO[bytes] = open(self.path, "xb")  # never overwrite an episode
            self._owns_stream = True
        else:
            self._stream = stream
            self._owns_stream = False
        try:
            self._writer = Writer(
                self._stream,
                chunk_size=chunk_size,
                compression=_COMPRESSION[compression],
                use_chunking=chunked,
            )
        except Exception:
            if self._owns_stream:
                self._stream.close()
            raise
        self._lock = threading.Lock()
        self._known_topics: set[str] = set()
        self._accepting = True
        self._closed = False
        self._summary: RecordingSummary | None = None
        self._final_metadata: dict[str, str] | None = None
        self._complete = False
        self._broken = False  # a write failed: the MCAP writer's state is no longer trusted

        # Status, read by any thread. `failed`, `error` and `dropped` change under the lock
        # (callers and writer both set them); the rest only the writer thread writes.
        self.failed = False
        self.error: str | None = None
        self.dropped = 0
        self.written = 0
        self.flushed = 0
        self.invalid = 0
        self._first_invalid: str | None = None
        self._schema_ids: dict[str, int] = {}
        self._channel_ids: dict[tuple[str, str], int] = {}  # (topic, message encoding) -> channel
        self._sequence: Counter[str] = Counter()
        self._topic_counts: Counter[str] = Counter()
        self._first_t: int | None = None
        self._last_t: int | None = None
        self._writer_cpu_final: float | None = None  # set by the writer thread as it ends

        self._thread = threading.Thread(target=self._run, name=f"recorder:{self.path.name}", daemon=True)
        self._release_switch_interval = hold_switch_interval(SWITCH_INTERVAL_S)  # released in close
        self._thread.start()

    # ----------------------------------------------------------------- caller side

    @property
    def writer_cpu_s(self) -> float:
        """CPU seconds the writer thread has used so far (encoding, compression, writing): over a
        span of wall time, the share of a core recording takes, and so how much more it could take."""
        final = self._writer_cpu_final
        if final is not None:
            return final
        try:
            return time.clock_gettime(time.pthread_getcpuclockid(self._thread.ident))  # type: ignore[arg-type]
        except (OSError, TypeError, AttributeError):  # not started, just ended, or no per-thread clocks here
            return self._writer_cpu_final or 0.0

    @property
    def pending(self) -> int:
        """Messages queued and not yet written."""
        return self._queue.qsize()

    def log(self, topic: str, message: Any, log_time_ns: int, publish_time_ns: int | None = None) -> None:
        """Queue a message for `topic` (never blocks). Unknown topics raise UnknownTopicError.

        If the queue is full the message is dropped, counted in `dropped`, and the
        recording is marked failed; so are all messages after a failure.
        After `close`, calls are ignored.
        """
        if topic not in self._known_topics:
            schema_name(topic)  # raises for a topic outside the contract
            self._known_topics.add(topic)
        if not self._accepting:
            if not self._closed:
                self._count_dropped(1)
            return
        try:
            self._queue.put_nowait((topic, message, log_time_ns, publish_time_ns))
        except queue.Full:
            self._count_dropped(1)
            self._fail(
                f"recorder queue full ({self._queue_size} messages): writing {self.path} cannot keep up; "
                "the recording stopped taking messages (everything queued before is kept)"
            )

    def close(self, final_metadata: Mapping[str, str] | None = None, timeout_s: float | None = None) -> RecordingSummary:
        """Write what is queued, the final metadata and the MCAP footer; join the writer.

        `final_metadata` holds the stop fields (stop_time_ns, label); the final record
        is the start metadata updated with it. Returns the same summary if called again.
        With `timeout_s`, gives up waiting for a stuck writer (the summary then says so).
        """
        if self._summary is not None:
            return self._summary
        final = _check_metadata(final_metadata or {}, "final_metadata")
        self._final_metadata = {**self._start_metadata, **final}
        self._accepting = False
        self._closed = True
        deadline = None if timeout_s is None else time.monotonic() + timeout_s
        while self._thread.is_alive():
            try:
                self._queue.put(_STOP, timeout=0.1)
                break
            except queue.Full:
                if deadline is not None and time.monotonic() > deadline:
                    break
        self._thread.join(None if deadline is None else max(0.0, deadline - time.monotonic()))
        if self._thread.is_alive():
            self._fail(f"the writer of {self.path} did not finish within {timeout_s} s (disk stuck?)")
        self._release_switch_interval()
        self._summary = RecordingSummary(
            path=self.path,
            complete=self._complete,
            written=self.written,
            flushed=self.flushed,
            dropped=self.dropped,
            invalid=self.invalid,
            failed=self.failed,
            error=self.error,
            bytes=self._file_size(),
            topics=dict(self._topic_counts),
            first_log_time_ns=self._first_t,
            last_log_time_ns=self._last_t,
            first_invalid=self._first_invalid,
            writer_cpu_s=self.writer_cpu_s,
        )
        return self._summary

    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _count_dropped(self, n: int) -> None:
        with self._lock:
            self.dropped += n

    def _fail(self, message: str) -> None:
        with self._lock:
            self._accepting = False
            if not self.failed:
                self.error = message  # before `failed`: a reader that sees failed also sees why
                self.failed = True

    def _file_size(self) -> int:
        try:
            return self.path.stat().st_size if self._owns_stream else int(self._stream.tell())
        except (OSError, ValueError):
            return 0

    # ----------------------------------------------------------------- writer thread

    def _run(self) -> None:
        try:
            self._write_until_stopped()
        finally:
            self._writer_cpu_final = time.thread_time()

    def _write_until_stopped(self) -> None:
        try:
            self._writer.start(profile=PROFILE, library=f"democollect {__version__}; {LIBRARY_IDENTIFIER}")
            self._writer.add_metadata(EPISODE_METADATA, self._start_metadata)
            self._flush(force_fsync=True)
        except Exception as e:  # noqa: BLE001 - any failure ends the recording, reported
            self._write_failed(e)
        next_flush = time.monotonic() + self._flush_interval_s
        last_fsync = time.monotonic()
        dirty = False
        while True:
            timeout = max(0.0, next_flush - time.monotonic())
            try:
                item = self._queue.get(timeout=timeout)
            except queue.Empty:
                item = None
            stop = False
            batch = 0
            while item is not None:
                if item is _STOP:
                    stop = True
                    break
                if self._broken:
                    self._count_dropped(1)
                else:
                    try:
                        dirty |= self._write_one(*item)
                    except Exception as e:  # noqa: BLE001
                        self._write_failed(e)
                batch += 1
                if batch >= _BATCH:
                    break
                try:
                    item = self._queue.get_nowait()
                except queue.Empty:
                    item = None
            if stop:
                break
            now = time.monotonic()
            if now >= next_flush:
                next_flush = now + self._flush_interval_s
                if dirty and not self._broken:
                    fsync = self._fsync_interval_s is not None and now - last_fsync >= self._fsync_interval_s
                    try:
                        self._flush(force_fsync=fsync)
                        dirty = False
                        if fsync:
                            last_fsync = now
                    except Exception as e:  # noqa: BLE001
                        self._write_failed(e)
        self._finish()

    def _write_one(self, topic: str, message: Any, log_time_ns: Any, publish_time_ns: Any) -> bool:
        try:
            log_t = operator.index(log_time_ns)
            pub_t = log_t if publish_time_ns is None else operator.index(publish_time_ns)
            if not (0 <= log_t <= _MAX_TIME_NS and 0 <= pub_t <= _MAX_TIME_NS):
                raise ValueError(f"times must be int64 ns >= 0, got log {log_t}, publish {pub_t}")
            encoding, data = encode_record(message)
        except (TypeError, ValueError, OverflowError) as e:  # orjson.JSONEncodeError is a TypeError
            self.invalid += 1
            if self._first_invalid is None:
                self._first_invalid = f"{topic}: {e}"
            return False
        channel_id = self._channel_ids.get((topic, encoding))
        if channel_id is None:
            channel_id = self._register(topic, encoding)
        self._writer.add_message(channel_id, log_t, data, pub_t, sequence=self._sequence[topic] & 0xFFFFFFFF)
        self._sequence[topic] += 1
        self.written += 1
        self._topic_counts[topic] += 1
        self._first_t = log_t if self._first_t is None else min(self._first_t, log_t)
        self._last_t = log_t if self._last_t is None else max(self._last_t, log_t)
        return True

    def _register(self, topic: str, encoding: str) -> int:
        # a JSON channel has its topic's JSON Schema; a CBOR one (packed /objects/state) none: the
        # schema describes the JSON form, and MCAP's schema id 0 says "self-describing"
        schema_id = 0
        if encoding == MESSAGE_ENCODING:
            name = schema_name(topic)
            schema_id = self._schema_ids.get(name)
            if schema_id is None:
                schema_id = self._writer.register_schema(name, SCHEMA_ENCODING, schema_bytes(name))
                self._schema_ids[name] = schema_id
        channel_id = self._writer.register_channel(topic, encoding, schema_id)
        self._channel_ids[(topic, encoding)] = channel_id
        return channel_id

    def _flush(self, force_fsync: bool) -> None:
        self._writer.flush()  # finalises the open chunk, writes it, flushes the stream
        self.flushed = self.written
        if force_fsync:
            self._fsync()

    def _fsync(self) -> None:
        try:
            fd = self._stream.fileno()
        except (AttributeError, io.UnsupportedOperation):
            return  # not a real file (an in-memory or wrapped stream): nothing to sync
        os.fsync(fd)

    def _write_failed(self, e: BaseException) -> None:
        self._broken = True
        if isinstance(e, OSError):
            what = f"{e.strerror or e} (errno {e.errno})" if e.errno else str(e)
        else:
            what = f"{type(e).__name__}: {e}"
        self._fail(
            f"writing {self.path} failed: {what}; recording stopped, {self.flushed} messages reached the file. "
            f"The file has no MCAP footer: run `democollect recover {self.path}` to get a complete copy"
        )

    def _finish(self) -> None:
        # Whatever is still queued after STOP was logged after close: ignored. Before
        # STOP everything was processed (FIFO).
        if not self._broken:
            try:
                self._writer.add_metadata(EPISODE_METADATA, self._final_metadata or self._start_metadata)
                self._writer.finish()
                self._stream.flush()
                self.flushed = self.written
                self._fsync()
                self._complete = True
            except Exception as e:  # noqa: BLE001
                self._write_failed(e)
        if self._owns_stream:
            try:
                self._stream.close()
            except OSError:
                pass  # already reported; a broken disk may refuse the last buffered bytes
