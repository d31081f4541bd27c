"""The end-effector's bounding polytope: points in the end-effector frame.

EE frame (the Panda's usual TCP): origin at the grasp point between the fingertip pads,
+z out of the hand towards the fingertips, fingers opening along +-y. The polytope is the
convex hull of fixed "hand" points and "finger" points; a finger point is given at zero
opening and moves outwards along y by half the gripper width (left finger y > 0,
right finger y < 0). Because the workspace is convex, the hull is inside it exactly when
every point is, so checking the points is enough.

Default Panda numbers, measured from pybullet_data's franka_panda/panda.urdf and its
collision meshes (see docs/safety.md): the hand frame sits at the flange; the EE origin is
0.1034 m along the hand's z (Franka's flange-to-TCP; the URDF's panda_grasptarget is at
0.105). Hand mesh: x +-0.0316, y -0.1040..0.1004, z -0.0259..0.0660 in the hand frame,
i.e. z -0.129..-0.037 in the EE frame. Finger joints at hand z 0.0584, finger mesh 0.0539
long, so the tips are at EE z +0.009; at the tip a finger is x +-0.0088 and reaches
0.0143 m outwards from its pad. The defaults below pad these by 1-2 mm so they bound the
hand for either TCP offset (0.1034 or 0.105).
"""

from __future__ import annotations

import math

import numpy as np

from democollect.geometry import Pose
from democollect.recipes import WorkspaceSpec

#: 8 corners boxing the Panda hand body, EE frame (m).
PANDA_HAND_VERTICES = np.array(
    [[sx * 0.032, sy * 0.105, z] for z in (-0.131, -0.036) for sx in (-1, 1) for sy in (-1, 1)], dtype=float
)
#: 4 fingertip points at zero opening, EE frame (m); y spreads by +-width/2.
PANDA_FINGER_VERTICES = np.array([[sx * 0.011, sy * 0.015, 0.011] for sx in (-1, 1) for sy in (-1, 1)], dtype=float)


def _points(values: object, what: str) -> np.ndarray:
    a = np.asarray(values, dtype=float)
    if a.size == 0:
        return np.zeros((0, 3))
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"{what}: expected a list of [x, y, z] points, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{what}: points must be finite")
    return a


class EEPolytope:
    """Bounding polytope of the end-effector: hand points plus width-dependent finger points."""

    def __init__(self, hand_vertices: np.ndarray, finger_vertices: np.ndarray | None = None) -> None:
        """Hand points (n, 3) and finger points at zero opening (k, 3), all in the EE frame."""
        self.hand = _points(hand_vertices, "ee_vertices")
        self.fingers = _points(finger_vertices if finger_vertices is not None else [], "finger_vertices")
        if self.hand.shape[0] + self.fingers.shape[0] == 0:
            raise ValueError("the end-effector polytope needs at least one point")
        if np.any(self.fingers[:, 1] == 0.0):
            raise ValueError("finger_vertices: y must be non-zero (its sign says which finger the point is on)")
        self._spread = np.zeros((self.fingers.shape[0], 3))
        self._spread[:, 1] = 0.5 * np.sign(self.fingers[:, 1])
        self._local0 = np.concatenate([self.hand, self.fingers])
        self._spread_all = np.concatenate([np.zeros_like(self.hand), self._spread])
        self._hand_r = float(np.linalg.norm(self.hand, axis=1).max()) if len(self.hand) else 0.0
        self._finger_r = float(np.linalg.norm(self.fingers, axis=1).max()) if len(self.fingers) else -math.inf

    @classmethod
    def panda(cls) -> "EEPolytope":
        """The default polytope of the Franka Panda hand (8 hand + 4 fingertip points)."""
        return cls(PANDA_HAND_VERTICES, PANDA_FINGER_VERTICES)

    @classmethod
    def from_spec(cls, spec: WorkspaceSpec) -> "EEPolytope":
        """The recipe's polytope; a field left out (None) takes the Panda default, [] means none."""
        hand = PANDA_HAND_VERTICES if spec.ee_vertices is None else spec.ee_vertices
        fingers = PANDA_FINGER_VERTICES if spec.finger_vertices is None else spec.finger_vertices
        return cls(np.asarray(hand, dtype=float), np.asarray(fingers, dtype=float))

    @property
    def n(self) -> int:
        """Number of points."""
        return int(self._local0.shape[0])

    def local_vertices(self, gripper_width: float) -> np.ndarray:
        """All points (n, 3) in the EE frame at this opening width (m): hand points first."""
        return self._local0 + float(gripper_width) * self._spread_all

    def local_vertices_batch(self, widths: np.ndarray) -> np.ndarray:
        """Points (k, n, 3) in the EE frame for k widths."""
        widths = np.asarray(widths, dtype=float).reshape(-1)
        return self._local0[None, :, :] + widths[:, None, None] * self._spread_all[None, :, :]

    def vertices_world(self, pose: Pose, gripper_width: float) -> np.ndarray:
        """All points (n, 3) in the world frame with the EE at `pose`, the gripper open by `gripper_width`."""
        return pose.transform_points(self.local_vertices(gripper_width))

    def radius(self, max_width: float) -> float:
        """Largest distance of a point from the EE origin for widths up to `max_width` (m)."""
        return float(np.max(np.linalg.norm(self.local_vertices(max(0.0, max_width)), axis=1)))

    def radius_bound(self, width: float) -> float:
        """A cheap upper bound of `radius(width)`: a finger point is at most width/2 further out."""
        return max(self._hand_r, self._finger_r + 0.5 * max(0.0, width))
