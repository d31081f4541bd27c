"""A replay plan from an MCAP recording: the recipe from its metadata, the rest from its streams.

Timing. The replay's t = 0 is the first recorded robot state. Commands are re-issued in
one of three ways:

- "steps" (sim recordings with a /sim/snapshot and the `sim_step` of every command and
  state): the sim is put into the snapshot's state, then stepped one physics step at a
  time; each command is re-issued once the step count reaches its `sim_step`, and each
  recorded state is compared at its own `sim_step`. This is the station's physics again,
  exactly (the sim is deterministic).

Without a snapshot, the start state is the first recorded robot state (joints, gripper
width) and the objects' first recorded poses, and commands go by their log times:

- "ticks" (sim recordings): the station's sim advances at control ticks only (the
  /robot/state log times), and a command received during a control period drives the
  physics of that whole period; so a command takes effect from the last state time
  before its log time, and each period lasts what the station let it last (at most
  MAX_TICK_S, the station's cap for a stalled machine). Replayed this way, a sim episode
  sees the physics the station ran.
- "log" (hardware recordings): the arm moved in real time, so a command takes effect at
  its own log time.

"auto" picks "steps" when the recording has what it needs, else "ticks" for a simulated
backend (robots/registry.py says which are) and "log" for any other.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import base64
import binascii

import numpy as np

from democollect.core.station import MAX_TICK_S  # the station's cap on robot time per control tick
from democollect.episodes.channels import OBJECT_STATES, ROBOT_COMMAND, ROBOT_STATE, SIM_SNAPSHOT, object_state_entries
from democollect.episodes.reader import NotRecordingError, UnfinishedRecordingError, read_episode
from democollect.geometry import Pose
from democollect.recipes import Recipe, RecipeError, recipe_from_yaml
from democollect.replay.plan import Command, ReplayError, ReplayPlan, exact_pose_from_dict, pose_from_dict
from democollect.robots.registry import UnknownBackend, backend_entry
from democollect.robots.sim_panda import SNAPSHOT_FORMAT

TIMINGS = ("auto", "steps", "ticks", "log")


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


def _sim_step(m: dict) -> int | None:
    """The message's `sim_step` (None if absent); ValueError if it is not a step count."""
    step = m.get("sim_step")
    if step is None:
        return None
    if isinstance(step, bool) or not isinstance(step, int) or step < 0:
        raise ValueError("sim_step")
    return step


def _parse_states(msgs: list, dropped: Counter, n_joints: int
                  ) -> list[tuple[int, np.ndarray, float, np.ndarray | None, np.ndarray | None, int | None]]:
    """(t, ee position, width, joints, joint velocities, sim_step) per state; joint vectors not of
    `n_joints` (the recipe's backend's) values are left out (None)."""
    out = []
    for t, m in msgs:
        try:
            pose = pose_from_dict(m["ee_pose"])
            width = float(m["gripper_width"])
            if not np.isfinite(width):
                raise ValueError("width")
            q = np.asarray(m.get("joint_positions") or [], dtype=float)
            dq = np.asarray(m.get("joint_velocities") or [], dtype=float)
            step = _sim_step(m)
        except (KeyError, TypeError, ValueError, AttributeError):
            dropped[ROBOT_STATE] += 1
            continue
        q_ok = q.shape == (n_joints,) and bool(np.all(np.isfinite(q)))
        dq_ok = dq.shape == (n_joints,) and bool(np.all(np.isfinite(dq)))
        out.append((int(t), pose.position, width, q if q_ok else None, dq if dq_ok else None, step))
    out.sort(key=lambda r: r[0])
    return out


def _parse_commands(msgs: list, dropped: Counter) -> list[tuple[int, Pose, float, int | None]]:
    out = []
    for t, m in msgs:
        try:
            pose = exact_pose_from_dict(m["pose"])
            width = float(m["gripper_width"])
            if not np.isfinite(width):
                raise ValueError("width")
            step = _sim_step(m)
        except (KeyError, TypeError, ValueError, AttributeError):
            dropped[ROBOT_COMMAND] += 1
            continue
        out.append((int(t), pose, width, step))
    out.sort(key=lambda r: r[0])  # stable: commands logged at the same ns keep their order
    return out


def _parse_snapshot(msgs: list, dropped: Counter) -> tuple[int, bytes] | None:
    """(sim_step, bytes) of the recording's first usable /sim/snapshot, None if it has none."""
    for _t, m in msgs:
        try:
            step = _sim_step(m)
            if step is None or m["format"] != SNAPSHOT_FORMAT:
                raise ValueError("format")
            return step, base64.b64decode(m["data"], validate=True)
        except (KeyError, TypeError, ValueError, AttributeError, binascii.Error):
            dropped[SIM_SNAPSHOT] += 1
    return None


def _parse_objects(msgs: list, keys: set[str], dropped: Counter
                   ) -> tuple[dict[str, Pose], dict[str, Pose], dict[str, int]]:
    """(first, last) visible recorded pose of each key in `keys`, and the log time of the last."""
    first: dict[str, Pose] = {}
    last: dict[str, Pose] = {}
    last_t: dict[str, int] = {}
    for t, m in msgs:
        try:
            entries = object_state_entries(m)
        except (KeyError, TypeError, ValueError):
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
            last_t[key] = int(t)
    return first, last, last_t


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


