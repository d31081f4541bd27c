"""The real Franka Panda through FrankaPy (iamlab-cmu/frankapy) behind the RobotBackend protocols.

How the arm is driven is how the reference station (Abraham190137/TeleoperationUnity,
`frankapy_extensions.GotoPoseLive`) drove it: one long *dynamic* pose skill,
`FrankaArm.goto_pose(pose, duration=T, dynamic=True, buffer_time=B)` (Cartesian impedance
control with a pass-through pose trajectory generator), then every goal streamed to it as a
`PosePositionSensorMessage(id, timestamp, position, quaternion)` wrapped by
`sensor_proto2ros_msg(..., SensorDataMessageType.POSE_POSITION)` and
`make_sensor_group_msg(trajectory_generator_sensor_msg=...)`, published on
`FrankaConstants.DEFAULT_SENSOR_PUBLISHER_TOPIC`. The skill ends by itself after T + B
seconds, so it is started again when its time is up or when it is found to have ended
(checked every `skill_check_s`). No rate limit or wall is applied here: democollect.safety
does that before a goal reaches the backend.

Frames. FrankaPy's poses are autolab_core RigidTransforms from "franka_tool" to "world"
(its world is the Franka base frame); their `.quaternion` is (w, x, y, z), and
franka-interface reads the streamed quaternion as w = q[0]. With no tool delta set (this
backend sets none), "franka_tool" is libfranka's end-effector frame O_T_EE: for the Franka
Hand 0.1034 m out of the flange and turned -45 deg about it, i.e. the centre between the
fingertips, z out of the hand, fingers opening along y. That is our EE frame, so the
default offset is zero; `tool_offset_*` (in the tool frame) moves our EE if the hand
differs (the sim URDF's grasp target sits 0.105 m from the hand, 1.6 mm further out).

    world_T_ee = base_pose * base_T_tool * tool_T_ee        (base_pose = recipe.robot.base_pose)

FrankaPy, rospy and autolab_core are imported when the backend is built, never at import
time; without them the constructor raises BackendUnavailable. The settings (`robot.settings`)
are `settings_frankapy.FrankaPyOptions`, checked when the recipe loads.
"""

from __future__ import annotations

import math
import time
from types import SimpleNamespace
from typing import Any, Callable

import numpy as np

from democollect.geometry import Pose
from democollect.robots.base import Hand
from democollect.robots.errors import BackendUnavailable
from democollect.robots.five_finger import HandGripper, make_five_finger_hand
from democollect.robots.settings import RobotSettings
from democollect.robots.settings_frankapy import FrankaPyOptions, FrankaPySettings

TOOL_FRAME = "franka_tool"
WORLD_FRAME = "world"
UNAVAILABLE = "the frankapy backend needs FrankaPy and ROS: see docs/hardware.md"


def _import_vendor() -> SimpleNamespace:
    """FrankaPy and its ROS / autolab_core dependencies, or BackendUnavailable."""
    try:
        import rospy
        from autolab_core import RigidTransform
        from franka_interface_msgs.msg import SensorDataGroup
        from frankapy import FrankaArm, FrankaConstants, SensorDataMessageType
        from frankapy.proto import PosePositionSensorMessage
        from frankapy.proto_utils import make_sensor_group_msg, sensor_proto2ros_msg
        from sensor_msgs.msg import JointState
    except ImportError as err:
        raise BackendUnavailable(f"{UNAVAILABLE} (import failed: {err})") from err
    return SimpleNamespace(
        rospy=rospy, RigidTransform=RigidTransform, SensorDataGroup=SensorDataGroup, FrankaArm=FrankaArm,
        FC=FrankaConstants, SensorDataMessageType=SensorDataMessageType,
        PosePositionSensorMessage=PosePositionSensorMessage, make_sensor_group_msg=make_sensor_group_msg,
        sensor_proto2ros_msg=sensor_proto2ros_msg, JointState=JointState,
    )


def _finite(x: np.ndarray, what: str) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(x)):
        raise ValueError(f"{what} is not finite: {x}")
    return x


