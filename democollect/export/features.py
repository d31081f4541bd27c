"""The LeRobot feature specs of an export, with a name for every vector element.

The layout (docs/export.md has the table):

- `observation.state` (8 + joints): end-effector position x, y, z, orientation qx, qy,
  qz, qw, gripper width, joint positions 1..n — all measured (`/robot/state`); n is the
  joint count of the recipe's backend (its registered settings), 7 for the Panda (15 values);
- `action` (8): goal end-effector position, orientation, goal gripper width — the
  command in force (`/robot/command`, after safety); with a five-finger hand in the recipe
  (`hand:`, or `robot.hand: five_finger`) 5 more: the finger bends in force
  (`/hand/command`), `hand.thumb` .. `hand.little`, 0 open .. 1 closed;
- `observation.environment_state` (8 per object and per target): for each of the recipe's
  objects, then each of its targets, in recipe order, its pose x, y, z, qx, qy, qz, qw and
  a visible flag (1.0 / 0.0) — the targets too, since a task's success depends on them;
- `observation.images.<camera>`: video (height, width, 3) for each recorded camera.

Every quaternion is in one fixed hemisphere (`QUAT_REFERENCE` for the end effector, each
object's or target's nominal recipe orientation for theirs): q and -q are the same
rotation, and a rule of the instant alone (not of the episode's history) is one a policy
can learn and the gym env (democollect/learning) applies the same way.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from democollect.recipes import Recipe
from democollect.tasks.layout import nominal_targets

STATE = "observation.state"
ACTION = "action"
ENVIRONMENT = "observation.environment_state"
IMAGE_PREFIX = "observation.images."

POSE_NAMES = ("x", "y", "z", "qx", "qy", "qz", "qw")

# The end effector's reference orientation (x, y, z, w): the tool pointing straight down,
# the nominal orientation of a table-top task (the Panda's home pose is within 45 deg of it).
# Its w is about 0, so the w >= 0 of the recorded poses flips sign at random: the export
# puts every end-effector quaternion in the hemisphere of this one instead.
QUAT_REFERENCE: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)


def state_names(n_joints: int) -> tuple[str, ...]:
    """The names of observation.state for an arm of `n_joints` joints."""
    return (*(f"ee.{n}" for n in POSE_NAMES), "gripper.width", *(f"joint_{i}.pos" for i in range(1, n_joints + 1)))


STATE_NAMES: tuple[str, ...] = state_names(7)  # a 7-joint arm's (the Panda backends')
ACTION_NAMES: tuple[str, ...] = (*(f"ee.{n}" for n in POSE_NAMES), "gripper.width")
FINGERS: tuple[str, ...] = ("thumb", "index", "middle", "ring", "little")  # link.messages.FINGER_NAMES' order
HAND_ACTION_NAMES: tuple[str, ...] = tuple(f"hand.{f}" for f in FINGERS)


def recipe_has_hand(recipe: Recipe) -> bool:
    """Whether the recipe's finger bends drive a five-finger hand (then the action has them)."""
    return recipe.hand is not None or recipe.robot.hand == "five_finger"
PER_OBJECT = len(POSE_NAMES) + 1  # pose + visible flag


def object_names(key: str) -> list[str]:
    """The 8 environment-state names of one object: its pose and visible flag."""
    return [*(f"{key}.{n}" for n in POSE_NAMES), f"{key}.visible"]


def image_key(camera: str) -> str:
    """The feature name of a camera's video."""
    return f"{IMAGE_PREFIX}{camera}"


@dataclass(frozen=True)
class CameraShape:
    """A recorded camera and the size of its frames (pixels)."""

    name: str
    height: int
    width: int


@dataclass(frozen=True)
class ExportLayout:
    """What one dataset holds: the objects (in order) and cameras every episode must match."""

    object_keys: tuple[str, ...]
    cameras: tuple[CameraShape, ...]
    robot_type: str
    n_joints: int  # joint positions in observation.state
    hand: bool = False  # five finger bends in the action
    target_keys: tuple[str, ...] = ()  # after the objects in observation.environment_state

    @classmethod
    def from_recipe(cls, recipe: Recipe, cameras: list[CameraShape] | tuple[CameraShape, ...] = ()) -> "ExportLayout":
        """The layout of a recipe's episodes, with the cameras found in the recordings; joints from its backend."""
        return cls(tuple(recipe.object_keys), tuple(cameras), recipe.robot.robot_type, recipe.robot.n_joints,
                   recipe_has_hand(recipe), tuple(t.key for t in recipe.targets))

    @property
    def entry_keys(self) -> tuple[str, ...]:
        """The keys of observation.environment_state, 8 columns each: the objects, then the targets."""
        return self.object_keys + self.target_keys

    @property
    def action_names(self) -> tuple[str, ...]:
        """Names of action."""
        return ACTION_NAMES + (HAND_ACTION_NAMES if self.hand else ())

    @property
    def state_names(self) -> tuple[str, ...]:
        """Names of observation.state."""
        return state_names(self.n_joints)

    @property
    def environment_names(self) -> list[str]:
        """Names of observation.environment_state, object by object, then target by target."""
        return [n for key in self.entry_keys for n in object_names(key)]

    def features(self) -> dict[str, dict]:
        """The `features` dict for LeRobotDataset.create."""
        out: dict[str, dict] = {
            STATE: {"dtype": "float32", "shape": (len(self.state_names),), "names": list(self.state_names)},
            ACTION: {"dtype": "float32", "shape": (len(self.action_names),), "names": list(self.action_names)},
        }
        if self.entry_keys:
            env = self.environment_names
            out[ENVIRONMENT] = {"dtype": "float32", "shape": (len(env),), "names": env}
        for cam in self.cameras:
            out[image_key(cam.name)] = {
                "dtype": "video",
                "shape": (cam.height, cam.width, 3),
                "names": ["height", "width", "channels"],
            }
        return out

    def describe(self) -> str:
        """Short text for error messages: objects and cameras."""
        cams = ", ".join(f"{c.name} {c.width}x{c.height}" for c in self.cameras) or "none"
        hand = ", five-finger hand" if self.hand else ""
        targets = f", targets [{', '.join(self.target_keys)}]" if self.target_keys else ""
        return (f"robot {self.robot_type} ({self.n_joints} joints{hand}), objects [{', '.join(self.object_keys)}]"
                f"{targets}, cameras [{cams}]")


def nominal_orientations(recipe: Recipe, keys: tuple[str, ...]) -> np.ndarray:
    """(len(keys), 4) the recipe's nominal orientation of each object or target key: its quaternion hemisphere."""
    targets = nominal_targets(recipe)
    out = []
    for key in keys:
        pose = targets[key] if key in targets else recipe.object(key).pose.to_pose()
        out.append(pose.orientation)
    return np.asarray(out, dtype=float).reshape(-1, 4)
