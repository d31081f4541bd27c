"""A replay plan from an MCAP recording: the recipe from its metadata, the rest from its streams.

Timing. The replay's t = 0 is the first recorded robot state; its joints, gripper width
and the objects' first recorded poses are the start state. Commands are re-issued at
their recorded times, in one of two ways:

- "ticks" (sim recordings): the station's sim advances at control ticks only (the
  /robot/state log times), and a command received during a control period drives the
  physics of that whole period; so a command takes effect from the last state time
  before its log time, and each period lasts what the station let it last (at most
  MAX_TICK_S, the station's cap for a stalled machine). Replayed this way, a sim episode
  sees the physics the station ran.
- "log" (hardware recordings): the arm moved in real time, so a command takes effect at
  its own log time.

"auto" picks "ticks" for the sim_panda backend and "log" for any other.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np

from democollect.episodes.channels import OBJECT_STATES, ROBOT_COMMAND, ROBOT_STATE
from democollect.episodes.reader import NotRecordingError, UnfinishedRecordingError, read_episode
from democollect.geometry import Pose
from democollect.recipes import Recipe, RecipeError, recipe_from_yaml
from democollect.replay.plan import Command, ReplayError, ReplayPlan, pose_from_dict

TIMINGS = ("auto", "ticks", "log")
MAX_TICK_S = 0.1  # the station never advances its sim by more than this per control tick (teleop.py)
N_JOINTS = 7


def recipe_of(metadata: dict[str, str], source: str) -> Recipe:
    """The recipe stored in a recording's metadata; ReplayError if absent or invalid."""
    text = metadata.get("recipe")
    if not text:
        raise ReplayError(f"{source}: the recording's metadata has no recipe, so its scene cannot be built")
    try:
        return recipe_from_yaml(text, source=f"{source} (metadata recipe)")
    except RecipeError as e:
        raise ReplayError(str(e)) from None


def _seed(metadata: dict[str, str]) -> int:
    try:
        return int(metadata.get("seed", "0") or 0)
    except ValueError:
        return 0


def _parse_states(msgs: list, dropped: Counter) -> list[tuple[int, np.ndarray, float, np.ndarray | None, np.ndarray | None]]:
    out = []
    for t, m in msgs:
        try:
            pose = pose_from_dict(m["ee_pose"])
            width = float(m["gripper_width"])
            if not np.isfinite(width):
                raise ValueError("width")
            q = np.asarray(m.get("joint_positions") or [], dtype=float)
            dq = np.asarray(m.get("joint_velocities") or [], dtype=float)
        except (KeyError, TypeError, ValueError):
            dropped[ROBOT_STATE] += 1
            continue
        q_ok = q.shape == (N_JOINTS,) and bool(np.all(np.isfinite(q)))
        dq_ok = dq.shape == (N_JOINTS,) and bool(np.all(np.isfinite(dq)))
        out.append((int(t), pose.position, width, q if q_ok else None, dq if dq_ok else None))
    out.sort(key=lambda r: r[0])
    return out


def _parse_commands(msgs: list, dropped: Counter) -> list[tuple[int, Pose, float]]:
    out = []
    for t, m in msgs:
        try:
            pose = pose_from_dict(m["pose"])
            width = float(m["gripper_width"])
            if not np.isfinite(width):
                raise ValueError("width")
        except (KeyError, TypeError, ValueError):
            dropped[ROBOT_COMMAND] += 1
            continue
        out.append((int(t), pose, width))
    out.sort(key=lambda r: r[0])  # stable: commands logged at the same ns keep their order
    return out


def _parse_objects(msgs: list, keys: set[str], dropped: Counter) -> tuple[dict[str, Pose], dict[str, Pose]]:
    """(first, last) visible recorded pose of each key in `keys`."""
    first: dict[str, Pose] = {}
    last: dict[str, Pose] = {}
    for _t, m in msgs:
        try:
            entries = list(m["objects"])
        except (KeyError, TypeError):
            dropped[OBJECT_STATES] += 1
            continue
        for e in entries:
            try:
                key = e["key"]
                if key not in keys or not e.get("visible", True):
                    continue
                pose = pose_from_dict(e["pose"])
            except (KeyError, TypeError, ValueError, AttributeError):
                dropped[OBJECT_STATES] += 1
                continue
            first.setdefault(key, pose)
            last[key] = pose
    return first, last


