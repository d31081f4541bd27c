"""Binary encoding of the link messages, protocol version 1 (byte layouts: docs/protocol.md).

Little-endian throughout. A datagram is a 28-byte header followed by (a fragment of) the
payload. Poses and vectors on the wire are in the headset's Unity frame (left-handed,
y up) as float32; the dataclasses in `messages.py` are in the station's world frame.
This module is the one place that converts, using the frame helpers of
`democollect.geometry` (whole arrays at once, so a message costs a few numpy calls, not
a few per field).
"""

from __future__ import annotations

import math
import struct
from collections.abc import Callable, Iterable
from typing import NamedTuple

import numpy as np

from democollect.geometry import (
    Pose,
    unity_angular_to_world,
    unity_vector_to_world,
    world_angular_to_unity,
    world_vector_to_unity,
)
from democollect.link.fragments import MAX_FRAGMENT_PAYLOAD, split
from democollect.link.key_blocks import KeyBlockCache
from democollect.link.messages import (
    BlockReason,
    Buttons,
    EpisodeLabel,
    EpisodeState,
    EpisodeStatus,
    GoalFeedback,
    GoalStatus,
    HeadsetFrame,
    LinkDrops,
    LinkState,
    Message,
    ObjectCreate,
    ObjectDescriptor,
    StationUpdate,
)
from democollect.link.object_rows import ObjectRows, keys_of, rows_of

MAGIC = b"DC"
VERSION = 1
TYPE_HEADSET_FRAME = 1
TYPE_STATION_UPDATE = 2
MESSAGE_TYPES = {TYPE_HEADSET_FRAME: HeadsetFrame, TYPE_STATION_UPDATE: StationUpdate}

# magic, version, type, session_id, seq, sent_ns, frag_index, frag_count, payload_len, flags
HEADER = struct.Struct("<2sBBIIqHHHH")
HEADER_SIZE = HEADER.size  # 28

# HeadsetFrame fixed part: goal pose (7f), goal width (f), controller pose (7f), held-button
# bitmask (B), 5 press counters (5B), flags (B: bit 0 finger bends valid), station seq ack (I),
# 5 finger bends (5f).
_HF_FIXED = struct.Struct("<15fB5BBI5f")
# StationUpdate fixed part: hand pose (7f), width (f), goal status (B), block reason (B),
# goal seq (I), goal sent_ns (q), episode state (B), label (B), flags (B: bit 0 paused),
# link state (B), episode index (I), episode count (I), elapsed s (f).
_SU_FIXED = struct.Struct("<8fBBIqBBBBIIf")
_U16 = struct.Struct("<H")
_CREATE_FIXED = struct.Struct("<7f")  # size xyz, colour RGBA
_DROPS = struct.Struct("<4I")  # StationUpdate's last field: malformed, stale, unauthenticated, refused
_UPDATE_FLOATS = 13  # position 3, orientation 4, velocity 3, angular velocity 3

_FLAG_FINGERS = 0x01
_FLAG_NO_GOAL = 0x02  # the frame carries no goal (hello before the hand is known, tracking lost)
_FLAG_RELEASE = 0x04  # the headset gives up control (its last frame)
_FLAG_PAUSED = 0x01
_NO_BENDS = (0.0,) * 5
_ZEROS6 = np.zeros(6)
# value -> member, faster than calling the enum (and a KeyError for an undefined value)
_GOAL_STATUS = {e.value: e for e in GoalStatus}
_BLOCK_REASON = {e.value: e for e in BlockReason}
_EPISODE_STATE = {e.value: e for e in EpisodeState}
_EPISODE_LABEL = {e.value: e for e in EpisodeLabel}
_LINK_STATE = {e.value: e for e in LinkState}


class CodecError(ValueError):
    """A datagram or payload that does not decode (counted as malformed by the endpoint)."""


class Header(NamedTuple):
    """The decoded fixed header of one datagram."""

    msg_type: int
    session_id: int
    seq: int
    sent_ns: int
    frag_index: int
    frag_count: int


# ---------------------------------------------------------------- frames (world <-> Unity)


