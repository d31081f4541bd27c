"""An object tracker that reads the simulator's ground truth (the sim stand-in for AprilTags)."""

from __future__ import annotations

from typing import Protocol

import numpy as np

from democollect.geometry import Pose
from democollect.vision.base import ObjectState


class GroundTruthSource(Protocol):
    """What the tracker needs from a sim (the sim Workcell has these)."""

    def object_poses(self) -> dict[str, Pose]: ...

    def object_velocities(self) -> dict[str, tuple[np.ndarray, np.ndarray]]: ...

    def target_poses(self) -> dict[str, Pose]: ...


class SimObjectTracker:
    """Every recipe object, every update, exactly where the simulator has it (implements ObjectTracker).

    With `include_targets` the targets are reported too (at rest), as the headset shows
    them as objects.
    """

    def __init__(self, source: GroundTruthSource, include_targets: bool = False) -> None:
        self.source = source
        self.include_targets = include_targets

    def update(self, now_s: float) -> list[ObjectState]:
        """States of all objects (and targets, if asked) now; `now_s` is not needed by ground truth."""
        poses = self.source.object_poses()
        velocities = self.source.object_velocities()
        states = [
            ObjectState(key, pose, velocities[key][0].copy(), velocities[key][1].copy()) for key, pose in poses.items()
        ]
        if self.include_targets:
            states += [ObjectState(key, pose) for key, pose in self.source.target_poses().items()]
        return states
