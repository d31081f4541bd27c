"""Render a recipe camera from the sim with pybullet's TinyRenderer (CPU, headless).

The image is what a pinhole camera with `intrinsics(spec)` placed at `camera_pose(spec)`
(OpenCV convention: x right, y down, z forward) sees, so detections made on it can be
turned into world poses exactly as with a real calibrated camera.
"""

from __future__ import annotations

import numpy as np

from democollect.recipes import CameraSpec
from democollect.vision.camera_model import camera_pose, intrinsics

__all__ = ["camera_pose", "intrinsics", "render", "render_intrinsics"]

NEAR = 0.01  # m, clipping planes of the render
FAR = 10.0


def render(client, spec: CameraSpec) -> np.ndarray:
    """HxWx3 uint8 RGB image of the scene seen by the camera."""
    view = client.computeViewMatrix(list(spec.position), list(spec.look_at), list(spec.up))
    proj = client.computeProjectionMatrixFOV(spec.fov_deg, spec.width / spec.height, NEAR, FAR)
    _, _, rgba, _, _ = client.getCameraImage(
        spec.width, spec.height, view, proj, renderer=client.ER_TINY_RENDERER, flags=client.ER_NO_SEGMENTATION_MASK
    )
    return np.asarray(rgba, dtype=np.uint8).reshape(spec.height, spec.width, 4)[:, :, :3].copy()


def render_intrinsics(spec: CameraSpec) -> np.ndarray:
    """The 3x3 K of `render`'s images in OpenCV's pixel convention (pixel centres at integers).

    TinyRenderer samples each pixel at its corner, not its centre, and flips rows: the
    optical axis lands on (W/2, H/2 - 1), not on the nominal ((W-1)/2, (H-1)/2). Measured on
    rendered tags (tests/test_tag_render.py); with the nominal centre, detected corners sit
    half a pixel to a pixel off.
    """
    k = intrinsics(spec)
    k[0, 2] = spec.width / 2.0
    k[1, 2] = spec.height / 2.0 - 1.0
    return k
