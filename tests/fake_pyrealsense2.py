"""A stand-in for the parts of pyrealsense2 the RealSense camera uses, behaving as the SDK does.

Modelled on pyrealsense2 2.5x: `context().query_devices()` lists devices with
`get_info(camera_info.serial_number)`; `config.enable_stream(stream, w, h, format, fps)`
asks for a mode, and `pipeline.start(config)` raises RuntimeError("Couldn't resolve
requests") for a mode the device lacks or a serial not connected; `wait_for_frames(ms)`
raises RuntimeError("Frame didn't arrive within <ms>") when nothing comes; a colour
frame's `get_data()` is a buffer numpy reads as HxWx3 uint8 and `get_timestamp()` is in
milliseconds of the device clock; a missing colour frame is falsy.
"""

from __future__ import annotations

import time
import types

import numpy as np


class stream:  # noqa: N801 - the SDK's names
    color = "color"
    depth = "depth"


class format:  # noqa: N801, A001
    rgb8 = "rgb8"
    bgr8 = "bgr8"
    z16 = "z16"


class camera_info:  # noqa: N801
    serial_number = "serial_number"
    name = "name"


class intrinsics:  # noqa: N801
    def __init__(self, width, height, fx, fy, ppx, ppy, coeffs):
        self.width, self.height, self.fx, self.fy, self.ppx, self.ppy = width, height, fx, fy, ppx, ppy
        self.coeffs = list(coeffs)
        self.model = "inverse_brown_conrady"


class FakeDevice:
    """One plugged-in camera: its serial, the colour modes it has, the frames it will deliver."""

    def __init__(self, serial: str, modes=((640, 480, 30), (1280, 720, 30)), frames: int = 1000):
        self.serial = serial
        self.modes = set(modes)
        self.frames_left = frames
        self.started = False
        self.timestamp_ms = 1.0e6

    def get_info(self, info):
        if info == camera_info.serial_number:
            return self.serial
        return "Intel RealSense D435 (fake)"


DEVICES: list[FakeDevice] = []


class _DeviceList(list):
    def size(self):
        return len(self)


class context:  # noqa: N801
    def query_devices(self):
        return _DeviceList(DEVICES)


class config:  # noqa: N801
    def __init__(self):
        self.serial = None
        self.streams = []

    def enable_device(self, serial):
        self.serial = serial

    def enable_stream(self, s, width, height, fmt, fps):
        self.streams.append((s, width, height, fmt, fps))


class _ColorFrame:
    def __init__(self, data: np.ndarray, ts: float):
        self._data, self._ts = data, ts

    def __bool__(self):
        return self._data is not None

    def get_data(self):
        return memoryview(self._data)

    def get_timestamp(self):
        return self._ts


class _Frameset:
    def __init__(self, color):
        self._color = color

    def get_color_frame(self):
        return self._color


class _VideoProfile:
    def __init__(self, intr):
        self._intr = intr

    def as_video_stream_profile(self):
        return self

    def get_intrinsics(self):
        return self._intr


class _Profile:
    def __init__(self, intr):
        self._intr = intr

    def get_stream(self, s):
        return _VideoProfile(self._intr)


class pipeline:  # noqa: N801
    def __init__(self):
        self.device = None
        self.mode = None
        self.n = 0
        self._next_due: float | None = None

    def start(self, cfg):
        dev = next((d for d in DEVICES if cfg.serial in (None, d.serial)), None)
        colour = [s for s in cfg.streams if s[0] == stream.color]
        if dev is None or dev.started or not colour or tuple(colour[0][1:3]) + (colour[0][4],) not in dev.modes:
            raise RuntimeError("Couldn't resolve requests")
        _, w, h, fmt, fps = colour[0]
        dev.started = True
        self.device, self.mode = dev, (w, h, fmt, fps)
        f = 0.9 * w  # a D435 colour stream is about 69 degrees wide
        return _Profile(intrinsics(w, h, f, f * 1.001, w / 2 - 3.2, h / 2 + 1.7, [0.1, -0.2, 0.001, 0.0005, 0.05]))

    def wait_for_frames(self, timeout_ms=5000):
        if self.device is None:
            raise RuntimeError("wait_for_frames cannot be called before start()")
        if self.device.frames_left <= 0:
            raise RuntimeError(f"Frame didn't arrive within {timeout_ms}")
        self.device.frames_left -= 1
        w, h, fmt, fps = self.mode
        # a device delivers at its frame rate: block until the next frame is due
        due = self._next_due if self._next_due is not None else time.monotonic()
        time.sleep(max(0.0, due - time.monotonic()))
        self._next_due = max(due, time.monotonic()) + 1.0 / fps
        self.n += 1
        img = np.zeros((h, w, 3), dtype=np.uint8)
        img[:, :, 0] = self.n % 256  # the frame number in the red channel
        self.device.timestamp_ms += 1000.0 / fps
        return _Frameset(_ColorFrame(img, self.device.timestamp_ms))

    def stop(self):
        if self.device is None:
            raise RuntimeError("stop() cannot be called before start()")
        self.device.started = False
        self.device = None


def as_module() -> types.ModuleType:
    """This fake as a module object to put in sys.modules['pyrealsense2']."""
    import sys

    return sys.modules[__name__]
