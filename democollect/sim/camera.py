"""Render a recipe camera from the sim with pybullet's TinyRenderer (CPU, headless).

The image is what a pinhole camera with `intrinsics(spec)` placed at `camera_pose(spec)`
(OpenCV convention: x right, y down, z forward) sees, so detections made on it can be
turned into world poses exactly as with a real calibrated camera. A wrist camera
(`mount: ee`) is rendered from the world pose the caller gives (`Workcell.render` composes
the end effector's pose with the camera's pose in it).
"""

from __future__ import annotations

import numpy as np

from democollect.geometry import Pose, quat_to_matrix
from democollect.recipes import CameraSpec
from democollect.vision.camera_model import camera_pose, intrinsics

__all__ = ["camera_pose", "intrinsics", "render"]

NEAR = 0.01  # m, clipping planes of the render
FAR = 10.0
ROW_SHIFT = 1.0


def render(client, spec: CameraSpec, camera_in_world: Pose | None = None) -> np.ndarray:
    """HxWx3 uint8 RGB image of the scene seen by the camera: from its recipe position / look_at / up, or
    from `camera_in_world` (its optical frame's world pose; needed for a wrist camera)."""
    if camera_in_world is None:
        if spec.mount != "world":
            raise ValueError(f"camera {spec.name!r} is mounted on the end effector: render it with its world pose")
        view = client.computeViewMatrix(list(spec.position), list(spec.look_at), list(spec.up))
    else:
        rot = quat_to_matrix(camera_in_world.orientation)  # columns: right, down, forward
        eye = camera_in_world.position
        view = client.computeViewMatrix(eye.tolist(), (eye + rot[:, 2]).tolist(), (-rot[:, 1]).tolist())
    proj = list(client.computeProjectionMatrixFOV(spec.fov_deg, spec.width / spec.height, NEAR, FAR))
    # TinyRenderer puts the optical axis one row above the centre `intrinsics` has (it samples
    # pixels at their corners and flips rows); shift the image down one row so that images and
    # the recorded intrinsics agree (measured on rendered tags: tests/test_tag_render.py)
    proj[9] += ROW_SHIFT * 2.0 / spec.height
    _, _, rgba, _, _ = client.getCameraImage(
        spec.width, spec.height, view, proj, renderer=client.ER_TINY_RENDERER, flags=client.ER_NO_SEGMENTATION_MASK
    )
    # bytes(): a pybullet built without numpy returns a tuple of ints, which np.asarray converts
    # ~10x slower (a third of the frame's time); with numpy it is an array, copied as it is
    return np.frombuffer(bytes(rgba), dtype=np.uint8).reshape(spec.height, spec.width, 4)[:, :, :3].copy()

