"""The FrankaPy backend against a faithful fake of FrankaPy, ROS and autolab_core.

The fake keeps FrankaPy's names, signatures and conventions: `FrankaArm.get_pose()` returns
a RigidTransform from "franka_tool" to "world" whose `.quaternion` is (w, x, y, z);
`goto_pose` checks the frames and refuses a second skill while one runs; streamed goals
are real proto2 bytes (PosePositionSensorMessage) in a SensorData / SensorDataGroup, and
the fake franka-interface decodes them as the real one does (quaternion(0) is w). The
fake gripper moves toward its goal at the commanded speed and publishes joint states.
"""

from __future__ import annotations

import math
import struct
import sys
import types
from typing import Any

import numpy as np
import pytest
import yaml

from democollect.geometry import Pose, quat_angle, quat_from_axis_angle, quat_multiply
from democollect.recipes import RECIPES_DIR, RecipeError, load_recipe, parse_recipe
from democollect.robots.base import Arm, Gripper, RobotBackend
from democollect.robots.errors import BackendUnavailable

POSE_POSITION = 10  # SensorDataMessageType.POSE_POSITION in frankapy (the 11th _enum_auto)


# --- a faithful fake of autolab_core.RigidTransform ----------------------------------

def _matrix_from_wxyz(q: np.ndarray) -> np.ndarray:
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def _wxyz_from_matrix(m: np.ndarray) -> np.ndarray:
    # Shepperd, written independently of democollect.geometry (so one bug cannot hide another)
    t = np.trace(m)
    if t > 0:
        s = 0.5 / math.sqrt(t + 1.0)
        q = [0.25 / s, (m[2, 1] - m[1, 2]) * s, (m[0, 2] - m[2, 0]) * s, (m[1, 0] - m[0, 1]) * s]
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        v = [0.0, 0.0, 0.0]
        v[i] = 0.25 * s
        v[j] = (m[j, i] + m[i, j]) / s
        v[k] = (m[k, i] + m[i, k]) / s
        q = [(m[k, j] - m[j, k]) / s, *v]
    return np.array(q)


class RigidTransform:
    """autolab_core.RigidTransform's behaviour: rotation matrix (or a wxyz quaternion), frames."""

    def __init__(self, rotation=np.eye(3), translation=np.zeros(3), from_frame="unassigned", to_frame="world"):
        if not isinstance(from_frame, str) or not isinstance(to_frame, str):
            raise ValueError("Must provide string name of input frame of data")
        self.rotation = rotation
        self.translation = translation
        self.from_frame = from_frame
        self.to_frame = to_frame

    @property
    def rotation(self) -> np.ndarray:
        return self._rotation

    @rotation.setter
    def rotation(self, rotation) -> None:
        if len(rotation) == 4:
            q = np.array(list(rotation), dtype=float)
            if abs(np.linalg.norm(q) - 1.0) > 1e-3:
                raise ValueError("Invalid quaternion. Must be norm 1.0")
            rotation = _matrix_from_wxyz(q)
        if not isinstance(rotation, np.ndarray) or rotation.shape != (3, 3):
            raise ValueError("Rotation must be specified as a 3x3 ndarray")
        if abs(np.linalg.det(rotation) - 1.0) > 1e-3:
            raise ValueError("Illegal rotation. Must have determinant == 1.0")
        self._rotation = rotation * 1.0

    @property
    def translation(self) -> np.ndarray:
        return self._translation

    @translation.setter
    def translation(self, translation) -> None:
        if not isinstance(translation, np.ndarray) or translation.squeeze().shape != (3,):
            raise ValueError("Translation must be specified as a 3-vector, 3x1 ndarray, or 1x3 ndarray")
        self._translation = translation.squeeze() * 1.0

    @property
    def quaternion(self) -> np.ndarray:
        """wxyz, as autolab_core."""
        return _wxyz_from_matrix(self._rotation)

    @property
    def matrix(self) -> np.ndarray:
        return np.r_[np.c_[self._rotation, self._translation], [[0, 0, 0, 1]]]

    def copy(self) -> "RigidTransform":
        return RigidTransform(self._rotation.copy(), self._translation.copy(), self.from_frame, self.to_frame)

    def inverse(self) -> "RigidTransform":
        m = np.linalg.inv(self.matrix)
        return RigidTransform(m[:3, :3], m[:3, 3], self.to_frame, self.from_frame)

    def __mul__(self, other: "RigidTransform") -> "RigidTransform":
        if other.to_frame != self.from_frame:
            raise ValueError(f"To frame of right hand side ({other.to_frame}) must match from frame of left hand side ({self.from_frame})")
        m = self.matrix @ other.matrix
        return RigidTransform(m[:3, :3], m[:3, 3], other.from_frame, self.to_frame)


