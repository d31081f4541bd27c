"""The replay entry points the CLI calls: one MCAP file, one dataset episode, many of either."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from democollect.replay.mcap_plan import plan_from_mcap
from democollect.replay.plan import ReplayError
from democollect.replay.runner import DEFAULT_VIDEO_FPS, run_plan


def replay_mcap(
    path: str | Path,
    speed: float = 1.0,
    video: str | Path | None = None,
    *,
    timing: str = "auto",
    camera: str | None = None,
    video_fps: float = DEFAULT_VIDEO_FPS,
    overlay: bool = False,
    progress: Any = None,
) -> dict[str, Any]:
    """Replay a recorded episode (MCAP) in the sim; returns the figures (see docs/replay.md).

    speed: wall-clock pacing (1.0 real time, 0 as fast as possible); results do not depend on it.
    video: write the replay, seen from `camera` (default: the recipe's first, else a default view), to this MP4.
    timing: "auto", "steps", "ticks" or "log" (replay/mcap_plan.py; "auto" takes "steps", the exact
    replay, when the recording has a sim snapshot). Raises ReplayError.
    """
    plan = plan_from_mcap(path, timing=timing)
    return run_plan(plan, speed=speed, video=video, camera=camera, video_fps=video_fps, overlay=overlay,
                    progress=progress).to_dict()


def replay_dataset(
    dataset_dir: str | Path,
    episode: int,
    speed: float = 1.0,
    video: str | Path | None = None,
    *,
    recipe: Any = None,
    camera: str | None = None,
    video_fps: float = DEFAULT_VIDEO_FPS,
    max_seed: int | None = None,
    overlay: bool = False,
    progress: Any = None,
) -> dict[str, Any]:
    """Replay episode `episode` of an exported LeRobot dataset, re-issuing its `action` at the dataset's fps.

    recipe: a Recipe, recipe name or path, when the dataset's task sentence matches no recipe in recipes/.
    max_seed: how far to search for the layout seed when the dataset does not store target poses.
    Raises ReplayError.
    """
    from democollect.replay.dataset import plan_from_dataset

    plan = plan_from_dataset(dataset_dir, episode, recipe=recipe, max_seed=max_seed)
    return run_plan(plan, speed=speed, video=video, camera=camera, video_fps=video_fps, overlay=overlay,
                    progress=progress).to_dict()


def _mcap_files(paths: list[str | Path] | str | Path) -> list[Path]:
    if isinstance(paths, (str, Path)):
        paths = [paths]
    out: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            out.extend(sorted(f for f in p.rglob("*.mcap") if f.is_file()))
        elif p.is_file():
            out.append(p)
        else:
            raise ReplayError(f"{p}: no such file or directory")
    return out


def summarize(results: list[dict[str, Any]], errors: list[dict[str, str]], ee_limit_mm: float = 5.0) -> dict[str, Any]:
    """Figures over many replays: agreement with the recording, success rate, ee tracking."""
    n = len(results)
    agree = sum(1 for r in results if r["recorded_success"] is not None and r["success"] == r["recorded_success"])
    rms = np.array([r["ee_rms_mm"] for r in results], dtype=float)
    return {
        "episodes": n,
        "errors": len(errors),
        "success": sum(1 for r in results if r["success"]),
        "success_rate": sum(1 for r in results if r["success"]) / n if n else 0.0,
        "recorded_success": sum(1 for r in results if r["recorded_success"]),
        "agree": agree,
        "agree_rate": agree / n if n else 0.0,
        "ee_rms_mm_mean": float(rms.mean()) if n else None,
        "ee_rms_mm_max": float(rms.max()) if n else None,
        "ee_max_mm_max": float(max(r["ee_max_mm"] for r in results)) if n else None,
        "ee_rms_within_limit": int((rms <= ee_limit_mm).sum()),
        "ee_limit_mm": ee_limit_mm,
        "results": results,
        "error_details": errors,
    }


def replay_many(paths: list[str | Path] | str | Path, *, timing: str = "auto") -> dict[str, Any]:
    """Replay every MCAP file named (directories searched recursively), as fast as possible.

    Returns `summarize`'s figures: `agree_rate` (success == recorded_success), `success_rate`,
    `ee_rms_mm_mean` / `_max`, per-episode `results`, and the files that could not be replayed.
    """
    results: list[dict[str, Any]] = []
    errors: list[dict[str, str]] = []
    for f in _mcap_files(paths):
        try:
            results.append(replay_mcap(f, speed=0.0, timing=timing))
        except ReplayError as e:
            errors.append({"path": str(f), "error": str(e)})
    return summarize(results, errors)


def replay_dataset_all(dataset_dir: str | Path, *, recipe: Any = None, max_seed: int | None = None) -> dict[str, Any]:
    """Replay every episode of a LeRobot dataset, as fast as possible; `summarize`'s figures."""
    from democollect.replay.dataset import dataset_episodes

    results: list[dict[str, Any]] = []
    errors: list[dict[str, str]] = []
    for index in dataset_episodes(dataset_dir):
        try:
            results.append(replay_dataset(dataset_dir, index, speed=0.0, recipe=recipe, max_seed=max_seed))
        except ReplayError as e:
            errors.append({"path": f"{dataset_dir}#{index}", "error": str(e)})
    return summarize(results, errors)
