"""The station's headset link on one UDP port, whichever protocol the headset speaks.

`StationLink` is the `core.transport.Transport` a live station runs on. With
`protocol="auto"` (the default) it waits for the first datagram it recognises - v1
starts with the bytes "DC" 0x01 (docs/protocol.md, part 1); the reference app's text
starts with "_inventory" (part 2) - and from then on hands every datagram to that
protocol's endpoint (`StationEndpoint` or `OpenVRStationEndpoint`). A headset of the other
protocol takes over only after the current one has been silent for `session_takeover_s`,
as a new v1 session would. Datagrams it cannot place are counted as malformed. With
`protocol="v1"` or `"openvr"` only that protocol is heard (the other counted malformed,
and said once).

`bandwidth_bits` caps what the station sends (link/bandwidth.py): `scene_budget()` tells
the core how many object bytes the next update may carry.

`on_notice` hears, once each: which protocol a headset speaks when it is first heard (or
takes over), a headset speaking a protocol the station was told not to, and the
openvr endpoint's warning when a scene outgrows the app's datagram.

Security (docs/security.md): with a `pairing`, v1 datagrams must carry a valid tag
(receiver.py), and a v1 headset takes the port over from an openvr one only with a
datagram that verifies. The text protocol cannot authenticate: with `lock_openvr` (on by
default when paired) the first openvr address heard is the only one ever heard in that
protocol, for the life of the link; every other address is ignored (counted foreign).
Once a paired v1 headset has been heard, no openvr datagram is heard at all: unauthenticated
text never takes the robot from a paired headset.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable
from typing import Any

from democollect.link.bandwidth import BandwidthCap
from democollect.link.codec import HEADER_SIZE, MAGIC, VERSION
from democollect.link.datagrams import Address, DatagramWire, OnWire
from democollect.link.endpoint import STATION_PORT, LinkBindError, StationEndpoint
from democollect.link.messages import HeadsetFrame, StationUpdate
from democollect.link.fragments import MAX_FRAGMENT_PAYLOAD
from democollect.link.openvr_endpoint import OpenVRStationEndpoint
from democollect.link.pairing import TAG_SIZE, Pairing
from democollect.link.reopening_wire import ReopeningUdpWire
from democollect.link.scene_budget import OPENVR_BUDGET, V1_BUDGET, V1_FIXED_BYTES, SceneBudget
from democollect.link.stats import LinkStats

PROTOCOLS = ("auto", "v1", "openvr")
PROTOCOL_NAMES = {"v1": "democollect v1 (binary)", "openvr": "the reference app's text protocol (openvr)"}
_V1_START = MAGIC + bytes([VERSION])
_OPENVR_FIXED = 200  # the index and _hand lines of a text update, a generous bound


def sniff(datagram: bytes) -> str | None:
    """The protocol a headset datagram is in ("v1", "openvr"), or None if neither."""
    if datagram.startswith(_V1_START):
        return "v1"
    if datagram.startswith(b"_inventory"):
        return "openvr"
    return None


class _SniffingWire:
    """The link's wire as one endpoint sees it: pushed-back datagrams first, and a datagram
    of the other protocol ends the endpoint's drain when the link switches to it."""

    def __init__(self, wire: DatagramWire, link: "StationLink", protocol: str) -> None:
        self._wire, self._link, self.protocol = wire, link, protocol
        self.pending: deque[tuple[bytes, Address]] = deque()

    @property
    def address(self) -> Address:
        return self._wire.address

    def fileno(self) -> int:
        return self._wire.fileno()  # type: ignore[attr-defined]

    def recv(self) -> tuple[bytes, Address] | None:
        if self.pending:
            return self.pending.popleft()
        while True:
            got = self._wire.recv()
            if got is None:
                return None
            kind = sniff(got[0])
            if kind is None or kind == self.protocol:
                return got
            verdict = self._link._switch_to(kind, got)
            if verdict == "switch":
                return None  # the rest goes to the other protocol's endpoint
            if verdict == "pass":
                return got  # the endpoint in use drops it (counted malformed)
            # "dropped": counted by the link already; read on

    def send(self, data: bytes, peer: Address) -> None:
        self._wire.send(data, peer)

    def wait_readable(self, timeout_s: float) -> bool:
        return bool(self.pending) or self._wire.wait_readable(timeout_s)

    def close(self) -> None:
        """Nothing: the link closes the wire."""