# --- proto2 wire format of frankapy's PosePositionSensorMessage -----------------------

def _varint(n: int) -> bytes:
    n &= (1 << 64) - 1
    out = bytearray()
    while True:
        b = n & 0x7F
        n >>= 7
        out.append(b | (0x80 if n else 0))
        if not n:
            return bytes(out)


class PosePositionSensorMessage:
    """frankapy.proto.PosePositionSensorMessage: required int32 id = 1, required double timestamp = 2,
    repeated double position = 3, repeated double quaternion = 4."""

    def __init__(self, id=None, timestamp=None, position=(), quaternion=()):
        for name, seq in (("position", position), ("quaternion", quaternion)):
            for v in seq:
                if not isinstance(v, (int, float)) or isinstance(v, bool):
                    raise TypeError(f"{name}: {v!r} has type {type(v)}, but expected one of: int, float")
        if id is not None and not isinstance(id, int):
            raise TypeError(f"id: {id!r} is not an int")
        self.id, self.timestamp = id, timestamp
        self.position, self.quaternion = [float(v) for v in position], [float(v) for v in quaternion]

    def SerializeToString(self) -> bytes:
        if self.id is None or self.timestamp is None:
            raise ValueError("Message PosePositionSensorMessage is missing required fields: id,timestamp")
        if not -(2**31) <= self.id < 2**31:
            raise ValueError(f"Value out of range: {self.id}")
        out = b"\x08" + _varint(self.id) + b"\x11" + struct.pack("<d", self.timestamp)
        out += b"".join(b"\x19" + struct.pack("<d", v) for v in self.position)
        out += b"".join(b"\x21" + struct.pack("<d", v) for v in self.quaternion)
        return out


def decode_pose_position(data: bytes) -> dict[str, Any]:
    """Parse the proto2 bytes back (what franka-interface's ParseFromString does)."""
    msg: dict[str, Any] = {"position": [], "quaternion": []}
    i = 0
    while i < len(data):
        tag = data[i]
        i += 1
        field, wire = tag >> 3, tag & 7
        if wire == 0:
            shift = value = 0
            while True:
                b = data[i]
                i += 1
                value |= (b & 0x7F) << shift
                shift += 7
                if not b & 0x80:
                    break
            msg["id"] = value
        elif wire == 1:
            (v,) = struct.unpack_from("<d", data, i)
            i += 8
            {2: lambda: msg.__setitem__("timestamp", v), 3: lambda: msg["position"].append(v),
             4: lambda: msg["quaternion"].append(v)}[field]()
        else:
            raise AssertionError(f"unexpected wire type {wire}")
    return msg


# --- ROS (rospy, franka_interface_msgs, sensor_msgs) -----------------------------------

class SensorData:
    def __init__(self):
        self.type, self.info, self.size, self.sensorData = 0, "", 0, b""


class SensorDataGroup:
    def __init__(self):
        self.has_trajectory_generator_sensor_data = False
        self.has_feedback_controller_sensor_data = False
        self.has_termination_handler_sensor_data = False
        self.trajectoryGeneratorSensorData = SensorData()
        self.feedbackControllerSensorData = SensorData()
        self.terminationHandlerSensorData = SensorData()


class JointState:
    def __init__(self, position=()):
        self.name, self.position, self.velocity, self.effort = [], list(position), [], []


def sensor_proto2ros_msg(sensor_proto_msg, sensor_data_type, info=""):
    ros_msg = SensorData()
    ros_msg.type = sensor_data_type
    ros_msg.info = info
    data = sensor_proto_msg.SerializeToString()
    ros_msg.size = len(data)
    ros_msg.sensorData = data
    return ros_msg


def make_sensor_group_msg(trajectory_generator_sensor_msg=None, feedback_controller_sensor_msg=None,
                          termination_handler_sensor_msg=None):
    group = SensorDataGroup()
    if trajectory_generator_sensor_msg is not None:
        group.has_trajectory_generator_sensor_data = True
        group.trajectoryGeneratorSensorData = trajectory_generator_sensor_msg
    if feedback_controller_sensor_msg is not None:
        group.has_feedback_controller_sensor_data = True
        group.feedbackControllerSensorData = feedback_controller_sensor_msg
    if termination_handler_sensor_msg is not None:
        group.has_termination_handler_sensor_data = True
        group.terminationHandlerSensorData = termination_handler_sensor_msg
    return group


