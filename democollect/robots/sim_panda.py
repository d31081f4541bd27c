"""The simulated Franka Panda (pybullet_data's URDF) behind the Arm / Gripper protocols.

The arm tracks its goal like a real arm does, never by teleporting: at the IK rate a
closed-loop damped-least-squares step (pybullet's Jacobian at the measured joint state,
with a null-space pull toward the home joints) gives joint targets inside the joint
limits, and the joint motors track them in POSITION_CONTROL capped at the recipe's
`max_joint_velocity`. pybullet's own null-space `calculateInverseKinematics` was
measured to leave a ~2 mm bias at the goal (its rest-pose pull is not projected out);
the closed loop here converges to well under a millimetre.

`SimPandaBackend.sim_snapshot()` captures everything that decides the trajectory from
then on and `restore_snapshot()` puts it back, so a replay can run the recorded physics
again bit for bit (see the method's docstring for what is captured and why the live
world is re-based on its own snapshot).

The end-effector frame is the Panda's grasp-target link, between the fingertips; its z
axis points out of the hand (down, when the gripper points at the table) and the
fingers open along its y axis.
"""

from __future__ import annotations

import math
import os
import tempfile
from typing import Any, Protocol

import numpy as np
import orjson

from democollect.geometry import Pose
from democollect.robots.settings import RobotSettings
from democollect.robots.settings_sim_panda import SimPandaOptions

PANDA_URDF = "franka_panda/panda.urdf"
ARM_JOINTS = list(range(7))
_N_ARM = len(ARM_JOINTS)
FINGER_JOINTS = (9, 10)
EE_LINK = 11  # panda_grasptarget, 0.105 m from the hand flange
ARM_FORCES = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)  # N m, the Panda's joint torque limits
LIMIT_MARGIN = 0.01  # rad kept clear of each joint limit
# Per IK step the task-space error is clipped to these (the linearisation holds; the
# arm then moves at the joint speed limit until close).
MAX_STEP_POS = 0.05  # m
MAX_STEP_ROT = 0.2  # rad
DAMPING = 0.01  # damped-least-squares lambda
NULLSPACE_GAIN = 0.5
POSITION_GAIN = 0.1  # pybullet's default kp of the joint position motors
_ZERO3 = [0.0, 0.0, 0.0]
# A snapshot is this line, a JSON line (the Python-side state), then pybullet's .bullet bytes.
SNAPSHOT_FORMAT = "democollect.sim_panda/1"
_SNAPSHOT_MAGIC = SNAPSHOT_FORMAT.encode("ascii")
_SNAPSHOT_KEYS = {"physics_hz", "ik_hz", "bodies", "time", "steps", "accumulator", "ik_phase", "arm", "gripper",
                  "world"}


def _finite(x: np.ndarray, what: str) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(x)):
        raise ValueError(f"{what} is not finite: {x}")
    return x


def _sim_options(spec: RobotSettings) -> SimPandaOptions:
    """The sim's own settings; the sim's defaults for another backend's recipe (a hardware episode replayed)."""
    return spec.settings if isinstance(spec.settings, SimPandaOptions) else SimPandaOptions()


def _rotation_error(goal_q: tuple, q: tuple) -> tuple[float, float, float]:
    """Axis-angle vector (world frame) rotating orientation q onto goal_q."""
    gx, gy, gz, gw = goal_q
    cx, cy, cz, cw = -q[0], -q[1], -q[2], q[3]  # conjugate of q
    # d = goal * conj(q), as plain floats (this runs in the control loop)
    dx = gw * cx + gx * cw + gy * cz - gz * cy
    dy = gw * cy - gx * cz + gy * cw + gz * cx
    dz = gw * cz + gx * cy - gy * cx + gz * cw
    dw = gw * cw - gx * cx - gy * cy - gz * cz
    if dw < 0:
        dx, dy, dz, dw = -dx, -dy, -dz, -dw
    s = math.sqrt(dx * dx + dy * dy + dz * dz)
    if s < 1e-12:
        return (0.0, 0.0, 0.0)
    k = 2.0 * math.atan2(s, dw) / s
    return (dx * k, dy * k, dz * k)


