"""Recent end-effector poses, so a wrist camera's frame is placed where the hand was when it was captured.

On hardware the camera threads detect tags while the loop drives the arm. The loop adds
the measured end-effector pose at every control tick (`EePoseSampler` wraps the rig's
tracker, whose update the core calls each tick, so no other thread touches the backend);
a camera thread asks for the pose at its frame's capture time and gets it interpolated
between the two samples around it. A frame newer than the last sample by more than
`max_extrapolation_s`, or older than what is kept, is not placed (the caller counts it).
"""

from __future__ import annotations

import bisect
import threading
from collections import deque
from typing import Protocol

from democollect.geometry import Pose
from democollect.vision.base import ObjectState, ObjectTracker


class _Arm(Protocol):
    def get_pose(self) -> Pose: ...


class PoseHistory:
    """Timed poses of the end effector (implements cameras.base.LinkPoses for the link "ee")."""

    def __init__(self, keep_s: float = 2.0, max_extrapolation_s: float = 0.05) -> None:
        self.keep_ns = int(keep_s * 1e9)
        self.max_extrapolation_ns = int(max_extrapolation_s * 1e9)
        self._t: deque[int] = deque()
        self._poses: deque[Pose] = deque()
        self._lock = threading.Lock()

    def add(self, t_ns: int, pose: Pose) -> None:
        """The end effector's pose measured at `t_ns` (station clock); older samples are dropped."""
        with self._lock:
            if self._t and t_ns <= self._t[-1]:
                return
            self._t.append(t_ns)
            self._poses.append(pose)
            while self._t and self._t[0] < t_ns - self.keep_ns:
                self._t.popleft()
                self._poses.popleft()

    def link_pose(self, link: str, t_ns: int) -> Pose | None:
        """The end effector's pose at `t_ns`, interpolated; None when out of the history's reach."""
        if link != "ee":
            return None
        with self._lock:
            if not self._t or t_ns < self._t[0]:
                return None
            if t_ns >= self._t[-1]:
                return self._poses[-1] if t_ns - self._t[-1] <= self.max_extrapolation_ns else None
            i = bisect.bisect_right(self._t, t_ns)
            t0, t1 = self._t[i - 1], self._t[i]
            return self._poses[i - 1].interpolate(self._poses[i], (t_ns - t0) / (t1 - t0))


class EePoseSampler:
    """An ObjectTracker that records the arm's pose into a PoseHistory before updating the tracker it wraps."""

    def __init__(self, tracker: ObjectTracker, arm: _Arm, history: PoseHistory) -> None:
        self.tracker = tracker
        self.arm = arm
        self.history = history

    def update(self, now_s: float) -> list[ObjectState]:
        """Sample the end effector at `now_s` (seconds, the station's monotonic clock), then track."""
        self.history.add(int(round(now_s * 1e9)), self.arm.get_pose())
        return self.tracker.update(now_s)
