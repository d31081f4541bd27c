"""Poses, quaternions and frame changes.

Conventions: SI units, quaternions as (x, y, z, w), the station's
world frame is right-handed with z up. The headset (Unity) frame is left-handed with
y up; `world_to_unity` / `unity_to_world` are the one place that conversion lives.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

IDENTITY_QUAT = np.array([0.0, 0.0, 0.0, 1.0])


def normalize_quat(q: np.ndarray) -> np.ndarray:
    """Unit quaternion with non-negative w (one representative of q and -q)."""
    q = np.asarray(q, dtype=float)
    n = np.linalg.norm(q)
    if not np.isfinite(n) or n < 1e-12:
        raise ValueError(f"quaternion {q} has no direction")
    q = q / n
    return -q if q[3] < 0 else q


def quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product a * b (apply b, then a)."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ]
    )


def quat_conjugate(q: np.ndarray) -> np.ndarray:
    """Inverse of a unit quaternion."""
    return np.array([-q[0], -q[1], -q[2], q[3]])


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """3x3 rotation matrix of a unit quaternion."""
    x, y, z, w = normalize_quat(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def matrix_to_quat(m: np.ndarray) -> np.ndarray:
    """Unit quaternion of a 3x3 rotation matrix (Shepperd's method)."""
    m = np.asarray(m, dtype=float)
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0:
        s = 2.0 * np.sqrt(tr + 1.0)
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s, (m[2, 1] - m[1, 2]) / s]
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = [(m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s, (m[0, 2] - m[2, 0]) / s]
    else:
        s = 2.0 * np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = [(m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s, (m[1, 0] - m[0, 1]) / s]
    return normalize_quat(np.array(q))


def quat_from_axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    """Quaternion rotating by `angle` radians about `axis`."""
    axis = np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    return np.concatenate([axis * np.sin(angle / 2.0), [np.cos(angle / 2.0)]])


def quat_from_euler(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Quaternion of extrinsic x-y-z (roll, pitch, yaw) angles, as pybullet's getQuaternionFromEuler."""
    qx = quat_from_axis_angle([1, 0, 0], roll)
    qy = quat_from_axis_angle([0, 1, 0], pitch)
    qz = quat_from_axis_angle([0, 0, 1], yaw)
    return normalize_quat(quat_multiply(qz, quat_multiply(qy, qx)))


def quat_angle(a: np.ndarray, b: np.ndarray) -> float:
    """Angle in radians of the rotation taking a to b."""
    d = abs(float(np.dot(normalize_quat(a), normalize_quat(b))))
    return 2.0 * float(np.arccos(min(1.0, d)))


def quat_angles(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise quat_angle: (n,) angles in radians of the rotations taking rows of a to rows of b ((n, 4) each).

    Computed in the rows' own float type (float32 rows: float32 angles, ~3e-4 rad of rounding near 0).
    """
    a, b = np.asarray(a), np.asarray(b)
    a = a / np.linalg.norm(a, axis=1, keepdims=True)  # (integer rows become float64 here)
    b = b / np.linalg.norm(b, axis=1, keepdims=True)
    return 2.0 * np.arccos(np.minimum(1.0, np.abs(np.einsum("ij,ij->i", a, b))))


def rotate_vector(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate vector(s) v (shape (3,) or (n, 3)) by q."""
    return np.asarray(v, dtype=float) @ quat_to_matrix(q).T


def slerp(a: np.ndarray, b: np.ndarray, t: float) -> np.ndarray:
    """Spherical linear interpolation from a (t=0) to b (t=1), shortest path."""
    a = normalize_quat(a)
    b = normalize_quat(b)
    d = float(np.dot(a, b))
    if d < 0:
        b, d = -b, -d
    if d > 0.9995:
        return normalize_quat(a + t * (b - a))
    theta = np.arccos(d)
    s = np.sin(theta)
    return normalize_quat((np.sin((1 - t) * theta) * a + np.sin(t * theta) * b) / s)


@dataclass(frozen=True)
class Pose:
    """A rigid pose: position (m) and orientation quaternion (x, y, z, w)."""

    position: np.ndarray = field(default_factory=lambda: np.zeros(3))
    orientation: np.ndarray = field(default_factory=lambda: IDENTITY_QUAT.copy())

    def __post_init__(self) -> None:
        object.__setattr__(self, "position", np.asarray(self.position, dtype=float).reshape(3))
        object.__setattr__(self, "orientation", normalize_quat(np.asarray(self.orientation, dtype=float).reshape(4)))

    @classmethod
    def trusted(cls, position: np.ndarray, orientation: np.ndarray) -> "Pose":
        """A Pose from float arrays already of shape (3,) and a unit (4,) quaternion, unchecked.

        For hot paths (decoding, simulator reads) where the checks of the normal constructor
        cost more than the work; callers guarantee the shapes and the unit norm.
        """
        p = object.__new__(cls)
        object.__setattr__(p, "position", position)
        object.__setattr__(p, "orientation", orientation)
        return p

    @classmethod
    def from_list(cls, values: list[float] | np.ndarray) -> "Pose":
        """Pose from [x, y, z, qx, qy, qz, qw]."""
        v = np.asarray(values, dtype=float)
        return cls(v[:3], v[3:7])

    def to_list(self) -> list[float]:
        """[x, y, z, qx, qy, qz, qw]."""
        return [*map(float, self.position), *map(float, self.orientation)]

    def matrix(self) -> np.ndarray:
        """4x4 homogeneous transform."""
        m = np.eye(4)
        m[:3, :3] = quat_to_matrix(self.orientation)
        m[:3, 3] = self.position
        return m

    def transform_points(self, points: np.ndarray) -> np.ndarray:
        """Points (n, 3) given in this pose's frame, expressed in the parent frame."""
        return rotate_vector(self.orientation, points) + self.position

    def compose(self, other: "Pose") -> "Pose":
        """self * other: other is expressed in self's frame."""
        return Pose(
            self.transform_points(other.position),
            quat_multiply(self.orientation, other.orientation),
        )

    def inverse(self) -> "Pose":
        """The inverse transform."""
        inv_q = quat_conjugate(self.orientation)
        return Pose(-rotate_vector(inv_q, self.position), inv_q)

    def distance(self, other: "Pose") -> float:
        """Euclidean distance between positions (m)."""
        return float(np.linalg.norm(self.position - other.position))

    def angle_to(self, other: "Pose") -> float:
        """Rotation angle between orientations (rad)."""
        return quat_angle(self.orientation, other.orientation)

    def interpolate(self, other: "Pose", t: float) -> "Pose":
        """Linear in position, slerp in orientation."""
        return Pose(self.position + t * (other.position - self.position), slerp(self.orientation, other.orientation, t))


# World (x forward, y left, z up; right-handed) -> Unity (x right, y up, z forward; left-handed).
# Unity x = -world y, Unity y = world z, Unity z = world x. det = -1 (a change of handedness).
_WORLD_TO_UNITY = np.array([[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])


def _convert_quat(m: np.ndarray, q: np.ndarray) -> np.ndarray:
    # A rotation's axis is a pseudovector: under a reflection-type map it picks up det(m) = -1.
    q = normalize_quat(q)
    return normalize_quat(np.concatenate([-(m @ q[:3]), [q[3]]]))


def world_to_unity(pose: Pose) -> Pose:
    """Express a world-frame pose in the headset's Unity frame (left-handed, y up)."""
    return Pose(_WORLD_TO_UNITY @ pose.position, _convert_quat(_WORLD_TO_UNITY, pose.orientation))


def unity_to_world(pose: Pose) -> Pose:
    """Express a Unity-frame pose in the station's world frame."""
    inv = _WORLD_TO_UNITY.T
    return Pose(inv @ pose.position, _convert_quat(inv, pose.orientation))


def world_vector_to_unity(v: np.ndarray) -> np.ndarray:
    """A (polar) vector such as a position offset or linear velocity, world -> Unity."""
    return _WORLD_TO_UNITY @ np.asarray(v, dtype=float)


def unity_vector_to_world(v: np.ndarray) -> np.ndarray:
    """A (polar) vector, Unity -> world."""
    return _WORLD_TO_UNITY.T @ np.asarray(v, dtype=float)


def world_angular_to_unity(w: np.ndarray) -> np.ndarray:
    """An angular velocity (a pseudovector: flips sign under a change of handedness), world -> Unity."""
    return -(_WORLD_TO_UNITY @ np.asarray(w, dtype=float))


def unity_angular_to_world(w: np.ndarray) -> np.ndarray:
    """An angular velocity, Unity -> world."""
    return -(_WORLD_TO_UNITY.T @ np.asarray(w, dtype=float))
