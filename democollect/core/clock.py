"""The station core's clocks: wall time for live sessions, sim time for runs that need no person.

The core asks its clock three things: what time it is (monotonic seconds, the loop's
schedule), what to stamp a recorded message with (int64 ns), and to wait until a deadline
or until the transport has input. A `WallClock` really waits. A `SimClock` jumps: time
moves only when the loop waits, and it runs the timers scheduled on it (a simulated
headset's frames) at their times on the way, so a minute of teleop runs in seconds and
the same seed gives the same run.
"""

from __future__ import annotations

import heapq
import itertools
import time
from collections.abc import Callable
from typing import Protocol

SIM_EPOCH_NS = 1_700_000_000_000_000_000  # a realistic wall-clock epoch for sim-time log times


class Readable(Protocol):
    """What a clock waits on: the transport's `wait_readable`."""

    def wait_readable(self, timeout_s: float) -> bool:
        """Block up to `timeout_s`; True when input is pending."""


class Clock(Protocol):
    """Time for the station core."""

    def now(self) -> float:
        """Monotonic seconds: the loop's schedule."""

    def time_ns(self) -> int:
        """The log time of a message recorded now (ns)."""

    def wait(self, source: Readable, until: float) -> None:
        """Return when `source` has input or at `until` (`now()` seconds), whichever is first."""


class WallClock:
    """Real time: time.monotonic for the schedule, time.time_ns for log times."""

    def now(self) -> float:
        """time.monotonic()."""
        return time.monotonic()

    def time_ns(self) -> int:
        """time.time_ns()."""
        return time.time_ns()

    def wait(self, source: Readable, until: float) -> None:
        """Block on the source until input or the deadline."""
        timeout = until - time.monotonic()
        if timeout > 0:
            source.wait_readable(timeout)


class SimClock:
    """Simulated time, advanced by waiting; runs scheduled timers in time order.

    `schedule(t, fn)` runs fn() when the clock reaches t (fn may schedule again). A wait
    returns as soon as a timer has made input pending, so the core answers at the time
    the input arrived.
    """

    def __init__(self, epoch_ns: int = SIM_EPOCH_NS) -> None:
        self.t = 0.0
        self.epoch_ns = epoch_ns
        self._timers: list[tuple[float, int, Callable[[], None]]] = []
        self._order = itertools.count()

    def now(self) -> float:
        """Seconds of sim time."""
        return self.t

    def time_ns(self) -> int:
        """The epoch plus sim time."""
        return self.epoch_ns + int(round(self.t * 1e9))

    def schedule(self, t: float, fn: Callable[[], None]) -> None:
        """Run fn() at sim time t (now, if t is past)."""
        heapq.heappush(self._timers, (max(t, self.t), next(self._order), fn))

    def wait(self, source: Readable, until: float) -> None:
        """Run due timers up to `until`; stop early once the source has input."""
        while not source.wait_readable(0.0):
            if not self._timers or self._timers[0][0] > until:
                self.t = max(self.t, until)
                return
            t, _, fn = heapq.heappop(self._timers)
            self.t = max(self.t, t)
            fn()
