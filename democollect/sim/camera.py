"""Render a recipe camera from the sim with pybullet's TinyRenderer (CPU, headless).

The image is what a pinhole camera with `intrinsics(spec)` placed at `camera_pose(spec)`
(OpenCV convention: x right, y down, z forward) sees, so detections made on it can be
turned into world poses exactly as with a real calibrated camera.
"""

from __future__ import annotations

import math

import numpy as np

from democollect.geometry import Pose, matrix_to_quat
from democollect.recipes import CameraSpec

NEAR = 0.01  # m, clipping planes of the render
FAR = 10.0


def intrinsics(spec: CameraSpec) -> np.ndarray:
    """3x3 pinhole matrix K for the spec's image size and vertical field of view (square pixels)."""
    fy = spec.height / (2.0 * math.tan(math.radians(spec.fov_deg) / 2.0))
    return np.array([[fy, 0.0, spec.width / 2.0], [0.0, fy, spec.height / 2.0], [0.0, 0.0, 1.0]])


def camera_pose(spec: CameraSpec) -> Pose:
    """World pose of the camera's optical frame (x right, y down, z along the view)."""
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


def render(client, spec: CameraSpec) -> np.ndarray:
    """HxWx3 uint8 RGB image of the scene seen by the camera."""
    view = client.computeViewMatrix(list(spec.position), list(spec.look_at), list(spec.up))
    proj = client.computeProjectionMatrixFOV(spec.fov_deg, spec.width / spec.height, NEAR, FAR)
    _, _, rgba, _, _ = client.getCameraImage(
        spec.width, spec.height, view, proj, renderer=client.ER_TINY_RENDERER, flags=client.ER_NO_SEGMENTATION_MASK
    )
    return np.asarray(rgba, dtype=np.uint8).reshape(spec.height, spec.width, 4)[:, :, :3].copy()
