"""Sim episodes recorded for tests: `democollect sim --out`, the station core on the sim clock."""

from __future__ import annotations

import shutil
from pathlib import Path

from democollect.recipes import Recipe
from democollect.session import run_sim


def record_sim_episode(path: Path, recipe: Recipe, seed: int, time_limit_s: float | None = None) -> str:
    """Record one scripted episode of layout `seed` to `path`; its label (by the recipe's success)."""
    out = path.parent / f".{path.stem}.run"
    result = run_sim(recipe, "scripted", episodes=1, seed=seed, out_dir=out, time_limit_s=time_limit_s)
    (episode,) = result["results"]
    path.parent.mkdir(parents=True, exist_ok=True)
    shutil.move(episode["path"], path)
    shutil.rmtree(out, ignore_errors=True)
    return "success" if episode["success"] else "failure"