def _resolve(topic: str) -> str:
    return topic if topic.startswith("/") else "/" + topic  # relative names resolve in the root namespace


class FakeROS:
    """One ROS graph: a clock, topics with publishers and subscribers."""

    def __init__(self):
        self.time = 100.0
        self.node: str | None = None
        self.subs: dict[str, list] = {}
        self.pubs: list = []

    def module(self) -> types.ModuleType:
        ros = self
        m = types.ModuleType("rospy")
        m.INFO = 2

        def init_node(name, anonymous=False, disable_signals=False, log_level=None):
            if ros.node is not None:
                raise RuntimeError("rospy.init_node() has already been called with different arguments")
            ros.node = name

        class Publisher:
            def __init__(self, name, data_class, queue_size=None):
                if ros.node is None:
                    raise RuntimeError("ROS node has not been initialized")
                self.name, self.data_class, self.unregistered = _resolve(name), data_class, False
                ros.pubs.append(self)

            def publish(self, msg):
                if self.unregistered:
                    raise RuntimeError("publish() to an unregistered() handle")
                if not isinstance(msg, self.data_class):
                    raise TypeError(f"expected {self.data_class.__name__}, got {type(msg).__name__}")
                for cb in list(ros.subs.get(self.name, [])):
                    cb(msg)

            def unregister(self):
                self.unregistered = True

        class Subscriber:
            def __init__(self, name, data_class, callback=None, queue_size=None):
                self.name, self.callback = _resolve(name), callback
                ros.subs.setdefault(self.name, []).append(callback)

            def unregister(self):
                ros.subs[self.name].remove(self.callback)

        class Time:
            def __init__(self, secs: float):
                self._t = secs

            @staticmethod
            def now() -> "Time":
                return Time(ros.time)

            def to_time(self) -> float:
                return self._t

        m.init_node, m.Publisher, m.Subscriber, m.Time = init_node, Publisher, Subscriber, Time
        m.is_shutdown = lambda: False
        return m

    def publish(self, topic: str, msg) -> None:
        for cb in list(self.subs.get(_resolve(topic), [])):
            cb(msg)


# --- frankapy ----------------------------------------------------------------------

class FrankaConstants:
    GRIPPER_WIDTH_MAX = 0.08
    GRIPPER_WIDTH_MIN = 0
    DEFAULT_TERM_BUFFER_TIME = 0.2
    DEFAULT_SENSOR_PUBLISHER_TOPIC = "franka_ros_interface/sensor"
    DEFAULT_TRANSLATIONAL_STIFFNESSES = [600.0, 600.0, 600.0]
    DEFAULT_ROTATIONAL_STIFFNESSES = [50.0, 50.0, 50.0]
    HOME_JOINTS = [0, -math.pi / 4, 0, -3 * math.pi / 4, 0, math.pi / 2, math.pi / 4]
    HOME_POSE = RigidTransform(rotation=np.array([[1, 0, 0], [0, -1, 0], [0, 0, -1]]),
                               translation=np.array([0.3069, 0, 0.4867]), from_frame="franka_tool", to_frame="world")
    WORKSPACE_WALLS = np.array([
        [0.15, 0.46, 0.5, 0, 0, 0, 1.2, 0.01, 1.1], [0.15, -0.46, 0.5, 0, 0, 0, 1.2, 0.01, 1.1],
        [-0.41, 0, 0.5, 0, 0, 0, 0.01, 1, 1.1], [0.75, 0, 0.5, 0, 0, 0, 0.01, 1, 1.1],
        [0.2, 0, 1, 0, 0, 0, 1.2, 1, 0.01], [0.2, 0, -0.05, 0, 0, 0, 1.2, 1, 0.01],
    ])


