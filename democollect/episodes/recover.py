"""Recover an unfinished recording: keep every intact record, write a complete MCAP.

A recording killed with kill -9, or stopped by a full disk, has no footer, and its last
record may be cut short. `Salvage` walks the file record by record (framing, then the
mcap library's record parsers on exactly each record's bytes, chunks checked against
their CRC) and stops at the first incomplete or damaged record. `recover` copies what
it found into a new, complete file, plus a `democollect.recovery` metadata record that
says what was kept. The source file is never modified.
"""

from __future__ import annotations

import io
import os
import struct
import time
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from mcap.data_stream import ReadDataStream
from mcap.opcode import Opcode
from mcap.records import Attachment, Channel, Chunk, DataEnd, Footer, Header, Message, Metadata, Schema
from mcap.stream_reader import breakup_chunk
from mcap.writer import CompressionType, Writer

from democollect import __version__
from democollect.episodes.channels import EPISODE_METADATA, RECOVERY_METADATA
from democollect.episodes.reader import MCAP_MAGIC, NotRecordingError, merge_metadata, recovered_path

_RECORD_HEADER = struct.Struct("<BQ")

# The records recover keeps, in file order. Indexes, statistics and summary repeats are rebuilt.
Salvaged = Schema | Channel | Message | Metadata | Attachment