def _steps_ready(snapshot: tuple[int, bytes] | None, states: list, commands: list) -> str | None:
    """Why "steps" timing cannot be used (None: it can)."""
    if snapshot is None:
        return f"the recording has no usable {SIM_SNAPSHOT}"
    state_steps, command_steps = [s[5] for s in states], [c[3] for c in commands]
    if None in state_steps or None in command_steps:
        return f"not every {ROBOT_STATE} and {ROBOT_COMMAND} has its sim_step"
    if min(state_steps + command_steps) < snapshot[0]:
        return f"a {ROBOT_STATE} or {ROBOT_COMMAND} has a sim_step before the snapshot's"
    if state_steps != sorted(state_steps):
        return f"the sim_step of {ROBOT_STATE} goes back in time"
    return None


def _simulated(backend: str) -> bool:
    """The recording's backend is a simulation (an unknown backend name: taken as hardware)."""
    try:
        return backend_entry(backend).simulated
    except UnknownBackend:
        return False


def plan_from_mcap(path: str | Path, timing: str = "auto") -> ReplayPlan:
    """Read a recording and build its replay plan; ReplayError if it cannot be replayed."""
    path = Path(path)
    if timing not in TIMINGS:
        raise ReplayError(f"timing must be one of {', '.join(TIMINGS)}, got {timing!r}")
    try:
        episode = read_episode(path, topics=[ROBOT_COMMAND, ROBOT_STATE, OBJECT_STATES, SIM_SNAPSHOT])
    except (UnfinishedRecordingError, NotRecordingError) as e:
        raise ReplayError(str(e)) from None
    except OSError as e:
        raise ReplayError(f"{path}: cannot read: {e}") from None
    recipe = recipe_of(episode.metadata, str(path))

    dropped: Counter[str] = Counter()
    states = _parse_states(episode.topic(ROBOT_STATE), dropped, recipe.robot.n_joints)
    commands = _parse_commands(episode.topic(ROBOT_COMMAND), dropped)
    if len(states) < 2:
        raise ReplayError(f"{path}: fewer than 2 usable {ROBOT_STATE} messages: nothing to compare the replay with")
    if not commands:
        raise ReplayError(f"{path}: no usable {ROBOT_COMMAND} messages: nothing to replay")
    snapshot = _parse_snapshot(episode.topic(SIM_SNAPSHOT), dropped)
    not_steps = _steps_ready(snapshot, states, commands)
    if timing == "auto":
        timing = "steps" if not_steps is None else "ticks" if _simulated(episode.metadata.get("backend") or recipe.robot.backend) else "log"
    elif timing == "steps" and not_steps is not None:
        raise ReplayError(f"{path}: cannot replay by physics steps: {not_steps}")
    object_keys = set(recipe.object_keys)
    target_keys = {t.key for t in recipe.targets}
    first, last, last_t = _parse_objects(episode.topic(OBJECT_STATES), object_keys | target_keys, dropped)

    state_t = np.array([s[0] for s in states], dtype=np.int64)
    steps_plan: dict = {}
    if timing == "steps":
        dt = 1.0 / recipe.rates.physics_hz
        ref_steps = np.array([s[5] for s in states], dtype=np.int64)
        sim_t = (ref_steps - ref_steps[0]) * dt
        commands.sort(key=lambda c: c[3])  # stable: the recorded order within a step
        cmd_steps = np.array([c[3] for c in commands], dtype=np.int64)
        cmd_t = (cmd_steps - ref_steps[0]) * dt
        # an object state is logged in the tick of the robot state of the same (or the latest earlier) time
        at = {k: max(0, int(np.searchsorted(state_t, t, side="right")) - 1) for k, t in last_t.items()}
        steps_plan = {"snapshot": snapshot[1], "ref_steps": ref_steps,  # type: ignore[index]
                      "final_object_steps": {k: int(ref_steps[i]) for k, i in at.items() if k in object_keys}}
    else:
        sim_t = _sim_times(state_t, timing)
        cmd_t = _command_times(np.array([c[0] for c in commands], dtype=np.int64), state_t, sim_t, timing)
        cmd_steps = [None] * len(commands)
    s0 = states[0]
    notes = []
    if s0[3] is None and timing != "steps":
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
        commands=[Command(float(t), pose, w, None if k is None else int(k))
                  for t, k, (_c, pose, w, _s) in zip(cmd_t, cmd_steps, commands)],
        ref_t=np.asarray(sim_t, dtype=float),
        ref_ee=np.array([s[1] for s in states], dtype=float),
        ref_gripper=np.array([s[2] for s in states], dtype=float),
        final_objects={k: v for k, v in last.items() if k in object_keys},
        duration_s=float(sim_t[-1]),
        timing=timing,
        label=episode.label,
        targets_source="recording" if target_keys <= first.keys() else f"layout of seed {_seed(episode.metadata)}",
        dropped=dict(dropped),
        notes=notes,
        **steps_plan,
    )