class SimPandaArm:
    """The Panda's 7 joints tracking a goal end-effector pose (implements robots.base.Arm)."""

    def __init__(self, client, body: int, spec: RobotSettings, physics_dt: float) -> None:
        self._c = client
        self._gains = [POSITION_GAIN] * len(ARM_JOINTS)
        self._max_step = float(spec.max_joint_velocity) * physics_dt / POSITION_GAIN
        self.home = np.asarray(spec.home_joints, dtype=float)
        self.max_joint_velocity = float(spec.max_joint_velocity)
        self.bind(body)
        if np.any(self.home < self.lower) or np.any(self.home > self.upper):
            raise ValueError(f"robot.home_joints {list(self.home)} lie outside the Panda's joint limits")
        self._lo = self.lower + LIMIT_MARGIN
        self._hi = self.upper - LIMIT_MARGIN
        # calculateJacobian wants every movable joint: the 7 of the arm and both fingers
        self._movable = [*ARM_JOINTS, *FINGER_JOINTS]
        self._zeros = [0.0] * len(self._movable)
        self._damp = DAMPING**2 * np.eye(6)
        self._goal: Pose | None = None
        self._targets = self.home.copy()

    def bind(self, body: int) -> None:
        """Drive this Panda body (after the world was rebuilt)."""
        self._body = body
        info = [self._c.getJointInfo(body, j) for j in ARM_JOINTS]
        self.joint_names = tuple(i[1].decode("utf-8") for i in info)
        self.lower = np.array([i[8] for i in info])
        self.upper = np.array([i[9] for i in info])

    @property
    def joint_limits(self) -> np.ndarray:
        """(7, 2) lower and upper joint positions (rad), from the URDF."""
        return np.stack([self.lower, self.upper], axis=1)

    # --- the Arm protocol -------------------------------------------------------------
    def go_to_pose(self, pose: Pose) -> None:
        """Set the goal end-effector pose (world frame); the arm starts tracking it at once."""
        _finite(pose.position, "goal position")
        _finite(pose.orientation, "goal orientation")
        self._set_goal(pose)

    def _set_goal(self, pose: Pose) -> None:
        self._goal = pose
        self._goal_xyz = tuple(pose.position.tolist())
        self._goal_xyzw = tuple(pose.orientation.tolist())

    def get_pose(self) -> Pose:
        """Current end-effector (grasp point) pose in the world frame."""
        s = self._c.getLinkState(self._body, EE_LINK, computeForwardKinematics=True)
        return Pose(s[4], s[5])

    def get_joint_positions(self) -> np.ndarray:
        """Joint positions (rad), shape (7,) (`joint_names`)."""
        return np.array([s[0] for s in self._c.getJointStates(self._body, ARM_JOINTS)])

    def get_joint_velocities(self) -> np.ndarray:
        """Joint velocities (rad/s), shape (7,)."""
        return np.array([s[1] for s in self._c.getJointStates(self._body, ARM_JOINTS)])

    def hold(self) -> None:
        """Stop: the goal becomes the current pose."""
        self._set_goal(self.get_pose())
        self._set_targets(self.get_joint_positions())

    @property
    def goal(self) -> Pose | None:
        """The goal being tracked (None before the first go_to_pose / reset)."""
        return self._goal

    # --- snapshots --------------------------------------------------------------------
    def snapshot_state(self) -> dict[str, Any]:
        """What control() reads besides the pybullet state: the goal and the joint motor targets."""
        goal = None if self._goal is None else [self._goal.position.tolist(), self._goal.orientation.tolist()]
        return {"goal": goal, "targets": self._targets.tolist()}

    def restore_state(self, state: dict[str, Any]) -> None:
        """Put back `snapshot_state()`, bit for bit, and re-issue the motor targets (pybullet does not save them)."""
        goal = state["goal"]
        if goal is None:
            self._goal = None
        else:  # trusted: re-normalising the quaternion could change its last bits
            self._set_goal(Pose.trusted(np.asarray(goal[0], dtype=float), np.asarray(goal[1], dtype=float)))
        self._set_targets(np.asarray(state["targets"], dtype=float))  # already inside the limits: unchanged

    # --- driven by the backend --------------------------------------------------------
    def reset(self) -> None:
        """Put the arm at the home joints, at rest, tracking the home pose."""
        self.set_joint_state(self.home)

    def set_joint_state(self, joints, velocities=None) -> None:  # noqa: ANN001 - 7 floats each
        """Put the arm at these joint positions (and velocities), holding the pose they give.

        A teleport, for resets, replays and renderers; teleoperation goes through go_to_pose.
        """
        q = _finite(np.asarray(joints, dtype=float).reshape(len(ARM_JOINTS)), "joint positions")
        dq = np.zeros(len(ARM_JOINTS)) if velocities is None else _finite(
            np.asarray(velocities, dtype=float).reshape(len(ARM_JOINTS)), "joint velocities")
        for j, qj, vj in zip(ARM_JOINTS, q, dq):
            self._c.resetJointState(self._body, j, float(qj), float(vj))
        self._set_targets(q)
        self._set_goal(self.get_pose())

    def control(self) -> None:
        """One IK step toward the goal from the measured state; sets the joint motor targets.

        Written for speed (it runs at the IK rate, inside the physics loop): plain floats
        for the 3- and 4-vectors, numpy only for the 6x7 algebra.
        """
        goal = self._goal
        if goal is None:
            return
        c, body = self._c, self._body
        q_all = [s[0] for s in c.getJointStates(body, self._movable)]
        _, _, _, _, p, o = c.getLinkState(body, EE_LINK, computeForwardKinematics=True)
        gx, gy, gz = self._goal_xyz
        ex, ey, ez = gx - p[0], gy - p[1], gz - p[2]
        n = math.sqrt(ex * ex + ey * ey + ez * ez)
        if n > MAX_STEP_POS:
            k = MAX_STEP_POS / n
            ex, ey, ez = ex * k, ey * k, ez * k
        rx, ry, rz = _rotation_error(self._goal_xyzw, o)
        n = math.sqrt(rx * rx + ry * ry + rz * rz)
        if n > MAX_STEP_ROT:
            k = MAX_STEP_ROT / n
            rx, ry, rz = rx * k, ry * k, rz * k
        jac_lin, jac_ang = c.calculateJacobian(body, EE_LINK, _ZERO3, q_all, self._zeros, self._zeros)
        jac = np.array(jac_lin + jac_ang)[:, :_N_ARM]
        q = np.array(q_all[:_N_ARM])
        pull = NULLSPACE_GAIN * (self.home - q)
        # dq = J+ e + (I - J+ J) pull = pull + J+ (e - J pull), J+ = J^T (J J^T + l^2 I)^-1
        y = np.linalg.solve(jac @ jac.T + self._damp, np.array([ex, ey, ez, rx, ry, rz]) - jac @ pull)
        self._set_targets(q + pull + jac.T @ y, q)

    def _set_targets(self, targets: np.ndarray, q: np.ndarray | None = None) -> None:
        """Joint motor targets inside the limits, and no further from q than the speed limit allows.

        pybullet's position motor asks for velocity kp * (target - q) / dt; capping the
        step to max_joint_velocity * dt / kp caps the joint speed (one array call instead
        of seven per-joint calls with maxVelocity).
        """
        if q is not None:
            reach = self._max_step
            targets = q + np.minimum(np.maximum(targets - q, -reach), reach)
        self._targets = np.minimum(np.maximum(targets, self._lo), self._hi)
        self._c.setJointMotorControlArray(
            self._body, ARM_JOINTS, self._c.POSITION_CONTROL, targetPositions=self._targets.tolist(),
            forces=ARM_FORCES, positionGains=self._gains,
        )


