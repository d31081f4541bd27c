"""Memory of the last long key list sent or received, so an unchanged one costs a byte compare.

Every headset frame lists every key in the headset's scene (docs/protocol.md, part 1,
section 5): with 10,000 objects that is 10,000 strings a frame, 90 frames a second, on
both sides of the link, and it changes only when an object comes or goes. A `keys` block
is self-delimiting (its count comes first), so bytes equal to the last block decode to
the same list, and a list equal to the last one encodes to the same bytes.
"""

from __future__ import annotations

from collections.abc import Callable

MIN_CACHED = 64  # shorter lists are cheaper to code again than to compare


class KeyBlockCache:
    """The last (keys, block bytes) pair, one cache per field (known keys of frames, say)."""

    __slots__ = ("_keys", "_block", "_list")

    def __init__(self) -> None:
        self._keys: tuple[str, ...] = ()
        self._block = b""
        self._list: list[str] = []

    def encoded(self, keys: list[str], encode: Callable[[list[str]], bytes]) -> bytes:
        """The block of `keys`: the last one again if `keys` are the same."""
        if len(keys) < MIN_CACHED:
            return encode(keys)
        if len(keys) != len(self._keys) or tuple(keys) != self._keys:
            self._keys, self._block = tuple(keys), encode(keys)
        return self._block

    def decoded(self, buf: bytes, offset: int, decode: Callable[[], tuple[list[str], int]]) -> tuple[list[str], int]:
        """(keys, end offset) of the block at `offset` of `buf`: the last list again (shared:
        do not change it) when the bytes there equal the last block, else `decode()`."""
        block = self._block
        if block and buf[offset:offset + len(block)] == block:
            return self._list, offset + len(block)
        keys, end = decode()
        if len(keys) >= MIN_CACHED:
            self._block, self._list = bytes(buf[offset:end]), keys
        return keys, end
