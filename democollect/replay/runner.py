"""Run a replay plan in the sim workcell and measure how closely the sim follows the recording.

The scene is the plan's recipe. With a snapshot (timing "steps") the sim is put into the
snapshot's state and stepped one physics step at a time: each command is re-issued when
the step count reaches its step, each recorded state is compared at its own step, and
each object's final pose is taken at the step of its last recorded pose — the recorded
physics again, exactly. Otherwise objects and targets go to their recorded start poses,
the arm's joints and the gripper are set to the first recorded state (set directly, at
rest, before the clock starts), and the clock runs: the physics advances (robot.advance,
whole physics steps) from one event to the next — a command to re-issue, a recorded
robot state to compare with, a video frame to render — and at each recorded state time
the sim's end-effector is compared with the recorded one. `speed` paces the wall clock
only (1.0 real time, 2.0 twice as fast, 0 as fast as possible); the results do not
depend on it.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from democollect.geometry import Pose
from democollect.recipes import CameraSpec
from democollect.replay.plan import ReplayError, ReplayPlan
from democollect.tasks import half_height
from democollect.video import Mp4Writer, VideoError

DEFAULT_VIDEO_FPS = 15.0
DEFAULT_CAMERA = CameraSpec(name="replay", width=480, height=360, fov_deg=50.0, position=[1.3, 0.55, 0.75],
                            look_at=[0.55, 0.0, 0.08])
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
    """The recipe camera named `camera`, else the recipe's first camera, else a default view."""
    cams = {c.name: c for c in plan.recipe.cameras}
    if camera is not None:
        if camera == DEFAULT_CAMERA.name:
            return DEFAULT_CAMERA
        if camera not in cams:
            known = ", ".join([*cams, DEFAULT_CAMERA.name])
            raise ReplayError(f"no camera {camera!r} in recipe {plan.recipe.name} (known: {known})")
        return cams[camera]
    return plan.recipe.cameras[0] if plan.recipe.cameras else DEFAULT_CAMERA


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
) -> ReplayResult:
    """Replay `plan` in a fresh workcell; with `video`, also render it to that MP4 file."""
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
        run = _run_steps if plan.snapshot is not None else _run
        errors, grip_errors, n_commands, final = run(cell, plan, pacer, writer, spec, video_fps)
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


def _run(cell: Any, plan: ReplayPlan, pacer: _Pacer, writer: Any, spec: CameraSpec | None,
         video_fps: float) -> tuple[np.ndarray, np.ndarray, int, dict[str, Pose]]:
    """The clock loop; returns per-state ee errors (m), gripper errors (m), commands issued, final object poses."""
    robot = cell.robot
    arm, grip = robot.arm, robot.gripper
    cmds = plan.commands
    ref_t, n_ref = plan.ref_t, plan.ref_t.size
    errors = np.zeros(n_ref)
    grip_errors = np.zeros(n_ref)
    ci = ri = 0
    n_frames = int(np.floor(plan.duration_s * video_fps + 1e-9)) + 1 if writer is not None else 0
    fi = 0
    t = 0.0
    issued = 0
    end = plan.duration_s
    while True:
        # everything due at t: commands first (they drive the physics after t), then the checks
        while ci < len(cmds) and cmds[ci].t <= t + 1e-12:
            arm.go_to_pose(cmds[ci].pose)
            grip.goto_gripper(cmds[ci].gripper_width)
            ci += 1
            issued += 1
        while ri < n_ref and ref_t[ri] <= t + 1e-9:
            errors[ri] = float(np.linalg.norm(arm.get_pose().position - plan.ref_ee[ri]))
            grip_errors[ri] = grip.get_gripper_width() - plan.ref_gripper[ri]
            ri += 1
        while fi < n_frames and fi / video_fps <= t + 1e-9:
            writer.write(cell.render(spec))
            fi += 1
        if t >= end - 1e-12 and ri >= n_ref and fi >= n_frames:
            break
        nxt = min(
            cmds[ci].t if ci < len(cmds) else np.inf,
            ref_t[ri] if ri < n_ref else np.inf,
            fi / video_fps if fi < n_frames else np.inf,
            end if t < end - 1e-12 else np.inf,
        )
        if not np.isfinite(nxt):
            break
        robot.advance(max(0.0, nxt - t))
        t = nxt
        pacer.wait(t)
    return errors, grip_errors, issued, cell.object_poses()


def _run_steps(cell: Any, plan: ReplayPlan, pacer: _Pacer, writer: Any, spec: CameraSpec | None,
               video_fps: float) -> tuple[np.ndarray, np.ndarray, int, dict[str, Pose]]:
    """The physics-step loop of timing "steps"; returns what `_run` returns.

    At each step count: the commands of that step first, in recorded order (they drive
    the physics from the next step on), then the recorded states of that step, the final
    object poses due, the video frames due (frame k shows sim time k / fps after the
    first recorded state); then one physics step.
    """
    robot = cell.robot
    arm, grip = robot.arm, robot.gripper
    cmds = plan.commands
    ref_steps, n_ref = plan.ref_steps, plan.ref_steps.size
    first, end = int(ref_steps[0]), int(ref_steps[-1])
    dt = robot.physics_dt
    errors = np.zeros(n_ref)
    grip_errors = np.zeros(n_ref)
    final_due = sorted(plan.final_object_steps.items(), key=lambda kv: kv[1])
    final: dict[str, Pose] = {}
    n_frames = int(np.floor(plan.duration_s * video_fps + 1e-9)) + 1 if writer is not None else 0
    ci = ri = fi = oi = issued = 0
    k = robot.sim_step
    while True:
        while ci < len(cmds) and cmds[ci].step <= k:
            arm.go_to_pose(cmds[ci].pose)
            grip.goto_gripper(cmds[ci].gripper_width)
            ci += 1
            issued += 1
        while ri < n_ref and ref_steps[ri] <= k:
            errors[ri] = float(np.linalg.norm(arm.get_pose().position - plan.ref_ee[ri]))
            grip_errors[ri] = grip.get_gripper_width() - plan.ref_gripper[ri]
            ri += 1
        if oi < len(final_due) and final_due[oi][1] <= k:
            poses = cell.object_poses()
            while oi < len(final_due) and final_due[oi][1] <= k:
                final[final_due[oi][0]] = poses[final_due[oi][0]]
                oi += 1
        t = (k - first) * dt
        while fi < n_frames and fi / video_fps <= t + 1e-9:
            writer.write(cell.render(spec))
            fi += 1
        if k >= end and ri >= n_ref and fi >= n_frames:
            break
        robot.step()
        k += 1
        pacer.wait((k - first) * dt)
    return errors, grip_errors, issued, final
