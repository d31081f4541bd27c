"""Read a finished episode recording: merged metadata and the decoded messages per topic.

Only complete files (with the MCAP footer) are read here; an unfinished one (the
recorder was killed or its disk failed) raises UnfinishedRecordingError, which says to
run `democollect recover FILE` first.
"""

from __future__ import annotations

import struct
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

from mcap.reader import make_reader

from democollect.episodes.channels import (
    EPISODE_METADATA,
    MESSAGE_ENCODING,
    PACKED_ENCODING,
    RECOVERY_METADATA,
    decode_record,
)
from democollect.errors import DemocollectError

MCAP_MAGIC = b"\x89MCAP0\r\n"
_FOOTER_OPCODE = 0x02
_FOOTER_RECORD_SIZE = 1 + 8 + 8 + 8 + 4  # opcode, length, summary_start, summary_offset_start, crc


class NotRecordingError(DemocollectError, ValueError):
    """A file that is not an MCAP recording at all."""


class UnfinishedRecordingError(DemocollectError, ValueError):
    """A recording without its MCAP footer: it must be recovered before it is read."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        super().__init__(
            f"{self.path} is an unfinished recording (no MCAP footer: the recording process was killed "
            f"or its disk failed). Run `democollect recover {self.path}` to write a complete copy "
            f"({recovered_path(self.path).name}) holding everything up to the last flush."
        )


def recovered_path(path: str | Path) -> Path:
    """Where `recover` writes by default: ep.mcap -> ep.recovered.mcap."""
    path = Path(path)
    stem = path.name[: -len(".mcap")] if path.name.endswith(".mcap") else path.name
    return path.with_name(f"{stem}.recovered.mcap")


def is_complete(path: str | Path) -> bool:
    """True if the file ends with an MCAP footer and magic; False if it is an unfinished MCAP.

    Raises NotRecordingError if it does not start like an MCAP file (an empty file counts
    as unfinished: the recorder may have died before its first write).
    """
    path = Path(path)
    with open(path, "rb") as f:
        head = f.read(len(MCAP_MAGIC))
        if not head:
            return False
        if not MCAP_MAGIC.startswith(head) or (len(head) == len(MCAP_MAGIC) and head != MCAP_MAGIC):
            raise NotRecordingError(f"{path} is not an MCAP file (it does not start with the MCAP magic)")
        size = f.seek(0, 2)
        tail_len = _FOOTER_RECORD_SIZE + len(MCAP_MAGIC)
        if size < len(MCAP_MAGIC) + tail_len:
            return False
        f.seek(size - tail_len)
        tail = f.read(tail_len)
    opcode, length = struct.unpack_from("<BQ", tail, 0)
    return tail.endswith(MCAP_MAGIC) and opcode == _FOOTER_OPCODE and length == _FOOTER_RECORD_SIZE - 9


def _require_complete(path: Path) -> None:
    if not is_complete(path):
        raise UnfinishedRecordingError(path)


class RecordedMessage(NamedTuple):
    """One message as read back."""

    topic: str
    log_time_ns: int
    publish_time_ns: int
    message: Any


def merge_metadata(records: Iterable[tuple[str, dict[str, str]]], name: str = EPISODE_METADATA) -> dict[str, str]:
    """Merge the metadata records called `name`, in file order: later values win."""
    merged: dict[str, str] = {}
    for record_name, data in records:
        if record_name == name:
            merged.update(data)
    return merged


def _metadata_records(path: Path) -> list[tuple[str, dict[str, str]]]:
    with open(path, "rb") as f:
        return [(m.name, dict(m.metadata)) for m in make_reader(f).iter_metadata()]


def read_metadata(path: str | Path) -> dict[str, str]:
    """The merged `democollect.episode` metadata of a complete recording."""
    path = Path(path)
    _require_complete(path)
    return merge_metadata(_metadata_records(path))


def iter_messages(
    path: str | Path, topics: Iterable[str] | None = None, log_time_order: bool = True
) -> Iterator[RecordedMessage]:
    """Decoded messages of a complete recording, optionally only `topics`.

    In log-time order across topics, or with `log_time_order=False` in file order (each topic
    still in the order it was logged; about twice as fast: no merge across topics).
    Raises UnfinishedRecordingError at the call (not at the first message) for an unfinished file.
    """
    path = Path(path)
    _require_complete(path)
    return _iter_messages(path, None if topics is None else list(topics), log_time_order)


def _iter_messages(path: Path, wanted: list[str] | None, log_time_order: bool = True) -> Iterator[RecordedMessage]:
    with open(path, "rb") as f:
        try:
            for _schema, channel, msg in make_reader(f).iter_messages(topics=wanted, log_time_order=log_time_order):
                if channel.message_encoding not in (MESSAGE_ENCODING, PACKED_ENCODING):
                    raise NotRecordingError(
                        f"{path}: channel {channel.topic} is {channel.message_encoding!r}, not democollect's (json, or cbor)"
                    )
                message = decode_record(channel.message_encoding, msg.data)
                yield RecordedMessage(channel.topic, msg.log_time, msg.publish_time, message)
        except NotRecordingError:
            raise
        except Exception as e:  # noqa: BLE001 - McapError, zstd/lz4 and struct errors of a damaged file
            raise NotRecordingError(
                f"{path}: the MCAP file is damaged ({type(e).__name__}: {e}); "
                f"`democollect recover {path}` keeps what is intact"
            ) from e


@dataclass
class Episode:
    """A recording read back: merged metadata and per-topic (log_time_ns, message) lists."""

    path: Path
    metadata: dict[str, str]
    messages: dict[str, list[tuple[int, Any]]] = field(default_factory=dict)
    schemas: dict[str, str] = field(default_factory=dict)  # topic -> schema name
    recovery: dict[str, str] | None = None  # set if the file was written by `recover`

    def topic(self, name: str) -> list[tuple[int, Any]]:
        """(log_time_ns, message) of one topic, in log-time order; empty if it was not recorded."""
        return self.messages.get(name, [])

    @property
    def task(self) -> str | None:
        """The recipe name."""
        return self.metadata.get("task") or None

    @property
    def label(self) -> str | None:
        """"success", "failure" or None (not labelled, or the episode never closed)."""
        return self.metadata.get("label") or None

    @property
    def start_time_ns(self) -> int | None:
        """Episode start time, from the metadata."""
        return _int_or_none(self.metadata.get("start_time_ns"))

    @property
    def stop_time_ns(self) -> int | None:
        """Episode stop time, from the metadata (absent in a recovered file)."""
        return _int_or_none(self.metadata.get("stop_time_ns"))

    @property
    def duration_s(self) -> float:
        """Stop minus start from the metadata, else the span of the messages."""
        return episode_duration_s(self.metadata, self.first_log_time_ns, self.last_log_time_ns)

    @property
    def first_log_time_ns(self) -> int | None:
        """Earliest message log time."""
        times = [m[0][0] for m in self.messages.values() if m]
        return min(times) if times else None

    @property
    def last_log_time_ns(self) -> int | None:
        """Latest message log time."""
        times = [m[-1][0] for m in self.messages.values() if m]
        return max(times) if times else None


def _int_or_none(value: str | None) -> int | None:
    try:
        return int(value) if value not in (None, "") else None
    except ValueError:
        return None


def episode_duration_s(metadata: dict[str, str], first_ns: int | None, last_ns: int | None) -> float:
    """Duration of an episode: metadata stop - start if both are there, else the message span."""
    start, stop = _int_or_none(metadata.get("start_time_ns")), _int_or_none(metadata.get("stop_time_ns"))
    if start is not None and stop is not None and stop >= start:
        return (stop - start) / 1e9
    if first_ns is not None and last_ns is not None:
        return (last_ns - first_ns) / 1e9
    return 0.0


def read_episode(path: str | Path, topics: Iterable[str] | None = None, log_time_order: bool = True) -> Episode:
    """Read a complete recording (all topics, or only `topics`) into memory.

    Each topic's list is in the order its messages were logged; `log_time_order=False`
    skips the merge across topics that `iter_messages` otherwise does (faster).

    Raises UnfinishedRecordingError for a file without footer (run `democollect recover`),
    NotRecordingError for a file that is not an MCAP recording.
    """
    path = Path(path)
    _require_complete(path)
    records = _metadata_records(path)
    recovery = merge_metadata(records, RECOVERY_METADATA) or None
    episode = Episode(path=path, metadata=merge_metadata(records), recovery=recovery)
    wanted = None if topics is None else list(topics)
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    if summary is not None:
        for channel in summary.channels.values():
            if wanted is None or channel.topic in wanted:
                schema = summary.schemas.get(channel.schema_id)
                episode.schemas[channel.topic] = schema.name if schema else ""
                episode.messages.setdefault(channel.topic, [])
    for topic in wanted or ():
        episode.messages.setdefault(topic, [])
    for m in iter_messages(path, wanted, log_time_order):
        episode.messages.setdefault(m.topic, []).append((m.log_time_ns, m.message))
    return episode