def _sim_times(state_t: np.ndarray, timing: str) -> np.ndarray:
    """Sim seconds of each state time from the first (ticks: each period capped at MAX_TICK_S)."""
    d = np.diff(state_t).astype(float) / 1e9
    if timing == "ticks":
        d = np.minimum(d, MAX_TICK_S)
    return np.concatenate([[0.0], np.cumsum(d)])


def _command_times(cmd_t: np.ndarray, state_t: np.ndarray, sim_t: np.ndarray, timing: str) -> np.ndarray:
    if timing == "ticks":
        # the last state time strictly before the command: the period it drove; -1 = before the start
        j = np.searchsorted(state_t, cmd_t, side="left") - 1
        return np.where(j < 0, -1.0, sim_t[np.maximum(j, 0)])
    # log timing: the sim clock runs with the log clock (less what ticks lost: none on hardware)
    return (cmd_t - state_t[0]).astype(float) / 1e9


def plan_from_mcap(path: str | Path, timing: str = "auto") -> ReplayPlan:
    """Read a recording and build its replay plan; ReplayError if it cannot be replayed."""
    path = Path(path)
    if timing not in TIMINGS:
        raise ReplayError(f"timing must be one of {', '.join(TIMINGS)}, got {timing!r}")
    try:
        episode = read_episode(path, topics=[ROBOT_COMMAND, ROBOT_STATE, OBJECT_STATES])
    except (UnfinishedRecordingError, NotRecordingError) as e:
        raise ReplayError(str(e)) from None
    except OSError as e:
        raise ReplayError(f"{path}: cannot read: {e}") from None
    recipe = recipe_of(episode.metadata, str(path))
    if timing == "auto":
        backend = episode.metadata.get("backend") or recipe.robot.backend
        timing = "ticks" if backend == "sim_panda" else "log"

    dropped: Counter[str] = Counter()
    states = _parse_states(episode.topic(ROBOT_STATE), dropped)
    commands = _parse_commands(episode.topic(ROBOT_COMMAND), dropped)
    if len(states) < 2:
        raise ReplayError(f"{path}: fewer than 2 usable {ROBOT_STATE} messages: nothing to compare the replay with")
    if not commands:
        raise ReplayError(f"{path}: no usable {ROBOT_COMMAND} messages: nothing to replay")
    object_keys = set(recipe.object_keys)
    target_keys = {t.key for t in recipe.targets}
    first, last = _parse_objects(episode.topic(OBJECT_STATES), object_keys | target_keys, dropped)

    state_t = np.array([s[0] for s in states], dtype=np.int64)
    sim_t = _sim_times(state_t, timing)
    cmd_t = _command_times(np.array([c[0] for c in commands], dtype=np.int64), state_t, sim_t, timing)
    s0 = states[0]
    notes = []
    if s0[3] is None:
        notes.append("the first robot state has no usable joint positions: the arm starts at the recipe's home")
    missing = sorted(object_keys - first.keys())
    if missing:
        seed = _seed(episode.metadata)
        notes.append(f"never seen in the recording, placed by the layout of seed {seed}: {', '.join(missing)}")
    return ReplayPlan(
        recipe=recipe,
        source=str(path),
        seed=_seed(episode.metadata),
        objects={k: v for k, v in first.items() if k in object_keys},
        targets={k: v for k, v in first.items() if k in target_keys},
        start_joints=s0[3],
        start_joint_velocities=s0[4],
        start_gripper_width=s0[2],
        commands=[Command(float(t), pose, w) for t, (_c, pose, w) in zip(cmd_t, commands)],
        ref_t=sim_t,
        ref_ee=np.array([s[1] for s in states], dtype=float),
        ref_gripper=np.array([s[2] for s in states], dtype=float),
        final_objects={k: v for k, v in last.items() if k in object_keys},
        duration_s=float(sim_t[-1]),
        timing=timing,
        label=episode.label,
        targets_source="recording" if target_keys <= first.keys() else f"layout of seed {_seed(episode.metadata)}",
        dropped=dict(dropped),
        notes=notes,
    )
