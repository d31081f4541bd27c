"""Episodes: the MCAP recording layer (recorder, reader, recover, inspect, Foxglove helpers).

The episode manager (lifecycle, controls, labels) builds on these.
"""

from democollect.episodes.channels import UnknownTopicError
from democollect.episodes.reader import (
    Episode,
    NotRecordingError,
    UnfinishedRecordingError,
    is_complete,
    iter_messages,
    read_episode,
    read_metadata,
    recovered_path,
)
from democollect.episodes.recorder import Recorder, RecordingSummary
from democollect.episodes.recover import RecoverSummary, recover

__all__ = [
    "Episode",
    "NotRecordingError",
    "RecordingSummary",
    "Recorder",
    "RecoverSummary",
    "UnfinishedRecordingError",
    "UnknownTopicError",
    "is_complete",
    "iter_messages",
    "read_episode",
    "read_metadata",
    "recover",
    "recovered_path",
]
