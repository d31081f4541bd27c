"""How many bytes the object part of the next station update may take, and what an object costs.

The scene sync (scene_sync.py) fills an update up to its budget; the station's link
(station_link.py) gives the budget of its protocol, less under a bandwidth cap.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from democollect.link.fragments import MAX_FRAGMENT_PAYLOAD

# v1: at most this many fragments a station update (38,400 bytes; docs/protocol.md, part 1, section 8: a
# headset needs up to 64), so no update outgrows a headset's reassembly or receive buffer.
V1_MAX_FRAGMENTS = 32
V1_FIXED_BYTES = 128  # the update's fixed part and counts, a generous bound


@dataclass(frozen=True, slots=True)
class SceneBudget:
    """Bytes for objects in one update; per-object costs on top of the key's UTF-8 bytes."""

    bytes: int
    record_bytes: int = 53  # v1: key length byte + 13 f32
    create_bytes: int = 32  # v1: three length bytes + 7 f32 (the key counted twice: its update too)
    delete_bytes: int = 1  # v1: the key's length byte

    def capped(self, limit: int) -> "SceneBudget":
        """The same costs with at most `limit` bytes (never below 0)."""
        return replace(self, bytes=max(0, min(self.bytes, int(limit))))


V1_BUDGET = SceneBudget(V1_MAX_FRAGMENTS * MAX_FRAGMENT_PAYLOAD - V1_FIXED_BYTES)
# The text protocol (text_codec.py): an object line of 13 numbers of up to 6 significant digits
# and their separators is about 100 bytes besides the key until one is measured (the station's
# link then prices a line at the longest the packer made in its last message: still objects'
# lines of zeros are shorter, moving blocks' average about 120 and reach 135); a `_newItem` line 45.
OPENVR_BUDGET = SceneBudget(65_507 - 300, record_bytes=100, create_bytes=45, delete_bytes=13)