class FakeFranka:
    """The robot, franka-interface and the gripper server behind a fake FrankaPy."""

    def __init__(self, ros: FakeROS):
        self.ros = ros
        self.o_t_ee = FrankaConstants.HOME_POSE.matrix  # libfranka's O_T_EE (tool base in the base frame)
        self.desired: np.ndarray | None = None
        self.joints = np.array(FrankaConstants.HOME_JOINTS, dtype=float)
        self.joint_velocities = np.zeros(7)
        self.in_skill = False
        self.skill_end = 0.0
        self.skills: list[dict] = []  # every goto_pose call
        self.stops = 0
        self.decoded: list[dict] = []  # streamed pose goals, as franka-interface parsed them
        self.ignored_messages = 0  # sensor data that arrived with no dynamic skill running
        self.gripper_width = 0.08
        self.gripper_goal = 0.08
        self.gripper_speed = 0.0
        self.gripper_commands: list[dict] = []
        self.gripper_width_calls = 0
        self.joint_moves: list[dict] = []
        self.arm_kwargs: dict | None = None

    # franka-interface: the sensor topic feeds the running skill's trajectory generator
    def on_sensor(self, group: SensorDataGroup) -> None:
        if not self.in_skill or not group.has_trajectory_generator_sensor_data:
            self.ignored_messages += 1
            return
        data = group.trajectoryGeneratorSensorData
        assert data.type == POSE_POSITION and data.size == len(data.sensorData)
        msg = decode_pose_position(data.sensorData)
        assert len(msg["position"]) == 3 and len(msg["quaternion"]) == 4
        self.decoded.append(msg)
        m = np.eye(4)
        m[:3, :3] = _matrix_from_wxyz(np.array(msg["quaternion"]) / np.linalg.norm(msg["quaternion"]))
        m[:3, 3] = msg["position"]
        self.desired = m

    def step(self, dt: float) -> None:
        """Let dt pass: the impedance controller reaches the goal, the gripper moves at its speed."""
        self.ros.time += dt
        if self.in_skill and self.ros.time > self.skill_end:
            self.in_skill = False  # the TimeTerminationHandler fired
        if self.in_skill and self.desired is not None:
            self.o_t_ee = self.desired.copy()
        reach = self.gripper_speed * dt
        self.gripper_width += float(np.clip(self.gripper_goal - self.gripper_width, -reach, reach))
        self.ros.publish("/franka_gripper_1/joint_states", JointState([self.gripper_width / 2] * 2))

    def module(self) -> types.ModuleType:
        robot = self
        C = FrankaConstants

        class FrankaArm:
            def __init__(self, rosnode_name="franka_arm_client", ros_log_level=2, robot_num=1, with_gripper=True,
                         old_gripper=False, offline=False, init_node=True):
                robot.arm_kwargs = dict(rosnode_name=rosnode_name, robot_num=robot_num, with_gripper=with_gripper)
                if init_node:
                    sys.modules["rospy"].init_node(rosnode_name, disable_signals=True, log_level=ros_log_level)
                self._with_gripper = with_gripper
                self._tool_delta_pose = RigidTransform(from_frame="franka_tool", to_frame="franka_tool_base")

            def get_pose(self, include_tool_offset=True):
                base = RigidTransform(robot.o_t_ee[:3, :3], robot.o_t_ee[:3, 3], "franka_tool_base", "world")
                return base * self._tool_delta_pose if include_tool_offset else base

            def get_joints(self):
                return robot.joints.copy()

            def get_joint_velocities(self):
                return robot.joint_velocities.copy()

            def is_skill_done(self, ignore_errors=True):
                return not robot.in_skill

            def stop_skill(self):
                robot.in_skill = False
                robot.stops += 1

            def goto_pose(self, tool_pose, duration=3, use_impedance=True, dynamic=False,
                          buffer_time=C.DEFAULT_TERM_BUFFER_TIME, force_thresholds=None, torque_thresholds=None,
                          cartesian_impedances=None, joint_impedances=None, block=True, ignore_errors=True,
                          ignore_virtual_walls=False, skill_desc="GoToPose"):
                if tool_pose.from_frame != "franka_tool" or tool_pose.to_frame != "world":
                    raise ValueError("pose has invalid frame names! Make sure pose has from_frame=franka_tool and to_frame=world")
                tool_base = tool_pose * self._tool_delta_pose.inverse()
                walls = C.WORKSPACE_WALLS[:, :3]
                if not ignore_virtual_walls and np.any([tool_base.translation <= walls.min(axis=0),
                                                        tool_base.translation >= walls.max(axis=0)]):
                    raise ValueError("Target pose is outside of workspace virtual walls!")
                if robot.in_skill:
                    raise ValueError("Cannot send another command when the previous skill is active!")
                robot.skills.append(dict(pose=tool_base.matrix, duration=duration, dynamic=dynamic,
                                         buffer_time=buffer_time, cartesian_impedances=cartesian_impedances))
                if dynamic:
                    robot.in_skill = True
                    robot.skill_end = robot.ros.time + duration + buffer_time
                    robot.desired = tool_base.matrix
                else:
                    robot.o_t_ee = tool_base.matrix

            def goto_joints(self, joints, duration=5, use_impedance=False, dynamic=False,
                            buffer_time=C.DEFAULT_TERM_BUFFER_TIME, force_thresholds=None, torque_thresholds=None,
                            cartesian_impedances=None, joint_impedances=None, k_gains=None, d_gains=None,
                            block=True, ignore_errors=True, ignore_virtual_walls=False, skill_desc="GoToJoints"):
                if robot.in_skill:
                    raise ValueError("Cannot send another command when the previous skill is active!")
                robot.joint_moves.append(dict(joints=list(joints), duration=duration, block=block))
                robot.joints = np.array(joints, dtype=float)

            def reset_joints(self, duration=5, block=True, ignore_errors=True, skill_desc=""):
                self.goto_joints(C.HOME_JOINTS, duration=duration, block=block)

            def goto_gripper(self, width, grasp=False, speed=0.04, force=0.0, epsilon_inner=0.08,
                             epsilon_outer=0.08, block=True, ignore_errors=True, skill_desc="GoToGripper"):
                if not self._with_gripper:
                    raise AttributeError("'FrankaArm' object has no attribute '_gripper_move_client'")
                if width < C.GRIPPER_WIDTH_MIN or width > C.GRIPPER_WIDTH_MAX:
                    raise ValueError(f"gripper width must be within the gripper limits of {C.GRIPPER_WIDTH_MIN} and {C.GRIPPER_WIDTH_MAX}")
                robot.gripper_commands.append(dict(width=width, grasp=grasp, speed=speed, force=force, block=block))
                robot.gripper_goal, robot.gripper_speed = width, speed

            def get_gripper_width(self):
                robot.gripper_width_calls += 1
                return robot.gripper_width

        m = types.ModuleType("frankapy")
        m.FrankaArm, m.FrankaConstants = FrankaArm, FrankaConstants
        m.SensorDataMessageType = types.SimpleNamespace(POSE_POSITION=POSE_POSITION, SHOULD_TERMINATE=11)
        return m


