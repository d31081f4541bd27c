"""Recorded episodes (MCAP or LeRobot) into the sim: replay, its figures, its video.

`replay_mcap(path)` and `replay_dataset(dir, episode)` build the episode's scene from its
recipe, start the arm and objects where the recording started (a sim recording: from the
sim's own snapshot, then exactly the recorded physics steps), re-issue the recorded
commands at their recorded times and report success by the recipe, object final errors
and end-effector tracking error (docs/replay.md). `replay_many` / `replay_dataset_all`
give the figures over many episodes.
"""

from democollect.replay.api import replay_dataset, replay_dataset_all, replay_many, replay_mcap, summarize
from democollect.replay.plan import Command, ReplayError, ReplayPlan
from democollect.replay.runner import ReplayResult, run_plan

__all__ = [
    "Command",
    "ReplayError",
    "ReplayPlan",
    "ReplayResult",
    "replay_dataset",
    "replay_dataset_all",
    "replay_many",
    "replay_mcap",
    "run_plan",
    "summarize",
]
