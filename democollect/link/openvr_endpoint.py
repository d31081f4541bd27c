"""Endpoints of the reference app's text protocol ("openvr"), over any datagram wire.

`OpenVRStationEndpoint` is a `core.transport.Transport`: the reference Unity app drives
the station core through it unchanged (it sends to the station's port 8001, listens on
8000 and sends from there). `OpenVRHeadsetEndpoint` is the app's side, for the simulated
headset (`--protocol openvr`) and tests.

What a HeadsetFrame has and the text protocol lacks is supplied here: a session per
headset address (a new address takes over after `session_takeover_s` of silence, as v1
sessions do), sequence numbers in arrival order, sender time 0 (unknown), no buttons, and
the gripper width from the finger line: twice the app's half width, or (hand tracking)
the width `width_from_bends` makes of the finger bends, else the last width. The app's
finger angles (rad) become bends 0 (open) .. 1 (closed) by the recipe's calibration.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace

import numpy as np

from democollect.link.codec import CodecError
from democollect.link.datagrams import Address, DatagramWire, OnWire, UdpWire
from democollect.link.endpoint import new_session_id
from democollect.link.messages import HeadsetFrame, StationUpdate
from democollect.link.scene_budget import OPENVR_BUDGET, SceneBudget
from democollect.link.scene_packer import ScenePacker
from democollect.link.stats import LinkStats
from democollect.link.text_codec import (
    DEFAULT_ORIGIN,
    MAX_DATAGRAM,
    AppFrame,
    decode_headset_text,
    decode_station_update_text,
    encode_headset_text,
    wire_rows,
)

PROTOCOL = "openvr"
# The reference rig's Pi script: the app's angle (rad) of an open and of a closed finger.
REFERENCE_OPEN_ANGLES = (1.0, 0.5, 0.5, 0.5, 0.5)
REFERENCE_CLOSED_ANGLES = (2.0, 3.2, 3.2, 3.2, 3.2)


@dataclass(frozen=True)
class FingerCalibration:
    """The app's finger angles (rad; thumb, index, middle, ring, little) of an open and a closed finger."""

    open_angles: tuple[float, ...] = REFERENCE_OPEN_ANGLES
    closed_angles: tuple[float, ...] = REFERENCE_CLOSED_ANGLES

    def __post_init__(self) -> None:
        o, c = np.asarray(self.open_angles, float), np.asarray(self.closed_angles, float)
        if o.shape != (5,) or c.shape != (5,) or not (np.isfinite(o).all() and np.isfinite(c).all()):
            raise ValueError("finger calibration needs 5 finite open and 5 finite closed angles")
        if np.any(np.abs(c - o) < 1e-6):
            raise ValueError("each finger's open and closed angles must differ")

    def bends(self, angles: np.ndarray) -> np.ndarray:
        """Bends 0 (open) .. 1 (closed), clipped, for the app's angles."""
        o, c = np.asarray(self.open_angles), np.asarray(self.closed_angles)
        return np.clip((np.asarray(angles, float) - o) / (c - o), 0.0, 1.0)

    def angles(self, bends: np.ndarray) -> np.ndarray:
        """The angles the app would send for bends (clipped to 0..1)."""
        o, c = np.asarray(self.open_angles), np.asarray(self.closed_angles)
        return o + np.clip(np.asarray(bends, float), 0.0, 1.0) * (c - o)


class _TextEndpoint(OnWire):
    """What both sides share: the wire, the stats, counting what arrives and what is sent."""

    protocol = PROTOCOL

    def __init__(self, wire: DatagramWire, stats: LinkStats | None, clock: Callable[[], float]) -> None:
        self._wire = wire
        self.stats = stats if stats is not None else LinkStats()
        self._clock = clock

    def _datagrams(self, max_datagrams: int) -> Iterator[tuple[bytes, Address]]:
        """The pending datagrams (at most `max_datagrams`), each counted as received."""
        st = self.stats
        for _ in range(max_datagrams):
            got = self._wire.recv()
            if got is None:
                return
            st.received += 1
            st.bytes_in += len(got[0])
            yield got

    def _send_datagram(self, data: bytes) -> int:
        peer, st = self.stats.peer, self.stats
        if peer is None:
            return 0
        try:
            self._wire.send(data, peer)
        except OSError:
            st.send_errors += 1
            return 0
        st.sent += 1
        st.messages_sent += 1
        st.bytes_out += len(data)
        return len(data)


