"""An Intel RealSense camera's colour stream through pyrealsense2 (imported when connecting).

The intrinsics are the device's own (factory calibration of the colour stream); frames
are stamped on the station clock when they arrive, and the device's timestamp is kept
for reference.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from democollect.geometry import Pose
from democollect.vision.cameras.base import CameraError, Frame, Mount
from democollect.vision.cameras.reader import LatestFrameReader

INSTALL_HINT = "pyrealsense2 is not installed: `pip install pyrealsense2` (Intel's wheels; Linux x86_64 and Windows)"


@dataclass
class RealSenseCameraConfig:
    """A RealSense colour stream: the device's serial number (None: the only one plugged in)."""

    name: str
    serial_number: str | None = None
    width: int = 640
    height: int = 480
    fps: int = 30
    mount: Mount = field(default_factory=lambda: Mount(Pose()))


def _import_rs() -> Any:
    try:
        import pyrealsense2 as rs  # noqa: PLC0415 - optional, hardware only
    except ImportError:
        raise CameraError(INSTALL_HINT) from None
    return rs


class RealSenseCamera:
    """Implements Camera with a pyrealsense2 pipeline."""

    def __init__(self, config: RealSenseCameraConfig) -> None:
        self.config = config
        self.name = config.name
        self._rs: Any = None
        self._pipeline: Any = None
        self._k: np.ndarray | None = None
        self._dist = np.zeros(5)
        self._reader: LatestFrameReader | None = None
        self.device_timestamp_ms: float | None = None

    @property
    def is_connected(self) -> bool:
        """True between connect and disconnect."""
        return self._pipeline is not None

    def connect(self) -> None:
        """Start the colour stream and read the device's intrinsics."""
        rs = self._rs = _import_rs()
        serials = [d.get_info(rs.camera_info.serial_number) for d in rs.context().query_devices()]
        if not serials:
            raise CameraError(f"camera {self.name!r}: no RealSense device is connected")
        if self.config.serial_number is None and len(serials) > 1:
            raise CameraError(f"camera {self.name!r}: several RealSense devices {serials}; give serial_number")
        if self.config.serial_number is not None and self.config.serial_number not in serials:
            raise CameraError(f"camera {self.name!r}: no RealSense {self.config.serial_number!r} (found {serials})")
        cfg = rs.config()
        cfg.enable_device(self.config.serial_number or serials[0])
        cfg.enable_stream(rs.stream.color, self.config.width, self.config.height, rs.format.rgb8, self.config.fps)
        pipeline = rs.pipeline()
        try:
            profile = pipeline.start(cfg)
        except RuntimeError as err:  # pyrealsense2 raises RuntimeError for unsupported modes, busy devices
            raise CameraError(f"camera {self.name!r}: RealSense would not start: {err}") from None
        intr = profile.get_stream(rs.stream.color).as_video_stream_profile().get_intrinsics()
        # RealSense's principal point is in OpenCV's convention already (pixel centres at integers)
        self._k = np.array([[intr.fx, 0.0, intr.ppx], [0.0, intr.fy, intr.ppy], [0.0, 0.0, 1.0]])
        coeffs = list(intr.coeffs)[:5]
        self._dist = np.asarray(coeffs + [0.0] * (5 - len(coeffs)), dtype=float)
        self._pipeline = pipeline

    def read(self, timeout_ms: int = 1000) -> Frame:
        """The next colour frame (blocking)."""
        if self._pipeline is None:
            raise CameraError(f"camera {self.name!r} is not connected")
        try:
            frames = self._pipeline.wait_for_frames(int(timeout_ms))
        except RuntimeError as err:  # "Frame didn't arrive within N"
            raise CameraError(f"camera {self.name!r}: {err}") from None
        t_ns = time.monotonic_ns()
        color = frames.get_color_frame()
        if not color:
            raise CameraError(f"camera {self.name!r}: a frame set without colour")
        image = np.asanyarray(color.get_data()).copy()
        if image.shape != (self.config.height, self.config.width, 3):
            raise CameraError(f"camera {self.name!r}: frame of shape {image.shape}, expected {self.config.height}x{self.config.width}x3")
        self.device_timestamp_ms = float(color.get_timestamp())
        return Frame(self.name, image, t_ns, self._k, self._dist, self.config.mount)

    def async_read(self, timeout_ms: float = 200.0) -> Frame:
        """The newest frame from a background reader (started on first use)."""
        if self._reader is None:
            self._reader = LatestFrameReader(self.name, self.read)
        return self._reader.latest(timeout_ms / 1000.0)

    def disconnect(self) -> None:
        """Stop the reader and the pipeline."""
        if self._reader is not None:  # first: it may be inside wait_for_frames
            self._reader.stop()
            self._reader = None
        pipeline, self._pipeline = self._pipeline, None
        if pipeline is not None:
            pipeline.stop()
