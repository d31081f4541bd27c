"""Record a scripted sim episode straight from the workcell, on the sim clock (no link, no wall time).

The loop is the station's (democollect/teleop.py) with the UDP link taken out: each
headset frame the scripted operator sees the hand and the objects, its goal goes through
the safety filter and the resulting command to the arm at once; each control tick the
safety filter ticks, the physics advances one control period, and robot and object
state are sampled. Everything is logged with the episode Recorder in the recording
format of docs/recording.md, log times being a fixed epoch plus sim time, so an episode
of a minute records in seconds. Used by the replay and plot tests and benchmarks; real
episodes come from `democollect record`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from democollect import __version__, streams
from democollect.episodes import channels as ch
from democollect.episodes.recorder import Recorder, RecordingSummary
from democollect.geometry import Pose
from democollect.link.messages import HeadsetFrame
from democollect.operators.base import OperatorObservation
from democollect.operators.scripted import ScriptedOperator
from democollect.recipes import Recipe
from democollect.safety.filter import SafetyFilter
from democollect.vision.base import ObjectState

T0_NS = 1_700_000_000_000_000_000  # a realistic wall-clock epoch (ns)
FRAME_PHASE = 0.4  # headset frames arrive this fraction of a control period after a tick
DONE_HOLD_S = 0.5  # recording goes on this long after the operator is done
PRE_ROLL_STEPS = 60  # at most 3 s of pre-roll (0.05 s steps)
PRE_ROLL_MARGIN = 0.12  # m inside the workspace box where the pre-roll leaves the hand


@dataclass(frozen=True)
class SimRecording:
    """What was recorded: the file, its label by the recipe, and the sim time it spans."""

    path: Path
    label: str
    duration_s: float
    commands: int
    summary: RecordingSummary


def _ns(t0_ns: int, t: float) -> int:
    return t0_ns + int(round(t * 1e9))


def record_scripted_episode(
    path: str | Path,
    recipe: Recipe,
    seed: int = 0,
    *,
    time_limit_s: float | None = None,
    t0_ns: int = T0_NS,
) -> SimRecording:
    """Run the scripted operator on the recipe's sim scene (layout `seed`) and record it to `path`.

    The episode ends DONE_HOLD_S after the operator is done, or at `time_limit_s`
    (default: the recipe's); the label is the recipe's success at that moment.
    """
    from democollect.sim.workcell import Workcell  # lazy: pybullet

    cell = Workcell(recipe, seed=seed)
    try:
        return _record(Path(path), recipe, cell, seed, time_limit_s or recipe.episode.time_limit_s, t0_ns)
    finally:
        cell.close()


def _pre_roll(cell, operator: ScriptedOperator) -> None:
    """Bring the hand to where the operator first wants it, before the episode starts.

    The recipe's home pose may lie outside the workspace walls (stack_blocks: x = 0.31 m,
    walls from 0.35 m); the safety filter then refuses the operator's first goal, clamped
    inside the walls, as a jump. The station has no such step yet; here the arm is driven
    (not teleported) to that goal moved well inside the walls in x and y, and the clock
    restarts.
    """
    arm, grip = cell.robot.arm, cell.robot.gripper
    scene = {**cell.object_poses(), **cell.target_poses()}
    goal = operator.act(OperatorObservation(0.0, arm.get_pose(), grip.get_gripper_width(), scene)).goal
    box = cell.recipe.workspace.box
    if box is not None:  # well inside in x and y, so the hand's whole polytope is inside too
        lo, hi = np.asarray(box.min) + PRE_ROLL_MARGIN, np.asarray(box.max) - PRE_ROLL_MARGIN
        xy = np.clip(goal.position[:2], lo[:2], np.maximum(lo[:2], hi[:2]))
        goal = Pose([xy[0], xy[1], goal.position[2]], goal.orientation)
    arm.go_to_pose(goal)
    for _ in range(PRE_ROLL_STEPS):
        cell.robot.advance(0.05)
        if arm.get_pose().distance(goal) < 0.002:
            break
    operator.reset(operator.seed)
    cell.robot.reset_clock()


def _record(path: Path, recipe: Recipe, cell, seed: int, time_limit_s: float, t0_ns: int) -> SimRecording:
    robot = cell.robot
    arm, grip = robot.arm, robot.gripper
    operator = ScriptedOperator(recipe, seed)
    _pre_roll(cell, operator)
    safety = SafetyFilter(recipe.workspace, recipe.safety, recipe.robot.gripper_max_width)
    metadata = {
        "recipe": recipe.to_yaml(),
        "task": recipe.name,
        "task_sentence": recipe.task,
        "operator": "scripted",
        "seed": str(seed),
        "democollect_version": __version__,
        "backend": recipe.robot.backend,
        "headset": "direct",
        "start_time_ns": str(t0_ns),
    }
    rec = Recorder(path, metadata, fsync_interval_s=None)
    rec.log(ch.EPISODE_EVENT, streams.episode_event("start", 1), t0_ns)
    for o in recipe.objects:
        create = streams.object_lifecycle("create", o.key, o.type, o.size, o.color, o.display_name)
        rec.log(ch.OBJECT_LIFECYCLE, create, t0_ns)
    rec.log(ch.SAFETY_DECISION, safety.reset(arm.get_pose(), grip.get_gripper_width(), 0.0).to_dict(), t0_ns)

    dt = 1.0 / recipe.rates.control_hz
    frame_dt = 1.0 / recipe.rates.headset_hz
    sent: tuple[object, float] | None = None
    commands = 0

    def apply(t: float, seq: int) -> None:
        nonlocal sent, commands
        pose, width = safety.command
        if sent is not None and sent[0] is pose and sent[1] == width:
            return
        arm.go_to_pose(pose)
        grip.goto_gripper(width)
        sent = (pose, width)
        commands += 1
        rec.log(ch.ROBOT_COMMAND, streams.robot_command(seq, pose, width, safety.state), _ns(t0_ns, t))

    def scene() -> dict:
        return {**cell.object_poses(), **cell.target_poses()}

    seq = 0
    next_frame = FRAME_PHASE * dt
    tick = 0
    done_at: float | None = None
    t = 0.0
    while True:
        t_tick = (tick + 1) * dt
        while next_frame < t_tick:  # the headset frames that arrive before this tick
            seq += 1
            action = operator.act(OperatorObservation(next_frame, arm.get_pose(), grip.get_gripper_width(), scene()))
            t_ns = _ns(t0_ns, next_frame)
            frame = HeadsetFrame(goal_pose=action.goal, gripper_width=action.gripper_width, seq=seq, sent_ns=t_ns,
                                 known_keys=list(scene()))
            rec.log(ch.HEADSET_GOAL, streams.headset_goal(frame), t_ns, t_ns)
            rec.log(ch.SAFETY_DECISION, safety.on_goal(action.goal, action.gripper_width, next_frame, seq).to_dict(), t_ns)
            apply(next_frame, seq)
            if action.done and done_at is None:
                done_at = next_frame
            next_frame += frame_dt
        tick += 1
        t = t_tick
        decision = safety.tick(t)
        if decision is not None:
            rec.log(ch.SAFETY_DECISION, decision.to_dict(), _ns(t0_ns, t))
        apply(t, -1)
        robot.advance(dt)
        t_ns = _ns(t0_ns, t)
        rec.log(ch.ROBOT_STATE, streams.robot_state(arm.get_pose(), grip.get_gripper_width(),
                                                    arm.get_joint_positions(), arm.get_joint_velocities()), t_ns)
        vel = cell.object_velocities()
        states = [ObjectState(k, p, *vel[k]) for k, p in cell.object_poses().items()]
        states += [ObjectState(k, p) for k, p in cell.target_poses().items()]
        rec.log(ch.OBJECT_STATES, streams.object_states(states), t_ns)
        if t >= time_limit_s or (done_at is not None and t >= done_at + DONE_HOLD_S):
            break

    label = "success" if cell.is_success() else "failure"
    stop_ns = _ns(t0_ns, t)
    rec.log(ch.EPISODE_EVENT, streams.episode_event("label", 1, label, "by the recipe's success condition"), stop_ns)
    rec.log(ch.EPISODE_EVENT, streams.episode_event("stop", 1, label, "scripted operator done"), stop_ns)
    summary = rec.close({"stop_time_ns": str(stop_ns), "label": label})
    if not summary.complete:
        raise RuntimeError(f"recording {path} failed: {summary.error}")
    return SimRecording(path, label, t, commands, summary)
