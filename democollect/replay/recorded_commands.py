"""A recording's commands as the station core's command source.

The core asks its command source for the command in force; this one answers with the
latest recorded command whose physics step the sim has reached. The core applies it
between physics steps, so each command acts from exactly the step it did when recorded.
There is no headset in a replay: a goal arriving here is a programming error.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from democollect.geometry import Pose
from democollect.safety.filter import FilterState, SafetyDecision


class RecordedCommands:
    """Commands keyed by physics step; `current_step()` says where the sim is."""

    def __init__(self, steps: Sequence[int], commands: Sequence[tuple[Pose, float]], current_step: Callable[[], int]) -> None:
        if len(steps) != len(commands):
            raise ValueError("one step per command")
        if any(b < a for a, b in zip(steps, steps[1:])):
            raise ValueError("recorded command steps must not go back")
        self._steps = list(steps)
        self._commands = list(commands)
        self._current_step = current_step
        self._next = 0  # the first command not yet in force
        self.issued = 0  # commands that came into force (each counted once, superseded ones too)

    @property
    def command(self) -> tuple[Pose, float] | None:
        """The latest command due at the sim's step; None before the first."""
        k = self._current_step()
        while self._next < len(self._steps) and self._steps[self._next] <= k:
            self._next += 1
            self.issued += 1
        return self._commands[self._next - 1] if self._next else None

    @property
    def state(self) -> FilterState:
        """Recorded commands were given while engaged."""
        return FilterState.ENGAGED

    def reset(self, pose: Pose, gripper_width: float, now_s: float) -> SafetyDecision | None:
        """The recording decides the commands: nothing to reset."""
        return None

    def on_goal(self, goal: Pose, gripper_width: float, now_s: float, seq: int) -> SafetyDecision:
        """A replay has no headset."""
        raise RuntimeError("a replay takes no headset goals")

    def tick(self, now_s: float) -> SafetyDecision | None:
        """No deadman: the recording's commands are the operator's."""
        return None

    def set_paused(self, paused: bool, now_s: float) -> SafetyDecision | None:
        """Pauses are in the recording already."""
        return None
