"""Virtual walls: is an end-effector configuration inside the workspace, and how far can it go?

`WallGuard.check` transforms every polytope point by the pose (at the given width) and
tests it against every wall, as the reference system does. `WallGuard.clamp` finds the
last safe configuration on the path from a safe start towards an unsafe goal; `slide`
then spends the rest of the goal's translation along the walls that stopped it, so the hand
slides along a wall instead of sticking to it.

The path search samples the path `SAMPLES` points at a time (vectorised), takes the first
unsafe sample, and refines between it and the sample before until no polytope point can
move more than `tol` (default 0.5 mm) within the bracket. The result is always a checked
safe configuration, and (when the goal is unsafe) within `tol` of a configuration that
crosses a wall.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from democollect.geometry import Pose
from democollect.safety.ee_polytope import EEPolytope
from democollect.safety.path import Config, distance, interpolate, quat_matrix, quats_to_matrices, rotation_angle
from democollect.safety.workspace import Workspace

SAMPLES = 16
DEFAULT_TOL = 0.5e-3
#: "Inside" means at least this far inside every wall (m), so that a command re-checked
#: with other floating-point arithmetic (e.g. geometry.Pose) is still inside.
INSIDE_EPS = 1e-9

_NO_POINTS = np.zeros((0, 3))
_NO_POINTS.setflags(write=False)

# A predicate over signed distances (k, n, m) -> allowed (k,).
Predicate = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class WallCheck:
    """Result of checking one configuration against the walls."""

    safe: bool
    vertex_indices: list[int] = field(default_factory=list)
    wall_indices: list[int] = field(default_factory=list)
    violating_points: np.ndarray = field(default_factory=lambda: _NO_POINTS)
    worst: float = 0.0  # largest signed distance of any point outside any wall (m); <= 0 when safe


@dataclass(frozen=True)
class PathResult:
    """Furthest allowed point on a path: its fraction, configuration, and the walls hit just beyond it."""

    fraction: float
    config: Config
    walls: list[int]
    blocked: bool


class WallGuard:
    """The walls of a workspace applied to an end-effector polytope."""

    def __init__(self, workspace: Workspace, polytope: EEPolytope) -> None:
        self.workspace = workspace
        self.polytope = polytope
        # Walls as one (4, m) matrix over homogeneous points: d = [x, y, z, 1] @ _walls_h.
        self._walls_h = np.vstack([workspace.normals.T, -workspace.offsets[None, :]])
        self._local_h_width: float | None = None
        self._local_h = np.ones((polytope.n, 4))

    # -- evaluation ---------------------------------------------------------------------

    def signed_distances(self, pos: np.ndarray, quats: np.ndarray, widths: np.ndarray) -> np.ndarray:
        """Signed distances (k, n, m) of the n points from the m walls for k configurations."""
        local = self.polytope.local_vertices_batch(widths)  # (k, n, 3)
        rot = quats_to_matrices(quats)  # (k, 3, 3)
        world = np.matmul(local, rot.transpose(0, 2, 1)) + pos[:, None, :]
        return world @ self.workspace.normals.T - self.workspace.offsets

    def distances_one(self, c: Config) -> np.ndarray:
        """Signed distances (n, m) for one configuration (the fast path for a single check)."""
        if c.w != self._local_h_width:  # widths repeat from goal to goal: keep the last one
            self._local_h[:, :3] = self.polytope.local_vertices(c.w)
            self._local_h_width = c.w
        x, y, z, w = c.q.tolist()
        px, py, pz = c.p.tolist()
        # Transposed homogeneous transform of the pose, rows: R^T columns..., then the translation.
        t_t = np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0.0],
                [2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0.0],
                [2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0.0],
                [px, py, pz, 1.0],
            ]
        )
        return self._local_h @ (t_t @ self._walls_h)

    def is_safe(self, c: Config) -> bool:
        """Every point inside every wall (by INSIDE_EPS)."""
        return bool(self.distances_one(c).max() <= -INSIDE_EPS)

    def wall_excess(self, c: Config) -> np.ndarray:
        """Per wall, how far (m) the furthest point is outside it (0 when none is), shape (m,)."""
        return np.maximum(self.distances_one(c).max(axis=0), 0.0)

    def check_config(self, c: Config) -> WallCheck:
        """Which points of configuration c are outside which walls."""
        d = self.distances_one(c)
        worst = float(d.max())
        if worst <= -INSIDE_EPS:
            return WallCheck(True, worst=worst)
        out = d > -INSIDE_EPS
        verts = np.flatnonzero(out.any(axis=1))
        local = self.polytope.local_vertices(c.w)[verts]
        points = local @ quat_matrix(c.q).T + c.p
        return WallCheck(
            False,
            [int(i) for i in verts],
            [int(j) for j in np.flatnonzero(out.any(axis=0))],
            points,
            worst,
        )

    def check(self, pose: Pose, gripper_width: float) -> WallCheck:
        """Check a pose and gripper width against the walls."""
        return self.check_config(Config.from_pose(pose, gripper_width))

    # -- path search --------------------------------------------------------------------

    def travel_per_fraction(self, a: Config, b: Config) -> float:
        """Upper bound (m) on how far any polytope point moves along the whole path a -> b."""
        r = self.polytope.radius_bound(max(a.w, b.w))
        return distance(a, b) + r * rotation_angle(a.q, b.q) + 0.5 * abs(b.w - a.w)

    def furthest(self, a: Config, b: Config, allowed: Predicate, tol: float = DEFAULT_TOL) -> PathResult:
        """Furthest point of the path a -> b before the first sample that is not `allowed`.

        `a` itself is assumed allowed. Samples the path SAMPLES points at a time and refines
        the bracket around the first disallowed sample until it spans less than `tol` of
        polytope-point travel.
        """
        travel = self.travel_per_fraction(a, b)
        if travel > tol:
            # Already pressed against a wall (the usual case while an operator pushes into one):
            # one check a hair along the path settles it without sampling the whole path.
            s_eps = 0.999 * tol / travel
            pos, quats, widths = interpolate(a, b, np.array([s_eps]))
            d = self.signed_distances(pos, quats, widths)
            if not allowed(d)[0]:
                return PathResult(0.0, a, [int(j) for j in np.flatnonzero((d[0] > -INSIDE_EPS).any(axis=0))], True)
        lo, hi = 0.0, 1.0
        hit: np.ndarray | None = None
        first = True
        while True:
            span = hi - lo
            s = lo + span * np.arange(1, SAMPLES + 1) / SAMPLES
            if not first:
                s = s[:-1]  # hi is already known to be disallowed
            pos, quats, widths = interpolate(a, b, s)
            d = self.signed_distances(pos, quats, widths)
            ok = allowed(d)
            bad = np.flatnonzero(~ok)
            if bad.size == 0:
                if first:
                    return PathResult(1.0, b, [], False)
                lo = float(s[-1])
            else:
                k = int(bad[0])
                hit = d[k]
                hi = float(s[k])
                lo = float(s[k - 1]) if k > 0 else lo
            first = False
            if (hi - lo) * travel < tol:
                break
        if lo <= 0.0:
            cfg = a
        else:
            pos, quats, widths = interpolate(a, b, np.array([lo]))
            cfg = Config(pos[0], quats[0], float(widths[0]))
        walls = [int(j) for j in np.flatnonzero((hit > -INSIDE_EPS).any(axis=0))] if hit is not None else []
        return PathResult(lo, cfg, walls, True)

    @staticmethod
    def safe_predicate(d: np.ndarray) -> np.ndarray:
        """Allowed = every point inside every wall (by INSIDE_EPS)."""
        return np.all(d <= -INSIDE_EPS, axis=(1, 2))

    def no_worse_predicate(self, current: Config) -> Predicate:
        """Allowed = safe, or no wall is crossed further than at `current` (for getting back inside)."""
        excess = np.maximum(self.distances_one(current).max(axis=0), -INSIDE_EPS)
        excess[excess > 0.0] += 1e-12  # float noise of a move along an outside wall is not "further out"

        def allowed(d: np.ndarray) -> np.ndarray:
            return np.all(np.maximum(d.max(axis=1), -INSIDE_EPS) <= excess[None, :], axis=1)

        return allowed

    def clamp(self, start: Config, goal: Config, tol: float = DEFAULT_TOL) -> PathResult:
        """Last safe configuration on the path from a safe `start` to `goal` (the `clamp` mode)."""
        return self.furthest(start, goal, self.safe_predicate, tol)

    def slide(self, start: Config, goal: Config, tol: float = DEFAULT_TOL, passes: int = 2) -> PathResult:
        """Clamp, then move the rest of the goal's translation along the walls that stopped it.

        The remaining translation loses its components into the blocking walls (projected
        onto the walls' common tangent directions); orientation and width stay where the
        clamp stopped them. Up to `passes` slides (the second one handles corners).
        The distance from the goal's position never grows with a slide.
        """
        res = self.clamp(start, goal, tol)
        if not res.blocked:
            return res
        current = res
        walls = set(res.walls)
        for _ in range(passes):
            r = goal.p - current.config.p
            n = self.workspace.normals[sorted(walls)] if walls else np.zeros((0, 3))
            active = n[n @ r > 0.0] if n.size else n
            r = _project_out(r, active)
            if math.sqrt(float(r @ r)) < tol:
                break
            end = Config(current.config.p + r, current.config.q, current.config.w)
            step = self.furthest(current.config, end, self.safe_predicate, tol)
            current = PathResult(res.fraction, step.config, sorted(walls | set(step.walls)), True)
            if not step.blocked:
                break
            walls |= set(step.walls)
        return current


def _project_out(r: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """r without its part in the span of `normals` (k, 3): the orthogonal projection onto their common tangent space."""
    k = normals.shape[0]
    if k == 0:
        return r
    if k == 1:
        n = normals[0]
        return r - float(n @ r) * n
    gram = normals @ normals.T
    if k >= 3 or abs(np.linalg.det(gram)) < 1e-12:
        coef, *_ = np.linalg.lstsq(normals.T, r, rcond=None)  # degenerate or 3 walls: general case
    else:
        coef = np.linalg.solve(gram, normals @ r)
    return r - normals.T @ coef
