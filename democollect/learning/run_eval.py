"""`democollect eval`: a `lerobot-train` checkpoint, run in the sim on unseen layouts."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from democollect.learning.checkpoint import check_features, load_checkpoint, recorded_seeds
from democollect.learning.env import LeRobotEnv
from democollect.learning.evaluate import EpisodeOutcome, eval_seeds, evaluate
from democollect.recipes import Recipe


def run_eval(
    recipe: Recipe,
    checkpoint: Path,
    episodes: int,
    seed: int | None = None,
    fps: int | None = None,
    images: bool = False,
    video_dir: Path | None = None,
    record_dir: Path | None = None,
    device: str = "cpu",
    time_limit_s: float | None = None,
    on_event: Callable[[str], None] | None = None,
) -> dict:
    """Load the checkpoint, check it against the env's features, run `episodes` episodes; the summary dict.

    Seeds: from `seed` on if given, else past every seed of the training dataset's
    episodes (meta/democollect.json), so no layout trained on is evaluated.
    """
    say = on_event or (lambda _line: None)
    loaded = load_checkpoint(checkpoint, device=device)
    probe = LeRobotEnv(recipe, fps=fps, images=images)
    try:
        shapes = {k: tuple(space.shape) for k, space in probe.observation_space.spaces.items()}
        check_features(loaded, shapes, tuple(probe.action_space.shape), probe.feature_names)
    finally:
        probe.close()
    trained = recorded_seeds(loaded)
    seeds = eval_seeds(episodes, trained, seed)
    say(f"policy {loaded.path} ({type(loaded.policy).__name__}); "
        f"{len(trained)} training seeds known; evaluating seeds {seeds[0]}..{seeds[-1]}")

    def on_episode(r: EpisodeOutcome) -> None:
        say(f"seed {r.seed:6d}  {'success' if r.success else 'failure'}  {r.steps:4d} steps  {r.wall_hits} wall hits")

    summary = evaluate(loaded, recipe, seeds, fps=fps, video_dir=video_dir, record_dir=record_dir,
                       on_episode=on_episode, images=images, time_limit_s=time_limit_s)
    summary.policy = str(loaded.path)
    out = summary.to_dict()
    out["training_seeds"] = len(trained)
    out["seen_seeds"] = sorted(set(seeds) & set(trained))
    return out
