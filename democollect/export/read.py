"""Read the topics an export needs from a recording, in file order (faster than log-time order).

A log-time merge across topics is half the reading time of an export; the exporter only
needs each topic on its own and sorts every stream by time itself.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from mcap.reader import make_reader

from democollect.episodes.reader import Episode, read_episode


def recorded_topics(path: Path) -> set[str]:
    """Every topic with a channel in the recording (from the MCAP summary)."""
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    return {c.topic for c in summary.channels.values()} if summary is not None else set()


def read_topics(path: str | Path, topics: Iterable[str]) -> Episode:
    """An Episode with the merged metadata and, for each of `topics`, its (log_time_ns, message) list.

    Within a topic, messages are in file order (the order they were logged), not merged
    across topics. Raises UnfinishedRecordingError / NotRecordingError like the reader.
    """
    return read_episode(path, topics, log_time_order=False)
