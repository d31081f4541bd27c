"""Many tracked objects as one array: what a tracker of thousands of objects reports.

`ObjectTable` is a sequence of `ObjectState` (what `ObjectTracker.update` returns) that
holds the keys in a list and the states in one (n, 13) float array - position (3),
quaternion x, y, z, w (4), velocity (3), angular velocity (3), world frame - making an
`ObjectState` only when one is asked for. The scene sync and the recording read the array
whole (`keys`, `rows`), so 10,000 objects cost a few numpy calls a tick.
"""

from __future__ import annotations

import numpy as np

from democollect.geometry import Pose
from democollect.keyed_rows import KeyedRows
from democollect.vision.base import ObjectState


class ObjectTable(KeyedRows[ObjectState]):
    """`keys[i]`'s state is `rows[i]`; every object in it is visible."""

    __slots__ = ()

    def _item(self, key: str, row: np.ndarray) -> ObjectState:
        return ObjectState(key, Pose.trusted(row[0:3].copy(), row[3:7].copy()), row[7:10].copy(), row[10:13].copy())
