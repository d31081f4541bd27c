"""Pinhole model of a recipe camera: intrinsics, its pose in the world, JPEG encoding."""

from __future__ import annotations

import cv2
import numpy as np

from democollect.geometry import Pose, matrix_to_quat
from democollect.recipes import CameraSpec


def intrinsics(spec: CameraSpec) -> np.ndarray:
    """3x3 K: the spec's calibrated `camera_matrix` if it has one, else from width, height and vertical
    field of view (square pixels, centred)."""
    calibrated = getattr(spec, "camera_matrix", None)
    if calibrated is not None:
        return np.asarray(calibrated, dtype=float)
    fy = spec.height / (2.0 * np.tan(np.radians(spec.fov_deg) / 2.0))
    return np.array([[fy, 0.0, spec.width / 2.0], [0.0, fy, spec.height / 2.0], [0.0, 0.0, 1.0]])


def camera_pose(spec: CameraSpec) -> Pose:
    """Pose of the camera's optical frame (z forward, x right, y down: OpenCV's, and Foxglove's) in the frame
    it is mounted in: the world for a static camera, the end effector for a wrist camera (`mount: ee`)."""
    eye = np.asarray(spec.position, dtype=float)
    forward = np.asarray(spec.look_at, dtype=float) - eye
    if np.linalg.norm(forward) < 1e-9:
        raise ValueError(f"camera {spec.name!r}: look_at equals position")
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, np.asarray(spec.up, dtype=float))
    if np.linalg.norm(right) < 1e-9:
        raise ValueError(f"camera {spec.name!r}: up is parallel to the viewing direction")
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    return Pose(eye, matrix_to_quat(np.column_stack([right, down, forward])))


def camera_in_world(spec: CameraSpec, ee_pose: Pose | None = None) -> Pose:
    """World pose of the camera's optical frame; a wrist camera needs the end effector's pose `ee_pose`."""
    if spec.mount == "world":
        return camera_pose(spec)
    if ee_pose is None:
        raise ValueError(f"camera {spec.name!r} is mounted on the end effector: its world pose needs the ee pose")
    return ee_pose.compose(camera_pose(spec))


def encode_jpeg(rgb: np.ndarray, quality: int = 85) -> bytes:
    """JPEG bytes of an HxWx3 uint8 RGB image."""
    ok, buf = cv2.imencode(".jpg", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, quality])
    if not ok:
        raise ValueError("JPEG encoding failed")
    return buf.tobytes()


def decode_jpeg(data: bytes) -> np.ndarray:
    """HxWx3 uint8 RGB image of JPEG bytes."""
    bgr = cv2.imdecode(np.frombuffer(data, dtype=np.uint8), cv2.IMREAD_COLOR)
    if bgr is None:
        raise ValueError("not a decodable JPEG")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
