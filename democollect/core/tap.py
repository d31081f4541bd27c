"""The station core's recording tap: the events a recording is made of, as the core emits them.

The core never writes files. While an episode is recorded, the session attaches a
`RecordingTap` (the MCAP one is `episodes.mcap_tap.McapTap`) and the core calls it with
each event at the moment it happens, stamped by the core's clock. Nothing is built for a
tap when none is attached, so a loop that does not record pays nothing.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from democollect.geometry import Pose
from democollect.link.messages import HeadsetFrame
from democollect.safety.filter import SafetyDecision
from democollect.vision.base import ObjectState


@dataclass(frozen=True)
class RobotSample:
    """The robot as measured at one control tick."""

    ee_pose: Pose
    gripper_width: float
    joint_positions: np.ndarray
    joint_velocities: np.ndarray
    sim_step: int | None = None  # the sim backend's physics step count (None: hardware)


@dataclass(frozen=True)
class RecordingStart:
    """Where the station stands as a recording begins."""

    link_state: str
    peer: str | None
    link_counters: dict
    objects: list[ObjectState]
    sim_snapshot: bytes | None = None  # the sim's whole state (None: hardware)
    sim_step: int | None = None


class RecordingTap(Protocol):
    """Receives the core's events while a recording is attached; must not block."""

    def started(self, start: RecordingStart, t_ns: int) -> None:
        """The recording begins."""

    def goal(self, frame: HeadsetFrame, t_ns: int) -> None:
        """A valid headset goal arrived (before safety)."""

    def decision(self, decision: SafetyDecision, t_ns: int) -> None:
        """The safety filter decided."""

    def command(self, goal_seq: int, pose: Pose, width: float, safety_state: str, sim_step: int | None, t_ns: int) -> None:
        """A new command went to the arm and gripper (it takes effect from `sim_step` on)."""

    def hand_command(self, goal_seq: int, bends: np.ndarray, t_ns: int) -> None:
        """Finger bends (thumb .. little, 0 open .. 1 closed) went to the five-finger hand."""

    def tick(self, now: float, t_ns: int, robot: RobotSample, objects: list[ObjectState], link_counters: dict) -> None:
        """A control tick: the robot and the objects as sampled."""

    def detections(self, detections: list, t_ns: int) -> None:
        """Tag detections (vision.detections.ObjectDetection) the tracker folded in at this tick."""

    def link_event(self, event: str, peer: str | None, detail: str, t_ns: int) -> None:
        """The link changed (connected, lost, resumed, session_changed)."""

    def episode_event(self, event: str, index: int, t_ns: int) -> None:
        """Pause or resume inside the episode."""
