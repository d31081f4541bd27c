"""The recorded scene of a sim episode, at any instant: what a re-render poses the sim with.

A sim camera's frame shows the arm's joints, the finger opening and the objects' poses
at one instant (sim/camera_process.py renders live frames from exactly these). The
recording holds all three: `/robot/state` (`joint_positions`, `gripper_width`, at every
control tick) and `/objects/state` (every object's pose). `SceneTrack.at(times)` gives
the `SceneSnapshot` of each instant: joints and width interpolated linearly, object
positions linearly and orientations by slerp, between the two samples around it (the
nearest sample outside the recording's span), so at the instant of a recorded state the
snapshot is that state, float for float. Messages that do not parse are left out.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from democollect.episodes.channels import OBJECT_STATES, ROBOT_STATE
from democollect.episodes.reader import Episode
from democollect.export.resample import interpolate_quats, interpolate_vectors
from democollect.sim.camera_process import SceneSnapshot

# Interpolate across any gap: a re-render shows the best estimate of the scene, never a hole.
NO_LIMIT_NS = np.iinfo(np.int64).max // 4


class NoSceneError(ValueError):
    """The recording lacks what a re-render needs (robot joints)."""


def _finite(values: Any, n: int | None = None) -> list[float] | None:
    if not isinstance(values, (list, tuple)) or (n is not None and len(values) != n):
        return None
    try:
        out = [float(v) for v in values]
    except (TypeError, ValueError):
        return None
    return out if all(map(math.isfinite, out)) else None


@dataclass(frozen=True)
class _Stream:
    times: np.ndarray  # sorted int64 ns
    values: np.ndarray  # (n, d)


def _robot_stream(records: list[tuple[int, Any]], n_joints: int) -> _Stream:
    """(gripper width, joints...) rows of the /robot/state messages that have them all."""
    times, rows = [], []
    for t, msg in records:
        if not isinstance(msg, dict):
            continue
        joints = _finite(msg.get("joint_positions"), n_joints)
        width = _finite([msg.get("gripper_width")])
        if joints is not None and width is not None:
            times.append(int(t))
            rows.append(width + joints)
    order = np.argsort(np.asarray(times, dtype=np.int64), kind="stable")
    return _Stream(np.asarray(times, dtype=np.int64)[order], np.asarray(rows, dtype=float).reshape(-1, 1 + n_joints)[order])


def _object_streams(records: list[tuple[int, Any]]) -> dict[str, _Stream]:
    """Per object key, its recorded poses [x, y, z, qx, qy, qz, qw] (visible or not: the tracker's best)."""
    found: dict[str, tuple[list[int], list[list[float]]]] = {}
    for t, msg in records:
        objects = msg.get("objects") if isinstance(msg, dict) else None
        for o in objects if isinstance(objects, list) else ():
            try:
                key, pose = str(o["key"]), o["pose"]
                values = (_finite(pose["position"], 3) or []) + (_finite(pose["orientation"], 4) or [])
            except (KeyError, TypeError):
                continue
            if len(values) == 7 and math.hypot(*values[3:]) > 1e-9:
                times, rows = found.setdefault(key, ([], []))
                times.append(int(t))
                rows.append(values)
    out = {}
    for key, (times, rows) in found.items():
        order = np.argsort(np.asarray(times, dtype=np.int64), kind="stable")
        out[key] = _Stream(np.asarray(times, dtype=np.int64)[order], np.asarray(rows, dtype=float)[order])
    return out


class SceneTrack:
    """A sim episode's recorded arm, fingers and objects, to be read at any instants."""

    def __init__(self, episode: Episode, n_joints: int, object_keys: Sequence[str]) -> None:
        """`object_keys`: the recipe's objects (the bodies a render poses); others are ignored."""
        self._robot = _robot_stream(episode.topic(ROBOT_STATE), n_joints)
        if self._robot.times.size == 0:
            raise NoSceneError(f"no {ROBOT_STATE} message has {n_joints} finite joint_positions and a gripper_width")
        streams = _object_streams(episode.topic(OBJECT_STATES))
        self._objects = {key: streams[key] for key in object_keys if key in streams}

    def at(self, times_ns: np.ndarray) -> list[SceneSnapshot]:
        """The scene at each of `times_ns` (int64 ns, log times of the recording)."""
        grid = np.asarray(times_ns, dtype=np.int64)
        robot = interpolate_vectors(self._robot.times, self._robot.values, grid, NO_LIMIT_NS).values
        poses = {}
        for key, s in self._objects.items():
            pos = interpolate_vectors(s.times, s.values[:, :3], grid, NO_LIMIT_NS).values
            quat = interpolate_quats(s.times, s.values[:, 3:], grid, NO_LIMIT_NS).values
            poses[key] = np.hstack([pos, quat])
        return [
            SceneSnapshot(
                joints=robot[k, 1:].tolist(),
                gripper_width=float(robot[k, 0]),
                poses={key: p[k].tolist() for key, p in poses.items()},
            )
            for k in range(grid.size)
        ]