@pytest.fixture
def franka(monkeypatch) -> FakeFranka:
    """Install the fake vendor modules (tests only) and return the fake robot."""
    ros = FakeROS()
    robot = FakeFranka(ros)
    frankapy = robot.module()
    proto = types.ModuleType("frankapy.proto")
    proto.PosePositionSensorMessage = PosePositionSensorMessage
    proto_utils = types.ModuleType("frankapy.proto_utils")
    proto_utils.sensor_proto2ros_msg, proto_utils.make_sensor_group_msg = sensor_proto2ros_msg, make_sensor_group_msg
    frankapy.proto, frankapy.proto_utils = proto, proto_utils
    fim, fim_msg = types.ModuleType("franka_interface_msgs"), types.ModuleType("franka_interface_msgs.msg")
    fim_msg.SensorData, fim_msg.SensorDataGroup = SensorData, SensorDataGroup
    sm, sm_msg = types.ModuleType("sensor_msgs"), types.ModuleType("sensor_msgs.msg")
    sm_msg.JointState = JointState
    autolab = types.ModuleType("autolab_core")
    autolab.RigidTransform = RigidTransform
    for name, mod in {
        "rospy": ros.module(), "frankapy": frankapy, "frankapy.proto": proto, "frankapy.proto_utils": proto_utils,
        "franka_interface_msgs": fim, "franka_interface_msgs.msg": fim_msg, "sensor_msgs": sm,
        "sensor_msgs.msg": sm_msg, "autolab_core": autolab,
    }.items():
        monkeypatch.setitem(sys.modules, name, mod)
    ros.subs.setdefault("/franka_ros_interface/sensor", []).append(robot.on_sensor)
    return robot


class Clock:
    def __init__(self):
        self.t = 0.0

    def __call__(self) -> float:
        return self.t


def make_recipe(**robot: Any):
    """The shipped hardware template with robot fields (and settings) overridden."""
    data = yaml.safe_load((RECIPES_DIR / "franka_template.yaml").read_text())
    settings = robot.pop("settings", None)
    data["robot"].update(robot)
    if settings is not None:
        data["robot"]["settings"] = settings
    return parse_recipe(data, "test")


def backend(recipe=None, clock=None, **kw):
    from democollect.robots.frankapy_backend import FrankaPyBackend

    return FrankaPyBackend(recipe or make_recipe(settings={}), clock=clock or Clock(), **kw)


