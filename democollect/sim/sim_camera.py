"""A sim camera behind the same `Camera` protocol as the OpenCV and RealSense cameras.

`SimCamera.read()` renders the workcell it is given as it stands now and returns a
`Frame` with the image, a capture time, the intrinsics the image matches, no distortion
and the camera's mount (the world, or the end effector for a wrist camera), so the code
that searches frames for tags and encodes them for the recording
(`vision.detections.frame_detections`, `encode_jpeg`) takes sim and real frames alike.
The render process (sim/camera_process.py) reads its replica of the scene through
SimCameras; in a test or a script one can read the live workcell directly.
"""

from __future__ import annotations

import time
from typing import Callable

import numpy as np

from democollect.recipes import CameraSpec
from democollect.vision.camera_model import camera_pose, intrinsics
from democollect.vision.cameras.base import CameraError, Frame, Mount
from democollect.vision.cameras.reader import LatestFrameReader


class SimCamera:
    """Implements Camera by rendering a Workcell (pybullet's TinyRenderer) from a recipe camera."""

    def __init__(self, spec: CameraSpec, cell, clock_ns: Callable[[], int] = time.monotonic_ns) -> None:  # noqa: ANN001
        """`cell`: the Workcell to render; `clock_ns`: the capture time a frame is stamped with (the scene's
        time on the station clock: the render process stamps the snapshot's)."""
        self.spec = spec
        self.name = spec.name
        self._cell = cell
        self._clock_ns = clock_ns
        self._k = intrinsics(spec)
        self._mount = Mount(camera_pose(spec), "ee" if spec.mount == "ee" else None)
        self._connected = False
        self._reader: LatestFrameReader | None = None
        self.frames_read = 0

    @property
    def is_connected(self) -> bool:
        """True between connect and disconnect."""
        return self._connected

    def connect(self) -> None:
        """Render once (warms the renderer's caches, shows that the camera can render)."""
        try:
            self._cell.render(self.spec)
        except Exception as err:  # noqa: BLE001 - a pybullet failure, a bad mount: the camera cannot be used
            raise CameraError(f"camera {self.name!r}: the sim cannot render it: {err}") from None
        self._connected = True

    def read(self) -> Frame:
        """The scene as the camera sees it now (blocking: one render, about 50 ms at 320x240)."""
        if not self._connected:
            raise CameraError(f"camera {self.name!r} is not connected")
        t_ns = self._clock_ns()
        image = self._cell.render(self.spec)
        self.frames_read += 1
        return Frame(self.name, image, t_ns, self._k, np.zeros(5), self._mount)

    def async_read(self, timeout_ms: float = 200.0) -> Frame:
        """The newest frame of a background reader (started on first use). The reader renders from its own
        thread: use it only on a workcell nothing else steps meanwhile (pybullet is not thread safe)."""
        if self._reader is None:
            self._reader = LatestFrameReader(self.name, self.read)
        return self._reader.latest(timeout_ms / 1000.0)

    def disconnect(self) -> None:
        """Stop the reader (the workcell stays its owner's)."""
        if self._reader is not None:
            self._reader.stop()
            self._reader = None
        self._connected = False
