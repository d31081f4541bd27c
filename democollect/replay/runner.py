"""Run a replay plan on the station core in the sim, and measure how closely the sim follows the recording.

A replay is a configuration of `core.station.StationCore`, like live teleop and `sim`: a
SimClock, no headset (`core.transport.NoHeadset`) and, in place of the safety filter, the
recording's own commands (replay/recorded_commands.py), which the core applies between
physics steps, each from the physics step it took effect at. The sim backend is wrapped
in a `ReplayProbe`, which before each physics step takes what the replay measures at that
step: the end-effector against each recorded state, the objects' final poses, the video
frames.

With a snapshot (timing "steps") the sim is put into the snapshot's state and the steps
are the recorded ones: the recorded physics again, exactly. Otherwise objects and targets
go to their recorded start poses, the arm's joints and the gripper to the first recorded
state (set directly, at rest), and command and state times become physics steps from that
start. `speed` paces the wall clock only (1.0 real time, 2.0 twice as fast, 0 as fast as
possible); the results do not depend on it.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from democollect.geometry import Pose
from democollect.recipes import CameraSpec
from democollect.replay.plan import ReplayError, ReplayPlan
from democollect.replay.probe import ReplayProbe, StepSchedule
from democollect.replay.video_frames import REPLAY_CAMERA, ReplayFrames
from democollect.tasks import half_height
from democollect.video import Mp4Writer, VideoError

DEFAULT_VIDEO_FPS = 15.0
DEFAULT_CAMERA = REPLAY_CAMERA  # frames the whole arm and the workspace
PENETRATION_TOLERANCE = 0.001  # m a start pose may sink into the table before it is lifted onto it


@dataclass
class ReplayResult:
    """The outcome of one replay (`to_dict` gives the CLI's --json keys and a few more)."""

    success: bool
    recorded_success: bool | None
    ee_rms_mm: float
    ee_max_mm: float
    object_final_error_mm: dict[str, float]
    gripper_rms_mm: float
    source: str
    label: str | None
    duration_s: float
    commands: int
    compared_states: int
    timing: str
    seed: int
    targets_source: str
    success_details: list[str] = field(default_factory=list)
    video: str | None = None
    video_frames: int = 0
    dropped: dict[str, int] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    wall_s: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-able dict."""
        return asdict(self)


def pick_camera(plan: ReplayPlan, camera: str | None) -> CameraSpec:
    """The recipe camera named `camera`, else the replay's own view (the whole arm and workspace)."""
    cams = {c.name: c for c in plan.recipe.cameras}
    if camera is not None:
        if camera == DEFAULT_CAMERA.name:
            return DEFAULT_CAMERA
        if camera not in cams:
            known = ", ".join([*cams, DEFAULT_CAMERA.name])
            raise ReplayError(f"no camera {camera!r} in recipe {plan.recipe.name} (known: {known})")
        return cams[camera]
    return DEFAULT_CAMERA


def _onto_table(plan: ReplayPlan, key: str, pose: Pose) -> Pose:
    """A start pose sunk into the table (tracker noise) is lifted to rest on it."""
    spec = plan.recipe.object(key)
    floor = plan.recipe.table_height + half_height(np.asarray(spec.size), pose)
    if pose.position[2] < floor - PENETRATION_TOLERANCE:
        return Pose([pose.position[0], pose.position[1], floor], pose.orientation)
    return pose


def _set_start(cell: Any, plan: ReplayPlan) -> None:
    """Objects, targets, arm and gripper as the recording started; the clock at zero."""
    for key, pose in plan.targets.items():
        cell.set_object_pose(key, pose)
    for key, pose in plan.objects.items():
        cell.set_object_pose(key, _onto_table(plan, key, pose))
    robot = cell.robot
    if plan.start_joints is not None:
        robot.arm.set_joint_state(plan.start_joints, plan.start_joint_velocities)
    robot.arm.hold()  # goal and joint motor targets := where the arm now is
    robot.gripper.reset(plan.start_gripper_width)
    robot.reset_clock()


def _restore_start(cell: Any, plan: ReplayPlan) -> None:
    """The sim's whole state at the recording's start, from the plan's snapshot."""
    try:
        cell.robot.restore_snapshot(plan.snapshot)
    except ValueError as e:
        raise ReplayError(f"{plan.source}: the recording's sim snapshot cannot be restored: {e}") from None


class _Pacer:
    """Keeps sim time at `speed` times wall time (speed 0: no waiting)."""

    def __init__(self, speed: float) -> None:
        if not (np.isfinite(speed) and speed >= 0):
            raise ReplayError(f"speed must be a number >= 0 (0: as fast as possible), got {speed}")
        self.speed = float(speed)
        self.start = time.monotonic()

    def wait(self, sim_t: float) -> None:
        if self.speed > 0:
            delay = self.start + sim_t / self.speed - time.monotonic()
            if delay > 0:
                time.sleep(delay)


def run_plan(
    plan: ReplayPlan,
    speed: float = 0.0,
    video: str | Path | None = None,
    *,
    camera: str | None = None,
    video_fps: float = DEFAULT_VIDEO_FPS,
    overlay: bool = False,
    progress: Callable[[int, int | None], None] | None = None,
) -> ReplayResult:
    """Replay `plan` in a fresh workcell; with `video`, also render it to that MP4 file
    (`overlay`: time, episode and label on each frame; `progress(done, total)` per frame)."""
    from democollect.sim.workcell import Workcell  # lazy: pybullet

    wall0 = time.monotonic()
    pacer = _Pacer(speed)
    spec = pick_camera(plan, camera) if video is not None else None
    if video is not None and not video_fps > 0:
        raise ReplayError(f"video_fps must be > 0, got {video_fps}")
    try:
        cell = Workcell(plan.recipe, seed=plan.seed)
    except ValueError as e:
        raise ReplayError(f"{plan.source}: the recipe's scene cannot be built: {e}") from None
    writer = None
    try:
        if plan.snapshot is not None:
            _restore_start(cell, plan)
        else:
            _set_start(cell, plan)
        plan.targets = cell.target_poses()  # recorded ones, plus the layout's for any not recorded
        if video is not None:
            writer = Mp4Writer(video, fps=video_fps, width=spec.width, height=spec.height)
        frames_of = None
        if writer is not None:
            n_video = int(np.floor(plan.duration_s * video_fps + 1e-9)) + 1
            frames_of = ReplayFrames(plan.recipe, spec, episode=Path(plan.source).stem, label=plan.label,
                                     overlay=overlay, n_frames=n_video, progress=progress)
        errors, grip_errors, n_commands, final = _run_on_core(cell, plan, pacer, writer, frames_of, video_fps)
        frames = writer.close().frames if writer is not None else 0
        writer = None
        results = cell.task.evaluate(cell.poses())
        success = all(r.ok for r in results)
        details = [r.line for r in results]
    except VideoError as e:
        raise ReplayError(f"{plan.source}: the video could not be written: {e}") from None
    finally:
        if writer is not None:
            writer.abort()
        cell.close()
    obj_err = {k: round(float(final[k].distance(p)) * 1000.0, 3) for k, p in plan.final_objects.items() if k in final}
    return ReplayResult(
        success=bool(success),
        recorded_success=plan.recorded_success,
        ee_rms_mm=round(float(np.sqrt(np.mean(errors**2))) * 1000.0, 3),
        ee_max_mm=round(float(errors.max()) * 1000.0, 3),
        object_final_error_mm=obj_err,
        gripper_rms_mm=round(float(np.sqrt(np.mean(grip_errors**2))) * 1000.0, 3),
        source=plan.source,
        label=plan.label,
        duration_s=round(plan.duration_s, 3),
        commands=n_commands,
        compared_states=int(errors.size),
        timing=plan.timing,
        seed=plan.seed,
        targets_source=plan.targets_source,
        success_details=details,
        video=str(video) if video is not None else None,
        video_frames=frames,
        dropped=dict(plan.dropped),
        notes=list(plan.notes),
        wall_s=round(time.monotonic() - wall0, 3),
    )


def _schedule(plan: ReplayPlan, physics_dt: float, start_step: int, video_fps: float, video: bool) -> StepSchedule:
    """The plan's commands, states and final poses as physics steps."""
    def steps(t: np.ndarray) -> np.ndarray:  # sim seconds from the start -> physics step
        return start_step + np.floor(np.asarray(t, dtype=float) / physics_dt + 1e-9).astype(np.int64)

    if plan.snapshot is not None:  # the recorded steps themselves
        ref_steps = np.asarray(plan.ref_steps, dtype=np.int64)
        cmd_steps = [int(c.step) for c in plan.commands]
        final_steps = dict(plan.final_object_steps)
        origin = int(ref_steps[0])
        end = int(ref_steps[-1])
    else:  # times from the start, whole physics steps
        ref_steps = steps(plan.ref_t)
        cmd_steps = [int(k) for k in steps(np.array([max(c.t, 0.0) for c in plan.commands]))]
        final_steps = {}
        origin = start_step
        end = int(steps(np.array([plan.duration_s]))[0])
    for key in plan.final_objects:
        final_steps.setdefault(key, end)
    n_frames = int(np.floor(plan.duration_s * video_fps + 1e-9)) + 1 if video else 0
    return StepSchedule(cmd_steps=cmd_steps, ref_steps=ref_steps, final_steps=final_steps, origin=origin, end=end,
                        n_frames=n_frames, video_fps=video_fps)


def _run_on_core(cell: Any, plan: ReplayPlan, pacer: _Pacer, writer: Any, frames_of: ReplayFrames | None,
                 video_fps: float) -> tuple[np.ndarray, np.ndarray, int, dict[str, Pose]]:
    """Drive the station core until the probe has seen the plan's last step.

    Returns per-state ee errors (m), gripper errors (m), commands issued, final object poses.
    """
    from democollect.core.clock import SimClock
    from democollect.core.station import StationCore
    from democollect.core.transport import NoHeadset
    from democollect.replay.recorded_commands import RecordedCommands
    from democollect.rig import sim_rig

    robot = cell.robot
    schedule = _schedule(plan, robot.physics_dt, robot.sim_step, video_fps, writer is not None)
    probe = ReplayProbe(robot, plan, schedule, frame=(lambda t: frames_of.frame(cell, t)) if frames_of is not None else None,
                        write_frame=writer.write if writer is not None else None, on_step=pacer.wait,
                        object_poses=cell.object_poses)
    commands = RecordedCommands(schedule.cmd_steps, [(c.pose, c.gripper_width) for c in plan.commands],
                                current_step=lambda: robot.sim_step)
    core = StationCore(sim_rig(cell, backend=probe), NoHeadset(), SimClock(), safety=commands)
    while not probe.done:
        core.step()
    return probe.errors, probe.grip_errors, commands.issued, probe.final
