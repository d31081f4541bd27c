"""The core's command seam: what turns headset goals into the robot's command.

Live and sim runs use `safety.filter.SafetyFilter` (jump check, speed limits, walls,
deadman). A replay uses the commands a recording already holds (replay/recorded_commands.py):
they were filtered when recorded, and re-filtering them on another clock would change them.
"""

from __future__ import annotations

from typing import Protocol

from democollect.geometry import Pose
from democollect.safety.filter import FilterState, SafetyDecision


class CommandSource(Protocol):
    """Goals in, the command in force out; `SafetyFilter` is the live one."""

    @property
    def command(self) -> tuple[Pose, float] | None:
        """The end-effector pose and gripper width to command now (None: nothing to command yet)."""

    @property
    def state(self) -> FilterState:
        """Recorded with each command."""

    def reset(self, pose: Pose, gripper_width: float, now_s: float) -> SafetyDecision | None:
        """The robot stands at `pose`: make it the command."""

    def on_goal(self, goal: Pose, gripper_width: float, now_s: float, seq: int) -> SafetyDecision:
        """A headset goal arrived."""

    def tick(self, now_s: float) -> SafetyDecision | None:
        """The control tick (deadman, rate-limited approach)."""

    def set_paused(self, paused: bool, now_s: float) -> SafetyDecision | None:
        """Control paused or resumed."""
