"""Many objects' states as one array: the keys in a list, the states in one (n, 13) array.

Each row is position (3), quaternion x, y, z, w (4), velocity (3), angular velocity (3),
world frame. `KeyedRows` is a read-only sequence that makes an item (an ObjectUpdate for the
link, an ObjectState for a tracker) only when one is asked for, so code that reads the
array whole (`keys`, `rows`) pays a few numpy calls for thousands of objects.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from typing import Generic, TypeVar, overload

import numpy as np

ROW_FLOATS = 13  # position 3, quaternion 4, velocity 3, angular velocity 3

T = TypeVar("T")


class KeyedRows(Sequence[T], Generic[T]):
    """`keys[i]`'s state is `rows[i]`; subclasses say what an item is (`_item`)."""

    __slots__ = ("keys", "rows")

    def __init__(self, keys: list[str], rows: np.ndarray) -> None:
        rows = np.asarray(rows, dtype=float).reshape(-1, ROW_FLOATS)
        if rows.shape[0] != len(keys):
            raise ValueError(f"{len(keys)} keys but {rows.shape[0]} rows")
        self.keys = keys
        self.rows = rows

    def _item(self, key: str, row: np.ndarray) -> T:
        raise NotImplementedError

    def __len__(self) -> int:
        return len(self.keys)

    @overload
    def __getitem__(self, i: int) -> T: ...

    @overload
    def __getitem__(self, i: slice) -> "KeyedRows[T]": ...

    def __getitem__(self, i):  # type: ignore[no-untyped-def]
        if isinstance(i, slice):
            return type(self)(self.keys[i], self.rows[i])
        return self._item(self.keys[i], self.rows[i])

    def __iter__(self) -> Iterator[T]:
        for i in range(len(self.keys)):
            yield self[i]

    def __repr__(self) -> str:
        return f"{type(self).__name__}({len(self.keys)} objects)"
