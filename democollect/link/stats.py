"""Link statistics: what one endpoint received, dropped and sent."""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from typing import Any

# The cumulative counters recorded on /link/stats (schemas/mcap/democollect.LinkStats.json).
RECORDED_COUNTERS = (
    "received", "accepted", "stale", "duplicate", "malformed", "fragments_incomplete", "foreign", "unauthenticated",
    "bad_tag", "replayed", "sent", "bytes_in", "bytes_out", "send_errors", "socket_errors",
)


@dataclass(slots=True)
class LinkStats:
    """Counters of one endpoint since it opened. Datagram counts unless a name says messages."""

    received: int = 0  # datagrams received (any content)
    accepted: int = 0  # messages delivered by poll()
    stale: int = 0  # datagrams older than the newest delivered message (or from a retired session)
    duplicate: int = 0  # datagrams already delivered or already held (same seq, same fragment)
    malformed: int = 0  # datagrams or reassembled messages that failed to decode
    fragments_incomplete: int = 0  # fragmented messages dropped with fragments missing
    foreign: int = 0  # datagrams from another session while the current peer session is live (refused)
    unauthenticated: int = 0  # v1 datagrams without a tag, to an endpoint that requires one (pairing.py)
    bad_tag: int = 0  # v1 datagrams whose tag does not verify (wrong pairing code, or altered)
    replayed: int = 0  # authentic datagrams of a session already replaced, released or refused
    released: int = 0  # sessions that gave up control (a frame with the release flag)
    refusals_sent: int = 0  # StationUpdates telling a second headset another one drives
    sessions: int = 0  # peer sessions adopted (1 after the first valid message; +1 on each restart)
    sent: int = 0  # datagrams sent
    messages_sent: int = 0
    send_errors: int = 0  # sends the OS refused (the message is lost, the endpoint carries on)
    socket_errors: int = 0  # times the socket failed and was closed to be reopened (link/reopening_wire.py)
    bytes_in: int = 0
    bytes_out: int = 0
    last_receive_time: float | None = None  # endpoint clock (s) when the latest message was delivered
    peer: tuple[str, int] | None = None  # where messages are sent (learned from the latest valid datagram)
    peer_session: int | None = None  # the peer's current session id

    def copy(self) -> "LinkStats":
        """A snapshot."""
        return replace(self)

    def to_dict(self) -> dict[str, Any]:
        """Every field, JSON-ready (peer as "host:port")."""
        d = asdict(self)
        d["peer"] = None if self.peer is None else f"{self.peer[0]}:{self.peer[1]}"
        return d

    def counters(self) -> dict[str, int]:
        """The counters recorded on /link/stats."""
        return {k: getattr(self, k) for k in RECORDED_COUNTERS}
