"""The two messages of the democollect link, version 1, as plain dataclasses.

Everything here is in the station's world frame (right-handed, z up, metres, quaternions
x, y, z, w). The wire carries the headset's Unity frame; `codec.py` converts, nowhere
else does. `to_dict` / `from_dict` give the JSON form described by schemas/link/*.json.

Header fields (`session_id`, `seq`, `sent_ns`) are stamped by the endpoint on send and
filled from the datagram header on receive.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from enum import IntEnum
from typing import Any

import numpy as np

from democollect.geometry import Pose

BUTTON_NAMES: tuple[str, ...] = ("pause", "start_stop", "success", "failure", "discard")
FINGER_NAMES: tuple[str, ...] = ("thumb", "index", "middle", "ring", "little")
PRESS_MODULUS = 256  # press counters travel as one byte each and wrap


class GoalStatus(IntEnum):
    """What the station did with the latest goal it applied."""

    NONE = 0  # no goal applied yet in this session
    ACCEPTED = 1
    CLAMPED = 2  # applied after safety modified it (safety mode "clamp")
    BLOCKED = 3  # not applied; the arm holds


class BlockReason(IntEnum):
    """Why a goal was blocked or clamped (NONE when accepted)."""

    NONE = 0
    WORKSPACE = 1  # the end-effector polytope would leave the workspace walls
    STEP_LIMIT = 2  # linear / angular / gripper speed limit
    JUMP = 3  # goal jumped too far from the hand; re-engage near the hand
    PAUSED = 4  # the operator paused control
    LINK = 5  # goals arrived too late (liveness hold / deadman)
    NOT_READY = 6  # station not accepting goals (resetting, saving ...)
    INVALID = 7  # goal not finite, or gripper width outside 0..max: rejected, never reinterpreted
    OTHER_DRIVER = 8  # another headset drives: this one is refused until it releases control or goes quiet
    OTHER = 255


class EpisodeState(IntEnum):
    """Where the station's episode lifecycle is."""

    IDLE = 0  # waiting for start
    RECORDING = 1
    RESETTING = 2
    AWAITING_LABEL = 3  # recording stopped, the operator is asked for a label
    DONE = 4  # all planned episodes recorded


class EpisodeLabel(IntEnum):
    """The label of the current (or last finished) episode."""

    NONE = 0
    SUCCESS = 1
    FAILURE = 2
    DISCARDED = 3


class LinkState(IntEnum):
    """The station's view of the headset link."""

    UNKNOWN = 0
    LIVE = 1  # goals arrive in time
    HOLD = 2  # goals late: the arm holds (deadman)
    LOST = 3  # no goals for a long time


