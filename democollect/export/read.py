"""Read the topics an export needs from a recording, in file order (faster than log-time order).

`episodes.reader.read_episode` merges all topics into log-time order through a heap,
which is half the reading time of an export; the exporter only needs each topic on its
own and sorts every stream by time itself. This returns the same `Episode`, built from
the reader's public pieces (completeness check, errors, metadata).
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from mcap.reader import make_reader

from democollect.episodes.channels import MESSAGE_ENCODING, decode_message
from democollect.episodes.reader import (
    Episode,
    NotRecordingError,
    UnfinishedRecordingError,
    is_complete,
    read_metadata,
)


def recorded_topics(path: Path) -> set[str]:
    """Every topic with a channel in the recording (from the MCAP summary)."""
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    return {c.topic for c in summary.channels.values()} if summary is not None else set()


def read_topics(path: str | Path, topics: Iterable[str]) -> Episode:
    """An Episode with the merged metadata and, for each of `topics`, its (log_time_ns, message) list.

    Within a topic, messages are in file order (the order they were logged), not sorted.
    Raises UnfinishedRecordingError / NotRecordingError like the reader.
    """
    path = Path(path)
    if not is_complete(path):
        raise UnfinishedRecordingError(path)
    wanted = list(topics)
    episode = Episode(path=path, metadata=read_metadata(path))
    for topic in wanted:
        episode.messages[topic] = []
    with open(path, "rb") as f:
        try:
            for _schema, channel, msg in make_reader(f).iter_messages(topics=wanted, log_time_order=False):
                if channel.message_encoding != MESSAGE_ENCODING:
                    raise NotRecordingError(
                        f"{path}: channel {channel.topic} is {channel.message_encoding!r}, not democollect's JSON"
                    )
                episode.messages[channel.topic].append((msg.log_time, decode_message(msg.data)))
        except NotRecordingError:
            raise
        except Exception as e:  # noqa: BLE001 - McapError, zstd/lz4, struct and JSON errors of a damaged file
            raise NotRecordingError(f"{path}: the MCAP file is damaged ({type(e).__name__}: {e})") from e
    return episode
