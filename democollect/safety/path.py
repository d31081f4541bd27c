"""End-effector configurations and the straight paths between them, vectorised.

A configuration is what the safety layer commands: a pose (position, orientation) and a
gripper opening width. The path from one configuration to another is the one
`geometry.Pose.interpolate` describes (position on a straight line, orientation on the
shortest great-circle arc, width linearly), but evaluated for many fractions at once and
with an exact slerp at small angles, so that a fraction s of the path turns the hand by
exactly s times the whole angle (the speed limits rely on that).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from democollect.geometry import Pose


@dataclass(frozen=True, slots=True)
class Config:
    """Position (3,), unit quaternion (x, y, z, w) (4,), and gripper width (m)."""

    p: np.ndarray
    q: np.ndarray
    w: float
    src: Pose | None = field(default=None, compare=False, repr=False)  # the Pose it came from, if any

    @classmethod
    def from_pose(cls, pose: Pose, width: float) -> "Config":
        """Configuration of a geometry.Pose and a width."""
        return cls(np.array(pose.position, dtype=float), np.array(pose.orientation, dtype=float), float(width), pose)

    def pose(self) -> Pose:
        """This configuration's pose as a geometry.Pose."""
        return self.src if self.src is not None else Pose(self.p, self.q)

    def same_as(self, other: "Config") -> bool:
        """Exactly the same configuration (q and -q count as the same)."""
        if self is other:
            return True
        if self.w != other.w or self.p.tolist() != other.p.tolist():
            return False
        q, oq = self.q.tolist(), other.q.tolist()
        return q == oq or q == [-x for x in oq]


def half_angle(q0: np.ndarray, q1: np.ndarray) -> float:
    """Half the rotation angle between two unit quaternions (rad), accurate at small angles."""
    ax, ay, az, aw = q0.tolist()
    bx, by, bz, bw = q1.tolist()
    d = ax * bx + ay * by + az * bz + aw * bw
    if d < 0.0:
        bx, by, bz, bw, d = -bx, -by, -bz, -bw, -d
    # |q1 - d q0| = sin(half angle); atan2 keeps precision where acos(d) would not.
    r = (bx - d * ax) ** 2 + (by - d * ay) ** 2 + (bz - d * az) ** 2 + (bw - d * aw) ** 2
    return math.atan2(math.sqrt(r), d)


def rotation_angle(q0: np.ndarray, q1: np.ndarray) -> float:
    """Angle of the rotation taking q0 to q1 (rad), in [0, pi]."""
    return 2.0 * half_angle(q0, q1)


def distance(a: Config, b: Config) -> float:
    """Distance between the positions (m)."""
    return math.dist(a.p.tolist(), b.p.tolist())


def _outer_to_matrix() -> tuple[np.ndarray, np.ndarray]:
    # R (row-major, 9) = products q_i q_j (16) @ C + I: one matmul for a whole batch.
    terms = {
        0: [(1, 1, -2), (2, 2, -2)], 1: [(0, 1, 2), (2, 3, -2)], 2: [(0, 2, 2), (1, 3, 2)],
        3: [(0, 1, 2), (2, 3, 2)], 4: [(0, 0, -2), (2, 2, -2)], 5: [(1, 2, 2), (0, 3, -2)],
        6: [(0, 2, 2), (1, 3, -2)], 7: [(1, 2, 2), (0, 3, 2)], 8: [(0, 0, -2), (1, 1, -2)],
    }
    c = np.zeros((16, 9))
    for col, items in terms.items():
        for i, j, k in items:
            c[4 * i + j, col] += k
    return c, np.eye(3).reshape(9)


_C_OUTER, _I9 = _outer_to_matrix()


def quats_to_matrices(q: np.ndarray) -> np.ndarray:
    """Rotation matrices (k, 3, 3) of unit quaternions (k, 4) with components (x, y, z, w)."""
    outer = (q[:, :, None] * q[:, None, :]).reshape(-1, 16)
    return (outer @ _C_OUTER + _I9).reshape(-1, 3, 3)


def quat_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrix (3, 3) of one unit quaternion (x, y, z, w); plain floats, fast for one."""
    x, y, z, w = q.tolist()
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def interpolate(a: Config, b: Config, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points of the path a -> b at fractions s (k,): positions (k,3), quaternions (k,4), widths (k,)."""
    s = np.asarray(s, dtype=float).reshape(-1)
    pos = a.p[None, :] + s[:, None] * (b.p - a.p)[None, :]
    widths = a.w + s * (b.w - a.w)
    q0, q1 = a.q, b.q
    d = float(q0 @ q1)
    if d < 0.0:
        q1, d = -q1, -d
    omega = half_angle(q0, q1)
    if omega < 1e-12:
        quats = np.repeat(q0[None, :], s.shape[0], axis=0)
    else:
        # Exact slerp: constant angular speed along the arc even at tiny angles.
        sin_o = np.sin(omega)
        c0 = np.sin((1.0 - s) * omega) / sin_o
        c1 = np.sin(s * omega) / sin_o
        quats = c0[:, None] * q0[None, :] + c1[:, None] * q1[None, :]
        quats /= np.linalg.norm(quats, axis=1, keepdims=True)
    return pos, quats, widths


def interpolate_one(a: Config, b: Config, s: float) -> Config:
    """The configuration at fraction s of the path a -> b (s = 1 gives b itself); plain floats, fast."""
    if s >= 1.0:
        return b
    if s <= 0.0:
        return a
    q0, q1 = a.q.tolist(), b.q.tolist()
    d = sum(x * y for x, y in zip(q0, q1))
    if d < 0.0:
        q1, d = [-y for y in q1], -d
    omega = half_angle(a.q, b.q)
    if omega < 1e-12:
        q = q0
    else:
        sin_o = math.sin(omega)
        c0, c1 = math.sin((1.0 - s) * omega) / sin_o, math.sin(s * omega) / sin_o
        q = [c0 * x + c1 * y for x, y in zip(q0, q1)]
        n = math.sqrt(sum(x * x for x in q))
        q = [x / n for x in q]
    return Config(a.p + s * (b.p - a.p), np.array(q), a.w + s * (b.w - a.w))
