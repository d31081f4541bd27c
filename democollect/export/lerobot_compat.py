"""How the export drives LeRobot's dataset writer: versions, and a quiet terminal. Imported lazily.

The dataset is written by LeRobot's own public API (`LeRobotDataset.create` / `add_frame`
/ `save_episode` / `finalize`), with `streaming_encoding=True` and
`encoder_drop_on_full=False` (LeRobot >= 0.7): frames go straight to the video encoder and
the feeder waits for room instead of dropping a frame, which would desynchronise video
and data in an offline export.

This module checks that the installed LeRobot is a supported release and keeps the
Hugging Face progress bars and FFmpeg's encoder chatter off the terminal (LeRobot
re-installs FFmpeg's printing log callback after each video), since nothing below the
CLI prints. Everything is undone when the `quiet_writer` context exits.

It does not patch LeRobot: `bench export` showed that skipping the no-op `embed_images`
pass of a state-only dataset is not needed for the export's speed targets on 0.7
(docs/export.md has the figures).
"""

from __future__ import annotations

import contextlib
import ctypes
import glob
import os
from collections.abc import Iterator
from typing import Any

_AV_LOG_ERROR = 16
SUPPORTED = ((0, 7), (0, 8))  # [lowest, first unsupported) (major, minor) of LeRobot


def lerobot_version() -> tuple[int, int]:
    """The installed LeRobot's (major, minor)."""
    from importlib.metadata import version

    parts = version("lerobot").split(".")
    return int(parts[0]), int("".join(ch for ch in parts[1] if ch.isdigit()) or 0)


def unsupported_lerobot() -> str | None:
    """Why the installed LeRobot cannot be used, or None when it is a supported release."""
    low, high = SUPPORTED
    have = lerobot_version()
    if low <= have < high:
        return None
    return (
        f"lerobot {have[0]}.{have[1]} is installed; the exporter supports lerobot "
        f">={low[0]}.{low[1]},<{high[0]}.{high[1]}: pip install 'democollect[lerobot]'"
    )


def _libavutil() -> Any | None:
    """PyAV's own libavutil (the bundled copy in av.libs, or the system one PyAV links)."""
    import av

    base = os.path.dirname(os.path.dirname(av.__file__))
    candidates = glob.glob(os.path.join(base, "av.libs", "libavutil*.so*")) + ["libavutil.so"]
    for path in candidates:
        try:
            lib = ctypes.CDLL(path)
            lib.av_log_get_level.restype = ctypes.c_int
            return lib
        except OSError:
            continue
    return None


@contextlib.contextmanager
def quiet_writer() -> Iterator[None]:
    """While exporting: hide Hugging Face progress bars and FFmpeg's info logs."""
    import av.logging
    import datasets

    pyav_level = av.logging.get_level()
    bars = datasets.is_progress_bar_enabled()
    datasets.disable_progress_bars()
    avutil = _libavutil()
    av_level = None
    if avutil is not None:
        av_level = avutil.av_log_get_level()
        avutil.av_log_set_level(_AV_LOG_ERROR)
    try:
        yield
    finally:
        if bars:
            datasets.enable_progress_bars()
        if avutil is not None and av_level is not None:
            avutil.av_log_set_level(av_level)
        # LeRobot leaves FFmpeg's printing callback installed; put PyAV's own state back.
        av.logging.set_level(pyav_level)
