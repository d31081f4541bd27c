"""What a camera delivers and the protocol every kind implements.

A `Frame` carries the image, when it was captured (station clock, ns), the intrinsics
that describe it (OpenCV convention: pixel centres at integer coordinates) and where the
camera was: a world pose, or a pose on a robot link (a wrist camera), which the caller
composes with the link's pose at `t_ns`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from democollect.errors import DemocollectError
from democollect.geometry import Pose


class CameraError(DemocollectError, RuntimeError):
    """A camera cannot be opened or read (missing driver, unplugged, no frame in time)."""


@dataclass(frozen=True)
class Mount:
    """Where a camera is: `pose` in the world, or on robot link `link` when it is set."""

    pose: Pose
    link: str | None = None


@dataclass(frozen=True)
class Frame:
    """One image of one camera."""

    camera: str
    image: np.ndarray  # HxWx3 uint8 RGB
    t_ns: int  # capture time, station clock (time.monotonic_ns)
    camera_matrix: np.ndarray  # 3x3 K
    dist_coeffs: np.ndarray  # OpenCV's (k1, k2, p1, p2, k3)
    mount: Mount


class LinkPoses(Protocol):
    """Where the robot's links were: a wrist camera's frames are placed with it."""

    def link_pose(self, link: str, t_ns: int) -> Pose | None:
        """World pose of `link` at time `t_ns` (station clock), None when not known."""


def frame_camera_pose(frame: Frame, links: LinkPoses | None) -> Pose | None:
    """World pose of the camera when `frame` was captured: its static mount, or its mount on a robot link
    composed with that link's pose at the capture time (None when the link's pose is not known)."""
    if frame.mount.link is None:
        return frame.mount.pose
    link = links.link_pose(frame.mount.link, frame.t_ns) if links is not None else None
    return None if link is None else link.compose(frame.mount.pose)


class Camera(Protocol):
    """A connected camera: `read` blocks for the next frame, `async_read` returns the newest one."""

    name: str

    def connect(self) -> None:
        """Open the device (raises CameraError)."""

    def read(self) -> Frame:
        """The next frame, captured after the call."""

    def async_read(self, timeout_ms: float = 200.0) -> Frame:
        """The newest frame of the background reader, waiting up to `timeout_ms` for a fresh one."""

    def disconnect(self) -> None:
        """Release the device (safe to call twice)."""
