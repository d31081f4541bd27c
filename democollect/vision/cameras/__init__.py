"""Cameras behind one protocol (`read` / `async_read`), shaped like LeRobot's: a config per kind."""

from democollect.vision.cameras.base import Camera, CameraError, Frame

__all__ = ["Camera", "CameraError", "Frame"]
