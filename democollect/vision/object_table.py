"""Many tracked objects as one array: what a tracker of thousands of objects reports.

`ObjectTable` is a sequence of `ObjectState` (what `ObjectTracker.update` returns) that
holds the keys in a list and the states in one (n, 13) float array - position (3),
quaternion x, y, z, w (4), velocity (3), angular velocity (3), world frame - making an
`ObjectState` only when one is asked for. The scene sync and the recording read the array
whole (`keys`, `rows`), so 10,000 objects cost a few numpy calls a tick.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from typing import overload

import numpy as np

from democollect.geometry import Pose
from democollect.vision.base import ObjectState


class ObjectTable(Sequence[ObjectState]):
    """`keys[i]`'s state is `rows[i]`; every object in it is visible."""

    __slots__ = ("keys", "rows")

    def __init__(self, keys: list[str], rows: np.ndarray) -> None:
        rows = np.asarray(rows, dtype=float).reshape(-1, 13)
        if rows.shape[0] != len(keys):
            raise ValueError(f"{len(keys)} keys but {rows.shape[0]} rows")
        self.keys = keys
        self.rows = rows

    def __len__(self) -> int:
        return len(self.keys)

    @overload
    def __getitem__(self, i: int) -> ObjectState: ...

    @overload
    def __getitem__(self, i: slice) -> "ObjectTable": ...

    def __getitem__(self, i):  # type: ignore[no-untyped-def]
        if isinstance(i, slice):
            return ObjectTable(self.keys[i], self.rows[i])
        r = self.rows[i]
        return ObjectState(self.keys[i], Pose.trusted(r[0:3].copy(), r[3:7].copy()), r[7:10].copy(), r[10:13].copy())

    def __iter__(self) -> Iterator[ObjectState]:
        for i in range(len(self.keys)):
            yield self[i]

    def __repr__(self) -> str:
        return f"ObjectTable({len(self.keys)} objects)"
