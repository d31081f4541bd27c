"""The frankapy backend's recipe settings and its registration (FrankaPy is imported by the factory only)."""

from __future__ import annotations

import math
from typing import Annotated, Any, ClassVar, Literal

from pydantic import Field

from democollect.geometry import Pose, quat_from_axis_angle
from democollect.robots.base import RobotBackend
from democollect.robots.panda import HOME_JOINTS, REAL_JOINTS
from democollect.robots.registry import register_backend
from democollect.robots.settings import Joint, NonNegative, Positive, RobotSettings
from democollect.robots.settings_five_finger import FiveFingerOptions


class FrankaPyOptions(FiveFingerOptions):
    """`robot.settings` of the frankapy backend (docs/hardware.md has the table), plus the hand's `hand_*` keys."""

    ros_topic: str = ""  # "" = FrankaConstants.DEFAULT_SENSOR_PUBLISHER_TOPIC (robot_num 1)
    ros_node_name: str = "democollect_station"
    robot_num: Annotated[int, Field(ge=1)] = 1
    pose_duration_s: Positive = 1000.0  # life of one dynamic skill (the reference used 1000 s)
    buffer_time_s: Positive = 10.0  # FrankaPy's termination buffer after the duration
    skill_check_s: NonNegative = 1.0  # how often to ask FrankaPy whether the skill still runs
    translational_stiffness: NonNegative = 0.0  # N/m, 0 = FrankaPy's default (600)
    rotational_stiffness: NonNegative = 0.0  # N m/rad, 0 = FrankaPy's default (50)
    ignore_virtual_walls: bool = False  # FrankaPy's own walls, checked when a skill starts
    gripper_speed: Positive = 0.15  # m/s, as the reference
    gripper_force: NonNegative = 60.0  # N, used when grasping
    gripper_grasp: bool = False  # close with a grasp (force) action instead of a move
    gripper_deadband: NonNegative = 0.001  # m: a goal this close to the last one sent is not re-sent
    gripper_state_topic: str = ""  # "" = /franka_gripper_<robot_num>/joint_states; "frankapy" = get_gripper_width()
    tool_offset_x: float = 0.0  # m, our EE origin in FrankaPy's tool frame
    tool_offset_y: float = 0.0
    tool_offset_z: float = 0.0
    tool_offset_yaw_deg: float = 0.0  # our EE frame turned about the tool z axis
    home_on_start: bool = False  # move to robot.home_joints when the backend is built
    home_duration_s: Positive = 5.0

    def tool_T_ee(self) -> Pose:
        """Our EE frame in FrankaPy's tool frame."""
        yaw = math.radians(self.tool_offset_yaw_deg)
        return Pose([self.tool_offset_x, self.tool_offset_y, self.tool_offset_z], quat_from_axis_angle([0, 0, 1], yaw))


class FrankaPySettings(RobotSettings):
    """`robot:` for a real Panda through FrankaPy (the arm's datasheet joint limits)."""

    JOINTS: ClassVar[tuple[Joint, ...]] = REAL_JOINTS

    backend: Literal["frankapy"]
    robot_type: str = "panda"
    home_joints: list[float] = list(HOME_JOINTS)
    hand: Literal["parallel", "five_finger"] = "parallel"
    settings: FrankaPyOptions = FrankaPyOptions()


def make_frankapy(settings: RobotSettings, **kwargs: Any) -> RobotBackend:
    """FrankaPyBackend for these settings (kwargs: `clock`, `hand`); BackendUnavailable without FrankaPy."""
    from democollect.robots.frankapy_backend import FrankaPyBackend

    return FrankaPyBackend(settings, **kwargs)


register_backend("frankapy", FrankaPySettings, make_frankapy)
