"""UDP endpoints of the link: the station's, and its mirror for a headset client.

Non-blocking, nothing threaded: the owner calls `poll()` once a tick (it drains
every pending datagram and returns the messages they complete, oldest first) and
`send(msg)` when it has something to say. The station needs no address typed in: it
replies to wherever the latest valid headset message came from. A headset client is
given the station's address, or broadcasts until the station first answers and then
talks to the address the answer came from.

Default ports as the reference app: the station listens on 8001, the headset on 8000.

The datagrams travel on a `DatagramWire` (datagrams.py): a UDP socket bound from
(host, port) by default, or any wire passed as `wire=` (an in-memory pipe for sim runs
and tests: `in_process_link()`).
"""

from __future__ import annotations

import errno
import secrets
import time
from collections.abc import Callable
from typing import ClassVar, Generic, TypeVar

from democollect.errors import DemocollectError
from democollect.link.codec import TYPE_HEADSET_FRAME, TYPE_STATION_UPDATE, encode_datagrams
from democollect.link.datagrams import BROADCAST, Address, DatagramWire, OnWire, UdpWire, memory_pipe
from democollect.link.fragments import MAX_FRAGMENT_PAYLOAD
from democollect.link.messages import BlockReason, GoalFeedback, GoalStatus, HeadsetFrame, LinkDrops, StationUpdate
from democollect.link.pairing import Pairing
from democollect.link.receiver import Receiver
from democollect.link.scene_budget import V1_BUDGET, SceneBudget
from democollect.link.stats import LinkStats

STATION_PORT = 8001
HEADSET_PORT = 8000
REFUSAL_INTERVAL_S = 0.25  # a refused headset hears why at most this often
REFUSALS_PER_S = 20  # and all refused senders together at most this often (no reflector for a flood)

In = TypeVar("In", HeadsetFrame, StationUpdate)
Out = TypeVar("Out", HeadsetFrame, StationUpdate)


class LinkBindError(DemocollectError, OSError):
    """The link's UDP socket cannot be bound (port in use, no such local address ...)."""

    @classmethod
    def from_os_error(cls, e: OSError, host: str, port: int, *, what: str = "bind the link to UDP",
                      port_option: str = "--port") -> "LinkBindError":
        """The error for a failed bind of (host, port), keeping its errno; `what` the bind tried
        to do, `port_option` the command-line option that chooses another port."""
        where = f"cannot {what} {host}:{port}"
        if e.errno == errno.EADDRINUSE:
            text = (f"{where}: the port is already in use (another democollect station?); "
                    f"stop that program or choose another port with {port_option}")
        elif e.errno == errno.EADDRNOTAVAIL:
            text = f"{where}: no network interface of this machine has that address; use one that does, or --host 0.0.0.0"
        else:
            text = f"{where}: {e.strerror or e}"
        err = cls(text)
        err.errno = e.errno
        return err


def new_session_id() -> int:
    """A random non-zero 32-bit session id."""
    return secrets.randbits(32) or 1


