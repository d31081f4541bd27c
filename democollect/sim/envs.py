"""Gymnasium environments over the sim workcell: `democollect/StackBlocks-v0`, `democollect/PickPlace-v0`.

The action is what the headset sends: an absolute goal end-effector pose plus a goal
gripper width, flattened as [x, y, z, qx, qy, qz, qw, width] (world frame; the
quaternion is normalised, positions are clipped to the workspace box). The
observation is the robot state plus the object and target poses (recipe order, each
[x, y, z, qx, qy, qz, qw]). As in panda-gym, the env composes the robot (the workcell's
sim Panda) with a task (`democollect.tasks.Task`: the layout of each reset and the success
test). `info["is_success"]` is the task's success test with the robot touching no object
(released, as a recording is labelled); the reward is 1 on success and 0 otherwise, an
episode terminates on success and is truncated at the recipe's time limit.
`reset(seed=S)` places the layout of seed S (`workcell.reset(S)`, a recording's seed).
For the export's features at the dataset's fps: `gymnasium.make(id, features="lerobot")`
(democollect/learning/env.py, docs/learning.md).
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from democollect.geometry import Pose
from democollect.recipes import CameraSpec, Recipe, load_recipe
from democollect.sim.workcell import Workcell
from democollect.tasks import Task

DEFAULT_CAMERA = CameraSpec(name="default", position=[1.3, 0.0, 0.6], look_at=[0.55, 0.0, 0.05])
FAR = 2.0  # m, goal position bound used when the recipe has no workspace box
POSE_BOUND = 10.0  # m, bound of observed positions (a dropped block lands on the floor, 0.8 m down)


MAX_JOINT_SPEED = 20.0  # rad/s, far above the Panda's 2.6 (a bound for the space, not a limit)


def _pose_space(*lead: int) -> spaces.Box:
    """Poses [x, y, z, qx, qy, qz, qw] of shape (*lead, 7): positions within POSE_BOUND m, unit quaternions."""
    high = np.broadcast_to(np.array([POSE_BOUND] * 3 + [1.0] * 4, np.float32), (*lead, 7))
    return spaces.Box(-high, high, dtype=np.float32)


def _pose_array(pose: Pose) -> np.ndarray:
    return np.concatenate([pose.position, pose.orientation]).astype(np.float32)


class TeleopEnv(gymnasium.Env):
    """A recipe's task in the sim, driven by absolute goal poses like the headset drives the robot."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(
        self, task: str | Recipe | Task = "stack_blocks", render_mode: str | None = None, control_hz: float | None = None
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']}, got {render_mode!r}")
        if not isinstance(task, Task):
            task = Task(task if isinstance(task, Recipe) else load_recipe(task))
        self.task = task
        self.recipe = task.recipe
        self.render_mode = render_mode
        self.control_hz = float(control_hz or self.recipe.rates.control_hz)
        self.workcell = Workcell(self.recipe, seed=0, task=task)
        self.camera = self.recipe.cameras[0] if self.recipe.cameras else DEFAULT_CAMERA
        self.metadata = {**self.metadata, "render_fps": self.camera.fps}
        box = self.recipe.workspace.box
        lo = np.array(box.min if box else [-FAR] * 3, dtype=np.float32)
        hi = np.array(box.max if box else [FAR] * 3, dtype=np.float32)
        width = self.workcell.robot.gripper.max_width
        self.action_space = spaces.Box(
            low=np.concatenate([lo, -np.ones(4, np.float32), [0.0]]).astype(np.float32),
            high=np.concatenate([hi, np.ones(4, np.float32), [width]]).astype(np.float32),
            dtype=np.float32,
        )
        arm = self.workcell.robot.arm
        obs = {
            "ee_pose": _pose_space(),
            "gripper_width": spaces.Box(0.0, 2 * width, (1,), np.float32),
            # the motors keep targets inside the limits; contact may push a joint a hair past
            "joint_positions": spaces.Box(
                (arm.lower - 0.1).astype(np.float32), (arm.upper + 0.1).astype(np.float32), dtype=np.float32
            ),
            "joint_velocities": spaces.Box(-MAX_JOINT_SPEED, MAX_JOINT_SPEED, (7,), np.float32),
            "object_poses": _pose_space(len(self.recipe.objects)),
        }
        if self.recipe.targets:
            obs["target_poses"] = _pose_space(len(self.recipe.targets))
        self.observation_space = spaces.Dict(obs)

    def _obs(self) -> dict[str, np.ndarray]:
        robot = self.workcell.robot
        out = {
            "ee_pose": _pose_array(robot.arm.get_pose()),
            # contact can push the fingers a hair past closed; the space says >= 0
            "gripper_width": np.array([max(0.0, robot.gripper.get_gripper_width())], np.float32),
            "joint_positions": robot.arm.get_joint_positions().astype(np.float32),
            "joint_velocities": robot.arm.get_joint_velocities().astype(np.float32),
            "object_poses": np.stack([_pose_array(p) for p in self.workcell.object_poses().values()]),
        }
        if self.recipe.targets:
            out["target_poses"] = np.stack([_pose_array(p) for p in self.workcell.target_poses().values()])
        return out

    def _info(self) -> dict[str, Any]:
        # success as a recording labels it: the conditions hold and the robot has let go
        return {"is_success": self.workcell.is_released_success(), "time": self.workcell.time}

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """The layout of `seed` (the workcell's `reset(seed)`, a recording's layout seed); without one, a drawn one."""
        super().reset(seed=seed)
        self.workcell.reset(int(seed) if seed is not None else int(self.np_random.integers(2**31)))
        return self._obs(), self._info()

    def _goal(self, action: np.ndarray) -> tuple[Pose, float]:
        a = np.asarray(action, dtype=float).reshape(-1)
        if a.shape != (8,) or not np.all(np.isfinite(a)):
            raise ValueError(f"action must be 8 finite numbers [x, y, z, qx, qy, qz, qw, width], got {action!r}")
        a = np.clip(a, self.action_space.low, self.action_space.high)
        q = a[3:7]
        if np.linalg.norm(q) < 1e-6:  # no direction: keep the orientation being tracked
            goal = self.workcell.robot.arm.goal
            q = goal.orientation if goal is not None else np.array([1.0, 0.0, 0.0, 0.0])
        return Pose(a[:3], q), float(a[7])

    def step(self, action):
        """Send the goal, let 1 / control_hz seconds pass, observe."""
        goal, width = self._goal(action)
        robot = self.workcell.robot
        robot.arm.go_to_pose(goal)
        robot.gripper.goto_gripper(width)
        robot.advance(1.0 / self.control_hz)
        info = self._info()
        terminated = bool(info["is_success"])
        truncated = bool(self.workcell.time >= self.recipe.episode.time_limit_s)
        return self._obs(), float(terminated), terminated, truncated, info

    def render(self):
        """An RGB image (HxWx3 uint8) from the recipe's first camera, when render_mode is rgb_array."""
        if self.render_mode != "rgb_array":
            return None
        return self.workcell.render(self.camera)

    def close(self) -> None:
        """Disconnect the sim."""
        self.workcell.close()
