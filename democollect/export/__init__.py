"""Export of recorded episodes: resampling onto a fixed-fps grid, and the LeRobot exporter.

`export_lerobot` is the entry point (docs/export.md); `read_sidecar` reads the
meta/democollect.json it writes beside LeRobot's files. lerobot itself is an optional
extra, imported only when an export runs.
"""

from democollect.export.episode_frames import EpisodeFrames, EpisodeSkip, Tolerances, episode_frames
from democollect.export.features import ExportLayout
from democollect.export.lerobot_export import (
    ExportedEpisode,
    ExportError,
    ExportProgress,
    ExportSummary,
    SkippedEpisode,
    export_lerobot,
    find_recordings,
)
from democollect.export.sidecar import SidecarError, read_sidecar, validate_sidecar

__all__ = [
    "EpisodeFrames",
    "EpisodeSkip",
    "ExportError",
    "ExportLayout",
    "ExportProgress",
    "ExportSummary",
    "ExportedEpisode",
    "SidecarError",
    "SkippedEpisode",
    "Tolerances",
    "episode_frames",
    "export_lerobot",
    "find_recordings",
    "read_sidecar",
    "validate_sidecar",
]
