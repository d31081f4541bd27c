"""The few places where the export adapts LeRobot 0.6's dataset writer. Imported lazily.

The dataset is still written by LeRobot's own `LeRobotDataset.create` / `add_frame` /
`save_episode` / `finalize`; this module only:

- streams video frames straight to the encoder (LeRobot's `streaming_encoding`, which
  skips writing, re-reading and re-decoding a PNG per frame) with back-pressure instead
  of LeRobot's drop-when-busy queue: a recorder may drop a frame it cannot keep up with, an offline
  export must not (it would desynchronise video and data);
- skips `embed_images` when the dataset has no image-typed column: datasets' per-row
  `map` that it runs is a no-op then but costs ~2.5 ms a frame, more than everything
  else in a state-only export;
- keeps the Hugging Face progress bars and FFmpeg's encoder chatter off the terminal
  (LeRobot re-installs FFmpeg's printing log callback after each video), since nothing
  below the CLI prints.

Everything is undone when the `quiet_fast_writer` context exits.
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
import glob
import os
import queue
from collections.abc import Iterator
from typing import Any

_AV_LOG_ERROR = 16
ENCODER_STALL_S = 120.0  # LeRobot's own limit for an encoder thread to finish an episode


@functools.cache
def dataset_class() -> type:
    """A LeRobotDataset whose streaming video encoder never drops frames."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset
    from lerobot.datasets.video_utils import StreamingVideoEncoder

    class BlockingStreamingEncoder(StreamingVideoEncoder):
        """StreamingVideoEncoder.feed_frame, but waiting for room in the queue instead of dropping."""

        def feed_frame(self, video_key: str, image: Any) -> None:
            frame_queue = self._frame_queues.get(video_key) if self._episode_active else None
            if frame_queue is None:
                return super().feed_frame(video_key, image)
            frame = image.copy()
            waited = 0.0
            while True:
                thread = self._threads[video_key]
                if not thread.is_alive():
                    return super().feed_frame(video_key, image)  # raises with the thread's error
                try:
                    frame_queue.put(frame, timeout=0.5)
                    return
                except queue.Full:
                    waited += 0.5
                    if waited >= ENCODER_STALL_S:
                        raise RuntimeError(f"the {video_key} video encoder took no frame for {waited:.0f} s") from None

    class ExportDataset(LeRobotDataset):
        @staticmethod
        def _build_streaming_encoder(fps, rgb_encoder, depth_encoder, encoder_queue_maxsize, encoder_threads):
            return BlockingStreamingEncoder(
                fps=fps,
                rgb_encoder=rgb_encoder,
                depth_encoder=depth_encoder,
                queue_maxsize=encoder_queue_maxsize,
                encoder_threads=encoder_threads,
            )

    return ExportDataset


def _embed_only_if_needed(original: Any) -> Any:
    from datasets.features.features import require_storage_embed

    def embed_images(dataset: Any) -> Any:
        if not any(require_storage_embed(f) for f in dataset.features.values()):
            return dataset  # nothing to embed: embed_table_storage would return every column unchanged
        return original(dataset)

    return embed_images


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
def quiet_fast_writer() -> Iterator[None]:
    """While exporting: skip the no-op embed pass, hide progress bars and FFmpeg's info logs."""
    import av.logging
    import datasets
    from lerobot.datasets import dataset_writer

    pyav_level = av.logging.get_level()
    original_embed = dataset_writer.embed_images
    dataset_writer.embed_images = _embed_only_if_needed(original_embed)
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
        dataset_writer.embed_images = original_embed
        if bars:
            datasets.enable_progress_bars()
        if avutil is not None and av_level is not None:
            avutil.av_log_set_level(av_level)
        # LeRobot leaves FFmpeg's printing callback installed; put PyAV's own state back.
        av.logging.set_level(pyav_level)