def q_xyzw(axis, angle_deg) -> np.ndarray:
    return quat_from_axis_angle(axis, math.radians(angle_deg))


# A gripper-down goal: 180 deg about x, then 30 deg about the world z.
GOAL_Q = quat_multiply(q_xyzw([0, 0, 1], 30), q_xyzw([1, 0, 0], 180))
GOAL = Pose([0.5, 0.1, 0.3], GOAL_Q)


def _same_rotation_wxyz(a, b) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    return bool(np.allclose(a, b, atol=1e-9) or np.allclose(a, -b, atol=1e-9))


# --- tests ---------------------------------------------------------------------------

def test_missing_frankapy_gives_clear_error(monkeypatch) -> None:
    monkeypatch.setitem(sys.modules, "frankapy", None)  # import frankapy -> ImportError
    with pytest.raises(BackendUnavailable, match="needs FrankaPy and ROS: see docs/hardware.md"):
        backend()


def test_protocols_and_template(franka: FakeFranka) -> None:
    b = backend(load_recipe("franka_template"))
    assert isinstance(b, RobotBackend) and isinstance(b.arm, Arm) and isinstance(b.gripper, Gripper)
    assert b.name == "frankapy"
    assert franka.arm_kwargs == dict(rosnode_name="democollect_station", robot_num=1, with_gripper=True)
    assert franka.joint_moves[-1]["joints"] == load_recipe("franka_template").robot.home_joints  # home_on_start
    assert b.arm.get_joint_positions().shape == (7,) and b.arm.get_joint_velocities().shape == (7,)


def test_go_to_pose_streams_position_and_w_first_quaternion(franka: FakeFranka) -> None:
    b = backend()
    b.arm.go_to_pose(GOAL)
    (skill,) = franka.skills
    assert skill["dynamic"] and skill["duration"] == 1000.0 and skill["buffer_time"] == 10.0
    # the skill starts where the arm is (no jump), the goal follows as a streamed message
    assert np.allclose(skill["pose"], FrankaConstants.HOME_POSE.matrix)
    (msg,) = franka.decoded
    assert msg["id"] == 1 and msg["timestamp"] >= 0.0
    assert np.allclose(msg["position"], GOAL.position)
    x, y, z, w = GOAL_Q
    assert _same_rotation_wxyz(msg["quaternion"], [w, x, y, z])
    assert not _same_rotation_wxyz(msg["quaternion"], GOAL_Q)  # not (x, y, z, w)
    franka.step(0.01)
    b.arm.go_to_pose(GOAL)
    assert [m["id"] for m in franka.decoded] == [1, 2]
    assert franka.decoded[1]["timestamp"] > franka.decoded[0]["timestamp"]
    assert len(franka.skills) == 1  # one skill, many goals


def test_get_pose_round_trip(franka: FakeFranka) -> None:
    b = backend()
    # FrankaPy's home pose (tool frame at the fingertip centre) is reported as our EE unchanged
    home = b.arm.get_pose()
    assert np.allclose(home.position, [0.3069, 0, 0.4867])
    assert quat_angle(home.orientation, q_xyzw([1, 0, 0], 180)) < 1e-9
    b.arm.go_to_pose(GOAL)
    franka.step(0.01)
    got = b.arm.get_pose()
    assert got.distance(GOAL) < 1e-9 and got.angle_to(GOAL) < 1e-9


def test_frame_offsets(franka: FakeFranka) -> None:
    base = Pose([0.1, -0.2, 0.05], q_xyzw([0, 0, 1], 90))
    offset = Pose([0.0, 0.0, 0.02], q_xyzw([0, 0, 1], 45))
    recipe = make_recipe(
        base_pose={"position": base.position.tolist(), "orientation": base.orientation.tolist()},
        settings={"tool_offset_z": 0.02, "tool_offset_yaw_deg": 45.0},
    )
    b = backend(recipe)
    b.arm.go_to_pose(GOAL)
    # what FrankaPy must be given: base^-1 * goal * offset^-1, by plain 4x4 algebra
    expected = np.linalg.inv(base.matrix()) @ GOAL.matrix() @ np.linalg.inv(offset.matrix())
    msg = franka.decoded[-1]
    assert np.allclose(msg["position"], expected[:3, 3])
    assert _same_rotation_wxyz(msg["quaternion"], _wxyz_from_matrix(expected[:3, :3]))
    franka.step(0.01)
    got = b.arm.get_pose()
    assert got.distance(GOAL) < 1e-9 and got.angle_to(GOAL) < 1e-9


