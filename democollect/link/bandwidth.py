"""A bandwidth cap on what the station sends: a token bucket the sender spends from.

Tokens (bytes) accrue at the cap's rate up to `burst_s` worth; every byte sent is spent.
The station asks `available()` before it fills an update's object part, so over any span
of time it sends at most the cap times that span plus one burst (the fixed part of an
update, about 100 bytes, goes even when the bucket is empty, and is paid back from the
next tokens).
"""

from __future__ import annotations

import time
from collections.abc import Callable

MIN_BITS_PER_S = 100_000  # below this the updates' fixed parts alone would not fit


class BandwidthCap:
    """At most `bits_per_s` on average, with bursts of `burst_s` worth."""

    def __init__(self, bits_per_s: float, burst_s: float = 0.01, clock: Callable[[], float] = time.monotonic) -> None:
        if not bits_per_s >= MIN_BITS_PER_S:
            raise ValueError(f"a bandwidth cap must be at least {MIN_BITS_PER_S} bits/s, got {bits_per_s}")
        self.bits_per_s = float(bits_per_s)
        self.rate = self.bits_per_s / 8.0  # bytes/s
        self.capacity = self.rate * burst_s
        self._clock = clock
        self._tokens = 0.0
        self._t = clock()

    def available(self) -> int:
        """Bytes that may go now (0 when the bucket is empty or owed)."""
        self._refill()
        return max(0, int(self._tokens))

    def spend(self, n: int) -> None:
        """Count `n` bytes sent."""
        self._refill()
        self._tokens -= n

    def _refill(self) -> None:
        now = self._clock()
        self._tokens = min(self.capacity, self._tokens + (now - self._t) * self.rate)
        self._t = now
