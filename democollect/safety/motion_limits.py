"""Motion limits of the commanded goal: speed limits per step, jump detection, re-engagement.

Speed: each step moves the command from where it is towards the target by at most
max_linear_speed * dt (the EE origin), max_angular_speed * dt (rotation angle) and
max_gripper_speed * dt (width). Position and orientation move by one common fraction of
the path, so they arrive together on a straight line and a great-circle arc; the gripper
moves on its own. dt is capped at `max_step_dt`, so a stalled loop never produces one
big step.

Jumps: a goal is not followed when it moved farther than `jump_threshold` (or turned more
than `jump_angle`) from the previous goal in the operator's stream - a discontinuity such
as a tracking glitch - or when it is farther than `jump_threshold` from the command itself
(the operator's hand got far from the robot: pushed far through a wall, or outran the speed
limit). A held robot re-engages on a goal within `reengage_distance` and `reengage_angle`
of the held command.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from democollect.recipes import SafetySpec
from democollect.safety.path import Config, distance, interpolate_one, rotation_angle

#: Defaults for settings SafetySpec does not (yet) carry; read from the spec when it does.
DEFAULT_JUMP_ANGLE_DEG = 60.0
DEFAULT_REENGAGE_ANGLE_DEG = 30.0
DEFAULT_MAX_STEP_DT = 0.1


@dataclass(frozen=True)
class MotionLimits:
    """Largest speeds of the commanded goal."""

    max_linear_speed: float  # m/s
    max_angular_speed: float  # rad/s
    max_gripper_speed: float  # m/s
    max_step_dt: float = DEFAULT_MAX_STEP_DT  # s

    def __post_init__(self) -> None:
        for name in ("max_linear_speed", "max_angular_speed", "max_gripper_speed", "max_step_dt"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be a positive number, got {v}")

    @classmethod
    def from_spec(cls, spec: SafetySpec) -> "MotionLimits":
        """Limits from a recipe's SafetySpec (angular speed given there in degrees per second)."""
        return cls(
            spec.max_linear_speed,
            math.radians(spec.max_angular_speed_deg),
            spec.max_gripper_speed,
            float(spec.max_step_dt),
        )

    def pose_fraction(self, current: Config, target: Config, dt: float) -> float:
        """Fraction of the pose path current -> target one step of dt may cover, in [0, 1]."""
        dt = min(max(dt, 0.0), self.max_step_dt)
        f = 1.0
        dist = distance(current, target)
        if dist > 0.0:
            f = min(f, self.max_linear_speed * dt / dist)
        angle = rotation_angle(current.q, target.q)
        if angle > 0.0:
            f = min(f, self.max_angular_speed * dt / angle)
        return f

    def step(self, current: Config, target: Config, dt: float) -> tuple[Config, bool]:
        """Where the command may be after dt heading for target, and whether a limit cut it short."""
        dt = min(max(dt, 0.0), self.max_step_dt)
        f = self.pose_fraction(current, target, dt)
        dw = target.w - current.w
        max_dw = self.max_gripper_speed * dt
        limited = f < 1.0 or abs(dw) > max_dw
        if not limited:
            return target, False
        pose = interpolate_one(Config(current.p, current.q, current.w), Config(target.p, target.q, current.w), f)
        w = current.w + min(max(dw, -max_dw), max_dw)
        return Config(pose.p, pose.q, w), True


@dataclass(frozen=True)
class JumpRule:
    """When a goal is a jump, and when a goal is close enough to re-engage a held robot."""

    jump_threshold: float  # m, between consecutive goals
    jump_angle: float  # rad, between consecutive goals
    reengage_distance: float  # m, goal to held command
    reengage_angle: float  # rad, goal to held command

    @classmethod
    def from_spec(cls, spec: SafetySpec) -> "JumpRule":
        """The rule from a recipe's SafetySpec (angles default when the spec has none)."""
        return cls(
            spec.jump_threshold,
            math.radians(float(spec.jump_angle_deg)),
            spec.reengage_distance,
            math.radians(float(spec.reengage_angle_deg)),
        )

    def jump(self, goal: Config, previous: Config | None) -> tuple[bool, float, float]:
        """(is a jump, distance m, angle rad) of goal from the previous goal."""
        if previous is None:
            return False, 0.0, 0.0
        d = distance(previous, goal)
        a = rotation_angle(previous.q, goal.q)
        return (d > self.jump_threshold or a > self.jump_angle), d, a

    def too_far(self, goal: Config, command: Config) -> tuple[bool, float]:
        """(farther than jump_threshold from the command, distance m): the robot would have to race to it."""
        d = distance(command, goal)
        return d > self.jump_threshold, d

    def near(self, goal: Config, held: Config) -> tuple[bool, float, float]:
        """(close enough to re-engage, distance m, angle rad) of goal from the held command."""
        d = distance(held, goal)
        a = rotation_angle(held.q, goal.q)
        return (d <= self.reengage_distance and a <= self.reengage_angle), d, a