class Salvage:
    """Iterate the intact data records of an MCAP file, finished or not.

    After iterating `records()`: `complete` (a footer was reached), `stop_reason` (why
    reading stopped early, None if complete), `good_bytes` (end of the last intact record),
    `file_bytes`, `header` and `orphans` (messages whose channel never appeared).
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.complete = False
        self.stop_reason: str | None = None
        self.good_bytes = 0
        self.file_bytes = 0
        self.header: Header | None = None
        self.orphans = 0

    def records(self) -> Iterator[Salvaged]:
        """Schema, Channel, Message, Metadata and Attachment records of the data section, in file order."""
        with open(self.path, "rb") as f:
            self.file_bytes = f.seek(0, io.SEEK_END)
            f.seek(0)
            magic = f.read(len(MCAP_MAGIC))
            if len(magic) < len(MCAP_MAGIC):
                if not MCAP_MAGIC.startswith(magic):
                    raise NotRecordingError(f"{self.path} is not an MCAP file")
                self.stop_reason = "the file ends before the MCAP magic (nothing was written)"
                return
            if magic != MCAP_MAGIC:
                raise NotRecordingError(f"{self.path} is not an MCAP file (it does not start with the MCAP magic)")
            self.good_bytes = f.tell()
            channels: set[int] = set()
            in_data = True
            while True:
                pos = f.tell()
                head = f.read(_RECORD_HEADER.size)
                if len(head) < _RECORD_HEADER.size:
                    self.stop_reason = (
                        f"the file ends at byte {pos} without an MCAP footer"
                        if not head
                        else f"record header cut short at byte {pos}"
                    )
                    return
                opcode, length = _RECORD_HEADER.unpack(head)
                if length > self.file_bytes - f.tell():
                    self.stop_reason = f"{_opcode_name(opcode)} record at byte {pos} is cut short ({length} bytes announced)"
                    return
                body = f.read(length)
                try:
                    found = _parse(opcode, body)
                except Exception as e:  # noqa: BLE001 - any parse failure means a damaged record
                    self.stop_reason = f"damaged {_opcode_name(opcode)} record at byte {pos}: {type(e).__name__}: {e}"
                    return
                if pos == len(MCAP_MAGIC) and not isinstance(found, Header):
                    raise NotRecordingError(f"{self.path}: the first record is not an MCAP header")
                self.good_bytes = f.tell()
                if isinstance(found, Header):
                    self.header = found
                    continue
                if isinstance(found, Footer):
                    if f.read(len(MCAP_MAGIC)) == MCAP_MAGIC:
                        self.complete = True
                        self.good_bytes = f.tell()
                    else:
                        self.stop_reason = f"the closing MCAP magic after the footer at byte {pos} is missing"
                    return
                if isinstance(found, DataEnd):
                    in_data = False  # the summary section only repeats and indexes
                    continue
                if not in_data or found is None:
                    continue
                for record in found if isinstance(found, list) else [found]:
                    if isinstance(record, Channel):
                        channels.add(record.id)
                    elif isinstance(record, Message) and record.channel_id not in channels:
                        self.orphans += 1
                        continue
                    yield record


def _opcode_name(opcode: int) -> str:
    try:
        return Opcode(opcode).name.lower()
    except ValueError:
        return f"unknown (0x{opcode:02x})"


def _parse(opcode: int, body: bytes) -> Header | Footer | DataEnd | Salvaged | list[Salvaged] | None:
    stream = ReadDataStream(io.BytesIO(body))
    if opcode == Opcode.HEADER:
        return Header.read(stream)
    if opcode == Opcode.FOOTER:
        return Footer.read(stream)
    if opcode == Opcode.DATA_END:
        return DataEnd.read(stream)
    if opcode == Opcode.SCHEMA:
        return Schema.read(stream)
    if opcode == Opcode.CHANNEL:
        return Channel.read(stream)
    if opcode == Opcode.MESSAGE:
        return Message.read(stream, len(body))
    if opcode == Opcode.METADATA:
        return Metadata.read(stream)
    if opcode == Opcode.ATTACHMENT:
        return Attachment.read(stream)
    if opcode == Opcode.CHUNK:
        chunk = Chunk.read(stream)
        # The CRC catches a chunk whose bytes are all there but wrong.
        return [r for r in breakup_chunk(chunk, validate_crc=True) if isinstance(r, (Schema, Channel, Message))]
    return None  # indexes, statistics, summary offsets: rebuilt by the writer


@dataclass(frozen=True)
class RecoverSummary:
    """What `recover` kept."""

    source: Path
    output: Path
    source_complete: bool  # the source already had its footer (nothing was missing)
    messages: int
    topics: dict[str, int] = field(default_factory=dict)
    first_log_time_ns: int | None = None
    last_log_time_ns: int | None = None
    bytes_kept: int = 0  # source bytes up to the end of the last intact record
    bytes_dropped: int = 0  # source bytes after it (a cut-short record, an unflushed tail)
    stop_reason: str | None = None
    metadata: dict[str, str] = field(default_factory=dict)  # merged democollect.episode metadata

    def lines(self) -> list[str]:
        """A short account for people: what was kept, from when to when, what was lost."""
        meta = self.metadata
        what = " ".join(x for x in (meta.get("task") and f"task {meta['task']}",
                                    meta.get("label") and f"label {meta['label']}") if x)
        out = [f"recovered {self.source} -> {self.output}" + (f" ({what})" if what else "")]
        if self.first_log_time_ns is not None and self.last_log_time_ns is not None:
            span = (self.last_log_time_ns - self.first_log_time_ns) / 1e9
            out.append(f"  kept     {self.messages} messages on {len(self.topics)} topics, "
                       f"{_utc(self.first_log_time_ns)} to {_utc(self.last_log_time_ns)} UTC ({span:.1f} s)")
        else:
            out.append(f"  kept     {self.messages} messages (none with a time)")
        if self.source_complete:
            out.append("  lost     nothing: the source was complete")
        else:
            out.append(f"  lost     {self.bytes_dropped} bytes after the last intact record "
                       f"({self.stop_reason or 'the file ends there'})")
        if self.topics:
            busiest = sorted(self.topics.items(), key=lambda kv: -kv[1])
            out.append("  topics   " + ", ".join(f"{t} {n}" for t, n in busiest[:6])
                       + (f", and {len(busiest) - 6} more" if len(busiest) > 6 else ""))
        return out


def _utc(t_ns: int) -> str:
    return time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime(t_ns / 1e9)) + f".{t_ns // 1_000_000 % 1000:03d}"


def recover(src: str | Path, dst: str | Path | None = None, overwrite: bool = False) -> RecoverSummary:
    """Write a complete MCAP holding every intact record of `src` (default dst: <src>.recovered.mcap).

    Raises FileExistsError if dst exists (unless `overwrite`), NotRecordingError if src is
    not an MCAP file. The output is written to a temporary name and renamed when done.
    """
    src = Path(src)
    dst = recovered_path(src) if dst is None else Path(dst)
    if dst.resolve() == src.resolve():
        raise ValueError(f"recover would overwrite its source {src}; choose another output path")
    if dst.exists() and not overwrite:
        raise FileExistsError(f"{dst} exists; remove it or pass --overwrite")
    salvage = Salvage(src)
    tmp = dst.with_name(dst.name + ".partial")
    topics: Counter[str] = Counter()
    metadata_records: list[tuple[str, dict[str, str]]] = []
    first_t: int | None = None
    last_t: int | None = None
    try:
        with open(tmp, "wb") as out:
            writer = Writer(out, compression=CompressionType.ZSTD)
            started = False
            schema_ids: dict[int, int] = {}
            channel_ids: dict[int, int] = {}
            channel_topics: dict[int, str] = {}
            for record in salvage.records():
                if not started:
                    profile = salvage.header.profile if salvage.header else ""
                    writer.start(profile=profile, library=f"democollect {__version__} recover")
                    started = True
                if isinstance(record, Schema):
                    if record.id not in schema_ids:
                        schema_ids[record.id] = writer.register_schema(record.name, record.encoding, record.data)
                elif isinstance(record, Channel):
                    if record.id not in channel_ids:
                        channel_ids[record.id] = writer.register_channel(
                            record.topic, record.message_encoding, schema_ids.get(record.schema_id, 0), record.metadata
                        )
                        channel_topics[record.id] = record.topic
                elif isinstance(record, Message):
                    writer.add_message(
                        channel_ids[record.channel_id], record.log_time, record.data, record.publish_time, record.sequence
                    )
                    topics[channel_topics[record.channel_id]] += 1
                    first_t = record.log_time if first_t is None else min(first_t, record.log_time)
                    last_t = record.log_time if last_t is None else max(last_t, record.log_time)
                elif isinstance(record, Metadata):
                    writer.add_metadata(record.name, dict(record.metadata))
                    metadata_records.append((record.name, dict(record.metadata)))
                elif isinstance(record, Attachment):
                    writer.add_attachment(record.create_time, record.log_time, record.name, record.media_type, record.data)
            if not started:
                writer.start(profile="", library=f"democollect {__version__} recover")
            messages = sum(topics.values())
            writer.add_metadata(
                RECOVERY_METADATA,
                {
                    "source": str(src),
                    "source_complete": "true" if salvage.complete else "false",
                    "messages": str(messages),
                    "first_log_time_ns": "" if first_t is None else str(first_t),
                    "last_log_time_ns": "" if last_t is None else str(last_t),
                    "bytes_kept": str(salvage.good_bytes),
                    "bytes_dropped": str(salvage.file_bytes - salvage.good_bytes),
                    "stop_reason": salvage.stop_reason or "",
                    "recovered_at_ns": str(time.time_ns()),
                    "democollect_version": __version__,
                },
            )
            writer.finish()
            out.flush()
            os.fsync(out.fileno())
        os.replace(tmp, dst)
    finally:
        if tmp.exists():
            tmp.unlink()
    return RecoverSummary(
        source=src,
        output=dst,
        source_complete=salvage.complete,
        messages=messages,
        topics=dict(topics),
        first_log_time_ns=first_t,
        last_log_time_ns=last_t,
        bytes_kept=salvage.good_bytes,
        bytes_dropped=salvage.file_bytes - salvage.good_bytes,
        stop_reason=salvage.stop_reason,
        metadata=merge_metadata(metadata_records, EPISODE_METADATA),
    )
