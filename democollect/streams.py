"""Builders of the recorded messages (the dicts of schemas/mcap/democollect.*.json).

The teleop loop calls these only when a recording sink is attached, so a loop that does
not record pays nothing for them.
"""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np

from democollect.geometry import Pose
from democollect.link.messages import BUTTON_NAMES, FINGER_NAMES, HeadsetFrame, pose_to_dict
from democollect.link.object_rows import ROW_FLOATS
from democollect.vision.base import ObjectState


class RecordSink(Protocol):
    """Where the loop's recorded messages go (an episode's Recorder, or a test's list)."""

    def log(self, topic: str, message: dict, log_time_ns: int, publish_time_ns: int | None = None) -> None:
        """Take one message; must not block."""


def headset_goal(frame: HeadsetFrame) -> dict[str, Any]:
    """/headset/goal: the decoded goal, with the headset's seq and time."""
    return {
        "session_id": frame.session_id,
        "seq": frame.seq,
        "headset_time_ns": frame.sent_ns,
        "goal_pose": pose_to_dict(frame.goal_pose),
        "gripper_width": float(frame.gripper_width),
        "controller_pose": pose_to_dict(frame.controller_pose),
        "buttons": {name: frame.buttons.held(name) for name in BUTTON_NAMES},
        "finger_bends": None if frame.finger_bends is None else [float(b) for b in frame.finger_bends],
        "known_keys": list(frame.known_keys),
        "unknown_keys": list(frame.unknown_keys),
    }


def robot_command(goal_seq: int, pose: Pose, width: float, outcome: str, *, sim_step: int | None = None) -> dict[str, Any]:
    """/robot/command: what was actually sent to the arm and gripper (from physics step `sim_step` on, in sim)."""
    out = {"goal_seq": int(goal_seq), "pose": pose_to_dict(pose), "gripper_width": float(width), "outcome": outcome}
    if sim_step is not None:
        out["sim_step"] = int(sim_step)
    return out


def hand_command(goal_seq: int, bends: np.ndarray) -> dict[str, Any]:
    """/hand/command: finger bends sent to the five-finger hand (0 open .. 1 closed), by finger name."""
    values = [float(b) for b in np.asarray(bends, dtype=float).reshape(-1)]
    return {"goal_seq": int(goal_seq), "bends": values, "names": list(FINGER_NAMES)}


def robot_state(pose: Pose, width: float, q: np.ndarray, dq: np.ndarray, *, sim_step: int | None = None) -> dict[str, Any]:
    """/robot/state: measured end-effector pose, gripper width, joints (at physics step `sim_step`, in sim)."""
    out = {
        "ee_pose": pose_to_dict(pose),
        "gripper_width": float(width),
        "joint_positions": [float(v) for v in q],
        "joint_velocities": [float(v) for v in dq],
    }
    if sim_step is not None:
        out["sim_step"] = int(sim_step)
    return out


def sim_snapshot(sim_step: int, data: bytes) -> dict[str, Any]:
    """/sim/snapshot: the sim's whole state at physics step `sim_step` (the recorder writes the bytes as base64).

    `format` is the snapshot's own first line (e.g. "democollect.sim_panda/1"), so it
    always names the layout of the bytes that follow.
    """
    data = bytes(data)
    return {"sim_step": int(sim_step), "format": data.split(b"\n", 1)[0].decode("ascii", "replace"), "data": data}


def pack_object_rows(keys: list[str], rows: np.ndarray) -> dict[str, Any]:
    """The packed /objects/state of a scene tracked as one array: `keys` and `packed`, the (n, 13)
    world rows - position (3), quaternion x, y, z, w (4), velocity (3), angular velocity (3) -
    as little-endian float32, every object visible. A list of 10,000 objects as JSON numbers is
    about 1.3 MB a tick; packed it is 0.75 MB. `packed` is bytes here: the recorder's writer
    thread turns it into base64 (episodes.channels.encode_message), off the loop."""
    data = np.ascontiguousarray(rows, dtype="<f4").reshape(len(keys), ROW_FLOATS)
    return {"keys": keys, "packed": data.tobytes()}


def object_states(states: list[ObjectState]) -> dict[str, Any]:
    """/objects/state: every tracked object at one tracker update (packed for an ObjectTable:
    pack_object_rows)."""
    rows = getattr(states, "rows", None)
    if rows is not None:
        return pack_object_rows(states.keys, rows)  # type: ignore[attr-defined]
    return {
        "objects": [
            {
                "key": s.key,
                "pose": pose_to_dict(s.pose),
                "velocity": [float(v) for v in s.velocity],
                "angular_velocity": [float(v) for v in s.angular_velocity],
                "visible": bool(s.visible),
            }
            for s in states
        ]
    }


def object_detections(detections: list) -> dict[str, Any]:
    """/objects/detections: the tag detections the tracker folded in (vision.detections.ObjectDetection)."""
    return {
        "detections": [
            {
                "camera": d.camera,
                "capture_t_s": float(d.t_s),
                "tag_id": int(d.tag_id),
                "key": d.key,
                "corners": [[float(x), float(y)] for x, y in np.asarray(d.corners, dtype=float).reshape(4, 2)],
                "reprojection_error_px": float(d.reprojection_error_px),
                "distance_m": float(d.distance_m),
                "object_pose": pose_to_dict(d.pose),
            }
            for d in detections
        ]
    }


def object_lifecycle(event: str, key: str, type_: str = "block", size=(0, 0, 0), color=(0, 0, 0, 0), name: str = "") -> dict[str, Any]:
    """/objects/lifecycle: an object entered ("create") or left ("delete") the scene."""
    return {
        "event": event,
        "key": key,
        "type": type_,
        "size": [float(v) for v in size],
        "color": [float(v) for v in color],
        "name": name,
    }


def link_event(event: str, peer: str | None, detail: str = "") -> dict[str, Any]:
    """/link/event: connected, lost, resumed, session_changed ..."""
    return {"event": event, "peer": peer or "", "detail": detail}


def episode_event(event: str, index: int, label: str | None = None, reason: str = "") -> dict[str, Any]:
    """/episode/event: start, stop, label, pause, resume, error."""
    return {"event": event, "index": int(index), "label": label, "reason": reason}
