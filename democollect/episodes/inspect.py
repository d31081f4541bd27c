"""Summaries of recordings for `democollect inspect FILE|DIR [--json]`.

A file: task, label, duration, and per topic the message count, rate and largest gap.
An unfinished file (no footer) is still counted, from its intact records, and marked
`complete: false` with a message pointing at `democollect recover`. An MCAP file that
another program wrote (its header names another library) is not a recording.
A directory: one row per recording found under it, and totals.
"""

from __future__ import annotations

import contextlib
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

import numpy as np
from mcap.reader import make_reader
from mcap.records import Channel, Message, Metadata, Schema

from democollect.episodes.channels import EPISODE_METADATA, RECOVERY_METADATA
from democollect.episodes.reader import (
    NotRecordingError,
    UnfinishedRecordingError,
    episode_duration_s,
    is_complete,
    merge_metadata,
    recovered_path,
)
from democollect.episodes.recover import Salvage

LIBRARY_PREFIX = "democollect"  # what the recorder and `recover` write in the MCAP header's library field


def mcap_library(path: str | Path) -> str | None:
    """The library named in the file's MCAP header: the program that wrote it.

    None when the file ends before the header (empty, or cut at once); raises
    NotRecordingError if it is not an MCAP file.
    """
    salvage = Salvage(path)
    with contextlib.closing(salvage.records()) as records:
        next(records, None)  # reads the header, and at most one record after it
    return salvage.header.library if salvage.header is not None else None


def require_democollect(path: str | Path) -> str | None:
    """mcap_library(path), or NotRecordingError if another program wrote the file."""
    library = mcap_library(path)
    if library is not None and not library.startswith(LIBRARY_PREFIX):
        writer = f"by {library!r}" if library else "by a program that does not name itself"
        raise NotRecordingError(f"{path} is an MCAP file written {writer}, not a democollect recording")
    return library


def recording_problem(path: str | Path) -> str | None:
    """None if `path` is a complete democollect recording, else what is wrong with it, in one line."""
    try:
        require_democollect(path)
        if not is_complete(path):
            return str(UnfinishedRecordingError(path))
    except NotRecordingError as e:
        return str(e)
    except OSError as e:
        return f"{path}: cannot read: {e.strerror or e}"
    return None


def _channel_stats(times: list[int]) -> dict[str, Any]:
    t = np.sort(np.asarray(times, dtype=np.int64))
    count = int(t.size)
    span_s = (int(t[-1]) - int(t[0])) / 1e9 if count > 1 else 0.0
    return {
        "count": count,
        "rate_hz": round((count - 1) / span_s, 3) if span_s > 0 else 0.0,
        "max_gap_s": round(float(np.diff(t).max()) / 1e9, 6) if count > 1 else 0.0,
    }


def _unfinished_message(path: Path, salvage: Salvage) -> str:
    return (
        f"unfinished recording: {salvage.stop_reason or 'no MCAP footer'}. "
        f"The counts are what can be read. Run `democollect recover {path}` to write a complete copy "
        f"({recovered_path(path).name})."
    )


def _read_complete(path: Path) -> tuple[dict[str, list[int]], dict[str, str], list[tuple[str, dict[str, str]]]]:
    times: dict[str, list[int]] = {}
    schemas: dict[str, str] = {}
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        if summary is not None:
            for ch in summary.channels.values():
                times.setdefault(ch.topic, [])
                sch = summary.schemas.get(ch.schema_id)
                schemas[ch.topic] = sch.name if sch else ch.message_encoding  # no schema: "cbor" (packed states)
        for schema, channel, message in reader.iter_messages(log_time_order=False):
            times.setdefault(channel.topic, []).append(message.log_time)
            schemas.setdefault(channel.topic, schema.name if schema else channel.message_encoding)
        records = [(m.name, dict(m.metadata)) for m in reader.iter_metadata()]
    return times, schemas, records


def _read_unfinished(path: Path) -> tuple[dict[str, list[int]], dict[str, str], list[tuple[str, dict[str, str]]], Salvage]:
    salvage = Salvage(path)
    times: dict[str, list[int]] = {}
    schemas: dict[str, str] = {}
    schema_names: dict[int, str] = {}
    topic_of: dict[int, str] = {}
    records: list[tuple[str, dict[str, str]]] = []
    for r in salvage.records():
        if isinstance(r, Schema):
            schema_names[r.id] = r.name
        elif isinstance(r, Channel):
            topic_of[r.id] = r.topic
            times.setdefault(r.topic, [])
            schemas[r.topic] = schema_names.get(r.schema_id) or r.message_encoding
        elif isinstance(r, Message):
            times[topic_of[r.channel_id]].append(r.log_time)
        elif isinstance(r, Metadata):
            records.append((r.name, dict(r.metadata)))
    return times, schemas, records, salvage