def _frame_block(vector: Callable[[np.ndarray], np.ndarray], angular: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
    """The frame change of one 13-float row (position, quaternion, velocity, angular velocity).

    Built from the geometry helpers (applied to the identity they give their matrices), so
    a whole message converts with one matrix product. A quaternion's vector part is a
    pseudovector, as an angular velocity is: it converts with the angular helper, and w is
    unchanged by a change of axes.
    """
    mv, ma = vector(np.eye(3)), angular(np.eye(3))
    b = np.zeros((_UPDATE_FLOATS, _UPDATE_FLOATS))
    b[0:3, 0:3], b[3:6, 3:6], b[6, 6], b[7:10, 7:10], b[10:13, 10:13] = mv, ma, 1.0, mv, ma
    return b


# Rows are converted as `rows @ block.T`.
_TO_UNITY_T = _frame_block(world_vector_to_unity, world_angular_to_unity).T.copy()
_TO_WORLD_T = _frame_block(unity_vector_to_world, unity_angular_to_world).T.copy()
_POSE_TO_UNITY_T = _TO_UNITY_T[:7, :7].copy()
_POSE_TO_WORLD_T = _TO_WORLD_T[:7, :7].copy()


def to_wire_frame(rows: np.ndarray, origin: Iterable[float] | None = None) -> np.ndarray:
    """World-frame rows (n, 7) poses or (n, 13) object records -> the wire's Unity frame.

    For other codecs (text_codec) so that the frame change stays in this module. `origin`:
    the world point that is the wire's origin (v1: the world origin; the reference app: 0.6 m
    in front of the robot base).
    """
    k = rows.shape[1]
    out = rows @ (_POSE_TO_UNITY_T if k == 7 else _TO_UNITY_T)
    if origin is not None:
        out[:, 0:3] -= world_vector_to_unity(np.asarray(list(origin), dtype=float))
    return out


def from_wire_frame(rows: np.ndarray, origin: Iterable[float] | None = None) -> np.ndarray:
    """Unity-frame rows (n, 7) or (n, 13) -> world frame (inverse of `to_wire_frame`)."""
    k = rows.shape[1]
    out = rows @ (_POSE_TO_WORLD_T if k == 7 else _TO_WORLD_T)
    if origin is not None:
        out[:, 0:3] += np.asarray(list(origin), dtype=float)
    return out


def rows_to_poses(w: np.ndarray) -> list[Pose]:
    """World-frame rows (n, >= 7: position, quaternion ...) -> Poses; raises CodecError."""
    if not math.isfinite(w[:, :7].sum()):
        raise CodecError("pose with a non-finite value")
    return _rows_to_poses(w)


def _rows_to_poses(w: np.ndarray) -> list[Pose]:
    """World-frame rows (n, >= 7: position, quaternion ...) -> Poses; raises CodecError."""
    out = []
    for i, (x, y, z, qw) in enumerate(w[:, 3:7].tolist()):
        # Normalise as Pose does (unit length, w >= 0); plain floats beat numpy for 4 numbers.
        n = math.sqrt(x * x + y * y + z * z + qw * qw)
        if n < 1e-6:
            raise CodecError("pose with a zero quaternion")
        if qw < 0:
            n = -n
        out.append(_pose(w[i, 0:3], np.array((x / n, y / n, z / n, qw / n))))
    return out


def normalise_quaternions(w: np.ndarray) -> None:
    """Normalise the quaternions (columns 3..6) of world rows in place, as Pose does (unit
    length, w >= 0), all at once; raises CodecError for a zero one."""
    q = w[:, 3:7]
    n = np.sqrt(np.einsum("ij,ij->i", q, q))
    if n.size and n.min() < 1e-6:
        raise CodecError("pose with a zero quaternion")
    q /= np.where(q[:, 3] < 0, -n, n)[:, None]


def _pose(position: np.ndarray, unit_quat: np.ndarray) -> Pose:
    # Pose.__post_init__ re-normalises with numpy (~15 us a pose on the station machine);
    # these are already normalised above, so build the frozen dataclass directly.
    # tests/test_link_codec.py checks this equals Pose(position, unit_quat).
    p = object.__new__(Pose)
    p.__dict__.update(position=position, orientation=unit_quat)
    return p


# ---------------------------------------------------------------- strings


def _put_str(out: bytearray, s: str, what: str) -> None:
    b = s.encode("utf-8")
    if len(b) > 255:
        raise ValueError(f"{what} {s[:40]!r}... is {len(b)} bytes in UTF-8; the limit is 255")
    out.append(len(b))
    out += b


def _put_text(out: bytearray, s: str) -> None:
    # Free text is cut (at a character boundary) rather than refused.
    b = s.encode("utf-8")
    if len(b) > 255:
        b = b[:255].decode("utf-8", "ignore").encode("utf-8")
    out.append(len(b))
    out += b


def _put_count(out: bytearray, n: int, what: str) -> None:
    if n > 0xFFFF:
        raise ValueError(f"{n} {what} in one message; the limit is 65535")
    out += _U16.pack(n)


def _put_keys(out: bytearray, keys: Iterable[str], what: str, cache: KeyBlockCache | None = None) -> None:
    keys = list(keys)
    if cache is not None:
        out += cache.encoded(keys, lambda ks: _keys_block(ks, what))
    else:
        out += _keys_block(keys, what)


def _keys_block(keys: list[str], what: str) -> bytes:
    if len(keys) > 0xFFFF:
        raise ValueError(f"{len(keys)} {what} in one message; the limit is 65535")
    try:
        return _U16.pack(len(keys)) + b"".join(map(_WIRE_KEYS.__getitem__, keys))
    except KeyError:
        for k in keys:
            if k not in _WIRE_KEYS:
                b = bytearray()
                _put_str(b, k, "key")  # ValueError for a key too long
                if len(_WIRE_KEYS) >= _WIRE_KEYS_MAX:
                    _WIRE_KEYS.clear()
                _WIRE_KEYS[k] = bytes(b)
        return _U16.pack(len(keys)) + b"".join(map(_WIRE_KEYS.__getitem__, keys))


# Each key as it travels (length byte + UTF-8), kept: a scene's keys go out update after update.
_WIRE_KEYS: dict[str, bytes] = {}
_WIRE_KEYS_MAX = 200_000


# The headset's known keys, the same in frame after frame (key_blocks.py): one cache each way.
_KNOWN_OUT = KeyBlockCache()
_KNOWN_IN = KeyBlockCache()


class _Reader:
    """Cursor over a payload; every read checks bounds and raises CodecError."""

    __slots__ = ("buf", "off")

    def __init__(self, buf: bytes) -> None:
        self.buf = buf
        self.off = 0

    def unpack(self, s: struct.Struct) -> tuple:
        end = self.off + s.size
        if end > len(self.buf):
            raise CodecError(f"payload ends at byte {len(self.buf)}, needed {end}")
        v = s.unpack_from(self.buf, self.off)
        self.off = end
        return v

    def u16(self) -> int:
        return self.unpack(_U16)[0]

    def str(self) -> str:
        if self.off >= len(self.buf):
            raise CodecError("payload ends inside a string length")
        n = self.buf[self.off]
        end = self.off + 1 + n
        if end > len(self.buf):
            raise CodecError(f"string of {n} bytes runs past the payload end")
        try:
            s = self.buf[self.off + 1 : end].decode("utf-8")
        except UnicodeDecodeError as e:
            raise CodecError(f"string is not UTF-8: {e}") from None
        self.off = end
        return s

    def keys(self, cache: KeyBlockCache | None = None) -> list[str]:
        if cache is None:
            return self._keys()[0]
        keys, self.off = cache.decoded(self.buf, self.off, self._keys)
        return keys

    def _keys(self) -> tuple[list[str], int]:
        return [self.str() for _ in range(self.u16())], self.off

    def floats(self, n: int) -> np.ndarray:
        end = self.off + 4 * n
        if end > len(self.buf):
            raise CodecError(f"payload ends at byte {len(self.buf)}, needed {end}")
        a = np.frombuffer(self.buf, dtype="<f4", count=n, offset=self.off).astype(np.float64)
        self.off = end
        return a

    def done(self) -> None:
        if self.off != len(self.buf):
            raise CodecError(f"{len(self.buf) - self.off} unexpected bytes after the message")


# ---------------------------------------------------------------- HeadsetFrame


def _finite(*xs: float) -> bool:
    return all(map(math.isfinite, xs))


def encode_headset_frame(m: HeadsetFrame) -> bytes:
    """Payload bytes of a HeadsetFrame (no header)."""
    g, c, b = m.goal_pose, m.controller_pose, m.buttons
    w = (np.concatenate((g.position, g.orientation, c.position, c.orientation)).reshape(2, 7) @ _POSE_TO_UNITY_T).tolist()
    if m.finger_bends is None:
        flags, bends = 0, _NO_BENDS
    else:
        bends = np.asarray(m.finger_bends, dtype=float).reshape(5).tolist()
        flags = _FLAG_FINGERS
    if not m.goal_valid:
        flags |= _FLAG_NO_GOAL
    if m.release:
        flags |= _FLAG_RELEASE
    try:
        out = bytearray(
            _HF_FIXED.pack(*w[0], m.gripper_width, *w[1], b.levels, *b.presses, flags, m.station_seq_ack, *bends)
        )
    except struct.error as e:
        raise ValueError(f"HeadsetFrame field out of range: {e}") from None
    _put_keys(out, m.known_keys, "known keys", _KNOWN_OUT)
    _put_keys(out, m.unknown_keys, "unknown keys")
    return bytes(out)


def decode_headset_frame(payload: bytes) -> HeadsetFrame:
    """HeadsetFrame from payload bytes (header fields left 0); raises CodecError."""
    r = _Reader(payload)
    v = r.unpack(_HF_FIXED)
    # v: 0-6 goal pose, 7 width, 8-14 controller pose, 15 levels, 16-20 presses, 21 flags, 22 ack, 23-27 bends
    levels, flags = v[15], v[21]
    if levels & ~0x1F:
        raise CodecError(f"button bitmask {levels:#x} has undefined bits")
    bends = None
    if flags & _FLAG_FINGERS:
        if not _finite(*v[23:28]):
            raise CodecError("non-finite finger bend")
        bends = np.array(v[23:28])
    if not math.isfinite(v[7]):
        raise CodecError("non-finite gripper width")
    if not _finite(*v[0:7], *v[8:15]):
        raise CodecError("pose with a non-finite value")
    goal, controller = _rows_to_poses(np.array((v[0:7], v[8:15])) @ _POSE_TO_WORLD_T)
    frame = HeadsetFrame(
        goal_pose=goal,
        gripper_width=v[7],
        controller_pose=controller,
        buttons=Buttons.from_levels(levels, v[16:21]),
        finger_bends=bends,
        known_keys=r.keys(_KNOWN_IN),
        unknown_keys=r.keys(),
        station_seq_ack=v[22],
        goal_valid=not flags & _FLAG_NO_GOAL,
        release=bool(flags & _FLAG_RELEASE),
    )
    r.done()
    return frame


# ---------------------------------------------------------------- StationUpdate


def encode_station_update(m: StationUpdate) -> bytes:
    """Payload bytes of a StationUpdate (no header)."""
    g, e, objects = m.goal, m.episode, m.objects
    n = len(objects)
    # The hand (row 0, zero velocities) and every object convert in one product.
    h = m.hand_pose
    try:
        hand = np.concatenate((h.position, h.orientation, _ZEROS6))
        rows = np.vstack((hand, rows_of(objects))) @ _TO_UNITY_T
    except ValueError as err:
        raise ValueError(f"object update with a badly shaped pose or velocity: {err}") from None
    try:
        out = bytearray(
            _SU_FIXED.pack(
                *rows[0, :7].tolist(), m.gripper_width,
                g.status, g.reason, g.seq, g.sent_ns,
                e.state, e.label, _FLAG_PAUSED if e.paused else 0, e.link,
                e.index, e.count, e.elapsed_s,
            )
        )
    except struct.error as err:
        raise ValueError(f"StationUpdate field out of range: {err}") from None
    _put_text(out, g.text)
    _put_keys(out, keys_of(objects), "object updates")
    if n:
        out += rows[1:].astype("<f4").tobytes()
    _put_count(out, len(m.creates), "creates")
    for c in m.creates:
        d = c.descriptor
        _put_str(out, d.type, "object type")
        _put_str(out, c.key, "key")
        _put_str(out, d.name, "object name")
        out += _CREATE_FIXED.pack(*d.size, *d.color)
    _put_keys(out, m.deletes, "deletes")
    d = m.drops
    out += _DROPS.pack(d.malformed & 0xFFFFFFFF, d.stale & 0xFFFFFFFF, d.unauthenticated & 0xFFFFFFFF, d.refused & 0xFFFFFFFF)
    return bytes(out)


def decode_station_update(payload: bytes) -> StationUpdate:
    """StationUpdate from payload bytes (header fields left 0); raises CodecError."""
    r = _Reader(payload)
    v = r.unpack(_SU_FIXED)
    # v: 0-6 hand pose, 7 width, 8 status, 9 reason, 10 goal seq, 11 goal sent_ns, 12 state,
    # 13 label, 14 flags, 15 link, 16 index, 17 count, 18 elapsed
    if not _finite(v[7], v[18]):
        raise CodecError("non-finite gripper width or elapsed time")
    try:
        goal = GoalFeedback(_GOAL_STATUS[v[8]], _BLOCK_REASON[v[9]], r.str(), v[10], v[11])
        episode = EpisodeStatus(
            _EPISODE_STATE[v[12]], v[16], v[17], v[18], _EPISODE_LABEL[v[13]], bool(v[14] & _FLAG_PAUSED), _LINK_STATE[v[15]]
        )
    except KeyError as err:
        raise CodecError(f"undefined enum value {err}") from None
    keys = r.keys()
    n = len(keys)
    a = r.floats(n * _UPDATE_FLOATS).reshape(n, _UPDATE_FLOATS)
    creates = []
    for _ in range(r.u16()):
        typ, key, name = r.str(), r.str(), r.str()
        f = r.unpack(_CREATE_FIXED)
        if not _finite(*f):
            raise CodecError(f"create {key!r}: non-finite size or colour")
        creates.append(ObjectCreate(key, ObjectDescriptor(typ, f[0:3], f[3:7], name)))
    deletes = r.keys()
    drops = LinkDrops(*r.unpack(_DROPS))
    r.done()
    rows = np.concatenate((v[0:7], _ZEROS6, a.ravel())).reshape(n + 1, _UPDATE_FLOATS)
    if not math.isfinite(rows.sum()):  # one reduction catches any NaN or infinity
        raise CodecError("hand pose or object update with a non-finite value")
    w = rows @ _TO_WORLD_T
    normalise_quaternions(w)
    hand = _pose(w[0, 0:3], w[0, 3:7])
    return StationUpdate(
        hand_pose=hand, gripper_width=v[7], goal=goal, objects=ObjectRows(keys, w[1:]), creates=creates,
        deletes=deletes, episode=episode, drops=drops,
    )


# ---------------------------------------------------------------- datagrams


def message_type(m: Message) -> int:
    """The wire type code of a message."""
    if isinstance(m, HeadsetFrame):
        return TYPE_HEADSET_FRAME
    if isinstance(m, StationUpdate):
        return TYPE_STATION_UPDATE
    raise TypeError(f"not a link message: {type(m).__name__}")


def encode_payload(m: Message) -> bytes:
    """Payload bytes of either message."""
    return encode_headset_frame(m) if isinstance(m, HeadsetFrame) else encode_station_update(m)


def decode_payload(msg_type: int, payload: bytes) -> Message:
    """Either message from its type code and payload; raises CodecError."""
    if msg_type == TYPE_HEADSET_FRAME:
        return decode_headset_frame(payload)
    if msg_type == TYPE_STATION_UPDATE:
        return decode_station_update(payload)
    raise CodecError(f"unknown message type {msg_type}")


def encode_datagrams(m: Message, max_payload: int = MAX_FRAGMENT_PAYLOAD) -> list[bytes]:
    """The datagrams of a message (header + fragment each), using its session_id, seq and sent_ns."""
    chunks = split(encode_payload(m), max_payload)
    if len(chunks) > 0xFFFF:
        raise ValueError(f"message needs {len(chunks)} fragments; the limit is 65535")
    t, count = message_type(m), len(chunks)
    try:
        return [
            HEADER.pack(MAGIC, VERSION, t, m.session_id, m.seq, m.sent_ns, i, count, len(c), 0) + c
            for i, c in enumerate(chunks)
        ]
    except struct.error as e:
        raise ValueError(f"header field out of range (session_id, seq: 0..2**32-1; sent_ns int64): {e}") from None


def decode_header(datagram: bytes) -> tuple[Header, bytes]:
    """The header and the fragment payload of one datagram; raises CodecError."""
    if len(datagram) < HEADER_SIZE:
        raise CodecError(f"datagram of {len(datagram)} bytes is shorter than the {HEADER_SIZE}-byte header")
    magic, version, t, session, seq, sent_ns, index, count, length, _flags = HEADER.unpack_from(datagram)
    if magic != MAGIC:
        raise CodecError(f"bad magic {magic!r}")
    if version != VERSION:
        raise CodecError(f"protocol version {version}, this station speaks {VERSION}")
    if t not in MESSAGE_TYPES:
        raise CodecError(f"unknown message type {t}")
    if length != len(datagram) - HEADER_SIZE:
        raise CodecError(f"header says {length} payload bytes, datagram has {len(datagram) - HEADER_SIZE}")
    if count == 0 or index >= count:
        raise CodecError(f"fragment {index} of {count}")
    if seq == 0:
        raise CodecError("sequence number 0 (numbering starts at 1)")
    return Header(t, session, seq, sent_ns, index, count), datagram[HEADER_SIZE:]


def stamp(m: Message, h: Header) -> Message:
    """Copy the header's session_id, seq and sent_ns into a decoded message."""
    m.session_id, m.seq, m.sent_ns = h.session_id, h.seq, h.sent_ns
    return m


def decode_datagram(datagram: bytes) -> Message:
    """A whole message from a single unfragmented datagram; raises CodecError."""
    h, payload = decode_header(datagram)
    if h.frag_count != 1:
        raise CodecError(f"fragment {h.frag_index} of {h.frag_count}: reassemble first (Reassembler)")
    return stamp(decode_payload(h.msg_type, payload), h)
