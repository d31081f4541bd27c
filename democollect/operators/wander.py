"""A wandering operator: smooth figure-of-eight motion inside the workspace.

For benchmarks and link tests, where what matters is a steady stream of plausible goals,
not a task. It starts from wherever the hand is and blends into the figure, so its first
goals are always near the hand.
"""

from __future__ import annotations

import numpy as np

from democollect.geometry import Pose, quat_from_euler
from democollect.recipes import Recipe


class WanderOperator:
    """Goals on a Lissajous curve at a gentle speed (about 0.1-0.2 m/s)."""

    def __init__(self, recipe: Recipe, seed: int = 0) -> None:
        box = recipe.workspace.box
        lo = np.array(box.min if box else [0.35, -0.25, 0.0])
        hi = np.array(box.max if box else [0.85, 0.25, 0.9])
        self.centre = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0.25])
        self.amplitude = np.array([0.1, 0.12, 0.06])
        self.orientation = quat_from_euler(np.pi, 0.0, 0.0)  # gripper pointing down
        self.reset(seed)

    def reset(self, seed: int | None = None) -> None:
        """Start over (a new phase per seed)."""
        rng = np.random.default_rng(seed)
        self.phase = float(rng.uniform(0, 2 * np.pi))
        self.start: Pose | None = None

    def act(self, obs):  # noqa: ANN001 - OperatorObservation; imported lazily to avoid a cycle
        """The next goal: blend from the hand's first pose into the figure over 2 s."""
        from democollect.operators.base import OperatorAction

        if self.start is None:
            self.start = obs.ee_pose
        w = 0.6
        t = obs.t
        p = self.centre + self.amplitude * np.array(
            [np.sin(w * t + self.phase), np.sin(2 * w * t + self.phase), np.sin(0.5 * w * t)]
        )
        figure = Pose(p, self.orientation)
        blend = min(1.0, t / 2.0)
        goal = self.start.interpolate(figure, blend * blend * (3 - 2 * blend))
        width = 0.04 + 0.03 * np.sin(0.8 * t)
        return OperatorAction(goal=goal, gripper_width=float(width), done=False)
