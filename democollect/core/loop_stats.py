"""Counters and recent timings of the station core (for the status view and the benchmarks)."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field


@dataclass
class LoopStats:
    """What the core counted; update times are the clock's, in ns."""

    goals_received: int = 0
    goals_applied: int = 0
    wall_hits: int = 0
    updates_sent: int = 0
    iterations: int = 0
    robot_time_s: float = 0.0  # robot time advanced by control ticks
    advance_cpu_s: float = 0.0  # this process's CPU time spent advancing it (physics, IK, motors)
    update_times_ns: deque = field(default_factory=lambda: deque(maxlen=100_000))
    goal_to_command_ns: deque = field(default_factory=lambda: deque(maxlen=100_000))

    def rate_hz(self, window_s: float = 2.0) -> float:
        """Scene updates per second over the last `window_s`."""
        if len(self.update_times_ns) < 2:
            return 0.0
        last = self.update_times_ns[-1]
        n = 0
        for t in reversed(self.update_times_ns):
            if last - t > window_s * 1e9:
                break
            n += 1
        span = (last - self.update_times_ns[-n]) / 1e9 if n > 1 else 0.0
        return (n - 1) / span if span > 0 else 0.0