class LinkEndpoint(OnWire, Generic[In, Out]):
    """One side of the link: a datagram wire (a bound UDP socket by default) plus the receive path.

    Keyword options: `peer` - where to send before anything is received (None: nowhere);
    `learn_peer` - send to the source of the latest valid message; `session_id` - this
    side's session (random by default); `max_payload` - fragment size; `clock` - seconds
    for liveness and expiry (time.monotonic); `time_ns` - the sender timestamp
    (time.time_ns); `session_takeover_s`, `reassembly_timeout_s`, `max_partial_messages`,
    `max_fragments` - see `Receiver`; `rcvbuf` - socket receive buffer to ask for;
    `wire` - carry datagrams on this wire instead of binding a UDP socket; `stats` - count
    in these LinkStats (shared with another endpoint on the same port); `pairing` - tag
    every datagram sent and accept only datagrams whose tag verifies (pairing.py; None:
    no authentication, as with `--insecure`).
    """

    protocol = "v1"
    receives: ClassVar[type]
    sends: ClassVar[type]
    _receive_type: ClassVar[int]

    def __init__(
        self,
        host: str,
        port: int,
        *,
        peer: Address | None = None,
        learn_peer: bool = True,
        session_id: int | None = None,
        max_payload: int = MAX_FRAGMENT_PAYLOAD,
        clock: Callable[[], float] = time.monotonic,
        time_ns: Callable[[], int] = time.time_ns,
        session_takeover_s: float = 0.5,
        reassembly_timeout_s: float = 0.5,
        max_partial_messages: int = 8,
        max_fragments: int = 1024,
        rcvbuf: int = 1 << 20,
        wire: DatagramWire | None = None,
        stats: LinkStats | None = None,
        pairing: Pairing | None = None,
    ) -> None:
        if not 0 < max_payload <= MAX_FRAGMENT_PAYLOAD:
            raise ValueError(f"max_payload must be within 1..{MAX_FRAGMENT_PAYLOAD}")
        self.session_id = new_session_id() if session_id is None else int(session_id)
        if not 0 < self.session_id < 2**32:
            raise ValueError("session_id must be within 1..2**32-1")
        self.stats = stats if stats is not None else LinkStats(peer=peer)
        self.learn_peer = learn_peer
        self.max_payload = max_payload
        self._clock = clock
        self._time_ns = time_ns
        self._seq = 0
        self.pairing = pairing
        self._receiver = Receiver(
            self._receive_type,
            self.stats,
            session_takeover_s=session_takeover_s,
            reassembly_timeout_s=reassembly_timeout_s,
            max_partial_messages=max_partial_messages,
            max_fragments=max_fragments,
            pairing=pairing,
        )
        if wire is None:
            try:
                wire = UdpWire(host, port, broadcast=peer is not None and peer[0] == BROADCAST, rcvbuf=rcvbuf)
            except OSError as e:
                raise LinkBindError.from_os_error(e, host, port) from None
        self._wire = wire

    # ------------------------------------------------------------ properties (the rest: OnWire)

    @property
    def peer_session(self) -> int | None:
        """The peer's current session id."""
        return self._receiver.session_id

    # ------------------------------------------------------------ receive

    def poll(self, max_datagrams: int = 10000) -> list[In]:
        """Drain pending datagrams (at most `max_datagrams`); the messages they complete, in order.

        Never blocks and never raises for bad input: stale, duplicate and malformed
        datagrams are counted in `stats` and dropped.
        """
        out: list[In] = []
        recv, feed = self._wire.recv, self._receiver.feed
        now = self._clock()
        for _ in range(max_datagrams):
            got = recv()
            if got is None:
                break
            data, addr = got
            msg = feed(data, now)
            if msg is not None:
                if self.learn_peer:
                    self.stats.peer = (addr[0], addr[1])
                out.append(msg)  # type: ignore[arg-type]
            elif self._receiver.refused:
                self._refused(addr, now)
        self._receiver.expire(now)
        return out

    def _refused(self, addr: Address, now: float) -> None:
        """A datagram of another session was refused while the current one is live (the station answers)."""

    # ------------------------------------------------------------ send

    def send(self, msg: Out) -> int:
        """Stamp `msg` (session_id, next seq, sent_ns) and send it; bytes sent (0: no peer yet or refused).

        A message larger than one fragment goes as several datagrams. OS errors are
        counted in `stats.send_errors`, never raised.
        """
        if not isinstance(msg, self.sends):
            raise TypeError(f"{type(self).__name__} sends {self.sends.__name__}, not {type(msg).__name__}")
        peer = self.stats.peer
        if peer is None:
            return 0
        return self._send_to(msg, peer)

    def _send_to(self, msg: Out, peer: Address) -> int:
        self._seq += 1
        msg.session_id, msg.seq, msg.sent_ns = self.session_id, self._seq, self._time_ns()
        datagrams = encode_datagrams(msg, self.max_payload)
        if self.pairing is not None:
            datagrams = [self.pairing.seal(d) for d in datagrams]
        total = 0
        st = self.stats
        for d in datagrams:
            try:
                self._wire.send(d, peer)
            except OSError:
                st.send_errors += 1
                break  # the rest of this message is useless without this fragment
            total += len(d)
            st.sent += 1
        else:
            st.messages_sent += 1
        st.bytes_out += total
        return total

