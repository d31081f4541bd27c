"""Object updates held as one array, for scenes of thousands of objects.

`ObjectRows` is a sequence of `ObjectUpdate` (what `StationUpdate.objects` holds) that
keeps the keys in a list and the states in one (n, 13) float array - position (3),
quaternion x, y, z, w (4), velocity (3), angular velocity (3), world frame - and makes an
`ObjectUpdate` only when one is asked for. The scene sync fills it and the codecs read and
write the array whole, so an update of 1,000 objects costs a few numpy calls, not 1,000
Python objects.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from democollect.geometry import Pose
from democollect.keyed_rows import ROW_FLOATS, KeyedRows
from democollect.link.messages import ObjectUpdate

__all__ = ["ROW_FLOATS", "ObjectRows", "keys_of", "rows_of"]


class ObjectRows(KeyedRows[ObjectUpdate]):
    """`keys[i]`'s state is `rows[i]` (world frame); items are `ObjectUpdate`s made on demand."""

    __slots__ = ()

    def _item(self, key: str, row: np.ndarray) -> ObjectUpdate:
        return ObjectUpdate(key, Pose.trusted(row[0:3], row[3:7]), row[7:10], row[10:13])

    def __eq__(self, other: object) -> bool:
        if isinstance(other, ObjectRows):
            return self.keys == other.keys and np.array_equal(self.rows, other.rows)
        if isinstance(other, list):
            return list(self) == other
        return NotImplemented


def keys_of(objects: Sequence[ObjectUpdate]) -> list[str]:
    """The keys of any sequence of object updates (ObjectRows: its list, no object made each)."""
    if isinstance(objects, ObjectRows):
        return objects.keys
    return [o.key for o in objects]


def rows_of(objects: Sequence[ObjectUpdate]) -> np.ndarray:
    """The (n, 13) world rows of any sequence of object updates (ObjectRows: its array, no copy)."""
    if isinstance(objects, ObjectRows):
        return objects.rows
    if not objects:
        return np.zeros((0, ROW_FLOATS))
    parts = []
    for o in objects:
        parts += (o.pose.position, o.pose.orientation, o.velocity, o.angular_velocity)
    try:
        return np.concatenate(parts).reshape(len(objects), ROW_FLOATS)
    except ValueError as err:
        raise ValueError(f"object update with a badly shaped pose or velocity: {err}") from None