def test_gripper_clamped_and_not_resent(franka: FakeFranka) -> None:
    b = backend(make_recipe(gripper_max_width=0.06, settings={"gripper_speed": 0.1, "gripper_force": 40.0}))
    assert b.gripper.max_width == 0.06
    b.gripper.goto_gripper(0.2)
    b.gripper.goto_gripper(-0.01)
    assert [c["width"] for c in franka.gripper_commands] == [0.06, 0.0]
    assert all(c["block"] is False and c["speed"] == 0.1 and c["force"] == 40.0 for c in franka.gripper_commands)
    b.gripper.goto_gripper(0.0004)  # within the deadband of the last goal
    assert len(franka.gripper_commands) == 2
    with pytest.raises(ValueError, match="not finite"):
        b.gripper.goto_gripper(float("nan"))
    assert len(franka.gripper_commands) == 2


def test_gripper_max_width_capped_by_frankapy(franka: FakeFranka) -> None:
    b = backend(make_recipe(gripper_max_width=0.1, settings={}))
    assert b.gripper.max_width == 0.08  # FrankaConstants.GRIPPER_WIDTH_MAX
    b.gripper.goto_gripper(0.1)
    assert franka.gripper_commands[-1]["width"] == 0.08


def test_gripper_moves_and_width_is_read_from_joint_states(franka: FakeFranka) -> None:
    b = backend(make_recipe(settings={"gripper_speed": 0.1}))
    assert b.gripper.get_gripper_width() == pytest.approx(0.08)  # no joint state yet: asks FrankaPy
    calls = franka.gripper_width_calls
    b.gripper.goto_gripper(0.02)
    widths = []
    for _ in range(10):
        franka.step(0.1)
        widths.append(b.gripper.get_gripper_width())
    assert franka.gripper_width_calls == calls  # the subscription answers, no blocking wait_for_message
    assert widths[0] == pytest.approx(0.07) and widths[-1] == pytest.approx(0.02)
    assert all(a >= c for a, c in zip(widths, widths[1:]))


def test_gripper_width_from_frankapy_when_asked(franka: FakeFranka) -> None:
    b = backend(make_recipe(settings={"gripper_state_topic": "frankapy"}))
    franka.step(0.1)
    b.gripper.get_gripper_width()
    assert franka.gripper_width_calls == 1


def test_grasp_when_closing_if_configured(franka: FakeFranka) -> None:
    b = backend(make_recipe(settings={"gripper_grasp": True}))
    b.gripper.goto_gripper(0.08)
    b.gripper.goto_gripper(0.01)
    b.gripper.goto_gripper(0.05)
    assert [c["grasp"] for c in franka.gripper_commands] == [False, True, False]


def test_hold_streams_the_current_pose(franka: FakeFranka) -> None:
    b = backend()
    b.arm.go_to_pose(GOAL)
    franka.step(0.01)
    pushed = np.eye(4)
    pushed[:3, :3] = _matrix_from_wxyz(np.array([0.0, 1.0, 0.0, 0.0]))
    pushed[:3, 3] = [0.45, -0.05, 0.25]
    franka.o_t_ee = pushed  # someone pushed the arm (impedance control gives way)
    franka.desired = None
    b.arm.hold()
    msg = franka.decoded[-1]
    assert np.allclose(msg["position"], [0.45, -0.05, 0.25])
    assert _same_rotation_wxyz(msg["quaternion"], [0.0, 1.0, 0.0, 0.0])
    assert b.arm.goal.distance(b.arm.get_pose()) < 1e-12


def test_nan_goal_refused_and_nothing_sent(franka: FakeFranka) -> None:
    b = backend()
    with pytest.raises(ValueError, match="not finite"):
        b.arm.go_to_pose(Pose([0.5, float("nan"), 0.3], GOAL_Q))
    assert franka.skills == [] and franka.decoded == []


def test_close_stops_the_skill(franka: FakeFranka) -> None:
    b = backend()
    b.arm.go_to_pose(GOAL)
    assert franka.in_skill
    b.close()
    assert not franka.in_skill and franka.stops == 1
    b.close()  # safe twice
    assert franka.stops == 1
    assert all(p.unregistered for p in franka.ros.pubs)
    assert franka.on_sensor in franka.ros.subs["/franka_ros_interface/sensor"]  # only ours were dropped
    assert not franka.ros.subs.get("/franka_gripper_1/joint_states")