def wxyz_to_xyzw(q: np.ndarray) -> np.ndarray:
    """autolab_core / FrankaPy quaternion order -> ours."""
    q = np.asarray(q, dtype=float)
    return np.array([q[1], q[2], q[3], q[0]])


def xyzw_to_wxyz(q: np.ndarray) -> np.ndarray:
    """Our quaternion order -> autolab_core / FrankaPy's."""
    q = np.asarray(q, dtype=float)
    return np.array([q[3], q[0], q[1], q[2]])


class FrankaPyArm:
    """The Panda arm tracking goals through one streamed dynamic pose skill (implements robots.base.Arm)."""

    def __init__(self, vendor: SimpleNamespace, fa: Any, spec: FrankaPySettings, settings: FrankaPyOptions,
                 clock: Callable[[], float]) -> None:
        self._v = vendor
        self.joint_names = spec.joint_names
        self.joint_limits = spec.joint_limits
        self._fa = fa
        self._s = settings
        self._clock = clock
        self.world_T_base = spec.base_pose.to_pose()
        self._base_T_world = self.world_T_base.inverse()
        self.tool_T_ee = settings.tool_T_ee()
        self._ee_T_tool = self.tool_T_ee.inverse()
        topic = settings.ros_topic
        if not topic:  # where FrankaArm itself publishes for this robot
            n = settings.robot_num
            topic = vendor.FC.DEFAULT_SENSOR_PUBLISHER_TOPIC if n == 1 else f"/franka_ros_interface_{n}/sensor"
        self.topic = topic
        self._pub = vendor.rospy.Publisher(topic, vendor.SensorDataGroup, queue_size=10)
        if settings.translational_stiffness > 0 or settings.rotational_stiffness > 0:
            t = settings.translational_stiffness or vendor.FC.DEFAULT_TRANSLATIONAL_STIFFNESSES[0]
            r = settings.rotational_stiffness or vendor.FC.DEFAULT_ROTATIONAL_STIFFNESSES[0]
            self._impedances: list[float] | None = [t, t, t, r, r, r]
        else:
            self._impedances = None
        self._goal: Pose | None = None
        self._skill_running = False
        self._skill_started = 0.0  # station clock
        self._skill_t0 = 0.0  # ROS time the streamed timestamps count from
        self._last_check = 0.0
        self._msg_id = 0
        self.skill_starts = 0  # how many dynamic skills were started
        self.messages_sent = 0

    # --- frames -----------------------------------------------------------------------
    def world_to_tool(self, world_T_ee: Pose) -> Pose:
        """The FrankaPy tool pose (base frame) that puts our EE at `world_T_ee`."""
        return self._base_T_world.compose(world_T_ee).compose(self._ee_T_tool)

    def tool_to_world(self, base_T_tool: Pose) -> Pose:
        """Our EE pose (world frame) for a FrankaPy tool pose (base frame)."""
        return self.world_T_base.compose(base_T_tool).compose(self.tool_T_ee)

    # --- the Arm protocol -------------------------------------------------------------
    def go_to_pose(self, pose: Pose) -> None:
        """Stream the goal EE pose (world frame) to the running skill; starts the skill if needed."""
        _finite(pose.position, "goal position")
        _finite(pose.orientation, "goal orientation")
        tool = self.world_to_tool(pose)
        _finite(tool.position, "goal tool position")
        self._ensure_skill()
        self._publish(tool)
        self._goal = pose

    def get_pose(self) -> Pose:
        """Current EE pose in the world frame, from FrankaPy's `get_pose()`."""
        rt = self._fa.get_pose()
        base_T_tool = Pose(_finite(rt.translation, "FrankaPy pose"), wxyz_to_xyzw(_finite(rt.quaternion, "FrankaPy quaternion")))
        return self.tool_to_world(base_T_tool)

    def get_joint_positions(self) -> np.ndarray:
        """Joint positions (rad), one per `joint_names`."""
        return np.asarray(self._fa.get_joints(), dtype=float).reshape(len(self.joint_names))

    def get_joint_velocities(self) -> np.ndarray:
        """Joint velocities (rad/s), one per `joint_names`."""
        return np.asarray(self._fa.get_joint_velocities(), dtype=float).reshape(len(self.joint_names))

    def hold(self) -> None:
        """Stop where the arm is: the current pose becomes the streamed goal."""
        self.go_to_pose(self.get_pose())

    @property
    def goal(self) -> Pose | None:
        """The last goal streamed (None before the first)."""
        return self._goal

    # --- the skill --------------------------------------------------------------------
    def _ensure_skill(self) -> None:
        now = self._clock()
        if self._skill_running and now - self._skill_started >= self._s.pose_duration_s:
            self.restart_skill()  # its time is up: FrankaPy would end it within buffer_time_s
        elif self._skill_running and now - self._last_check >= self._s.skill_check_s:
            self._last_check = now
            if self._fa.is_skill_done():  # ended early (an error, a reflex, someone else's stop)
                self._skill_running = False
        if not self._skill_running:
            self._start_skill()

    def _start_skill(self) -> None:
        # Start at the measured pose (no jump), then the first streamed goal follows at once.
        current = self._fa.get_pose()
        kwargs: dict[str, Any] = dict(
            duration=self._s.pose_duration_s, dynamic=True, buffer_time=self._s.buffer_time_s,
            ignore_virtual_walls=self._s.ignore_virtual_walls,
        )
        if self._impedances is not None:
            kwargs["cartesian_impedances"] = list(self._impedances)
        self._fa.goto_pose(current, **kwargs)
        self._skill_running = True
        self._skill_started = self._last_check = self._clock()
        self._skill_t0 = self._v.rospy.Time.now().to_time()
        self._msg_id = 0
        self.skill_starts += 1

    def restart_skill(self) -> None:
        """Stop the dynamic skill and start a new one at the current pose."""
        self.stop()
        self._start_skill()

    def stop(self) -> None:
        """Stop the dynamic skill (the arm stays where it is, under FrankaPy's own hold)."""
        if self._skill_running:
            self._skill_running = False
            self._fa.stop_skill()

    def _publish(self, base_T_tool: Pose) -> None:
        v = self._v
        self._msg_id = (self._msg_id + 1) % 2**31  # an int32 in the proto
        msg = v.PosePositionSensorMessage(
            id=self._msg_id, timestamp=v.rospy.Time.now().to_time() - self._skill_t0,
            position=[float(x) for x in base_T_tool.position],
            quaternion=[float(x) for x in xyzw_to_wxyz(base_T_tool.orientation)],  # w first!
        )
        ros_msg = v.make_sensor_group_msg(
            trajectory_generator_sensor_msg=v.sensor_proto2ros_msg(msg, v.SensorDataMessageType.POSE_POSITION)
        )
        self._pub.publish(ros_msg)
        self.messages_sent += 1

    def close(self) -> None:
        """Stop the skill and drop the publisher."""
        self.stop()
        unregister = getattr(self._pub, "unregister", None)
        if unregister is not None:
            unregister()