class OpenVRStationEndpoint(_TextEndpoint):
    """The station's side of the text protocol (a core.transport.Transport).

    The text carries no key, so anyone could send it: with `lock_first` the endpoint takes
    frames only from the first address it hears (or `bound`, one heard before), for its
    whole life, and `on_bound` hears that address once. A restarted app sends from the same
    address and port (8000) and is heard again; every other address is counted foreign.
    Without it, another address takes over after `session_takeover_s` of silence.
    """

    def __init__(
        self,
        host: str = "0.0.0.0",
        port: int = 8001,
        *,
        wire: DatagramWire | None = None,
        origin: tuple[float, float, float] = DEFAULT_ORIGIN,
        fingers: FingerCalibration = FingerCalibration(),
        width_from_bends: Callable[[np.ndarray], float] | None = None,
        budget: int = MAX_DATAGRAM,
        clock: Callable[[], float] = time.monotonic,
        session_takeover_s: float = 0.5,
        on_notice: Callable[[str], None] | None = None,
        stats: LinkStats | None = None,
        rcvbuf: int = 1 << 20,
        lock_first: bool = False,
        bound: Address | None = None,
        on_bound: Callable[[Address], None] | None = None,
    ) -> None:
        if wire is None:
            wire = UdpWire(host, port, rcvbuf=rcvbuf)
        super().__init__(wire, stats, clock)
        self.lock_first = lock_first
        self.bound = None if bound is None else (bound[0], bound[1])
        self.on_bound = on_bound
        self.origin = tuple(float(v) for v in origin)
        self.fingers = fingers
        self.width_from_bends = width_from_bends
        self.session_takeover_s = session_takeover_s
        self.packer = ScenePacker(budget)
        self.on_notice = on_notice
        self._index = 0
        self._seq = 0
        self._session = 0
        self._width = 0.0
        self._warned = False

    @property
    def peer_session(self) -> int | None:
        """The made-up session of the current headset address (None before one is heard)."""
        return self._session or None

    @property
    def update_budget(self) -> SceneBudget:
        """What the objects of one update may take, before any bandwidth cap (StationLink.scene_budget
        adds that): the app's one datagram, an object line priced at the longest the packer made
        last time once it made one (the numbers vary in length)."""
        measured = self.packer.line_bytes_besides_key
        return OPENVR_BUDGET if measured is None else replace(OPENVR_BUDGET, record_bytes=measured)

    def poll(self, max_datagrams: int = 10000) -> list[HeadsetFrame]:
        """The frames of every pending datagram, oldest first; bad ones counted, never raised."""
        out: list[HeadsetFrame] = []
        st, now = self.stats, self._clock()
        for data, addr in self._datagrams(max_datagrams):
            try:
                app = decode_headset_text(data, self.origin)
            except CodecError:
                st.malformed += 1
                continue
            if not self._adopt(addr, now):
                st.foreign += 1
                continue
            out.append(self._frame(app))
            st.accepted += 1
            st.last_receive_time = now
        return out

    def _adopt(self, addr: Address, now: float) -> bool:
        """Whether a datagram from `addr` belongs to the current headset (a new one takes over after silence)."""
        st = self.stats
        addr = (addr[0], addr[1])
        if self.lock_first:
            if self.bound is None:
                self.bound = addr
                if self.on_bound is not None:
                    self.on_bound(addr)
            elif addr != self.bound:
                return False
        if st.peer == addr and self._session:
            return True
        last = st.last_receive_time
        if self._session and last is not None and now - last < self.session_takeover_s:
            return False
        self._session = new_session_id()
        self._seq = 0
        st.peer, st.peer_session = addr, self._session
        st.sessions += 1
        self.packer.forget()
        return True

    def _frame(self, app: AppFrame) -> HeadsetFrame:
        bends = None
        if app.half_width is not None:
            self._width = 2.0 * app.half_width
        elif app.finger_angles is not None:
            bends = self.fingers.bends(app.finger_angles)
            if self.width_from_bends is not None:
                self._width = float(self.width_from_bends(bends))
        self._seq += 1
        return HeadsetFrame(
            goal_pose=app.goal_pose, gripper_width=self._width, controller_pose=app.goal_pose,
            finger_bends=bends, known_keys=app.known_keys, unknown_keys=app.unknown_keys,
            session_id=self._session, seq=self._seq, sent_ns=0,
        )

    def send(self, msg: StationUpdate) -> int:
        """Send `msg` as one datagram (what fits, see scene_packer); bytes sent (0: no peer or refused)."""
        if not isinstance(msg, StationUpdate):
            raise TypeError(f"the station sends StationUpdate, not {type(msg).__name__}")
        if self.stats.peer is None:
            return 0
        self._index += 1
        msg.session_id, msg.seq, msg.sent_ns = self._session, self._index, 0
        packed = self.packer.pack(self._index, msg, wire_rows(msg, self.origin))
        if packed.objects_left_out and not self._warned:
            self._warned = True
            self._notice(
                f"openvr: the scene ({packed.objects_sent + packed.objects_left_out} objects) does not fit the "
                f"app's one datagram of {self.packer.budget} bytes; sending {packed.objects_sent} (nearest the hand "
                f"and moving first) and the rest in the next messages (said once)"
            )
        return self._send_datagram(packed.data)

    def _notice(self, text: str) -> None:
        if self.on_notice is not None:
            self.on_notice(text)
        else:
            import logging

            logging.getLogger("democollect.link").warning(text)


