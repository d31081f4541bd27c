"""The workspace: a convex polytope of half-spaces A p <= b in the world frame.

Built from a recipe's `WorkspaceSpec`: the box (if any) gives six walls first, in the
order x_min, x_max, y_min, y_max, z_min, z_max (wall indices 0..5), then every entry of
`half_spaces` in recipe order. Normals are scaled to unit length, so a signed distance
a . p - b is in metres (positive = outside that wall).
"""

from __future__ import annotations

import numpy as np

from democollect.recipes import WorkspaceSpec


class Workspace:
    """A convex set of points: those inside every wall."""

    def __init__(self, normals: np.ndarray, offsets: np.ndarray, names: list[str] | None = None) -> None:
        """Walls n_j . p <= o_j; normals (m, 3) need not be unit length but must not be zero."""
        a = np.asarray(normals, dtype=float).reshape(-1, 3)
        b = np.asarray(offsets, dtype=float).reshape(-1)
        if a.shape[0] == 0:
            raise ValueError("a workspace needs at least one wall")
        if b.shape[0] != a.shape[0]:
            raise ValueError(f"{a.shape[0]} wall normals but {b.shape[0]} offsets")
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            raise ValueError("wall normals and offsets must be finite")
        norms = np.linalg.norm(a, axis=1)
        bad = np.flatnonzero(norms < 1e-12)
        if bad.size:
            raise ValueError(f"wall {int(bad[0])} has a zero normal")
        self.normals = a / norms[:, None]
        self.offsets = b / norms
        self.names = list(names) if names is not None else [f"wall_{j}" for j in range(a.shape[0])]
        if len(self.names) != a.shape[0]:
            raise ValueError("one name per wall")

    @classmethod
    def box(cls, lo: np.ndarray, hi: np.ndarray) -> "Workspace":
        """An axis-aligned box from its min and max corners."""
        lo = np.asarray(lo, dtype=float)
        hi = np.asarray(hi, dtype=float)
        normals, offsets, names = [], [], []
        for axis, label in enumerate("xyz"):
            e = np.zeros(3)
            e[axis] = 1.0
            normals += [-e, e]
            offsets += [-lo[axis], hi[axis]]
            names += [f"box.{label}_min", f"box.{label}_max"]
        return cls(np.array(normals), np.array(offsets), names)

    @classmethod
    def from_spec(cls, spec: WorkspaceSpec) -> "Workspace":
        """The walls of a recipe's workspace: the box's six walls, then the half-spaces."""
        normals: list[np.ndarray] = []
        offsets: list[float] = []
        names: list[str] = []
        if spec.box is not None:
            box = cls.box(np.array(spec.box.min), np.array(spec.box.max))
            normals += list(box.normals)
            offsets += list(box.offsets)
            names += box.names
        for i, h in enumerate(spec.half_spaces):
            normals.append(np.asarray(h.normal, dtype=float))
            offsets.append(float(h.offset))
            names.append(f"half_spaces.{i}")
        return cls(np.array(normals), np.array(offsets), names)

    def __len__(self) -> int:
        return int(self.normals.shape[0])

    def signed_distances(self, points: np.ndarray) -> np.ndarray:
        """a_j . p - b_j for points (..., 3) -> (..., m); positive means outside wall j (m)."""
        return np.asarray(points, dtype=float) @ self.normals.T - self.offsets

    def violations(self, points: np.ndarray, margin: float = 0.0) -> tuple[list[int], list[int]]:
        """(indices of points outside some wall, indices of walls some point is outside), sorted."""
        d = self.signed_distances(np.asarray(points, dtype=float).reshape(-1, 3)) > -margin
        return [int(i) for i in np.flatnonzero(d.any(axis=1))], [int(j) for j in np.flatnonzero(d.any(axis=0))]

    def contains(self, points: np.ndarray, margin: float = 0.0) -> bool:
        """True when every point (3,) or (n, 3) is inside every wall by at least `margin` (m)."""
        return bool(np.all(self.signed_distances(np.asarray(points, dtype=float).reshape(-1, 3)) <= -margin))