class FrankaPyGripper:
    """The Franka Hand's gripper through FrankaPy (implements robots.base.Gripper)."""

    def __init__(self, vendor: SimpleNamespace, fa: Any, spec: FrankaPySettings, settings: FrankaPyOptions) -> None:
        self._fa = fa
        self._s = settings
        self.max_width = float(min(spec.gripper_max_width, vendor.FC.GRIPPER_WIDTH_MAX))
        self.min_width = float(vendor.FC.GRIPPER_WIDTH_MIN)
        self._sent: float | None = None
        self._width: float | None = None  # from the joint-state topic
        self._sub = None
        self.commands_sent = 0
        if settings.gripper_state_topic != "frankapy":
            topic = settings.gripper_state_topic or f"/franka_gripper_{settings.robot_num}/joint_states"
            self._sub = vendor.rospy.Subscriber(topic, vendor.JointState, self._on_joint_state, queue_size=1)

    def _on_joint_state(self, msg: Any) -> None:
        pos = list(msg.position)
        if len(pos) >= 2 and math.isfinite(pos[0]) and math.isfinite(pos[1]):
            self._width = float(pos[0] + pos[1])  # the two fingers, as FrankaPy's get_gripper_width

    def goto_gripper(self, width: float) -> None:
        """Goal opening (m), clipped to the gripper's range; NaN refused; returns at once."""
        width = float(width)
        if not math.isfinite(width):
            raise ValueError(f"gripper width is not finite: {width}")
        width = min(max(width, self.min_width), self.max_width)
        if self._sent is not None and abs(width - self._sent) <= self._s.gripper_deadband:
            return  # the gripper already goes there; re-sending would restart its motion
        grasp = self._s.gripper_grasp and self._sent is not None and width < self._sent
        self._fa.goto_gripper(width, grasp=grasp, speed=self._s.gripper_speed, force=self._s.gripper_force, block=False)
        self._sent = width
        self.commands_sent += 1

    def get_gripper_width(self) -> float:
        """Current opening (m): the joint-state topic's latest, else FrankaPy's get_gripper_width()."""
        if self._width is not None:
            return self._width
        return float(self._fa.get_gripper_width())

    @property
    def goal(self) -> float | None:
        """The last width sent (None before the first)."""
        return self._sent

    def close(self) -> None:
        """Drop the joint-state subscription."""
        if self._sub is not None and hasattr(self._sub, "unregister"):
            self._sub.unregister()
        self._sub = None


