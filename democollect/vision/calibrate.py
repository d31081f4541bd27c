"""A camera's pose from one image of a tag board of known layout (extrinsic calibration).

The board is a grid of 36h11 tags, ids `first_id`, `first_id + 1`, ... row by row, each
tag's black square `tag_size` wide, centres `pitch` apart. Board frame: origin at the
centre of the first tag, x along a row, y towards the previous row (so tags are printed
upright, +y up the page), z out of the board. All corners of all tags seen go into one
solvePnP, so the pose is far better conditioned than from a single tag. Intrinsics come
from the camera (a RealSense's factory values, or an OpenCV calibration).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from democollect.errors import DemocollectError
from democollect.geometry import Pose, matrix_to_quat
from democollect.vision.tags import TagDetection, tag_object_points


class CalibrationError(DemocollectError, ValueError):
    """The board was not seen well enough to give a pose."""


@dataclass(frozen=True)
class TagBoard:
    """A grid of tags: `cols` x `rows`, `pitch` (m) between tag centres."""

    cols: int
    rows: int
    tag_size: float
    pitch: float
    first_id: int = 0

    def tag_centre(self, tag_id: int) -> np.ndarray | None:
        """Centre of tag `tag_id` in the board frame, None if the board has no such tag."""
        i = tag_id - self.first_id
        if not 0 <= i < self.cols * self.rows:
            return None
        r, c = divmod(i, self.cols)
        return np.array([c * self.pitch, -r * self.pitch, 0.0])

    def corner_points(self, tag_id: int) -> np.ndarray | None:
        """The tag's four corners in the board frame (aruco order), None if not on the board."""
        centre = self.tag_centre(tag_id)
        return None if centre is None else tag_object_points(self.tag_size) + centre


@dataclass(frozen=True)
class BoardPose:
    """The result: the board's pose in the camera frame and the camera's in the board frame."""

    board_in_camera: Pose
    camera_in_board: Pose
    tags_used: int
    rms_px: float


def board_pose(detections: list[TagDetection], board: TagBoard, camera_matrix: np.ndarray,
               dist_coeffs: np.ndarray | None = None, min_tags: int = 2) -> BoardPose:
    """Solve the board's pose from the detections of its tags (others are ignored)."""
    obj, img = [], []
    for d in detections:
        pts = board.corner_points(d.tag_id)
        if pts is not None:
            obj.append(pts)
            img.append(d.corners)
    if len(obj) < min_tags:
        raise CalibrationError(f"saw {len(obj)} tag(s) of the board, need at least {min_tags}")
    obj_pts, img_pts = np.concatenate(obj), np.concatenate(img).astype(np.float64)
    dist = np.zeros(5) if dist_coeffs is None else np.asarray(dist_coeffs, dtype=float)
    ok, rvec, tvec = cv2.solvePnP(obj_pts, img_pts, camera_matrix, dist, flags=cv2.SOLVEPNP_ITERATIVE)
    if not ok:
        raise CalibrationError("solvePnP found no pose for the board")
    proj, _ = cv2.projectPoints(obj_pts, rvec, tvec, camera_matrix, dist)
    rms = float(np.sqrt(np.mean(np.sum((proj.reshape(-1, 2) - img_pts) ** 2, axis=1))))
    rot, _ = cv2.Rodrigues(rvec)
    pose = Pose(tvec.ravel(), matrix_to_quat(rot))
    return BoardPose(pose, pose.inverse(), len(obj), rms)
