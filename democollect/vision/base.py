"""What an object tracker reports, whatever its source (sim state or AprilTags)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from democollect.geometry import Pose


@dataclass(frozen=True)
class ObjectState:
    """One tracked object at one instant, in the world frame."""

    key: str
    pose: Pose
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    angular_velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    visible: bool = True


class ObjectTracker(Protocol):
    """Produces the current object states; objects not seen are absent or not visible."""

    def update(self, now_s: float) -> list[ObjectState]:
        """States of the objects known at `now_s` (seconds, station clock)."""


@dataclass(frozen=True)
class CameraFrame:
    """One JPEG frame of a named camera, stamped with the time of the scene it shows."""

    camera: str
    t_ns: int
    jpeg: bytes


class CameraSource(Protocol):
    """Cameras that deliver frames asynchronously, so capture never stalls the loop."""

    specs: dict

    def capture(self, t_ns: int, names: list[str]) -> bool:
        """Ask for a frame of each named camera now; False when skipped (still busy)."""

    def frames(self) -> list[CameraFrame]:
        """Frames finished since the last call."""

    def close(self) -> None:
        """Release the cameras."""
