"""The replay's view into the sim: the sim backend, measured before each physics step.

The station core advances the backend as it always does (physics-step slices in each
control tick); the probe stands in for the backend, and at each step count, before the
step, takes what the replay compares: the end-effector and gripper against the recorded
states of that step, the final pose of each object due at that step, the video frames due.
Once the plan's last step is measured it stops the physics, so the scene the replay then
judges is the one at that step.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from democollect.geometry import Pose
from democollect.replay.plan import ReplayPlan


@dataclass(frozen=True)
class StepSchedule:
    """A plan in physics steps: when each command acts, each state and final pose is compared, the last step."""

    cmd_steps: list[int]
    ref_steps: np.ndarray
    final_steps: dict[str, int]
    origin: int  # the step of replay time 0 (video frame 0)
    end: int  # the last step measured
    n_frames: int
    video_fps: float


class ReplayProbe:
    """A sim backend that measures itself at each physics step; everything else is the backend's own."""

    def __init__(self, backend: Any, plan: ReplayPlan, schedule: StepSchedule, *,
                 frame: Callable[[float], Any] | None, write_frame: Callable[[Any], None] | None,
                 on_step: Callable[[float], None], object_poses: Callable[[], dict[str, Pose]]) -> None:
        self._backend = backend
        self._plan = plan
        self._s = schedule
        self._frame, self._write_frame = frame, write_frame
        self._on_step = on_step
        self._object_poses = object_poses
        self._final_due = sorted(schedule.final_steps.items(), key=lambda kv: kv[1])
        self._accumulator = 0.0
        self._ri = self._fi = self._oi = 0
        n = schedule.ref_steps.size
        self.errors = np.zeros(n)
        self.grip_errors = np.zeros(n)
        self.final: dict[str, Pose] = {}
        self.done = False

    def __getattr__(self, name: str) -> Any:  # arm, gripper, physics_dt, sim_step, ...: the backend's
        return getattr(self._backend, name)

    def advance(self, dt: float) -> None:
        """Let dt pass in whole physics steps (the remainder carried), measuring before each."""
        physics_dt = self._backend.physics_dt
        self._accumulator += float(dt)
        n = int((self._accumulator + 1e-9) / physics_dt)
        self._accumulator = max(0.0, self._accumulator - n * physics_dt)
        for _ in range(n):
            self._measure()
            if self.done:
                return
            self._backend.step()
            self._on_step((self._backend.sim_step - self._s.origin) * physics_dt)

    def _measure(self) -> None:
        s, plan, backend = self._s, self._plan, self._backend
        k = backend.sim_step
        ref = s.ref_steps
        while self._ri < ref.size and ref[self._ri] <= k:
            self.errors[self._ri] = float(np.linalg.norm(backend.arm.get_pose().position - plan.ref_ee[self._ri]))
            self.grip_errors[self._ri] = backend.gripper.get_gripper_width() - plan.ref_gripper[self._ri]
            self._ri += 1
        if self._oi < len(self._final_due) and self._final_due[self._oi][1] <= k:
            poses = self._object_poses()
            while self._oi < len(self._final_due) and self._final_due[self._oi][1] <= k:
                key = self._final_due[self._oi][0]
                if key in poses:
                    self.final[key] = poses[key]
                self._oi += 1
        t = (k - s.origin) * backend.physics_dt
        while self._fi < s.n_frames and self._fi / s.video_fps <= t + 1e-9:
            self._write_frame(self._frame(self._fi / s.video_fps))
            self._fi += 1
        self.done = k >= s.end and self._ri >= ref.size and self._fi >= s.n_frames and self._oi >= len(self._final_due)