class FrankaPyBackend:
    """A real Panda driven by FrankaPy (implements robots.base.RobotBackend).

    Build it on the station PC that runs ROS with FrankaPy's control PC reachable (see
    docs/hardware.md). With `robot.hand: five_finger` the Franka gripper is not used:
    `hand` is an Inspire RH56 on a serial line and `gripper` drives it as a gripper.
    """

    name = "frankapy"

    def __init__(self, recipe: Any, clock: Callable[[], float] = time.monotonic,
                 hand: Hand | None = None) -> None:
        """`recipe`: a Recipe or its `robot` settings (FrankaPySettings)."""
        spec = recipe if isinstance(recipe, RobotSettings) else recipe.robot
        if not isinstance(spec, FrankaPySettings):
            raise ValueError(f"robot.backend is {spec.backend!r}; FrankaPyBackend drives 'frankapy'")
        self.settings = spec.settings
        vendor = _import_vendor()
        five_finger = spec.hand == "five_finger"
        if five_finger and hand is None:
            hand = make_five_finger_hand(spec.settings)  # before the arm: a missing hand fails early
        self.fa = vendor.FrankaArm(
            rosnode_name=self.settings.ros_node_name, robot_num=self.settings.robot_num, with_gripper=not five_finger,
        )
        self._closed = False
        self.hand: Hand | None = hand if five_finger else None
        self.arm = FrankaPyArm(vendor, self.fa, spec, self.settings, clock)
        self.gripper: FrankaPyGripper | HandGripper
        if five_finger:
            self.gripper = HandGripper(hand, spec.gripper_max_width)
        else:
            self.gripper = FrankaPyGripper(vendor, self.fa, spec, self.settings)
        self.home_joints = [float(q) for q in spec.home_joints]
        if self.settings.home_on_start:
            self.home()

    def home(self) -> None:
        """Stop streaming, move to `robot.home_joints` (blocking) and open the gripper."""
        self.arm.stop()
        self.fa.goto_joints(self.home_joints, duration=self.settings.home_duration_s, block=True)
        self.gripper.goto_gripper(self.gripper.max_width)

    def advance(self, dt: float) -> None:
        """Nothing to do: on hardware, time passes by itself."""

    def close(self) -> None:
        """Stop the skill, drop the ROS publisher / subscriber, close the hand's port (safe twice)."""
        if self._closed:
            return
        self._closed = True
        self.arm.close()
        if isinstance(self.gripper, FrankaPyGripper):
            self.gripper.close()
        if self.hand is not None and hasattr(self.hand, "close"):
            self.hand.close()
