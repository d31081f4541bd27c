"""Is the task done? The recipe's success conditions, evaluated on object and target poses.

Pure geometry on a dict key -> Pose (objects and targets alike), so the sim, replay and
the episode manager all judge success the same way. A key that is missing (an object
not seen) makes its conditions false.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from democollect.geometry import Pose, quat_to_matrix
from democollect.recipes import NearCondition, OnTopCondition, Recipe, SuccessCondition


@dataclass(frozen=True)
class ConditionResult:
    """One condition's verdict, with a short reason a person can read."""

    condition: SuccessCondition
    ok: bool
    detail: str


def _size(recipe: Recipe, key: str) -> np.ndarray:
    for spec in (*recipe.objects, *recipe.targets):
        if spec.key == key:
            return np.asarray(spec.size, dtype=float)
    raise KeyError(key)


def half_height(size: np.ndarray, pose: Pose) -> float:
    """Half the world-z extent of a box of this size in this pose (a tilted box stands taller)."""
    r = quat_to_matrix(pose.orientation)
    return 0.5 * float(np.abs(r[2, :]) @ np.asarray(size, dtype=float))


def _near(c: NearCondition, poses: dict[str, Pose]) -> ConditionResult:
    d = poses[c.object].distance(poses[c.target])
    return ConditionResult(c, d <= c.tolerance, f"{c.object} is {d * 100:.1f} cm from {c.target} (<= {c.tolerance * 100:.1f})")


def _on_top(c: OnTopCondition, recipe: Recipe, poses: dict[str, Pose]) -> ConditionResult:
    obj, base = poses[c.object], poses[c.base]
    obj_size, base_size = _size(recipe, c.object), _size(recipe, c.base)
    expected = half_height(obj_size, obj) + half_height(base_size, base)
    dz = float(obj.position[2] - base.position[2])
    # horizontally over the base: the object's centre inside the base's footprint (base frame)
    local = base.inverse().transform_points(obj.position[None, :])[0]
    over = abs(local[0]) <= base_size[0] / 2 and abs(local[1]) <= base_size[1] / 2
    ok = over and abs(dz - expected) <= c.tolerance
    return ConditionResult(
        c, ok, f"{c.object} is {dz * 100:.1f} cm above {c.base} (expect {expected * 100:.1f} +- {c.tolerance * 100:.1f}), "
        f"{'over' if over else 'not over'} it"
    )


def evaluate_conditions(recipe: Recipe, poses: dict[str, Pose]) -> list[ConditionResult]:
    """Each of the recipe's success conditions, in recipe order."""
    out: list[ConditionResult] = []
    for c in recipe.success:
        other = c.target if isinstance(c, NearCondition) else c.base
        missing = [k for k in (c.object, other) if k not in poses]
        if missing:
            out.append(ConditionResult(c, False, f"not seen: {', '.join(missing)}"))
        elif isinstance(c, NearCondition):
            out.append(_near(c, poses))
        elif isinstance(c, OnTopCondition):
            out.append(_on_top(c, recipe, poses))
        else:  # a new condition type the recipe schema allowed but this file does not know
            raise TypeError(f"unknown success condition {type(c).__name__}")
    return out


def is_success(recipe: Recipe, poses: dict[str, Pose]) -> bool:
    """True when every success condition of the recipe holds."""
    return all(r.ok for r in evaluate_conditions(recipe, poses))