class OpenVRHeadsetEndpoint(_TextEndpoint):
    """The app's side: sends HeadsetFrames as the app's text, receives StationUpdates.

    As the app: a message whose index equals the previous one is skipped (counted
    duplicate); replies go to the station's address, learned from its messages.
    """

    def __init__(
        self,
        station: Address,
        host: str = "0.0.0.0",
        port: int = 8000,
        *,
        wire: DatagramWire | None = None,
        origin: tuple[float, float, float] = DEFAULT_ORIGIN,
        fingers: FingerCalibration = FingerCalibration(),
        clock: Callable[[], float] = time.monotonic,
        rcvbuf: int = 1 << 20,
    ) -> None:
        if wire is None:
            wire = UdpWire(host, port, rcvbuf=rcvbuf)
        super().__init__(wire, LinkStats(peer=station), clock)
        self.origin = tuple(float(v) for v in origin)
        self.fingers = fingers
        self._previous_index: int | None = None
        self._seq = 0

    def poll(self, max_datagrams: int = 10000) -> list[StationUpdate]:
        """The station's updates since the last poll (seq = the message index)."""
        out: list[StationUpdate] = []
        st, now = self.stats, self._clock()
        for data, addr in self._datagrams(max_datagrams):
            try:
                index, msg = decode_station_update_text(data, self.origin)
            except CodecError:
                st.malformed += 1
                continue
            if index == self._previous_index:
                st.duplicate += 1
                continue
            self._previous_index = index
            msg.seq = index
            st.peer = (addr[0], addr[1])
            st.accepted += 1
            st.last_receive_time = now
            out.append(msg)
        return out

    def send(self, msg: HeadsetFrame) -> int:
        """Send a frame as the app would: goal, keys, half width (or finger angles from the bends)."""
        if not isinstance(msg, HeadsetFrame):
            raise TypeError(f"the headset sends HeadsetFrame, not {type(msg).__name__}")
        self._seq += 1
        msg.seq = self._seq
        app = AppFrame(msg.goal_pose, list(msg.known_keys), list(msg.unknown_keys))
        if msg.finger_bends is not None:
            app.finger_angles = self.fingers.angles(msg.finger_bends)
        else:
            app.half_width = msg.gripper_width / 2.0
        return self._send_datagram(encode_headset_text(app, self.origin))
