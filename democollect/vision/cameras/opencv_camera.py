"""A USB webcam (or a video file) through cv2.VideoCapture."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from democollect.geometry import Pose
from democollect.vision.cameras.base import CameraError, Frame, Mount
from democollect.vision.cameras.reader import LatestFrameReader


@dataclass
class OpenCVCameraConfig:
    """An OpenCV camera: a device index (/dev/videoN) or a path (a video file, a stream URL).

    `camera_matrix` / `dist_coeffs` come from a calibration; without them the intrinsics
    are the nominal pinhole of `fov_deg` (good enough to try, not to measure).
    """

    name: str
    index_or_path: int | str
    width: int | None = None
    height: int | None = None
    fps: float | None = None
    fov_deg: float = 60.0
    camera_matrix: list[list[float]] | None = None
    dist_coeffs: list[float] = field(default_factory=lambda: [0.0] * 5)
    mount: Mount = field(default_factory=lambda: Mount(Pose()))


class OpenCVCamera:
    """Implements Camera with cv2.VideoCapture."""

    def __init__(self, config: OpenCVCameraConfig) -> None:
        self.config = config
        self.name = config.name
        self._cap: cv2.VideoCapture | None = None
        self._reader: LatestFrameReader | None = None
        self._k: np.ndarray | None = None
        self.frames_read = 0

    @property
    def is_connected(self) -> bool:
        """True between connect and disconnect."""
        return self._cap is not None

    def connect(self) -> None:
        """Open the device or file, apply the asked size and rate, check one frame arrives."""
        src = self.config.index_or_path
        if isinstance(src, str) and not src.isdigit() and "://" not in src and not Path(src).exists():
            raise CameraError(f"camera {self.name!r}: no such video file or device {src!r}")
        cap = cv2.VideoCapture(int(src) if isinstance(src, str) and src.isdigit() else src)
        if not cap.isOpened():
            raise CameraError(f"camera {self.name!r}: OpenCV cannot open {src!r}")
        if self.config.width:
            cap.set(cv2.CAP_PROP_FRAME_WIDTH, self.config.width)
        if self.config.height:
            cap.set(cv2.CAP_PROP_FRAME_HEIGHT, self.config.height)
        if self.config.fps:
            cap.set(cv2.CAP_PROP_FPS, self.config.fps)
        w, h = int(cap.get(cv2.CAP_PROP_FRAME_WIDTH)), int(cap.get(cv2.CAP_PROP_FRAME_HEIGHT))
        if (self.config.width and w != self.config.width) or (self.config.height and h != self.config.height):
            cap.release()
            raise CameraError(f"camera {self.name!r}: asked for {self.config.width}x{self.config.height}, it gives {w}x{h}")
        self._cap = cap
        self._k = self._intrinsics(w, h)

    def _intrinsics(self, w: int, h: int) -> np.ndarray:
        if self.config.camera_matrix is not None:
            return np.asarray(self.config.camera_matrix, dtype=float)
        f = h / (2.0 * np.tan(np.radians(self.config.fov_deg) / 2.0))
        return np.array([[f, 0.0, (w - 1) / 2.0], [0.0, f, (h - 1) / 2.0], [0.0, 0.0, 1.0]])

    def read(self) -> Frame:
        """The next frame (blocking); CameraError at the end of a file or when the device fails."""
        if self._cap is None:
            raise CameraError(f"camera {self.name!r} is not connected")
        ok, bgr = self._cap.read()
        t_ns = time.monotonic_ns()
        if not ok or bgr is None:
            raise CameraError(f"camera {self.name!r}: no frame (end of the video, or the device stopped)")
        self.frames_read += 1
        return Frame(self.name, cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB), t_ns, self._k,
                     np.asarray(self.config.dist_coeffs, dtype=float), self.config.mount)

    def async_read(self, timeout_ms: float = 200.0) -> Frame:
        """The newest frame from a background reader (started on first use)."""
        if self._reader is None:
            self._reader = LatestFrameReader(self.name, self.read)
        return self._reader.latest(timeout_ms / 1000.0)

    def disconnect(self) -> None:
        """Stop the reader and release the capture."""
        if self._reader is not None:  # first: it may be inside cap.read()
            self._reader.stop()
            self._reader = None
        cap, self._cap = self._cap, None
        if cap is not None:
            cap.release()
