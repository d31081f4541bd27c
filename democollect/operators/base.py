"""What an operator (a person at the headset, or a script standing in for one) sees and does."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Protocol

from democollect.geometry import Pose


@dataclass
class OperatorObservation:
    """What the operator sees at one instant (world frame)."""

    t: float  # seconds since the episode started
    ee_pose: Pose  # current hand pose as seen by the operator
    gripper_width: float
    # every object AND target the operator can see, by key (targets are shown to the headset as objects too)
    objects: Mapping[str, Pose] = field(default_factory=dict)


@dataclass
class OperatorAction:
    """What the operator asks for: an absolute goal end-effector pose and gripper width."""

    goal: Pose  # absolute goal end-effector pose (world frame)
    gripper_width: float  # goal gripper width (m)
    done: bool = False  # the operator thinks it has finished the task (then it holds still)


class Operator(Protocol):
    """A (simulated) human driving the goal pose."""

    def reset(self, seed: int | None = None) -> None:
        """Start a new episode (a new seed gives a different person-day: speed, noise)."""

    def act(self, obs: OperatorObservation) -> OperatorAction:
        """The goal for this instant."""
