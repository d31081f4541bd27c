"""The LeRobot feature specs of an export, with a name for every vector element.

The layout (docs/export.md has the table):

- `observation.state` (8 + joints): end-effector position x, y, z, orientation qx, qy,
  qz, qw, gripper width, joint positions 1..n — all measured (`/robot/state`); n is the
  joint count of the recipe's backend (its registered settings), 7 for the Panda (15 values);
- `action` (8): goal end-effector position, orientation, goal gripper width — the
  command in force (`/robot/command`, after safety); with a five-finger hand in the recipe
  (`hand:`, or `robot.hand: five_finger`) 5 more: the finger bends in force
  (`/hand/command`), `hand.thumb` .. `hand.little`, 0 open .. 1 closed;
- `observation.environment_state` (8 per object): for each of the recipe's objects, in
  recipe order, its pose x, y, z, qx, qy, qz, qw and a visible flag (1.0 / 0.0);
- `observation.images.<camera>`: video (height, width, 3) for each recorded camera.
"""

from __future__ import annotations

from dataclasses import dataclass

from democollect.recipes import Recipe

STATE = "observation.state"
ACTION = "action"
ENVIRONMENT = "observation.environment_state"
IMAGE_PREFIX = "observation.images."

POSE_NAMES = ("x", "y", "z", "qx", "qy", "qz", "qw")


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

    @classmethod
    def from_recipe(cls, recipe: Recipe, cameras: list[CameraShape] | tuple[CameraShape, ...] = ()) -> "ExportLayout":
        """The layout of a recipe's episodes, with the cameras found in the recordings; joints from its backend."""
        return cls(tuple(recipe.object_keys), tuple(cameras), recipe.robot.robot_type, recipe.robot.n_joints,
                   recipe_has_hand(recipe))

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
        """Names of observation.environment_state, object by object."""
        return [n for key in self.object_keys for n in object_names(key)]

    def features(self) -> dict[str, dict]:
        """The `features` dict for LeRobotDataset.create."""
        out: dict[str, dict] = {
            STATE: {"dtype": "float32", "shape": (len(self.state_names),), "names": list(self.state_names)},
            ACTION: {"dtype": "float32", "shape": (len(self.action_names),), "names": list(self.action_names)},
        }
        if self.object_keys:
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
        return f"robot {self.robot_type} ({self.n_joints} joints{hand}), objects [{', '.join(self.object_keys)}], cameras [{cams}]"
