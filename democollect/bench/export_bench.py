"""`democollect bench export`: how fast recordings become a LeRobot dataset, as multiples of real time.

Records its own synthetic episodes with the episode Recorder — realistic streams:
90 Hz headset goals, commands and robot state, 30 Hz object updates, and, for the video
case, a 320x240 camera at 15 Hz with textured JPEG frames — then times `export_lerobot`
end to end (reading the MCAP files, resampling, LeRobot's writer, video encoding,
finalize). x real time = seconds of demonstration exported / wall-clock seconds, the
best of `repeats` runs. Importing lerobot (torch) and the first, warm-up export are
one-off costs of the process and are timed separately.

The re-rendering export (`export --render`, the CLI's default for sim episodes) exports the
same recordings with the recipe's 320x240 camera rendered anew at every one of its 30 fps
frames, from the recorded joints and object poses, in render processes (one per core):
`render_x_realtime`. The recorded JPEGs are not read then.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Any

from democollect.export.lerobot_export import DEFAULT_VIDEO_CODEC, require_lerobot, export_lerobot
from democollect.export.render import RenderOptions
from democollect.export.render_pool import default_workers
from democollect.export.synthetic import SyntheticSpec, write_synthetic_episode


def _record(directory: Path, episodes: int, duration_s: float, camera_hz: float) -> None:
    for i in range(episodes):
        spec = SyntheticSpec(duration_s=duration_s, camera_hz=camera_hz, textured=True, seed=i)
        write_synthetic_episode(directory / f"episode_{i:03d}.mcap", spec, index=i)


def _render_ms_per_frame(recording: Path, fps: int, frames: int = 30) -> float:
    """Milliseconds one process takes to render one frame of the recipe's cameras (the re-render's own cost)."""
    import numpy as np

    from democollect.episodes.reader import read_episode
    from democollect.export.render import cameras_to_render
    from democollect.export.render_pool import RenderPool
    from democollect.export.scene_track import SceneTrack
    from democollect.recipes import recipe_from_yaml

    episode = read_episode(recording)
    recipe = recipe_from_yaml(episode.metadata["recipe"])
    start = min(t for t, _ in episode.topic("/robot/state"))
    scenes = SceneTrack(episode, recipe.robot.n_joints, recipe.object_keys).at(
        start + np.arange(frames + 1, dtype=np.int64) * round(1e9 / fps))
    cameras = cameras_to_render(recipe, RenderOptions()) or []
    with RenderPool(workers=0) as pool:
        images = pool.frames(recipe, cameras, scenes)
        next(images)  # builds the workcell
        t = time.perf_counter()
        for _ in images:
            pass
        return (time.perf_counter() - t) / frames * 1000


def _run(recordings: Path, out: Path, fps: int, repeats: int, render: RenderOptions | None = None) -> dict[str, Any]:
    """Export `repeats` times; the fastest run counts (the others met a busy machine)."""
    runs = []
    for i in range(repeats):
        target = out.with_name(f"{out.name}_{i}")
        runs.append(export_lerobot([recordings], target, repo_id=f"bench/{out.name}", fps=fps, render=render))
    best = min(runs, key=lambda s: s.seconds)
    return {
        "frames": best.frames,
        "seconds": best.seconds,
        "all_seconds": [s.seconds for s in runs],
        "recorded_seconds": best.recorded_seconds,
        "x_realtime": best.recorded_seconds / best.seconds,
        "frames_per_s": best.frames / best.seconds,
        "size_bytes": best.size_bytes,
    }


def bench_export(
    episodes: int = 3, duration_s: float = 20.0, fps: int = 30, repeats: int = 2, workdir: Path | None = None,
    render_workers: int | None = None,
) -> dict[str, Any]:
    """Export synthetic recordings state-only, with one 320x240 camera, and with it re-rendered; returns the figures.

    Keys: state_only_x_realtime, with_video_x_realtime, render_x_realtime (the headline
    numbers, best of `repeats` runs), the same as frames per second, per-case details
    (frames, seconds of each run, dataset size), the set-up, and the one-off import_s / warmup_s.
    `workdir` keeps the recordings and datasets there (default: a temporary directory, removed).
    `render_workers`: render processes of the re-rendering export (default one per core).
    """
    workers = default_workers() if render_workers is None else render_workers
    t = time.perf_counter()
    require_lerobot()
    import_s = time.perf_counter() - t
    with tempfile.TemporaryDirectory(prefix="democollect-bench-export-") as tmp:
        base = Path(workdir) if workdir is not None else Path(tmp)
        _record(base / "state_only", episodes, duration_s, camera_hz=0.0)
        _record(base / "with_video", episodes, duration_s, camera_hz=15.0)
        # First use of the parquet / video writers in the process: not part of the rate.
        _record(base / "warmup", 1, 1.0, camera_hz=15.0)
        t = time.perf_counter()
        export_lerobot([base / "warmup"], base / "dataset_warmup", repo_id="bench/warmup", fps=fps)
        warmup_s = time.perf_counter() - t
        state = _run(base / "state_only", base / "dataset_state_only", fps, repeats)
        video = _run(base / "with_video", base / "dataset_with_video", fps, repeats)
        rendered = _run(base / "with_video", base / "dataset_rendered", fps, repeats, RenderOptions(workers=workers))
        render_ms = _render_ms_per_frame(base / "with_video" / "episode_000.mcap", fps)
    return {
        "state_only_x_realtime": state["x_realtime"],
        "with_video_x_realtime": video["x_realtime"],
        "render_x_realtime": rendered["x_realtime"],
        "state_only_frames_per_s": state["frames_per_s"],
        "with_video_frames_per_s": video["frames_per_s"],
        "render_frames_per_s": rendered["frames_per_s"],
        "state_only": state,
        "with_video": video,
        "rendered": rendered,
        "render_workers": workers,
        # one process rendering alone, same run: the ceiling is render_workers * 1000 / (ms * fps) x real time
        "render_ms_per_frame": render_ms,
        "episodes": episodes,
        "episode_s": duration_s,
        "fps": fps,
        "streams": "state/commands/goals 90 Hz, objects 30 Hz; video: 1 camera 320x240 JPEG at 15 Hz; "
                   "rendered: that camera rendered at every frame",
        "video_codec": DEFAULT_VIDEO_CODEC,
        "repeats": repeats,
        "import_s": import_s,
        "warmup_s": warmup_s,
    }
