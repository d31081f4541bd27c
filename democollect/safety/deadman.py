"""The link's deadman: no goal for `timeout` seconds means the link is lost.

It only keeps time: `feed` on every usable goal, `fire` each loop iteration. `fire` returns
True once per silence (the moment the silence exceeds the timeout); the next `feed` re-arms
it. What a lost link does to the robot (hold) is decided by the SafetyFilter.
"""

from __future__ import annotations

import math


class Deadman:
    """Watches the time since the last goal."""

    def __init__(self, timeout: float) -> None:
        if not (math.isfinite(timeout) and timeout > 0):
            raise ValueError(f"link_timeout must be a positive number of seconds, got {timeout}")
        self.timeout = float(timeout)
        self._last = 0.0
        self._tripped = False

    def arm(self, now_s: float) -> None:
        """Start timing from now, as if a goal had just arrived."""
        self._last = now_s
        self._tripped = False

    def silent_for(self, now_s: float) -> float:
        """Seconds since the last goal (or since arm)."""
        return max(0.0, now_s - self._last)

    def expired(self, now_s: float) -> bool:
        """The silence is longer than the timeout."""
        return self.silent_for(now_s) > self.timeout

    def feed(self, now_s: float) -> float:
        """A goal arrived: returns the silence it ended (s) and re-arms."""
        gap = self.silent_for(now_s)
        self._last = max(self._last, now_s)
        self._tripped = False
        return gap

    def fire(self, now_s: float) -> bool:
        """True exactly once per silence, when it first exceeds the timeout."""
        if self._tripped or not self.expired(now_s):
            return False
        self._tripped = True
        return True

    @property
    def tripped(self) -> bool:
        """The current silence has already fired."""
        return self._tripped
