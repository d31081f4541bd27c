"""The export's features of one instant, from the recorded messages of that instant.

The exporter (episode_frames.py) reads every recorded sample with the row functions
here before it puts the samples on its frame grid, and applies the same quaternion rule
(`canonical_pose_rows`). The gym env with LeRobot features (democollect/learning/env.py)
builds each observation with `instant_features` from the very messages the station's
recording tap makes at that control tick. One code path for both, so they cannot drift;
tests/test_env_export_features.py checks it frame by frame.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from democollect.export.features import (
    ACTION,
    ENVIRONMENT,
    PER_OBJECT,
    QUAT_REFERENCE,
    STATE,
    ExportLayout,
    nominal_orientations,
)
from democollect.export.resample import hemisphere_quats
from democollect.geometry import IDENTITY_QUAT
from democollect.recipes import Recipe
from democollect.tasks.layout import nominal_targets


def numbers(value: Any, n: int) -> list[Any]:
    """`value` if it is a list of n items (checked for numbers later, for many rows at once); else ValueError."""
    if not isinstance(value, list) or len(value) != n:
        raise ValueError(f"expected {n} numbers")
    return value


def state_row(n_joints: int) -> Callable[[Any], list[Any]]:
    """A `/robot/state` message -> observation.state's values (ee pose, gripper width, n joint positions)."""

    def row(m: Any) -> list[Any]:
        p = m["ee_pose"]
        return [
            *numbers(p["position"], 3), *numbers(p["orientation"], 4), m["gripper_width"],
            *numbers(m["joint_positions"], n_joints),
        ]

    return row


def command_row(m: Any) -> list[Any]:
    """A `/robot/command` message -> the action's first 8 values (goal ee pose, goal gripper width)."""
    p = m["pose"]
    return [*numbers(p["position"], 3), *numbers(p["orientation"], 4), m["gripper_width"]]


def pose_row(p: Any) -> list[float]:
    """A recorded pose {position, orientation} -> [x, y, z, qx, qy, qz, qw], finite, non-zero quaternion."""
    out = [float(v) for v in [*numbers(p["position"], 3), *numbers(p["orientation"], 4)]]
    if not all(np.isfinite(out)):
        raise ValueError("non-finite number")
    if float(np.linalg.norm(out[3:7])) < 1e-9:
        raise ValueError("zero quaternion")
    return out


def objects_row(m: Any) -> dict[str, tuple[list[float], bool]]:
    """An `/objects/state` message -> key -> (pose, visible)."""
    return {str(o["key"]): (pose_row(o["pose"]), bool(o["visible"])) for o in m["objects"]}


def nominal_pose(recipe: Recipe, key: str) -> np.ndarray:
    """The recipe's pose of an object or target never seen: [x, y, z, qx, qy, qz, qw]."""
    targets = nominal_targets(recipe)
    if key in targets:
        pose = targets[key]
    elif key in recipe.object_keys:
        pose = recipe.object(key).pose.to_pose()
    else:
        return np.array([0.0, 0.0, 0.0, *IDENTITY_QUAT])
    return np.concatenate([pose.position, pose.orientation])


def canonical_pose_rows(rows: np.ndarray, quat_at: int, reference: np.ndarray) -> np.ndarray:
    """Rows with the quaternion at columns quat_at..quat_at+3 put in `reference`'s hemisphere (in place)."""
    rows[:, quat_at:quat_at + 4] = hemisphere_quats(rows[:, quat_at:quat_at + 4], reference)
    return rows


def canonical_environment(env: np.ndarray, layout: ExportLayout, recipe: Recipe) -> np.ndarray:
    """(n, 8 * entries) environment rows with each entry's quaternion in its nominal hemisphere (in place)."""
    refs = nominal_orientations(recipe, layout.entry_keys)
    for j in range(len(layout.entry_keys)):
        canonical_pose_rows(env[:, PER_OBJECT * j:PER_OBJECT * (j + 1)], 3, refs[j])
    return env


def instant_features(
    layout: ExportLayout,
    recipe: Recipe,
    state_msg: Any,
    objects_msg: Any | None,
    command_msg: Any | None,
    last_seen: Mapping[str, np.ndarray] | None = None,
) -> dict[str, np.ndarray]:
    """The export's state, environment state and action (float32) of one instant's messages.

    `state_msg`, `objects_msg`, `command_msg`: the `/robot/state`, `/objects/state` and
    `/robot/command` messages in force (as the recording tap builds them). An entry missing
    from `objects_msg` is not visible: it keeps its pose in `last_seen` (key -> 7 values),
    else the recipe's nominal pose — the exporter's rules for an object that left or was
    never seen. Without a command there is no ACTION entry.
    """
    state = np.asarray([state_row(layout.n_joints)(state_msg)], dtype=float)
    out = {STATE: canonical_pose_rows(state, 3, np.asarray(QUAT_REFERENCE))[0].astype(np.float32)}
    if layout.entry_keys:
        rows = objects_row(objects_msg) if objects_msg is not None else {}
        env = np.zeros((1, PER_OBJECT * len(layout.entry_keys)))
        for j, key in enumerate(layout.entry_keys):
            if key in rows:
                pose, visible = np.asarray(rows[key][0]), rows[key][1]
            else:
                pose = last_seen[key] if last_seen is not None and key in last_seen else nominal_pose(recipe, key)
                visible = False
            env[0, PER_OBJECT * j:PER_OBJECT * j + 7] = pose
            env[0, PER_OBJECT * j + 7] = 1.0 if visible else 0.0
        out[ENVIRONMENT] = canonical_environment(env, layout, recipe)[0].astype(np.float32)
    if command_msg is not None:
        action = np.asarray([command_row(command_msg)], dtype=float)
        out[ACTION] = canonical_pose_rows(action, 3, np.asarray(QUAT_REFERENCE))[0].astype(np.float32)
    return out
