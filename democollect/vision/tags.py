"""AprilTag 36h11 detection (OpenCV's aruco module) and tag poses by solvePnP (IPPE square).

Conventions, because half a pixel shows up as millimetres:

- Corners come in aruco's order: the marker's top-left, top-right, bottom-right,
  bottom-left as printed (whatever way up the camera sees it), in OpenCV pixel
  coordinates, where the centre of pixel (0, 0) is (0.0, 0.0).
- The tag frame is the one `cv2.SOLVEPNP_IPPE_SQUARE` expects: origin at the tag's centre,
  x to the printed right, y to the printed top, z out of the printed face (towards a
  viewer), so the corners are (-s/2, s/2), (s/2, s/2), (s/2, -s/2), (-s/2, -s/2).
- `size` is the edge of the black square (the 8x8-cell code with its black border), not
  of the white margin around it.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from democollect.geometry import Pose, matrix_to_quat

FAMILY = "tag36h11"
APRILTAG_CORNER_OFFSET_PX = 0.5
# IPPE's second solution counts as a possible pose when it reprojects this close (RMS px): on
# rendered 640x480 views of 3 cm tags the wrong tilt reprojected within 0.2-0.5 px, and seen
# head-on it was now and then the better of the two (docs/vision.md, "Tags seen head-on")
AMBIGUOUS_PX = 1.0
DETECTOR_NAME = "opencv-aruco-36h11 (apriltag corner refinement)"


@dataclass(frozen=True)
class TagDetection:
    """One tag found in one image: its id and corners (4x2, pixels, aruco order)."""

    tag_id: int
    corners: np.ndarray


@dataclass(frozen=True)
class TagPose:
    """A detection with the tag's pose in the camera's optical frame (x right, y down, z forward)."""

    tag_id: int
    corners: np.ndarray
    pose: Pose  # tag frame in the camera frame
    reprojection_error_px: float  # RMS over the four corners
    # IPPE's other solution when it too explains the corners (within AMBIGUOUS_PX): a tag seen
    # nearly head-on has two poses, tilted either way, that fit about equally well
    alternative: Pose | None = None


def tag_object_points(size: float) -> np.ndarray:
    """The tag's corners in its own frame (4x3, m), in aruco's corner order."""
    h = size / 2.0
    return np.array([[-h, h, 0.0], [h, h, 0.0], [h, -h, 0.0], [-h, -h, 0.0]])


def _dictionary() -> cv2.aruco.Dictionary:
    return cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_APRILTAG_36h11)


def tag_image(tag_id: int, pixels_per_cell: int = 10) -> np.ndarray:
    """The 8x8-cell black square of tag `tag_id` as a uint8 grey image (no white margin)."""
    return cv2.aruco.generateImageMarker(_dictionary(), tag_id, 8 * pixels_per_cell, borderBits=1)


class TagDetector:
    """Finds 36h11 tags in grey or RGB images, corners refined to subpixel accuracy."""

    name = DETECTOR_NAME

    def __init__(self) -> None:
        params = cv2.aruco.DetectorParameters()
        # AprilTag's own edge fit: on rendered 640x480 views its corners gave a third of the
        # position error of cornerSubPix, whose corners sit outward on small tags (measured:
        # docs/vision.md)
        params.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_APRILTAG
        params.minMarkerPerimeterRate = 0.02  # small tags far away in a 320x240 image
        # read each code cell from 8x8 pixels of the unwarped tag (default 4): on 320x240
        # views a quarter more small tags decode, at little cost (measured: docs/vision.md)
        params.perspectiveRemovePixelPerCell = 8
        self._detector = cv2.aruco.ArucoDetector(_dictionary(), params)

    def detect(self, image: np.ndarray) -> list[TagDetection]:
        """The tags in `image` (HxW grey or HxWx3 RGB uint8)."""
        grey = image if image.ndim == 2 else cv2.cvtColor(image, cv2.COLOR_RGB2GRAY)
        corners, ids, _ = self._detector.detectMarkers(grey)
        if ids is None:
            return []
        # The AprilTag refinement reports corners with pixel centres at +0.5 (the AprilTag
        # library's convention), half a pixel off OpenCV's: measured against cornerSubPix and
        # against projected ground truth (tests/test_tag_render.py).
        return [
            TagDetection(int(i), c.reshape(4, 2).astype(float) - APRILTAG_CORNER_OFFSET_PX)
            for i, c in zip(ids.ravel(), corners)
        ]


def estimate_tag_pose(
    detection: TagDetection, size: float, camera_matrix: np.ndarray, dist_coeffs: np.ndarray | None = None
) -> TagPose | None:
    """The tag's pose in the camera frame (None when solvePnP fails): IPPE's better solution, and its other
    one as `alternative` when that reprojects within AMBIGUOUS_PX too."""
    obj = tag_object_points(size)
    dist = np.zeros(5) if dist_coeffs is None else np.asarray(dist_coeffs, dtype=float)
    img = detection.corners.reshape(4, 1, 2).astype(np.float64)
    try:
        n, rvecs, tvecs, _ = cv2.solvePnPGeneric(obj, img, camera_matrix, dist, flags=cv2.SOLVEPNP_IPPE_SQUARE)
    except cv2.error:
        return None
    if not n:
        return None
    solutions = []
    for rvec, tvec in zip(rvecs, tvecs):
        projected, _ = cv2.projectPoints(obj, rvec, tvec, camera_matrix, dist)
        # RMS over the four corners of the pixel distance (OpenCV's own figure is per coordinate)
        err = float(np.sqrt(np.mean(np.sum((projected.reshape(4, 2) - detection.corners) ** 2, axis=1))))
        rot, _ = cv2.Rodrigues(rvec)
        solutions.append((err, Pose(tvec.ravel(), matrix_to_quat(rot))))
    solutions.sort(key=lambda s: s[0])
    (err, pose), rest = solutions[0], solutions[1:]
    alternative = rest[0][1] if rest and rest[0][0] <= AMBIGUOUS_PX else None
    return TagPose(detection.tag_id, detection.corners, pose, err, alternative)