def inspect_file(path: str | Path) -> dict[str, Any]:
    """Summary of one recording.

    Keys: task, label, duration_s, complete, channels (topic -> {count, rate_hz, max_gap_s}),
    plus path, bytes, messages, schemas (topic -> schema name), metadata (merged),
    start_time_ns, stop_time_ns, first_log_time_ns, last_log_time_ns, recovered (written
    by `recover`), recovery (its record, or None) and message (None, or what is wrong and
    what to do). Raises NotRecordingError if the file is not an MCAP file, or is one that
    another program wrote.
    """
    path = Path(path)
    complete = is_complete(path)
    require_democollect(path)
    message = None
    if complete:
        try:
            times, schemas, records = _read_complete(path)
        except Exception as e:  # noqa: BLE001 - a damaged file is reported, never a crash
            times, schemas, records, _salvage = _read_unfinished(path)
            message = (
                f"damaged recording ({type(e).__name__}: {e}). The counts are what can be read. "
                f"Run `democollect recover {path}` to write a copy without the damaged part."
            )
    else:
        times, schemas, records, salvage = _read_unfinished(path)
        message = _unfinished_message(path, salvage)
    metadata = merge_metadata(records, EPISODE_METADATA)
    recovery = merge_metadata(records, RECOVERY_METADATA) or None
    all_times = [t for ts in times.values() for t in ts]
    first = min(all_times) if all_times else None
    last = max(all_times) if all_times else None
    return {
        "path": str(path),
        "task": metadata.get("task") or None,
        "label": metadata.get("label") or None,
        "duration_s": round(episode_duration_s(metadata, first, last), 6),
        "complete": complete,
        "channels": {topic: _channel_stats(ts) for topic, ts in sorted(times.items())},
        "messages": len(all_times),
        "bytes": path.stat().st_size,
        "schemas": dict(sorted(schemas.items())),
        "metadata": metadata,
        "start_time_ns": _int(metadata.get("start_time_ns")),
        "stop_time_ns": _int(metadata.get("stop_time_ns")),
        "first_log_time_ns": first,
        "last_log_time_ns": last,
        "recovered": recovery is not None,
        "recovery": recovery,
        "message": message,
    }


def _int(v: str | None) -> int | None:
    try:
        return int(v) if v else None
    except ValueError:
        return None


def _row(path: Path, root: Path) -> dict[str, Any]:
    """A directory row: from the summary section when complete (fast), else by salvage."""
    row: dict[str, Any] = {"path": str(path.relative_to(root)), "task": None, "label": None, "duration_s": 0.0,
                           "complete": False, "messages": 0, "bytes": path.stat().st_size, "recovered": False,
                           "recovered_copy": None, "message": None}
    try:
        complete = is_complete(path)
        require_democollect(path)
        if complete:
            with open(path, "rb") as f:
                reader = make_reader(f)
                summary = reader.get_summary()
                records = [(m.name, dict(m.metadata)) for m in reader.iter_metadata()]
            stats = summary.statistics if summary else None
            messages = stats.message_count if stats else 0
            first = stats.message_start_time if stats and messages else None
            last = stats.message_end_time if stats and messages else None
        else:
            times, _schemas, records, salvage = _read_unfinished(path)
            all_times = [t for ts in times.values() for t in ts]
            messages = len(all_times)
            first, last = (min(all_times), max(all_times)) if all_times else (None, None)
            row["message"] = _unfinished_message(path, salvage)
            copy = recovered_path(path)
            row["recovered_copy"] = str(copy.relative_to(root)) if copy.exists() else None
    except (NotRecordingError, UnfinishedRecordingError, OSError, ValueError) as e:
        row["message"] = f"cannot read: {e}"
        return row
    metadata = merge_metadata(records, EPISODE_METADATA)
    row.update(
        task=metadata.get("task") or None,
        label=metadata.get("label") or None,
        duration_s=round(episode_duration_s(metadata, first, last), 6),
        complete=complete,
        messages=messages,
        recovered=bool(merge_metadata(records, RECOVERY_METADATA)),
    )
    return row


def inspect_dir(path: str | Path) -> dict[str, Any]:
    """One row per *.mcap under `path` (recursively) and totals.

    Row keys: path (relative), task, label, duration_s, complete, messages, bytes,
    recovered, recovered_copy (for an unfinished file whose recovered copy exists), message.
    Totals: files, complete, unfinished, unreadable, duration_s, messages, bytes,
    labels {success, failure, unlabelled}, tasks {task: files}.
    """
    root = Path(path)
    if not root.is_dir():
        raise NotADirectoryError(f"{root} is not a directory")
    rows = [_row(p, root) for p in sorted(root.rglob("*.mcap")) if p.is_file()]
    labels: Counter[str] = Counter({"success": 0, "failure": 0, "unlabelled": 0})
    tasks: defaultdict[str, int] = defaultdict(int)
    for r in rows:
        labels[r["label"] if r["label"] in ("success", "failure", "empty") else "unlabelled"] += 1
        tasks[r["task"] or "(unknown)"] += 1
    unreadable = sum(1 for r in rows if r["message"] and r["message"].startswith("cannot read"))
    totals = {
        "files": len(rows),
        "complete": sum(1 for r in rows if r["complete"]),
        "unfinished": sum(1 for r in rows if not r["complete"]) - unreadable,
        "unreadable": unreadable,
        "duration_s": round(sum(r["duration_s"] for r in rows), 6),
        "messages": sum(r["messages"] for r in rows),
        "bytes": sum(r["bytes"] for r in rows),
        "labels": dict(labels),
        "tasks": dict(sorted(tasks.items())),
    }
    return {"path": str(root), "episodes": rows, "totals": totals}


def inspect_path(path: str | Path) -> dict[str, Any]:
    """inspect_dir for a directory, inspect_file for a file."""
    p = Path(path)
    return inspect_dir(p) if p.is_dir() else inspect_file(p)
