"""The small protocols every robot backend implements.

They mirror the four commands of the reference system (FrankaPy's go-to-pose,
go-to-gripper, get-pose, get-gripper-width) plus joint state. Nothing above robots/
knows which backend it drives: it holds a `RobotBackend` and calls these.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np

from democollect.geometry import Pose


@runtime_checkable
class Arm(Protocol):
    """An arm that tracks a goal end-effector pose in the world frame.

    Its joints are the backend's: `joint_names` (the order of every joint vector) and
    `joint_limits`, (n, 2) lower and upper positions (rad). Nothing assumes a count.
    """

    joint_names: tuple[str, ...]
    joint_limits: np.ndarray

    def go_to_pose(self, pose: Pose) -> None:
        """Set the goal end-effector pose; returns at once, the arm tracks it."""

    def get_pose(self) -> Pose:
        """Current end-effector pose."""

    def get_joint_positions(self) -> np.ndarray:
        """Joint positions (rad), shape (len(joint_names),)."""

    def get_joint_velocities(self) -> np.ndarray:
        """Joint velocities (rad/s), shape (len(joint_names),)."""

    def hold(self) -> None:
        """Stop and hold the current pose (the goal becomes where the arm is)."""


@runtime_checkable
class Gripper(Protocol):
    """A parallel gripper."""

    max_width: float

    def goto_gripper(self, width: float) -> None:
        """Set the goal opening width (m); values beyond the range are clipped."""

    def get_gripper_width(self) -> float:
        """Current opening width (m)."""


@runtime_checkable
class Hand(Protocol):
    """A five-finger hand driven by finger bends in 0 (open) .. 1 (closed)."""

    def set_finger_bends(self, bends: np.ndarray) -> None:
        """Goal bends, shape (5,): thumb, index, middle, ring, little."""

    def get_finger_bends(self) -> np.ndarray:
        """Current bends, shape (5,)."""


@runtime_checkable
class RobotBackend(Protocol):
    """An arm with a gripper, plus the clock hook a simulator needs."""

    name: str
    arm: Arm
    gripper: Gripper

    def advance(self, dt: float) -> None:
        """Let `dt` seconds of robot time pass: a simulator steps physics, hardware does nothing."""

    def close(self) -> None:
        """Release the backend (disconnect, stop controllers)."""
