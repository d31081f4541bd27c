"""The station core's transport seam: what the core needs of the headset link.

`link.endpoint.StationEndpoint` is one: over UDP (live) or over an in-memory pipe
(`link.endpoint.in_process_link`, for sim runs and tests). A new transport (WebSocket,
another wire protocol) is a new implementation of this, not a new loop.
"""

from __future__ import annotations

from typing import Protocol

from democollect.link.datagrams import Address
from democollect.link.messages import HeadsetFrame, StationUpdate
from democollect.link.stats import LinkStats


class Transport(Protocol):
    """Headset frames in, station updates out; never blocks except in `wait_readable`."""

    @property
    def peer(self) -> Address | None:
        """The headset updates go to (None: none heard yet)."""

    @property
    def last_receive_time(self) -> float | None:
        """Clock time of the latest message delivered."""

    @property
    def stats(self):  # noqa: ANN201 - link.stats.LinkStats
        """Link counters (`counters()` is what is recorded)."""

    def poll(self) -> list[HeadsetFrame]:
        """The frames completed since the last poll, oldest first; bad input is counted, not raised."""

    def send(self, msg: StationUpdate) -> int:
        """Send to the peer; bytes sent (0 when there is none)."""

    def wait_readable(self, timeout_s: float) -> bool:
        """Block up to `timeout_s` for input; True when some is pending."""

    def close(self) -> None:
        """Release it."""

    # Optional: `take_link_events() -> list[tuple[str, str]]`, the wire's own (event, detail)
    # since the last call (its socket failing and reopened, link/station_link.py); the core
    # records each on /link/event.


class NoHeadset:
    """A transport with no headset on it: a replay, or a station run headless. Never readable."""

    def __init__(self) -> None:
        self.stats = LinkStats()

    @property
    def peer(self) -> Address | None:
        """Always None."""
        return None

    @property
    def last_receive_time(self) -> float | None:
        """Always None."""
        return None

    def poll(self) -> list[HeadsetFrame]:
        """Nothing, ever."""
        return []

    def send(self, msg: StationUpdate) -> int:
        """Nowhere to send: 0 bytes."""
        return 0

    def wait_readable(self, timeout_s: float) -> bool:
        """Never input (the clock does the waiting)."""
        return False

    def close(self) -> None:
        """Nothing to release."""