class StationLink(OnWire):
    """One port, either protocol (a core.transport.Transport); see the module docstring.

    `openvr` holds OpenVRStationEndpoint's keyword options (origin, fingers,
    width_from_bends, budget); `v1` StationEndpoint's.
    """

    def __init__(
        self,
        host: str = "0.0.0.0",
        port: int = STATION_PORT,
        *,
        protocol: str = "auto",
        wire: DatagramWire | None = None,
        openvr: dict[str, Any] | None = None,
        v1: dict[str, Any] | None = None,
        on_notice: Callable[[str], None] | None = None,
        clock: Callable[[], float] = time.monotonic,
        time_ns: Callable[[], int] = time.time_ns,
        session_takeover_s: float = 0.5,
        rcvbuf: int = 1 << 20,
        pairing: Pairing | None = None,
        lock_openvr: bool | None = None,
        bandwidth_bits: float | None = None,
    ) -> None:
        if protocol not in PROTOCOLS:
            raise ValueError(f"protocol must be one of {', '.join(PROTOCOLS)}, got {protocol!r}")
        if wire is None:
            try:
                wire = ReopeningUdpWire(host, port, rcvbuf=rcvbuf)  # a socket error does not end the link
            except OSError as e:
                raise LinkBindError.from_os_error(e, host, port) from None
        self._wire = wire
        self.requested = protocol
        self.stats = LinkStats()
        self.on_notice = on_notice
        self._clock, self._time_ns = clock, time_ns
        self.session_takeover_s = session_takeover_s
        self._options = {"v1": dict(v1 or {}), "openvr": dict(openvr or {})}
        self._active: StationEndpoint | OpenVRStationEndpoint | None = None
        self._switch: tuple[str, tuple[bytes, Address]] | None = None
        self._said: set[str] = set()
        self._heard: str | None = None  # the protocol last announced as heard
        self.pairing = pairing
        self.lock_openvr = pairing is not None if lock_openvr is None else lock_openvr
        self.openvr_bound: Address | None = None  # the one openvr headset address heard (lock_openvr)
        self._paired_heard = False  # a paired v1 headset was heard: openvr is shut out (lock_openvr)
        self.cap = BandwidthCap(bandwidth_bits, clock=clock) if bandwidth_bits else None
        if protocol != "auto":
            self._start(protocol, None)

    # --- what the core and the session read ---------------------------------------------

    @property
    def protocol(self) -> str | None:
        """The protocol of the current headset ("v1", "openvr"), None before one is heard (auto)."""
        return self._heard if self._heard is not None else (None if self.requested == "auto" else self.requested)

    @property
    def wire(self) -> DatagramWire:
        """The port's datagram wire (a ReopeningUdpWire unless one was given)."""
        return self._wire

    @property
    def secure(self) -> bool:
        """Whether v1 headsets must pair (a tag on every datagram)."""
        return self.pairing is not None

    def security_lines(self) -> list[str]:
        """What the station says at start about who may drive (the code itself is shown apart)."""
        lines = []
        if self.requested != "openvr":
            lines.append("v1 headsets must pair with the code shown: datagrams without a valid tag are dropped"
                         if self.secure else
                         "INSECURE (--insecure): pairing is off; any machine that reaches this port can drive the robot")
        if self.requested != "v1":
            lines.append("the reference app's text protocol (openvr) cannot authenticate: " + (
                "the station takes goals only from the first openvr headset address it hears and ignores all others "
                "(and none at all once a paired v1 headset has been heard)"
                if self.lock_openvr else "any address takes over after the current headset goes quiet"))
        return lines

    def security_status(self) -> str:
        """One line for the status view: paired, bound to an openvr address, or insecure."""
        if self._heard == "openvr" or self.requested == "openvr":
            if self.lock_openvr:
                bound = self.openvr_bound
                return ("openvr: bound to {}:{}, other addresses ignored".format(*bound) if bound
                        else "openvr: binds to the first headset address heard")
            return "openvr: unauthenticated, takeover after silence"
        if not self.secure:
            return "INSECURE: pairing off"
        return f"paired (code {self.pairing.code})"  # type: ignore[union-attr]

    @property
    def endpoint(self) -> StationEndpoint | OpenVRStationEndpoint | None:
        """The protocol endpoint in use (None before a headset is heard, with auto)."""
        return self._active

    # --- the Transport ------------------------------------------------------------------

    def poll(self) -> list[HeadsetFrame]:
        """The frames since the last poll, oldest first (whichever protocol they came in)."""
        if self._active is None and not self._detect():
            return []
        assert self._active is not None
        frames = self._active.poll()
        if self._switch is not None:
            kind, first = self._switch
            self._switch = None
            self._start(kind, first)
            frames += self._active.poll()
        if frames and self._active.protocol == "v1" and self.pairing is not None:
            self._paired_heard = True
        if frames and self._heard != self._active.protocol:
            self._heard = self._active.protocol
            peer = self.stats.peer
            where = f"{peer[0]}:{peer[1]}" if peer else "?"
            self.notice(f"headset heard at {where}: it speaks {PROTOCOL_NAMES[self._heard]}")
        return frames

    def send(self, msg: StationUpdate) -> int:
        """Send to the headset in its protocol (0 before one is heard); the bytes count against the cap."""
        if self._active is None:
            return 0
        sent = self._active.send(msg)
        if self.cap is not None:
            self.cap.spend(sent)
        return sent

    def scene_budget(self) -> SceneBudget:
        """The object budget of the next update: the protocol's message, less under the bandwidth cap."""
        openvr = self.protocol == "openvr"
        if self._active is not None:
            budget = self._active.update_budget
        else:
            budget = OPENVR_BUDGET if openvr else V1_BUDGET
        if self.cap is None:
            return budget
        tokens = self.cap.available()
        if not openvr:  # v1 spends a 28-byte header (and, paired, a 16-byte tag) on every 1200 bytes of payload
            overhead = HEADER_SIZE + (TAG_SIZE if self.pairing is not None else 0)
            tokens = tokens * MAX_FRAGMENT_PAYLOAD // (MAX_FRAGMENT_PAYLOAD + overhead)
        return budget.capped(tokens - (_OPENVR_FIXED if openvr else V1_FIXED_BYTES))

    def take_link_events(self) -> list[tuple[str, str]]:
        """(event, detail) of the wire since the last call: its socket failing and being reopened
        (link/reopening_wire.py; none for other wires). Each is also said to `on_notice`."""
        take = getattr(self._wire, "take_events", None)
        if take is None:
            return []
        events = take()
        self.stats.socket_errors = getattr(self._wire, "errors", 0)
        for event, detail in events:
            self.notice(f"link {event.replace('_', ' ')}: {detail}")
        return events

    def wait_readable(self, timeout_s: float) -> bool:
        """Block up to `timeout_s` for input."""
        if self._switch is not None:
            return True
        if self._active is not None:
            return self._active.wait_readable(timeout_s)
        return self._wire.wait_readable(timeout_s)

    # --- internals ----------------------------------------------------------------------

    def _detect(self) -> bool:
        """Read until a datagram of a known protocol starts its endpoint; False if none came."""
        st = self.stats
        while True:
            got = self._wire.recv()
            if got is None:
                return False
            kind = sniff(got[0])
            if kind is not None:
                self._start(kind, got)
                return True
            st.received += 1
            st.bytes_in += len(got[0])
            st.malformed += 1

    def _start(self, kind: str, first: tuple[bytes, Address] | None) -> None:
        wire = _SniffingWire(self._wire, self, kind)
        if first is not None:
            wire.pending.append(first)
        options = dict(self._options[kind])
        if kind == "v1":
            self._active = StationEndpoint(wire=wire, stats=self.stats, clock=self._clock, time_ns=self._time_ns,
                                           session_takeover_s=self.session_takeover_s, pairing=self.pairing, **options)
        else:
            options.setdefault("on_notice", self.notice)
            self._active = OpenVRStationEndpoint(wire=wire, stats=self.stats, clock=self._clock,
                                                 session_takeover_s=self.session_takeover_s,
                                                 bound=self.openvr_bound if self.lock_openvr else None,
                                                 lock_first=self.lock_openvr, on_bound=self._openvr_bound, **options)

    def _openvr_bound(self, address: Address) -> None:
        self.openvr_bound = address
        self.notice(f"openvr: the text protocol cannot authenticate; goals now come only from {address[0]}:"
                     f"{address[1]}, the first headset heard, and every other address is ignored until the "
                     f"station restarts")

    def _switch_to(self, kind: str, got: tuple[bytes, Address]) -> str:
        """For datagram `got` of protocol `kind`: "switch" to it, "pass" it to the endpoint in use
        (which drops it as malformed), or "dropped" (counted here: it fails pairing)."""
        if self.requested != "auto":
            self._say_once(f"wrong:{kind}", f"a headset at {got[1][0]}:{got[1][1]} speaks {PROTOCOL_NAMES[kind]}, "
                                            f"but this station was started with --protocol {self.requested}: "
                                            f"its datagrams are dropped (use --protocol auto)")
            return "pass"
        if kind == "v1" and self.pairing is not None:
            _, why = self.pairing.open(got[0])
            if why != "ok":  # an unpaired v1 sender never takes the port from an openvr headset
                st = self.stats
                st.received += 1
                st.bytes_in += len(got[0])
                setattr(st, why, getattr(st, why) + 1)
                return "dropped"
        if kind == "openvr" and self.lock_openvr and (self.openvr_bound not in (None, (got[1][0], got[1][1]))
                                                      or (self.openvr_bound is None and self._paired_heard)):
            # unauthenticated text never takes over from a paired headset, nor from the bound address
            self.stats.received += 1
            self.stats.bytes_in += len(got[0])
            self.stats.foreign += 1
            return "dropped"
        last = self.stats.last_receive_time
        if last is not None and self._clock() - last < self.session_takeover_s:
            return "pass"  # the current headset is live: the other one waits (counted malformed)
        self._switch = (kind, got)
        return "switch"

    def _say_once(self, key: str, text: str) -> None:
        if key not in self._said:
            self._said.add(key)
            self.notice(text)

    def notice(self, text: str) -> None:
        """Tell the operator something about the link (the station's notice callback)."""
        if self.on_notice is not None:
            self.on_notice(text)