@dataclass(frozen=True, slots=True)
class Buttons:
    """The five episode/control buttons.

    Each button travels twice: its level (held down in this frame) and a press counter
    that the headset increments on every press (mod 256). A lost datagram can lose a
    level but not a press: the station counts presses as counter differences between
    the frames it receives (`presses_since`).
    """

    pause: bool = False
    start_stop: bool = False
    success: bool = False
    failure: bool = False
    discard: bool = False
    presses: tuple[int, int, int, int, int] = (0, 0, 0, 0, 0)

    def __post_init__(self) -> None:
        p = tuple(int(c) % PRESS_MODULUS for c in self.presses)
        if len(p) != len(BUTTON_NAMES):
            raise ValueError(f"presses needs {len(BUTTON_NAMES)} counters, got {len(p)}")
        object.__setattr__(self, "presses", p)

    @property
    def levels(self) -> int:
        """Held buttons as a bitmask: bit i is BUTTON_NAMES[i]."""
        return (
            int(self.pause)
            | int(self.start_stop) << 1
            | int(self.success) << 2
            | int(self.failure) << 3
            | int(self.discard) << 4
        )

    @classmethod
    def from_levels(cls, levels: int, presses: tuple[int, ...] = (0, 0, 0, 0, 0)) -> "Buttons":
        """Buttons from a level bitmask and press counters."""
        return cls(
            bool(levels & 1), bool(levels & 2), bool(levels & 4), bool(levels & 8), bool(levels & 16),
            tuple(presses),  # type: ignore[arg-type]
        )

    def held(self, name: str) -> bool:
        """Whether button `name` is down in this frame."""
        return bool(getattr(self, _button(name)))

    def count(self, name: str) -> int:
        """The press counter of button `name` (0..255)."""
        return self.presses[BUTTON_NAMES.index(_button(name))]

    def press(self, name: str) -> "Buttons":
        """These buttons after one more press of `name` (what a headset does on a press)."""
        i = BUTTON_NAMES.index(_button(name))
        counts = list(self.presses)
        counts[i] = (counts[i] + 1) % PRESS_MODULUS
        return replace(self, presses=tuple(counts))  # type: ignore[arg-type]

    def presses_since(self, earlier: "Buttons | None") -> dict[str, int]:
        """New presses per button since `earlier`, the previous frame of the same session.

        None (this is the first frame heard of a session) gives no presses: the first frame
        is the baseline, so a station that starts, or a session it picks up, mid-way never
        acts on presses it did not see happen. Correct as long as fewer than 256 presses of
        one button fall between two received frames.
        """
        if earlier is None:
            return dict.fromkeys(BUTTON_NAMES, 0)
        return {n: (now - was) % PRESS_MODULUS for n, now, was in zip(BUTTON_NAMES, self.presses, earlier.presses)}

    def to_dict(self) -> dict[str, Any]:
        """JSON form: {"held": {name: bool}, "presses": {name: int}}."""
        return {
            "held": {n: bool(getattr(self, n)) for n in BUTTON_NAMES},
            "presses": dict(zip(BUTTON_NAMES, self.presses)),
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "Buttons":
        """Inverse of `to_dict`."""
        held = d.get("held", {})
        presses = d.get("presses", {})
        levels = {n: bool(held.get(n, False)) for n in BUTTON_NAMES}
        counts = tuple(int(presses.get(n, 0)) for n in BUTTON_NAMES)
        return cls(**levels, presses=counts)  # type: ignore[arg-type]


def _button(name: str) -> str:
    if name not in BUTTON_NAMES:
        raise ValueError(f"unknown button {name!r}; buttons are {', '.join(BUTTON_NAMES)}")
    return name


@dataclass(slots=True)
class HeadsetFrame:
    """Headset -> station, every headset frame (world frame)."""

    goal_pose: Pose = field(default_factory=Pose)
    gripper_width: float = 0.0  # goal opening, full width between the fingers (m)
    controller_pose: Pose = field(default_factory=Pose)
    buttons: Buttons = field(default_factory=Buttons)
    finger_bends: np.ndarray | None = None  # (5,) 0 open .. 1 closed, FINGER_NAMES order; None without hand tracking
    known_keys: list[str] = field(default_factory=list)
    unknown_keys: list[str] = field(default_factory=list)
    station_seq_ack: int = 0  # seq of the latest StationUpdate the headset applied (0: none yet)
    goal_valid: bool = True  # False: no goal in this frame (hello before the hand is known, tracking lost)
    release: bool = False  # the headset gives up control (its last frame): another headset may drive at once
    session_id: int = 0
    seq: int = 0
    sent_ns: int = 0

    def to_dict(self) -> dict[str, Any]:
        """JSON form (schemas/link/headset_frame.schema.json)."""
        return {
            "session_id": self.session_id,
            "seq": self.seq,
            "sent_ns": self.sent_ns,
            "station_seq_ack": self.station_seq_ack,
            "goal_valid": bool(self.goal_valid),
            "release": bool(self.release),
            "goal_pose": pose_to_dict(self.goal_pose),
            "gripper_width": float(self.gripper_width),
            "controller_pose": pose_to_dict(self.controller_pose),
            "buttons": self.buttons.to_dict(),
            "finger_bends": None if self.finger_bends is None else [float(b) for b in self.finger_bends],
            "known_keys": list(self.known_keys),
            "unknown_keys": list(self.unknown_keys),
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "HeadsetFrame":
        """Inverse of `to_dict`."""
        bends = d.get("finger_bends")
        return cls(
            goal_pose=pose_from_dict(d["goal_pose"]),
            gripper_width=float(d["gripper_width"]),
            controller_pose=pose_from_dict(d["controller_pose"]),
            buttons=Buttons.from_dict(d["buttons"]),
            finger_bends=None if bends is None else np.asarray(bends, dtype=float),
            known_keys=list(d.get("known_keys", [])),
            unknown_keys=list(d.get("unknown_keys", [])),
            station_seq_ack=int(d.get("station_seq_ack", 0)),
            goal_valid=bool(d.get("goal_valid", True)),
            release=bool(d.get("release", False)),
            session_id=int(d.get("session_id", 0)),
            seq=int(d.get("seq", 0)),
            sent_ns=int(d.get("sent_ns", 0)),
        )


@dataclass(frozen=True, slots=True)
class GoalFeedback:
    """What happened to the latest goal the station applied, echoing its seq and send time."""

    status: GoalStatus = GoalStatus.NONE
    reason: BlockReason = BlockReason.NONE
    text: str = ""  # human-readable reason for the headset's HUD (<= 255 UTF-8 bytes on the wire)
    seq: int = 0  # HeadsetFrame.seq of that goal (0: none yet)
    sent_ns: int = 0  # HeadsetFrame.sent_ns of that goal: the headset's round trip = now - this

    def to_dict(self) -> dict[str, Any]:
        """JSON form."""
        return {
            "status": self.status.name.lower(),
            "reason": self.reason.name.lower(),
            "text": self.text,
            "seq": self.seq,
            "sent_ns": self.sent_ns,
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "GoalFeedback":
        """Inverse of `to_dict`."""
        status, reason = GoalStatus[d["status"].upper()], BlockReason[d["reason"].upper()]
        return cls(status, reason, d.get("text", ""), int(d["seq"]), int(d["sent_ns"]))


@dataclass(frozen=True, slots=True)
class EpisodeStatus:
    """The episode manager's state, shown on the headset."""

    state: EpisodeState = EpisodeState.IDLE
    index: int = 0  # current episode number (1-based; 0 before the first)
    count: int = 0  # episodes planned in this session (0: open-ended)
    elapsed_s: float = 0.0  # time into the current episode
    label: EpisodeLabel = EpisodeLabel.NONE
    paused: bool = False
    link: LinkState = LinkState.UNKNOWN

    def to_dict(self) -> dict[str, Any]:
        """JSON form."""
        return {
            "state": self.state.name.lower(),
            "index": self.index,
            "count": self.count,
            "elapsed_s": float(self.elapsed_s),
            "label": self.label.name.lower(),
            "paused": bool(self.paused),
            "link": self.link.name.lower(),
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "EpisodeStatus":
        """Inverse of `to_dict`."""
        return cls(
            EpisodeState[d["state"].upper()], int(d["index"]), int(d["count"]), float(d["elapsed_s"]),
            EpisodeLabel[d["label"].upper()], bool(d["paused"]), LinkState[d["link"].upper()],
        )


@dataclass(frozen=True, slots=True)
class ObjectDescriptor:
    """What a headset needs to build an object: its type and looks (as the reference's create)."""

    type: str = "block"
    size: tuple[float, float, float] = (0.04, 0.04, 0.04)  # m, along the object's own x, y, z
    color: tuple[float, float, float, float] = (0.5, 0.5, 0.5, 1.0)  # RGBA, each 0..1
    name: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "size", tuple(float(s) for s in self.size))
        object.__setattr__(self, "color", tuple(float(c) for c in self.color))
        if len(self.size) != 3 or len(self.color) != 4:
            raise ValueError("an object descriptor needs 3 sizes and 4 colour components (RGBA)")


@dataclass(frozen=True, slots=True)
class ObjectCreate:
    """Create (or replace) object `key` on the headset."""

    key: str
    descriptor: ObjectDescriptor = field(default_factory=ObjectDescriptor)

    def to_dict(self) -> dict[str, Any]:
        """JSON form."""
        d = self.descriptor
        return {"key": self.key, "type": d.type, "size": list(d.size), "color": list(d.color), "name": d.name}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "ObjectCreate":
        """Inverse of `to_dict`."""
        desc = ObjectDescriptor(d["type"], tuple(d["size"]), tuple(d["color"]), d.get("name", ""))  # type: ignore[arg-type]
        return cls(d["key"], desc)


@dataclass(slots=True)
class ObjectUpdate:
    """The kinematic state of a known object (world frame)."""

    key: str
    pose: Pose
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))  # m/s
    angular_velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))  # rad/s, world axes

    def to_dict(self) -> dict[str, Any]:
        """JSON form."""
        return {
            "key": self.key,
            "pose": pose_to_dict(self.pose),
            "velocity": [float(v) for v in self.velocity],
            "angular_velocity": [float(w) for w in self.angular_velocity],
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "ObjectUpdate":
        """Inverse of `to_dict`."""
        vel, avel = np.asarray(d["velocity"], float), np.asarray(d["angular_velocity"], float)
        return cls(d["key"], pose_from_dict(d["pose"]), vel, avel)


@dataclass(frozen=True, slots=True)
class LinkDrops:
    """Datagrams the station dropped since it started, by reason (cumulative, each mod 2**32).

    Sent in every StationUpdate so a headset can tell its frames are being dropped: counts
    that rise while it sends mean its frames (or someone else's) do not get through.
    """

    malformed: int = 0  # did not decode
    stale: int = 0  # older than (or a copy of) a frame already delivered, or of a session replaced
    unauthenticated: int = 0  # no tag, or a tag that does not verify (unpaired or wrong code)
    refused: int = 0  # from another paired headset while one drives

    def to_dict(self) -> dict[str, int]:
        """JSON form."""
        return {"malformed": self.malformed, "stale": self.stale, "unauthenticated": self.unauthenticated,
                "refused": self.refused}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "LinkDrops":
        """Inverse of `to_dict`."""
        return cls(int(d.get("malformed", 0)), int(d.get("stale", 0)), int(d.get("unauthenticated", 0)),
                   int(d.get("refused", 0)))


@dataclass(slots=True)
class StationUpdate:
    """Station -> headset, every station update (world frame).

    The headset applies deletes, then creates, then object updates, in that order.
    """

    hand_pose: Pose = field(default_factory=Pose)
    gripper_width: float = 0.0  # current opening, full width (m)
    goal: GoalFeedback = field(default_factory=GoalFeedback)
    objects: list[ObjectUpdate] = field(default_factory=list)
    creates: list[ObjectCreate] = field(default_factory=list)
    deletes: list[str] = field(default_factory=list)
    episode: EpisodeStatus = field(default_factory=EpisodeStatus)
    drops: LinkDrops = field(default_factory=LinkDrops)  # filled in by the station's endpoint when it sends
    session_id: int = 0
    seq: int = 0
    sent_ns: int = 0

    def to_dict(self) -> dict[str, Any]:
        """JSON form (schemas/link/station_update.schema.json)."""
        return {
            "session_id": self.session_id,
            "seq": self.seq,
            "sent_ns": self.sent_ns,
            "hand_pose": pose_to_dict(self.hand_pose),
            "gripper_width": float(self.gripper_width),
            "goal": self.goal.to_dict(),
            "objects": [o.to_dict() for o in self.objects],
            "creates": [c.to_dict() for c in self.creates],
            "deletes": list(self.deletes),
            "episode": self.episode.to_dict(),
            "drops": self.drops.to_dict(),
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "StationUpdate":
        """Inverse of `to_dict`."""
        return cls(
            hand_pose=pose_from_dict(d["hand_pose"]),
            gripper_width=float(d["gripper_width"]),
            goal=GoalFeedback.from_dict(d["goal"]),
            objects=[ObjectUpdate.from_dict(o) for o in d.get("objects", [])],
            creates=[ObjectCreate.from_dict(c) for c in d.get("creates", [])],
            deletes=list(d.get("deletes", [])),
            episode=EpisodeStatus.from_dict(d["episode"]),
            drops=LinkDrops.from_dict(d.get("drops", {})),
            session_id=int(d.get("session_id", 0)),
            seq=int(d.get("seq", 0)),
            sent_ns=int(d.get("sent_ns", 0)),
        )


Message = HeadsetFrame | StationUpdate


def pose_to_dict(p: Pose) -> dict[str, list[float]]:
    """{"position": [x, y, z], "orientation": [x, y, z, w]}."""
    return {"position": p.position.tolist(), "orientation": p.orientation.tolist()}


def pose_from_dict(d: dict[str, Any]) -> Pose:
    """Inverse of `pose_to_dict`."""
    return Pose(np.asarray(d["position"], dtype=float), np.asarray(d["orientation"], dtype=float))