def test_skill_restarted_when_its_time_is_up_or_it_ended(franka: FakeFranka) -> None:
    clock = Clock()
    b = backend(make_recipe(settings={"pose_duration_s": 5.0, "buffer_time_s": 1.0, "skill_check_s": 0.5}), clock)
    b.arm.go_to_pose(GOAL)
    clock.t = 3.0
    b.arm.go_to_pose(GOAL)
    assert b.arm.skill_starts == 1
    clock.t = 5.5  # past pose_duration_s: stopped and started afresh before FrankaPy ends it
    b.arm.go_to_pose(GOAL)
    assert b.arm.skill_starts == 2 and franka.stops == 1
    assert franka.decoded[-1]["id"] == 1  # ids count from the new skill
    franka.in_skill = False  # ended by itself (a reflex, an error)
    clock.t = 6.2
    b.arm.go_to_pose(GOAL)
    assert b.arm.skill_starts == 3 and franka.ignored_messages == 0


def test_advance_does_nothing(franka: FakeFranka) -> None:
    b = backend()
    before = b.arm.get_pose()
    b.advance(0.5)
    assert franka.skills == [] and franka.decoded == [] and franka.gripper_commands == []
    assert b.arm.get_pose().distance(before) == 0.0


def test_impedances_passed_when_set(franka: FakeFranka) -> None:
    b = backend(make_recipe(settings={"translational_stiffness": 400.0}))
    b.arm.go_to_pose(GOAL)
    assert franka.skills[0]["cartesian_impedances"] == [400.0, 400.0, 400.0, 50.0, 50.0, 50.0]


@pytest.mark.parametrize(
    "settings, match",
    [({"pose_duraton_s": 3.0}, "robot.settings.pose_duraton_s: unknown field"),
     ({"robot_num": "one"}, "robot.settings.robot_num: Input should be a valid integer"),
     ({"pose_duration_s": 0.0}, "robot.settings.pose_duration_s: Input should be greater than 0"),
     ({"gripper_grasp": 1}, "robot.settings.gripper_grasp: Input should be a valid boolean"),
     ({"gripper_force": float("inf")}, "robot.settings.gripper_force: Input should be a finite number"),
     ({"hand_speed": 5000}, "robot.settings.hand_speed: Input should be less than or equal to 1000"),
     ({"finger_force": 10.0}, "robot.settings.finger_force: unknown field")],  # a sim_panda key
)
def test_bad_settings_named_at_load(franka: FakeFranka, settings: dict, match: str) -> None:
    with pytest.raises(RecipeError, match=match):
        make_recipe(settings=settings)
    assert franka.skills == []  # nothing was built


def test_hand_and_joints_checked_at_load() -> None:
    with pytest.raises(RecipeError, match="robot.hand: Input should be 'parallel' or 'five_finger'"):
        make_recipe(hand="three_finger")
    with pytest.raises(RecipeError, match="robot.home_joints: .*6 values; this backend's arm has 7 joints"):
        make_recipe(home_joints=[0.0] * 6)
    with pytest.raises(RecipeError, match="panda_joint4 at 0.5 is outside its limits"):
        make_recipe(home_joints=[0.0, 0.0, 0.0, 0.5, 0.0, 1.0, 0.0])


def test_joint_names_from_the_settings(franka: FakeFranka) -> None:
    b = backend()
    assert b.arm.joint_names == tuple(f"panda_joint{i}" for i in range(1, 8))
    assert b.arm.joint_limits.shape == (7, 2) and b.arm.joint_limits[3, 1] == pytest.approx(-0.0698)
    assert b.arm.get_joint_positions().shape == (len(b.arm.joint_names),)


def test_five_finger_hand_in_place_of_the_gripper(franka: FakeFranka) -> None:
    class StubHand:
        def __init__(self):
            self.bends = np.zeros(5)
            self.closed = False

        def set_finger_bends(self, bends):
            self.bends = np.asarray(bends, dtype=float)

        def get_finger_bends(self):
            return self.bends.copy()

        def close(self):
            self.closed = True

    hand = StubHand()
    b = backend(make_recipe(hand="five_finger", settings={}), hand=hand)
    assert franka.arm_kwargs["with_gripper"] is False and b.hand is hand
    b.gripper.goto_gripper(0.02)
    assert np.allclose(hand.bends, 0.75) and b.gripper.get_gripper_width() == pytest.approx(0.02)
    assert franka.gripper_commands == []
    b.close()
    assert hand.closed
