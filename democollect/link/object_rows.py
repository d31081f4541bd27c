"""Object updates held as one array, for scenes of thousands of objects.

`ObjectRows` is a sequence of `ObjectUpdate` (what `StationUpdate.objects` holds) that
keeps the keys in a list and the states in one (n, 13) float array - position (3),
quaternion x, y, z, w (4), velocity (3), angular velocity (3), world frame - and makes an
`ObjectUpdate` only when one is asked for. The scene sync fills it and the codecs read and
write the array whole, so an update of 1,000 objects costs a few numpy calls, not 1,000
Python objects.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from typing import overload

import numpy as np

from democollect.geometry import Pose
from democollect.link.messages import ObjectUpdate

ROW_FLOATS = 13  # position 3, quaternion 4, velocity 3, angular velocity 3


class ObjectRows(Sequence[ObjectUpdate]):
    """`keys[i]`'s state is `rows[i]` (world frame); items are `ObjectUpdate`s made on demand."""

    __slots__ = ("keys", "rows")

    def __init__(self, keys: list[str], rows: np.ndarray) -> None:
        rows = np.asarray(rows, dtype=float).reshape(-1, ROW_FLOATS)
        if rows.shape[0] != len(keys):
            raise ValueError(f"{len(keys)} keys but {rows.shape[0]} rows")
        self.keys = keys
        self.rows = rows

    def __len__(self) -> int:
        return len(self.keys)

    @overload
    def __getitem__(self, i: int) -> ObjectUpdate: ...

    @overload
    def __getitem__(self, i: slice) -> "ObjectRows": ...

    def __getitem__(self, i):  # type: ignore[no-untyped-def]
        if isinstance(i, slice):
            return ObjectRows(self.keys[i], self.rows[i])
        r = self.rows[i]
        return ObjectUpdate(self.keys[i], Pose.trusted(r[0:3], r[3:7]), r[7:10], r[10:13])

    def __iter__(self) -> Iterator[ObjectUpdate]:
        for i in range(len(self.keys)):
            yield self[i]

    def __eq__(self, other: object) -> bool:
        if isinstance(other, ObjectRows):
            return self.keys == other.keys and np.array_equal(self.rows, other.rows)
        if isinstance(other, list):
            return list(self) == other
        return NotImplemented

    def __repr__(self) -> str:
        return f"ObjectRows({len(self.keys)} objects)"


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
