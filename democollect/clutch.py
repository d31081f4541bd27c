"""The clutch: goals re-anchored on the held pose after an un-pause."""

from __future__ import annotations

from democollect.geometry import Pose, quat_conjugate, quat_multiply


class Clutch:
    """Re-anchors the operator's goals after an un-pause, as a clutch does.

    While paused the operator moves their hand freely; on un-pause the first goal is taken to
    mean "the hand where it is held", and later goals move the hand by as much as the
    controller moves from there. A reset releases the clutch (goals are absolute again).
    """

    def __init__(self) -> None:
        self._anchor: tuple[Pose, Pose] | None = None  # (held pose, goal) at engagement
        self._pending = False

    def engage_on_next_goal(self) -> None:
        """The next goal anchors the mapping."""
        self._pending = True

    def release(self) -> None:
        """Goals are absolute again."""
        self._anchor, self._pending = None, False

    def map(self, goal: Pose, held: Pose) -> Pose:
        """The goal the safety filter sees: controller motion since the anchor, applied to the held pose.

        Translation in world axes (moving the hand right moves the gripper right), rotation as
        a world-frame offset, so turning the wrist turns the gripper the same way.
        """
        if self._pending:
            self._anchor = (held, goal)
            self._pending = False
        if self._anchor is None:
            return goal
        h, g0 = self._anchor
        turn = quat_multiply(h.orientation, quat_conjugate(g0.orientation))
        return Pose(h.position + (goal.position - g0.position), quat_multiply(turn, goal.orientation))