class SimPandaGripper:
    """The Panda's two fingers as one parallel gripper (implements robots.base.Gripper)."""

    def __init__(self, client, body: int, spec: RobotSettings) -> None:
        self._c = client
        self._body = body
        limit = 2.0 * client.getJointInfo(body, FINGER_JOINTS[0])[9]  # 0.04 m per finger
        self.max_width = float(min(spec.gripper_max_width, limit))
        options = _sim_options(spec)
        self.force = float(options.finger_force)  # N per finger
        self.speed = float(options.finger_speed)  # m/s per finger
        self._goal = self.max_width

    def bind(self, body: int) -> None:
        """Drive this Panda body (after the world was rebuilt)."""
        self._body = body

    def goto_gripper(self, width: float) -> None:
        """Set the goal opening (m), clipped to 0..max_width; closing on an object squeezes it."""
        width = float(width)
        if not math.isfinite(width):
            raise ValueError(f"gripper width is not finite: {width}")
        goal = min(max(width, 0.0), self.max_width)
        if goal != self._goal:  # the motors keep the last command; skip repeating it
            self._goal = goal
            self._command()

    def get_gripper_width(self) -> float:
        """Current opening width (m): the sum of both finger joints."""
        return float(sum(s[0] for s in self._c.getJointStates(self._body, FINGER_JOINTS)))

    @property
    def goal(self) -> float:
        """The goal width being tracked."""
        return self._goal

    def snapshot_state(self) -> dict[str, Any]:
        """The goal width (the finger motors' target)."""
        return {"goal": self._goal}

    def restore_state(self, state: dict[str, Any]) -> None:
        """Put back `snapshot_state()` and re-issue the finger motor targets."""
        self._goal = float(state["goal"])
        self._command()

    def reset(self, width: float | None = None) -> None:
        """Put the fingers at `width` (default fully open), at rest."""
        self._goal = self.max_width if width is None else min(max(float(width), 0.0), self.max_width)
        for j in FINGER_JOINTS:
            self._c.resetJointState(self._body, j, self._goal / 2.0, 0.0)
        self._command()

    def _command(self) -> None:
        for j in FINGER_JOINTS:
            self._c.setJointMotorControl2(
                self._body, j, self._c.POSITION_CONTROL, targetPosition=self._goal / 2.0, force=self.force, maxVelocity=self.speed
            )


