"""A background thread that keeps the newest frame of a blocking `read`, for `async_read`."""

from __future__ import annotations

import threading
from typing import Callable

from democollect.vision.cameras.base import CameraError, Frame


class LatestFrameReader:
    """Calls `read` in a loop on a daemon thread; `latest` waits for a frame newer than the last taken."""

    def __init__(self, name: str, read: Callable[[], Frame]) -> None:
        self._read = read
        self._cond = threading.Condition()
        self._frame: Frame | None = None
        self._seq = 0
        self._taken = 0
        self._error: BaseException | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name=f"camera-{name}", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                frame = self._read()
            except BaseException as err:  # noqa: BLE001 - handed to the caller of latest()
                with self._cond:
                    self._error = err
                    self._cond.notify_all()
                return
            with self._cond:
                self._frame = frame
                self._seq += 1
                self._cond.notify_all()

    def latest(self, timeout_s: float) -> Frame:
        """A frame not returned before (the newest), or CameraError after `timeout_s`."""
        with self._cond:
            if not self._cond.wait_for(lambda: self._seq > self._taken or self._error is not None, timeout_s):
                raise CameraError(f"no new camera frame within {timeout_s * 1000:.0f} ms")
            if self._seq > self._taken:
                self._taken = self._seq
                return self._frame
            raise CameraError(f"the camera reader stopped: {self._error}") from self._error

    def stop(self) -> None:
        """Ask the thread to end and wait for it (a blocked read ends it at its next frame)."""
        self._stop.set()
        self._thread.join(timeout=2.0)
