"""Box geometry the conditions and the plan hints share: sizes by key, heights as posed."""

from __future__ import annotations

import numpy as np

from democollect.geometry import Pose, quat_to_matrix
from democollect.recipes import Recipe


def half_height(size: np.ndarray, pose: Pose) -> float:
    """Half the world-z extent of a box of this size in this pose (a tilted box stands taller)."""
    r = quat_to_matrix(pose.orientation)
    return 0.5 * float(np.abs(r[2, :]) @ np.asarray(size, dtype=float))


def size_of(recipe: Recipe, key: str) -> np.ndarray:
    """Size [x, y, z] (m) of the recipe's object or target `key`; KeyError if it has none."""
    for spec in (*recipe.objects, *recipe.targets):
        if spec.key == key:
            return np.asarray(spec.size, dtype=float)
    raise KeyError(key)