class SimWorld(Protocol):
    """The scene around the backend, as a snapshot needs it (the sim Workcell that built the world)."""

    def rebuild_world(self) -> None:
        """Clear the pybullet world and build the same bodies again, in the same order, unplaced."""

    def world_state(self) -> dict[str, Any]:
        """The scene's Python-side state (JSON-able), for a snapshot."""

    def set_world_state(self, state: dict[str, Any]) -> None:
        """Put back `world_state()`."""


class SimPandaBackend:
    """The sim Panda arm + gripper; `advance(dt)` steps the physics (implements robots.base.RobotBackend).

    The backend shares its pybullet client with the workcell that built the scene;
    `close()` disconnects that client (the sim robot is the sim).
    """

    name = "sim_panda"

    def __init__(self, client, spec: RobotSettings, physics_hz: float = 240.0, ik_hz: float | None = None) -> None:
        if physics_hz <= 0:
            raise ValueError(f"physics_hz must be > 0, got {physics_hz}")
        self._c = client
        self.physics_hz = float(physics_hz)
        self.physics_dt = 1.0 / self.physics_hz
        ik_hz = float(_sim_options(spec).get("ik_hz", ik_hz if ik_hz is not None else physics_hz))
        if ik_hz <= 0:
            raise ValueError(f"ik_hz must be > 0, got {ik_hz}")
        self.ik_hz = min(ik_hz, self.physics_hz)
        self.spec = spec
        self.body = self._load()
        self.arm = SimPandaArm(client, self.body, spec, self.physics_dt)
        self.gripper = SimPandaGripper(client, self.body, spec)
        self.time = 0.0  # simulated seconds since reset
        self.steps = 0  # physics steps since reset
        self._accumulator = 0.0
        self._ik_phase = 1.0
        self.world: SimWorld | None = None  # set by the workcell; snapshots need it

    def _load(self) -> int:
        base = self.spec.base_pose.to_pose()
        body = self._c.loadURDF(
            PANDA_URDF, base.position.tolist(), base.orientation.tolist(), useFixedBase=True,
            flags=self._c.URDF_ENABLE_CACHED_GRAPHICS_SHAPES,
        )
        for j in FINGER_JOINTS:
            # high friction, and anchored contacts (without the anchor a carried block creeps out)
            self._c.changeDynamics(body, j, lateralFriction=2.0, spinningFriction=0.01, frictionAnchor=True)
        return body

    def reload(self) -> None:
        """Load the Panda again into a world that was just cleared (`resetSimulation`); then `reset`."""
        self.body = self._load()
        self.arm.bind(self.body)
        self.gripper.bind(self.body)

    def reset(self) -> None:
        """Home the arm, open the gripper, clear the clock."""
        self.arm.reset()
        self.gripper.reset()
        self.time = 0.0
        self.steps = 0
        self._accumulator = 0.0
        self._ik_phase = 1.0

    def reset_clock(self) -> None:
        """Start counting simulated time from zero (the episode starts now)."""
        self.time = 0.0
        self.steps = 0
        self._accumulator = 0.0

    def advance(self, dt: float) -> None:
        """Let dt seconds pass: whole physics steps of physics_dt, the remainder carried over."""
        dt = float(dt)
        if not math.isfinite(dt) or dt < 0:
            raise ValueError(f"advance needs a finite dt >= 0, got {dt}")
        self._accumulator += dt
        n = int((self._accumulator + 1e-9) / self.physics_dt)
        self._accumulator = max(0.0, self._accumulator - n * self.physics_dt)
        for _ in range(n):
            self.step()

    def step(self) -> None:
        """One physics step, with an IK update first when one is due."""
        if self._ik_phase >= 1.0:
            self._ik_phase -= 1.0
            self.arm.control()
        self._ik_phase += self.ik_hz / self.physics_hz
        self._c.stepSimulation()
        self.steps += 1
        self.time = self.steps * self.physics_dt

    # --- snapshots ------------------------------------------------------------------
    @property
    def sim_step(self) -> int:
        """Physics steps done since the last reset or reset_clock (a command applied now acts from the next one)."""
        return self.steps

    def sim_snapshot(self) -> bytes:
        """Everything that decides the trajectory from now on, as bytes for `restore_snapshot`.

        pybullet's own state (its .bullet file: poses and velocities of every body and
        joint, contact manifolds with their warm-start impulses) and the Python side that
        step() and control() read: arm goal and joint motor targets, gripper goal, IK
        phase, step count, clock, and the workcell's (target poses). Motor targets are not
        in pybullet's file; restore re-issues them.

        pybullet cannot put back all a world carries from step to step (sleep timers,
        world-frame inertia, broadphase pairs), and those change the trajectory. So this
        world is re-based on its own snapshot: rebuilt and restored exactly as a replay
        restores it, and the two run on from the same state bit for bit. The rebuild
        costs about 0.1 s (loading the Panda): take snapshots at recording start, between
        physics steps, not inside a control tick.
        """
        state = {
            "format": SNAPSHOT_FORMAT,
            "physics_hz": self.physics_hz,
            "ik_hz": self.ik_hz,
            "bodies": self._c.getNumBodies(),
            "time": self.time,
            "steps": self.steps,
            "accumulator": self._accumulator,
            "ik_phase": self._ik_phase,
            "arm": self.arm.snapshot_state(),
            "gripper": self.gripper.snapshot_state(),
            "world": self._require_world().world_state(),
        }
        with tempfile.TemporaryDirectory(prefix="democollect-snapshot-") as tmp:
            path = os.path.join(tmp, "state.bullet")
            self._c.saveBullet(path)
            with open(path, "rb") as f:
                bullet = f.read()
        data = b"\n".join([_SNAPSHOT_MAGIC, orjson.dumps(state), bullet])
        self.restore_snapshot(data)
        return data

    def restore_snapshot(self, data: bytes) -> None:
        """Put the world and this backend into the state `sim_snapshot()` captured.

        The world is rebuilt first (the workcell's bodies, same recipe), so any workcell
        of the snapshot's recipe will do. Raises ValueError for bytes that are not a
        snapshot of this scene (if pybullet itself refuses them, the world is left
        rebuilt and unplaced: reset it).
        """
        parts = bytes(data).split(b"\n", 2)
        if len(parts) != 3 or not parts[0].startswith(b"democollect."):
            raise ValueError("not a sim_panda snapshot")
        magic, header, bullet = parts
        if magic != _SNAPSHOT_MAGIC:
            raise ValueError(f"snapshot format {magic[:40].decode('ascii', 'replace')!r}, expected {SNAPSHOT_FORMAT!r}")
        try:
            state = orjson.loads(header)
        except orjson.JSONDecodeError:
            state = None
        if not isinstance(state, dict) or not _SNAPSHOT_KEYS <= state.keys():
            raise ValueError("a sim_panda snapshot with a malformed header")
        rates, bodies = (state["physics_hz"], state["ik_hz"]), state["bodies"]
        if rates != (self.physics_hz, self.ik_hz):
            raise ValueError(f"snapshot taken at physics_hz {rates[0]}, ik_hz {rates[1]}; "
                             f"this sim runs at {self.physics_hz}, {self.ik_hz}")
        if self._c.getNumBodies() != bodies:  # a rebuild makes the same bodies again
            raise ValueError(f"snapshot of a scene with {bodies} bodies; this one has {self._c.getNumBodies()}")
        world = self._require_world()
        world.rebuild_world()
        with tempfile.TemporaryDirectory(prefix="democollect-snapshot-") as tmp:
            path = os.path.join(tmp, "state.bullet")
            with open(path, "wb") as f:
                f.write(bullet)
            try:
                self._c.restoreState(fileName=path)
            except Exception as e:  # noqa: BLE001 - pybullet.error
                raise ValueError(f"pybullet could not restore the snapshot: {e}") from None
        self.arm.restore_state(state["arm"])
        self.gripper.restore_state(state["gripper"])
        self.time = float(state["time"])
        self.steps = int(state["steps"])
        self._accumulator = float(state["accumulator"])
        self._ik_phase = float(state["ik_phase"])
        world.set_world_state(state["world"])

    def _require_world(self) -> SimWorld:
        if self.world is None:
            raise RuntimeError("snapshots need the workcell that built this backend's world (backend.world)")
        return self.world

    def close(self) -> None:
        """Disconnect the simulation (safe to call twice)."""
        self._c.disconnect()
