"""A policy in the headset's place: its actions reach the station core as headset goals.

`PolicyLink` is a `core.transport.Transport` with no wire: `send_goal(pose, width)` makes
one `HeadsetFrame` pending, the core's next pass takes it and puts it through the same
`SafetyFilter` (jump check, speed limits, walls, deadman) as a headset's goal. The core's
updates for the headset go nowhere (there is no peer).
"""

from __future__ import annotations

from democollect.core.clock import Clock
from democollect.geometry import Pose
from democollect.link.datagrams import Address
from democollect.link.messages import HeadsetFrame, StationUpdate
from democollect.link.stats import LinkStats

SESSION_ID = 1


class PolicyLink:
    """The transport of a policy's goals (implements core.transport.Transport)."""

    def __init__(self, clock: Clock) -> None:
        self.clock = clock
        self.stats = LinkStats()
        self._pending: list[HeadsetFrame] = []
        self._seq = 0
        self._last_receive: float | None = None

    def send_goal(self, pose: Pose, width: float) -> None:
        """The policy's goal end-effector pose and gripper width, for the core's next pass."""
        self._seq += 1
        self._pending.append(HeadsetFrame(goal_pose=pose, gripper_width=float(width), session_id=SESSION_ID,
                                          seq=self._seq, sent_ns=self.clock.time_ns()))

    @property
    def peer(self) -> Address | None:
        """None: the station's updates are not sent anywhere."""
        return None

    @property
    def last_receive_time(self) -> float | None:
        """Clock time the latest goal was taken."""
        return self._last_receive

    def poll(self) -> list[HeadsetFrame]:
        """The goals sent since the last poll."""
        frames, self._pending = self._pending, []
        if frames:
            self._last_receive = self.clock.now()
            self.stats.received += len(frames)
            self.stats.accepted += len(frames)
        return frames

    def send(self, msg: StationUpdate) -> int:
        """No headset: nothing sent."""
        return 0

    def wait_readable(self, timeout_s: float) -> bool:
        """True while a goal is pending (the sim clock does the waiting)."""
        return bool(self._pending)

    def close(self) -> None:
        """Nothing to release."""