class StationEndpoint(LinkEndpoint[HeadsetFrame, StationUpdate]):
    """The station's side: receives HeadsetFrames, sends StationUpdates to the learned headset."""

    receives = HeadsetFrame
    sends = StationUpdate
    _receive_type = TYPE_HEADSET_FRAME

    def __init__(self, host: str = "0.0.0.0", port: int = STATION_PORT, **options) -> None:  # type: ignore[no-untyped-def]
        options.setdefault("peer", None)
        super().__init__(host, port, **options)
        self._last_sent: StationUpdate | None = None
        self._refusal_times: dict[Address, float] = {}
        self._last_refusal = float("-inf")

    @property
    def last_goal_time(self) -> float | None:
        """`clock()` time the latest valid HeadsetFrame arrived (what the deadman watches)."""
        return self.stats.last_receive_time

    @property
    def update_budget(self) -> SceneBudget:
        """What the objects of one update may take in v1, before any bandwidth cap
        (StationLink.scene_budget adds that): its fragments, at its fixed record sizes."""
        return V1_BUDGET

    def send(self, msg: StationUpdate) -> int:
        """As `LinkEndpoint.send`, with the drop counters (`msg.drops`) filled in from this endpoint's stats."""
        if isinstance(msg, StationUpdate):
            msg.drops = self.drops()
            self._last_sent = msg
        return super().send(msg)

    def drops(self) -> LinkDrops:
        """What this endpoint dropped so far, as a headset is told (StationUpdate.drops)."""
        st = self.stats
        return LinkDrops(malformed=st.malformed, stale=st.stale + st.duplicate + st.replayed,
                         unauthenticated=st.unauthenticated + st.bad_tag, refused=st.foreign)

    def _refused(self, addr: Address, now: float) -> None:
        """Tell a second headset that another one drives: a StationUpdate with goal status
        blocked / other_driver, at most 4 a second to one address and 20 in all (no scene: it does not drive)."""
        addr = (addr[0], addr[1])
        last = self._refusal_times.get(addr)
        if (last is not None and now - last < REFUSAL_INTERVAL_S) or now - self._last_refusal < 1.0 / REFUSALS_PER_S:
            return
        if len(self._refusal_times) >= 64:
            self._refusal_times.clear()
        self._refusal_times[addr] = self._last_refusal = now
        base = self._last_sent or StationUpdate()
        text = "another headset is driving: wait until it releases control or goes quiet"
        refusal = StationUpdate(hand_pose=base.hand_pose, gripper_width=base.gripper_width,
                                goal=GoalFeedback(GoalStatus.BLOCKED, BlockReason.OTHER_DRIVER, text),
                                episode=base.episode, drops=self.drops())
        if self._send_to(refusal, addr):
            self.stats.refusals_sent += 1


class HeadsetEndpoint(LinkEndpoint[StationUpdate, HeadsetFrame]):
    """A headset client's side: sends HeadsetFrames, receives StationUpdates.

    `station` is the station's (host, port); None broadcasts to port 8001 until the
    station first answers, then talks to the address the answer came from.
    """

    receives = StationUpdate
    sends = HeadsetFrame
    _receive_type = TYPE_STATION_UPDATE

    def __init__(  # type: ignore[no-untyped-def]
        self, station: Address | None = None, host: str = "0.0.0.0", port: int = HEADSET_PORT, **options
    ) -> None:
        super().__init__(host, port, peer=station if station is not None else (BROADCAST, STATION_PORT), **options)

    def release(self) -> int:
        """Give up control: a last frame with the release flag, so another headset may drive at once."""
        return self.send(HeadsetFrame(goal_valid=False, release=True))


def in_process_link(
    clock: Callable[[], float] = time.monotonic, time_ns: Callable[[], int] = time.time_ns,
    pairing: Pairing | None = None,
) -> tuple[StationEndpoint, HeadsetEndpoint]:
    """A station and a headset endpoint joined by an in-memory pipe: the whole link, no socket.

    Both sides read `clock` for liveness and stamp messages with `time_ns`, so a sim clock
    makes the link run in sim time. With `pairing` both sides tag and verify (as over UDP).
    """
    station_wire, headset_wire = memory_pipe()
    station = StationEndpoint(wire=station_wire, clock=clock, time_ns=time_ns, pairing=pairing)
    headset = HeadsetEndpoint(station_wire.address, wire=headset_wire, clock=clock, time_ns=time_ns, pairing=pairing)
    return station, headset

