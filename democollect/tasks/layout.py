"""Where a recipe's objects and targets start: nominal poses plus the recipe's randomisation.

Pure numpy (no pybullet): the same generator state gives the same layout, and physical
objects never start overlapping one another. The order of the random draws is part of
the contract (recorded seeds replay their layouts): objects in recipe order, each retried
until it fits, then one draw per target in recipe order.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from democollect.geometry import Pose, quat_from_axis_angle, quat_multiply
from democollect.recipes import ObjectSpec, Randomization, Recipe, TargetSpec

CLEARANCE = 0.01  # m kept free between the footprints of two objects
MAX_TRIES = 200


@dataclass(frozen=True)
class Layout:
    """One episode's start: object and target poses, by key, in recipe order."""

    objects: dict[str, Pose]
    targets: dict[str, Pose]

    @property
    def poses(self) -> dict[str, Pose]:
        """Objects and targets together, as the success conditions want them."""
        return {**self.objects, **self.targets}


def _jitter(pose: Pose, r: Randomization, rng: np.random.Generator) -> Pose:
    """Pose moved by a uniform offset in +-r.position and turned by a uniform yaw in +-r.yaw_deg."""
    dp = rng.uniform(-1.0, 1.0, 3) * np.asarray(r.position)
    yaw = np.radians(r.yaw_deg) * rng.uniform(-1.0, 1.0)
    q = quat_multiply(quat_from_axis_angle([0.0, 0.0, 1.0], yaw), pose.orientation)
    return Pose(pose.position + dp, q)


def _radius(spec: ObjectSpec) -> float:
    """Half the diagonal of the object's footprint: a circle it never leaves whatever its yaw."""
    return 0.5 * float(np.hypot(spec.size[0], spec.size[1]))


def sample_objects(recipe: Recipe, rng: np.random.Generator) -> dict[str, Pose]:
    """Start poses of the recipe's objects, randomised, inside the workspace, not overlapping."""
    placed: dict[str, Pose] = {}
    for spec in recipe.objects:
        nominal = spec.pose.to_pose()
        for _ in range(MAX_TRIES):
            pose = _jitter(nominal, spec.randomize, rng)
            if not recipe.workspace.contains(pose.position):
                continue
            clear = all(
                np.linalg.norm(pose.position[:2] - other.position[:2])
                >= _radius(spec) + _radius(recipe.object(k)) + CLEARANCE
                for k, other in placed.items()
            )
            if clear:
                break
        else:
            raise ValueError(
                f"objects.{spec.key}: no start pose found in {MAX_TRIES} tries that is inside the "
                "workspace and clear of the other objects; reduce its randomisation"
            )
        placed[spec.key] = pose
    return placed


def resolve_targets(targets: list[TargetSpec], local: Mapping[str, Pose]) -> dict[str, Pose]:
    """World poses of targets whose `local` pose is an offset from their `relative_to` parent's.

    ValueError when `relative_to` forms a cycle.
    """
    specs: dict[str, TargetSpec] = {t.key: t for t in targets}
    resolved: dict[str, Pose] = {}

    def resolve(key: str, chain: tuple[str, ...]) -> Pose:
        if key in resolved:
            return resolved[key]
        if key in chain:
            raise ValueError(f"targets: relative_to forms a cycle: {' -> '.join(chain + (key,))}")
        parent = specs[key].relative_to
        pose = local[key] if parent is None else resolve(parent, chain + (key,)).compose(local[key])
        resolved[key] = pose
        return pose

    for key in specs:
        resolve(key, ())
    return {t.key: resolved[t.key] for t in targets}


def sample_targets(recipe: Recipe, rng: np.random.Generator) -> dict[str, Pose]:
    """Target poses, randomised; a target with `relative_to` is an offset in its parent's frame."""
    # one draw per target in recipe order, so the draws do not depend on the resolve order
    local = {t.key: _jitter(t.pose.to_pose(), t.randomize, rng) for t in recipe.targets}
    return resolve_targets(recipe.targets, local)


def nominal_targets(recipe: Recipe) -> dict[str, Pose]:
    """Target poses without randomisation (relative_to resolved), in recipe order."""
    return resolve_targets(recipe.targets, {t.key: t.pose.to_pose() for t in recipe.targets})


def sample_layout(recipe: Recipe, rng: np.random.Generator) -> Layout:
    """Objects, then targets, drawn from one generator (the workcell's order)."""
    objects = sample_objects(recipe, rng)
    return Layout(objects, sample_targets(recipe, rng))
