"""From one camera image to object pose estimates: detect tags, pose them, apply the tag map."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from democollect.geometry import Pose
from democollect.vision.cameras.base import Frame, LinkPoses, frame_camera_pose
from democollect.vision.tag_map import TagEntry
from democollect.vision.tags import TagDetector, estimate_tag_pose


@dataclass(frozen=True)
class ObjectDetection:
    """One object's pose as one tag in one camera frame gives it (what is recorded per detection)."""

    camera: str
    t_s: float  # capture time, station clock
    tag_id: int
    key: str
    pose: Pose  # the object's, world frame
    corners: np.ndarray  # 4x2 pixels, aruco order, OpenCV pixel centres
    reprojection_error_px: float
    distance_m: float  # camera to tag
    alternative: Pose | None = None  # the object's pose from IPPE's other solution, when it fits too (a head-on tag)

    @property
    def image_area_px(self) -> float:
        """Area (px^2) of the tag's image: its size, distance and obliqueness in one figure."""
        x, y = self.corners[:, 0], self.corners[:, 1]
        return float(abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))) / 2.0)

    def to_record(self) -> dict:
        """A JSON-ready dict of the detection (for the recording)."""
        return {
            "camera": self.camera,
            "t_s": self.t_s,
            "tag_id": self.tag_id,
            "key": self.key,
            "pose": self.pose.to_list(),
            "corners": self.corners.round(3).tolist(),
            "reprojection_error_px": self.reprojection_error_px,
            "distance_m": self.distance_m,
        }


@dataclass
class DetectionCounts:
    """Tags seen that the tag map does not know, and tags whose pose could not be solved."""

    unknown_tags: int = 0
    unsolved: int = 0
    unplaced: int = 0  # frames of a wrist camera whose link pose was not known (not searched)


def detect_objects(
    image: np.ndarray,
    camera: str,
    t_s: float,
    camera_matrix: np.ndarray,
    camera_in_world: Pose,
    tags: dict[int, TagEntry],
    detector: TagDetector,
    dist_coeffs: np.ndarray | None = None,
    counts: DetectionCounts | None = None,
) -> list[ObjectDetection]:
    """The object poses the tags in `image` give; unknown ids and failed poses are counted and dropped."""
    out = []
    for det in detector.detect(image):
        entry = tags.get(det.tag_id)
        if entry is None:
            if counts is not None:
                counts.unknown_tags += 1
            continue
        tp = estimate_tag_pose(det, entry.size, camera_matrix, dist_coeffs)
        if tp is None:
            if counts is not None:
                counts.unsolved += 1
            continue
        tag_world = camera_in_world.compose(tp.pose)
        alternative = None if tp.alternative is None else entry.object_pose(camera_in_world.compose(tp.alternative))
        out.append(
            ObjectDetection(
                camera, t_s, det.tag_id, entry.key, entry.object_pose(tag_world), det.corners,
                tp.reprojection_error_px, float(np.linalg.norm(tp.pose.position)), alternative,
            )
        )
    return out


def frame_detections(frame: Frame, tags: dict[int, TagEntry], detector: TagDetector,
                     links: LinkPoses | None = None, counts: DetectionCounts | None = None) -> list[ObjectDetection]:
    """The object poses the tags in a camera `Frame` give (any camera kind: sim, OpenCV, RealSense), with the
    frame's own intrinsics, distortion and mount; a wrist camera's frame is placed by `links`."""
    camera_in_world = frame_camera_pose(frame, links)
    if camera_in_world is None:
        if counts is not None:
            counts.unplaced += 1
        return []
    return detect_objects(frame.image, frame.camera, frame.t_ns / 1e9, frame.camera_matrix, camera_in_world,
                          tags, detector, frame.dist_coeffs, counts)
