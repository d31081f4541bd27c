"""Run a policy in the sim, episode by episode, and count its successes (`democollect eval`).

Each episode is one `LeRobotEnv` episode (the export's features, the dataset's fps, the
safety filter between the policy and the robot, success once the robot has let go): the
seed gives the layout, the policy acts until success or the recipe's time limit.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Protocol

import numpy as np

from democollect.learning.env import LeRobotEnv
from democollect.recipes import Recipe

UNSEEN_START = 10_000  # first eval seed when the recorded seeds are unknown (recordings count from 0)


class Policy(Protocol):
    """What the eval needs of a policy: a fresh start per episode, then an action per frame."""

    def reset(self) -> None:
        """Forget the previous episode (action queues, history)."""

    def act(self, observation: dict[str, np.ndarray]) -> np.ndarray:
        """The action (the export's `action` vector) for this frame's observation."""


@dataclass(frozen=True)
class EpisodeOutcome:
    """One evaluated episode."""

    seed: int
    success: bool
    steps: int  # frames acted (at the env's fps)
    sim_s: float
    wall_hits: int  # goals the safety filter found against a wall
    goals_applied: int
    video: str | None = None


@dataclass
class EvalSummary:
    """What `democollect eval --json` prints."""

    task: str
    fps: int
    results: list[EpisodeOutcome] = field(default_factory=list)
    policy: str | None = None
    wall_s: float = 0.0

    @property
    def successes(self) -> int:
        """Episodes that succeeded."""
        return sum(r.success for r in self.results)

    def to_dict(self) -> dict:
        """success_rate, episodes, successes, mean_steps, wall_hits, results (per episode), ..."""
        n = len(self.results)
        return {
            "task": self.task,
            "policy": self.policy,
            "fps": self.fps,
            "episodes": n,
            "successes": self.successes,
            "success_rate": self.successes / n if n else 0.0,
            "mean_steps": float(np.mean([r.steps for r in self.results])) if n else 0.0,
            "wall_hits": sum(r.wall_hits for r in self.results),
            "seeds": [r.seed for r in self.results],
            "wall_s": round(self.wall_s, 3),
            "results": [asdict(r) for r in self.results],
        }


def eval_seeds(episodes: int, recorded: Iterable[int] = (), start: int | None = None) -> list[int]:
    """`episodes` layout seeds: from `start` on (as given), else past the recorded ones and none of them."""
    if episodes < 1:
        raise ValueError(f"episodes must be >= 1, got {episodes}")
    if start is not None:
        return list(range(int(start), int(start) + episodes))
    taken = set(int(s) for s in recorded)
    seed = max(taken) + 1 if taken else UNSEEN_START
    return list(range(seed, seed + episodes))


def evaluate(
    policy: Policy,
    recipe: Recipe,
    seeds: list[int],
    fps: int | None = None,
    video_dir: Path | None = None,
    record_dir: Path | None = None,
    on_episode: Callable[[EpisodeOutcome], None] | None = None,
    images: bool = False,
    time_limit_s: float | None = None,
) -> EvalSummary:
    """Run one episode per seed; `video_dir`: an MP4 per episode from the recipe's first camera."""
    import time

    started = time.perf_counter()
    env = LeRobotEnv(recipe, fps=fps, render_mode="rgb_array" if video_dir is not None else None,
                     record_dir=record_dir, images=images, time_limit_s=time_limit_s)
    summary = EvalSummary(recipe.name, env.fps)
    try:
        for seed in seeds:
            outcome = _episode(env, policy, seed, video_dir)
            summary.results.append(outcome)
            if on_episode is not None:
                on_episode(outcome)
    finally:
        env.close()
    summary.wall_s = time.perf_counter() - started
    return summary


def _episode(env: LeRobotEnv, policy: Policy, seed: int, video_dir: Path | None) -> EpisodeOutcome:
    policy.reset()
    obs, info = env.reset(seed=seed)
    writer = None
    if video_dir is not None:
        from democollect.video import Mp4Writer

        frame = env.render()
        writer = Mp4Writer(Path(video_dir) / f"{env.recipe.name}_seed{seed}.mp4", env.fps, frame.shape[1], frame.shape[0])
        writer.write(frame)
    steps, done = 0, False
    try:
        while not done:
            obs, _reward, terminated, truncated, info = env.step(policy.act(obs))
            steps += 1
            done = terminated or truncated
            if writer is not None:
                writer.write(env.render())
    except BaseException:
        if writer is not None:
            writer.abort()
        raise
    video = str(writer.close().path) if writer is not None else None
    return EpisodeOutcome(seed=seed, success=bool(info["is_success"]), steps=steps, sim_s=round(info["time"], 4),
                          wall_hits=int(info["wall_hits"]), goals_applied=int(info["goals_applied"]), video=video)
