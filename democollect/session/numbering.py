"""Episode numbers and file names in a task folder, and the control loop's measured rate.

Files are `episode_NNNN_<UTC stamp>.mcap`. A session's first number is one more than the
highest already in the folder (a recovered copy, `*.recovered.mcap`, counts too), so a
second session into the same folder continues the count and `episode_0001_*.mcap` names
one file. A LeRobot export of the whole folder takes the files in name order: dataset
episode i is the i-th file exported (episode_{i+1:04d} when every file was exported).
"""

from __future__ import annotations

import re
from collections import deque
from pathlib import Path

_NAME = re.compile(r"^episode_(\d{4,})_")


def episode_number(path: Path) -> int | None:
    """The episode number in a recording's file name (None for another name)."""
    m = _NAME.match(path.name)
    return int(m.group(1)) if m else None


def next_episode_number(task_dir: Path) -> int:
    """One more than the highest episode number of the files in `task_dir` (1 for none)."""
    if not task_dir.is_dir():
        return 1
    numbers = [n for f in task_dir.iterdir() if f.suffix == ".mcap" and (n := episode_number(f)) is not None]
    return max(numbers, default=0) + 1


def episode_path(task_dir: Path, number: int, stamp: str) -> Path:
    """A new file for episode `number`: never the name of one that exists."""
    path = task_dir / f"episode_{number:04d}_{stamp}.mcap"
    k = 2
    while path.exists():  # the same number re-recorded within one second
        path = task_dir / f"episode_{number:04d}_{stamp}_{k}.mcap"
        k += 1
    return path


class ControlRate:
    """Control ticks per second, seen from outside the loop: robot time advances once per tick.

    The core's own rate figure counts scene updates sent, which are none until a headset
    is heard; this one is true from the first tick, headset or not.
    """

    def __init__(self, window_s: float = 2.0) -> None:
        self.window_s = window_s
        self._ticks: deque[float] = deque(maxlen=4096)
        self._robot_time = None

    def note(self, robot_time_s: float, now: float) -> None:
        """After a loop step: `robot_time_s` is the core's running total of robot time."""
        if self._robot_time is not None and robot_time_s > self._robot_time:
            self._ticks.append(now)
        self._robot_time = robot_time_s

    def rate_hz(self) -> float:
        """Ticks per second over the last `window_s` (0 before two ticks)."""
        ticks = self._ticks
        if len(ticks) < 2:
            return 0.0
        last = ticks[-1]
        n = 0
        for t in reversed(ticks):
            if last - t > self.window_s:
                break
            n += 1
        span = last - ticks[-n] if n > 1 else 0.0
        return (n - 1) / span if span > 0 else 0.0
