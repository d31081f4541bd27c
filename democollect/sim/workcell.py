"""The sim workcell: a headless pybullet world with a table, the Panda, the recipe's blocks
and its targets (translucent, visual-only boxes).

Reproducible: `reset(seed)` builds the world anew (about 0.1 s) and places everything from
the layout the recipe's `Task` (democollect/tasks) draws from the seed, so the same seed and the same commands give the same
trajectory bit for bit. The workcell is also the robot's `SimWorld`: a snapshot of the
robot (`robot.sim_snapshot()`) holds the target poses too, and restoring one rebuilds
this world first.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from democollect.geometry import Pose
from democollect.recipes import CameraSpec, Recipe
from democollect.robots.sim_panda import SimPandaBackend
from democollect.sim import camera as _camera
from democollect.sim import tag_blocks
from democollect.sim.bullet import BulletClient
from democollect.tasks import Task
from democollect.vision import camera_model
from democollect.vision.tag_map import face_tags

GRAVITY = 9.81
TABLE_EXTENT = ((-0.3, 1.1), (-0.6, 0.6))  # m, x and y range of the table top
TABLE_THICKNESS = 0.05
TABLE_FRICTION = 0.6
SOLVER_ITERATIONS = 20
SETTLE_S = 0.1  # physics time after placing objects, before the episode starts


class Workcell:
    """A recipe's scene in pybullet, with the sim Panda as `robot`."""

    def __init__(self, recipe: Recipe, seed: int = 0, ik_hz: float | None = None, task: Task | None = None) -> None:
        if task is not None and task.recipe != recipe:
            raise ValueError(f"task is of recipe {task.recipe.name!r}, the workcell's is {recipe.name!r}")
        self.recipe = recipe
        self.task = task if task is not None else Task(recipe)  # the layout and the success conditions
        self.physics_dt = 1.0 / recipe.rates.physics_hz
        self.client = BulletClient()
        self._ik_hz = ik_hz if ik_hz is not None else recipe.rates.control_hz
        self.robot: SimPandaBackend | None = None
        self._build()
        self._targets: dict[str, Pose] = {}
        self.seed = seed
        self._rng = np.random.default_rng(seed)
        self.reset(seed)

    # --- building --------------------------------------------------------------------
    def _build(self) -> None:
        """Build the world from nothing (same bodies, same ids, same order every time)."""
        c = self.client
        c.resetSimulation()
        c.setGravity(0.0, 0.0, -GRAVITY)
        c.setTimeStep(self.physics_dt)
        # 20 solver iterations (pybullet's default is 50) hold a grasped block just as well
        # and make a physics step ~20% cheaper
        iterations = int(self.recipe.robot.settings.get("solver_iterations", SOLVER_ITERATIONS))
        c.setPhysicsEngineParameter(deterministicOverlappingPairs=1, numSolverIterations=iterations)
        self._build_table()
        if self.robot is None:
            self.robot = SimPandaBackend(c, self.recipe.robot, self.recipe.rates.physics_hz, self._ik_hz)
            self.robot.world = self
        else:
            self.robot.reload()  # the same backend object: callers may hold on to it
        self._object_ids = {
            o.key: self._add_block(o.size, o.color, o.mass, o.friction, tags=face_tags(o))
            for o in self.recipe.objects
        }
        self._target_ids = {t.key: self._add_block(t.size, t.color) for t in self.recipe.targets}
        self._fresh = True

    def _build_table(self) -> None:
        c = self.client
        (x0, x1), (y0, y1) = TABLE_EXTENT
        half = [(x1 - x0) / 2, (y1 - y0) / 2, TABLE_THICKNESS / 2]
        top = self.recipe.table_height
        self.table = c.createMultiBody(
            baseMass=0.0,
            baseCollisionShapeIndex=c.createCollisionShape(c.GEOM_BOX, halfExtents=half),
            baseVisualShapeIndex=c.createVisualShape(c.GEOM_BOX, halfExtents=half, rgbaColor=[0.78, 0.66, 0.5, 1.0]),
            basePosition=[(x0 + x1) / 2, (y0 + y1) / 2, top - TABLE_THICKNESS / 2],
        )
        c.changeDynamics(self.table, -1, lateralFriction=TABLE_FRICTION)
        # a floor well below, so a dropped block comes to rest instead of falling forever
        # (a box, not a plane: a plane's endless bounding box would pair with every link)
        self.floor = c.createMultiBody(
            baseMass=0.0,
            baseCollisionShapeIndex=c.createCollisionShape(c.GEOM_BOX, halfExtents=[3.0, 3.0, 0.05]),
            basePosition=[0.0, 0.0, top - 0.8],
        )

    def _add_block(self, size, color, mass: float = 0.0, friction: float | None = None, tags=None) -> int:
        """A box body; without friction it is a visual-only marker (a target).

        `tags` (vision.tag_map.FaceTag list): the block is a mesh printed with its tags.
        """
        c = self.client
        half = [s / 2 for s in size]
        if tags is None:
            visual = c.createVisualShape(c.GEOM_BOX, halfExtents=half, rgbaColor=list(color))
        else:
            visual = tag_blocks.tagged_visual(c, tags, list(size), color)
        if friction is None:
            return c.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=-1, baseVisualShapeIndex=visual)
        body = c.createMultiBody(
            baseMass=mass,
            baseCollisionShapeIndex=c.createCollisionShape(c.GEOM_BOX, halfExtents=half),
            baseVisualShapeIndex=visual,
            useMaximalCoordinates=True,  # a plain rigid body: much cheaper than a floating-base multibody
        )
        if tags is not None:
            tag_blocks.add_tag_texture(c, body, tags, list(size), color)
        # A block left alone sleeps (no contact solving) until something touches it.
        c.changeDynamics(
            body, -1, lateralFriction=friction, spinningFriction=0.002, rollingFriction=0.0, restitution=0.0,
            activationState=c.ACTIVATION_STATE_ENABLE_SLEEPING,
        )
        return body

    # --- episode ---------------------------------------------------------------------
    def reset(self, seed: int | None = None) -> None:
        """Home the arm, open the gripper, place objects and targets from a fresh random layout.

        With a seed the layout (and so the episode) is a function of that seed alone;
        without one the workcell's generator continues.
        """
        if seed is not None:
            self.seed = seed
            self._rng = np.random.default_rng(seed)
        # A new world every episode: pybullet's restoreState keeps contact caches and motor
        # warm starts, which made replays of one seed drift apart by ~1e-5 m.
        if not self._fresh:
            self._build()
        self._fresh = False
        layout = self.task.sample_layout(self._rng)
        self._targets = dict(layout.targets)
        for key, pose in layout.objects.items():
            self._place(self._object_ids[key], pose)
        for key, pose in self._targets.items():
            self._place(self._target_ids[key], pose)
        self.robot.reset()
        self.robot.advance(SETTLE_S)
        self.robot.reset_clock()

    def _place(self, body: int, pose: Pose) -> None:
        c = self.client
        c.resetBasePositionAndOrientation(body, pose.position.tolist(), pose.orientation.tolist())
        c.resetBaseVelocity(body, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
        c.changeDynamics(body, -1, activationState=c.ACTIVATION_STATE_WAKE_UP)

    # --- the robot's SimWorld (snapshots) -----------------------------------------------
    def rebuild_world(self) -> None:
        """Clear the world and build the same bodies again, unplaced (a snapshot restore places them)."""
        self._build()
        self._fresh = False  # the next reset builds anew, as after any episode

    def world_state(self) -> dict[str, Any]:
        """The target poses (pybullet holds every body's pose; the workcell keeps the targets' too)."""
        return {"targets": {key: pose.to_list() for key, pose in self._targets.items()}}

    def set_world_state(self, state: dict[str, Any]) -> None:
        """Put back `world_state()` (the target bodies themselves are in pybullet's snapshot)."""
        self._targets = {
            key: Pose.trusted(np.asarray(v[:3], dtype=float), np.asarray(v[3:], dtype=float))
            for key, v in state["targets"].items()
        }

    @property
    def time(self) -> float:
        """Simulated seconds since the last reset."""
        return self.robot.time

    # --- state -----------------------------------------------------------------------
    def object_poses(self) -> dict[str, Pose]:
        """Poses of the recipe's objects, by key, in recipe order."""
        out = {}
        for key, body in self._object_ids.items():
            p, q = self.client.getBasePositionAndOrientation(body)
            out[key] = Pose(p, q)
        return out

    def object_velocities(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """(linear m/s, angular rad/s) world-frame velocity of each object, by key."""
        out = {}
        for key, body in self._object_ids.items():
            v, w = self.client.getBaseVelocity(body)
            out[key] = (np.asarray(v, dtype=float), np.asarray(w, dtype=float))
        return out

    def target_poses(self) -> dict[str, Pose]:
        """Poses of the recipe's targets, by key, in recipe order."""
        return dict(self._targets)

    def set_object_pose(self, key: str, pose: Pose) -> None:
        """Move an object (or a target) to a pose, at rest; for replay."""
        if key in self._object_ids:
            self._place(self._object_ids[key], pose)
        elif key in self._target_ids:
            self._targets[key] = pose
            self._place(self._target_ids[key], pose)
        else:
            raise KeyError(f"no object or target {key!r} in recipe {self.recipe.name!r}")

    def poses(self) -> dict[str, Pose]:
        """Objects and targets together, as the success conditions want them."""
        return {**self.object_poses(), **self._targets}

    def is_success(self) -> bool:
        """True when every success condition of the recipe holds now."""
        return self.task.is_success(self.poses())

    def held_objects(self) -> list[str]:
        """Keys of the objects the robot touches now (held, or pushed), in recipe order."""
        return [key for key, body in self._object_ids.items()
                if self.client.getContactPoints(bodyA=self.robot.body, bodyB=body)]

    def is_released_success(self) -> bool:
        """Success as a recording labels it: the conditions hold and the robot has let go (touches no object)."""
        return self.is_success() and not self.held_objects()

    def success_details(self) -> list[str]:
        """One readable line per success condition (for reports)."""
        return self.task.success_details(self.poses())

    def link_pose(self, link: str, t_ns: int | None = None) -> Pose:
        """World pose of a robot link cameras mount on: "ee", the end effector (now; `t_ns` is not needed)."""
        if link != "ee":
            raise KeyError(f"no robot link {link!r} to mount a camera on (cameras mount on 'ee')")
        return self.robot.arm.get_pose()

    def camera_in_world(self, camera: CameraSpec) -> Pose:
        """World pose of a recipe camera's optical frame now (a wrist camera follows the end effector)."""
        return camera_model.camera_in_world(camera, self.link_pose("ee") if camera.mount == "ee" else None)

    def render(self, camera: CameraSpec, show_targets: bool = False) -> np.ndarray:
        """HxWx3 uint8 RGB image from a recipe camera (a wrist camera from where the hand is now).

        Targets exist only in the headset, so by default a camera does not see them, as a
        real camera would not. They are visual-only bodies: moving them aside for the
        render changes nothing in the physics.
        """
        pose = self.camera_in_world(camera) if camera.mount != "world" else None
        if show_targets or not self._target_ids:
            return _camera.render(self.client, camera, pose)
        for i, body in enumerate(self._target_ids.values()):
            self._place(body, Pose([0.0, 0.0, -100.0 - i]))
        try:
            return _camera.render(self.client, camera, pose)
        finally:
            for key, body in self._target_ids.items():
                self._place(body, self._targets[key])

    def close(self) -> None:
        """Disconnect the simulation (safe to call twice)."""
        self.robot.close()
