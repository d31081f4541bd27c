"""Cutting the operator's pauses out of an episode (`democollect export --trim-idle`).

A person (or the scripted operator) pauses: waits for the arm to arrive, reacts, looks.
In those frames nothing moves and the action is "stay where you are". A policy that
reads only the present state (ACT, diffusion) cannot tell the first frame of a pause
from the last, so at that state it learns to stay - and, run closed loop, it stays
there for good (measured here: ACT hovering with the block over the target). Dropping
such no-op frames is the usual remedy (OpenVLA filtered the no-op actions out of its
LIBERO demos the same way).

A frame is still when, from it to the next frame, the hand moved less than STILL_SPEED,
turned less than STILL_TURN, the gripper opened or closed less than STILL_WIDTH_SPEED,
the goal (the action) did the same, and a five-finger hand's bends changed less than
STILL_BEND_SPEED. Each run of still frames is cut to its first `keep` frames, so the
dataset still shows that the hand stopped; `keep` must stay below a policy's
n_action_steps, or the pause is long enough to be a fixed point again.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from democollect.export.episode_frames import EpisodeFrames
from democollect.geometry import quat_angles

STILL_SPEED = 0.04  # m/s: a hand's tremor alone moves it ~0.03 m/s (the scripted operator's: 1-3 mm at 0.2-1.5 Hz)
STILL_TURN = 0.1  # rad/s
STILL_WIDTH_SPEED = 0.005  # m/s of gripper width
STILL_BEND_SPEED = 0.05  # /s of a five-finger hand's finger bend (0 open .. 1 closed)
DEFAULT_KEEP = 2  # frames of each pause kept


@dataclass(frozen=True)
class IdleCut:
    """`count` still grid frames left out after dataset frame `after` of the trimmed episode."""

    after: int
    count: int


def still_frames(state: np.ndarray, action: np.ndarray, fps: int) -> np.ndarray:
    """(n,) True where nothing moves from this frame to the next (the last frame: as the one before).

    state and action rows start [x, y, z, qx, qy, qz, qw, gripper width] (the export's layout);
    the action's further columns, if any, are a five-finger hand's bends.
    """
    n = state.shape[0]
    if n < 2:
        return np.zeros(n, dtype=bool)
    dt = 1.0 / fps
    still = np.ones(n - 1, dtype=bool)
    for rows in (state, action):
        still &= np.linalg.norm(np.diff(rows[:, :3], axis=0), axis=1) < STILL_SPEED * dt
        still &= quat_angles(rows[:-1, 3:7], rows[1:, 3:7]) < STILL_TURN * dt
        still &= np.abs(np.diff(rows[:, 7])) < STILL_WIDTH_SPEED * dt
    if action.shape[1] > 8:
        still &= (np.abs(np.diff(action[:, 8:], axis=0)) < STILL_BEND_SPEED * dt).all(axis=1)
    return np.append(still, still[-1])


def kept_rows(still: np.ndarray, keep: int = DEFAULT_KEEP) -> tuple[np.ndarray, list[IdleCut]]:
    """Indices of the frames kept when each run of still frames is cut to its first `keep`, and the cuts."""
    if keep < 1:
        raise ValueError(f"keep must be >= 1 (frame 0 stays), got {keep}")
    rows: list[int] = []
    cuts: list[IdleCut] = []
    run = 0
    for k, is_still in enumerate(still):
        run = run + 1 if is_still else 0
        if run > keep:
            if cuts and cuts[-1].after == len(rows) - 1:
                cuts[-1] = IdleCut(cuts[-1].after, cuts[-1].count + 1)
            else:
                cuts.append(IdleCut(len(rows) - 1, 1))
            continue
        rows.append(k)
    return np.asarray(rows, dtype=np.int64), cuts


def trim_idle(frames: EpisodeFrames, fps: int, keep: int = DEFAULT_KEEP) -> tuple[EpisodeFrames, list[IdleCut]]:
    """The episode without its pauses (each cut to `keep` frames) and where frames were left out.

    Frame 0 is always kept, so the episode's start (and its time) is unchanged.
    """
    rows, cuts = kept_rows(still_frames(frames.state, frames.action, fps), keep)
    return frames.take(rows), cuts
