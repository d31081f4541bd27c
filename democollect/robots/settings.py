"""The typed settings every robot backend's recipe section builds on (pydantic, no hardware).

A recipe's `robot:` mapping is validated by the settings model of the backend it names
(`robots/registry.py` knows them all): a subclass of `RobotSettings` with `backend` as a
`Literal` of its name, its joints (`JOINTS`: names and limits) and its `settings:` model (a
subclass of `BackendOptions`). Everything here is light: recipes.py imports it, so nothing
here may import recipes.py, pybullet or a vendor library.

`PoseSpec` and the number types live here, not in recipes.py, for that reason; recipes.py
re-exports them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated, Any, ClassVar

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, FieldSerializationInfo, field_serializer, field_validator

from democollect.geometry import Pose

Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
Quat = Annotated[list[float], Field(min_length=4, max_length=4)]
Positive = Annotated[float, Field(gt=0)]
NonNegative = Annotated[float, Field(ge=0)]


class StrictModel(BaseModel):
    """A recipe section: unknown fields are errors, values are immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class PoseSpec(StrictModel):
    """A pose in the world frame; orientation as a quaternion (x, y, z, w)."""

    position: Vec3
    orientation: Quat = [0.0, 0.0, 0.0, 1.0]

    @field_validator("orientation")
    @classmethod
    def _unit(cls, q: list[float]) -> list[float]:
        if float(np.linalg.norm(q)) < 1e-9:
            raise ValueError("orientation quaternion must not be zero")
        return q

    def to_pose(self) -> Pose:
        """The geometry.Pose this spec describes."""
        return Pose(self.position, self.orientation)


@dataclass(frozen=True)
class Joint:
    """One arm joint: its name and position limits (rad)."""

    name: str
    lower: float
    upper: float


class BackendOptions(StrictModel):
    """The `robot.settings` mapping of a backend: strict types (no "1" for 1, no 1 for true), finite numbers."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)

    def get(self, key: str, default: Any = None) -> Any:
        """Mapping-style read: the setting `key`, or `default` if this backend has no such key or it is unset (None)."""
        value = getattr(self, key, None) if key in type(self).model_fields else None
        return default if value is None else value


class RobotSettings(StrictModel):
    """The fields every backend's `robot:` section has; a backend subclasses it (see registry.py)."""

    JOINTS: ClassVar[tuple[Joint, ...]] = ()  # the arm's joints, in the order of recorded joint positions

    backend: str
    robot_type: str = "robot"
    base_pose: PoseSpec = PoseSpec(position=[0.0, 0.0, 0.0])
    home_joints: list[float]
    max_joint_velocity: Positive = 2.0
    gripper_max_width: Positive = 0.08
    hand: str = "parallel"
    settings: BackendOptions = BackendOptions()

    @field_validator("home_joints")
    @classmethod
    def _home_within_limits(cls, q: list[float]) -> list[float]:
        if len(q) != len(cls.JOINTS):
            raise ValueError(f"{len(q)} values; this backend's arm has {len(cls.JOINTS)} joints "
                             f"({', '.join(j.name for j in cls.JOINTS)})")
        for value, j in zip(q, cls.JOINTS):
            if not j.lower <= value <= j.upper:
                raise ValueError(f"{j.name} at {value} is outside its limits {j.lower}..{j.upper} rad")
        return q

    @field_serializer("settings")
    def _settings_as_written(self, options: BackendOptions, info: FieldSerializationInfo) -> dict[str, Any]:
        # Only the keys the recipe set: a stored recipe stays loadable when its backend is
        # swapped (a sim recording replayed as hardware) and defaults may improve.
        return options.model_dump(mode=info.mode, exclude_unset=True)

    @property
    def joint_names(self) -> tuple[str, ...]:
        """The arm's joint names, in the order of recorded joint positions."""
        return tuple(j.name for j in self.JOINTS)

    @property
    def n_joints(self) -> int:
        """How many joints the arm has (the length of its joint positions)."""
        return len(self.JOINTS)

    @property
    def joint_limits(self) -> np.ndarray:
        """(n_joints, 2) lower and upper position limits (rad)."""
        return np.array([[j.lower, j.upper] for j in self.JOINTS], dtype=float).reshape(-1, 2)


class HandSpec(StrictModel):
    """A recipe's `hand:` section: a five-finger hand the headset's finger bends drive, of a
    registered `kind` (robots/registry.py: `register_hand`); a kind subclasses it."""

    kind: str
