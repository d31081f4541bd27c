"""`democollect bench export`: how fast recordings become a LeRobot dataset, as multiples of real time.

Records its own synthetic episodes with the episode Recorder — realistic streams:
90 Hz headset goals, commands and robot state, 30 Hz object updates, and, for the video
case, a 320x240 camera at 15 Hz with textured JPEG frames — then times `export_lerobot`
end to end (reading the MCAP files, resampling, LeRobot's writer, video encoding,
finalize). x real time = seconds of demonstration exported / wall-clock seconds.
Importing lerobot (torch) is a one-off cost of the process and is timed separately.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Any

from democollect.export.lerobot_export import DEFAULT_VIDEO_CODEC, require_lerobot, export_lerobot
from democollect.export.synthetic import SyntheticSpec, write_synthetic_episode


def _record(directory: Path, episodes: int, duration_s: float, camera_hz: float) -> None:
    for i in range(episodes):
        spec = SyntheticSpec(duration_s=duration_s, camera_hz=camera_hz, textured=True, seed=i)
        write_synthetic_episode(directory / f"episode_{i:03d}.mcap", spec, index=i)


def _run(recordings: Path, out: Path, fps: int) -> dict[str, Any]:
    summary = export_lerobot([recordings], out, repo_id=f"bench/{out.name}", fps=fps)
    return {
        "frames": summary.frames,
        "seconds": summary.seconds,
        "recorded_seconds": summary.recorded_seconds,
        "x_realtime": summary.recorded_seconds / summary.seconds,
        "frames_per_s": summary.frames / summary.seconds,
        "size_bytes": summary.size_bytes,
    }


def bench_export(episodes: int = 3, duration_s: float = 20.0, fps: int = 30, workdir: Path | None = None) -> dict[str, Any]:
    """Export synthetic recordings state-only and with one 320x240 camera; returns the figures.

    Keys: state_only_x_realtime, with_video_x_realtime (the headline numbers), the same
    as frames per second, frames, seconds, dataset sizes, the set-up, and import_s.
    `workdir` keeps the recordings and datasets there (default: a temporary directory, removed).
    """
    t = time.perf_counter()
    require_lerobot()
    import_s = time.perf_counter() - t
    with tempfile.TemporaryDirectory(prefix="democollect-bench-export-") as tmp:
        base = Path(workdir) if workdir is not None else Path(tmp)
        _record(base / "state_only", episodes, duration_s, camera_hz=0.0)
        _record(base / "with_video", episodes, duration_s, camera_hz=15.0)
        state = _run(base / "state_only", base / "dataset_state_only", fps)
        video = _run(base / "with_video", base / "dataset_with_video", fps)
    return {
        "state_only_x_realtime": state["x_realtime"],
        "with_video_x_realtime": video["x_realtime"],
        "state_only_frames_per_s": state["frames_per_s"],
        "with_video_frames_per_s": video["frames_per_s"],
        "state_only": state,
        "with_video": video,
        "episodes": episodes,
        "episode_s": duration_s,
        "fps": fps,
        "streams": "state/commands/goals 90 Hz, objects 30 Hz; video: 1 camera 320x240 JPEG at 15 Hz",
        "video_codec": DEFAULT_VIDEO_CODEC,
        "import_s": import_s,
    }
