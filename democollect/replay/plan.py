"""What a replay needs, whatever the source: the scene, the start state, the commands, the reference.

A `ReplayPlan` is built from an MCAP recording (here) or a LeRobot dataset episode
(replay/dataset.py) and run in the sim by replay/runner.py. All times in a plan are sim
seconds from the replay's start (t = 0, when the arm is put where the recording started).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from democollect.errors import DemocollectError
from democollect.geometry import Pose
from democollect.recipes import Recipe
from democollect.tasks import Task


class ReplayError(DemocollectError, ValueError):
    """An episode that cannot be replayed; the message says which and why."""


@dataclass(frozen=True)
class Command:
    """A command to re-issue: goal end-effector pose and gripper width, from sim time `t`.

    `step` (timing "steps"): re-issued once the sim has done this many physics steps.
    """

    t: float
    pose: Pose
    gripper_width: float
    step: int | None = None


@dataclass
class ReplayPlan:
    """Everything the runner needs to replay one episode."""

    recipe: Recipe
    source: str  # what was replayed (file, or dataset dir and episode)
    seed: int  # layout seed of the workcell (objects and targets are then placed as recorded)
    objects: dict[str, Pose]  # start pose of each object found in the recording
    targets: dict[str, Pose]  # target poses (empty: the workcell's layout for `seed`)
    start_joints: np.ndarray | None  # (7,) arm joints at t = 0 (None: the recipe's home)
    start_joint_velocities: np.ndarray | None
    start_gripper_width: float | None
    commands: list[Command]  # in time order; a command at t <= 0 is in force from the start
    ref_t: np.ndarray  # (n,) times of the recorded robot states
    ref_ee: np.ndarray  # (n, 3) recorded end-effector positions at ref_t
    ref_gripper: np.ndarray  # (n,) recorded gripper widths at ref_t
    final_objects: dict[str, Pose]  # each object's last recorded pose
    duration_s: float  # the replay runs to here
    timing: str  # how command times were derived ("steps", "ticks", "log", "frames")
    label: str | None = None  # the recording's label, if any
    targets_source: str = "recording"  # where the target poses came from
    dropped: dict[str, int] = field(default_factory=dict)  # malformed messages left out, per stream
    notes: list[str] = field(default_factory=list)  # what the runner should report
    # timing "steps" only: the sim's snapshot at the recording's start, the physics step of each
    # recorded state (ref_t = (ref_steps - ref_steps[0]) * physics_dt), and the step of each
    # object's last recorded pose
    snapshot: bytes | None = None
    ref_steps: np.ndarray | None = None
    final_object_steps: dict[str, int] = field(default_factory=dict)

    @property
    def recorded_success(self) -> bool | None:
        """The recipe's success on the last recorded poses (None when an object was never seen)."""
        poses = {**self.final_objects, **self.targets}
        results = Task(self.recipe).evaluate(poses)
        if any(r.detail.startswith("not seen") for r in results):
            return None
        return all(r.ok for r in results)


def pose_from_dict(d: object) -> Pose:
    """Pose of a recorded {"position": [3], "orientation": [4]}; ValueError if malformed or not finite."""
    if not isinstance(d, dict):
        raise ValueError("pose is not a mapping")
    p = np.asarray(d["position"], dtype=float)
    q = np.asarray(d["orientation"], dtype=float)
    if p.shape != (3,) or q.shape != (4,) or not (np.all(np.isfinite(p)) and np.all(np.isfinite(q))):
        raise ValueError("pose needs a finite position [3] and orientation [4]")
    return Pose(p, q)


def exact_pose_from_dict(d: object) -> Pose:
    """As `pose_from_dict`, but with the recorded floats kept exactly, for exact replays.

    The station sent the arm these very floats; normalising the quaternion again may
    change its last bits, and with them the physics.
    """
    pose_from_dict(d)  # checks shapes, finiteness and that the quaternion has a direction
    position, orientation = d["position"], d["orientation"]  # type: ignore[index]
    return Pose.trusted(np.asarray(position, dtype=float), np.asarray(orientation, dtype=float))


def pose_from_row(v: np.ndarray) -> Pose:
    """Pose of [x, y, z, qx, qy, qz, qw]; ValueError if not finite."""
    v = np.asarray(v, dtype=float)
    if v.shape != (7,) or not np.all(np.isfinite(v)):
        raise ValueError("pose row needs 7 finite numbers")
    return Pose(v[:3], v[3:7])

