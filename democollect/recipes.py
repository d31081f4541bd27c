"""Task recipes: YAML files in recipes/ -> typed, validated configuration.

A bad recipe fails at load with `RecipeError`, whose message names the file, the field
(as a dotted path such as `objects.0.color.3`) and what is wrong.

A task name is looked up in the folders given by the caller (`--recipes DIR`), then in
those of the `DEMOCOLLECT_RECIPES` environment variable (separated like PATH), then in the
recipes that ship with democollect; the first folder that has `<name>.yaml` wins. A path
to a YAML file works from anywhere.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Any, Literal, Union, get_args

import numpy as np
import yaml
from pydantic import (
    BaseModel,
    Field,
    SerializeAsAny,
    TypeAdapter,
    ValidationError,
    WrapValidator,
    field_validator,
    model_validator,
)

from democollect.errors import DemocollectError
from democollect.link.openvr_endpoint import REFERENCE_CLOSED_ANGLES, REFERENCE_OPEN_ANGLES, FingerCalibration
from democollect.link.text_codec import DEFAULT_ORIGIN
from democollect.resources import recipes_dir
from democollect.robots.registry import backend_names, backend_settings_models, hand_kinds, hand_settings_models
# PoseSpec and the number types are defined beside the robot settings (which may not
# import this module) and re-exported here.
from democollect.robots.settings import HandSpec, NonNegative, PoseSpec, Positive, Quat, RobotSettings, Vec3  # noqa: F401
from democollect.robots.settings import StrictModel as _Strict

RECIPES_DIR = recipes_dir()  # the recipes shipped with democollect
RECIPES_ENV = "DEMOCOLLECT_RECIPES"


class RecipeError(DemocollectError, ValueError):
    """A recipe that cannot be used; the message names file, field and problem."""


class Randomization(_Strict):
    """Uniform randomisation around the initial pose: +-position (m per axis), +-yaw (deg)."""

    position: Vec3 = [0.0, 0.0, 0.0]
    yaw_deg: NonNegative = 0.0

    @field_validator("position")
    @classmethod
    def _non_negative(cls, v: list[float]) -> list[float]:
        if any(x < 0 for x in v):
            raise ValueError("randomisation ranges must be >= 0")
        return v


def _check_color(c: list[float]) -> list[float]:
    for i, x in enumerate(c):
        if not 0.0 <= x <= 1.0:
            raise ValueError(f"colour component {i} is {x}; RGBA components must be within 0..1")
    return c


TAG_FACES = ("+z", "-z", "+x", "-x", "+y", "-y")  # the faces of a block a tag can be centred on


class FaceTagSpec(_Strict):
    """A further AprilTag of an object, centred on one face of its box (docs/vision.md, "Several tags")."""

    id: Annotated[int, Field(ge=0)]
    face: Literal["+z", "-z", "+x", "-x", "+y", "-y"] = Field(
        description="the face (outward normal in the object frame); side tags are printed upright along +z")
    size: Positive | None = Field(default=None, description="edge of the black square (m); default 3/4 of the face")


def face_extent(size: Sequence[float], face: str) -> tuple[float, float]:
    """(width, height) of a box face as its tag is printed: along the tag's x (printed right) and y (printed up)."""
    axis = "xyz".index(face[1])
    if axis == 2:
        return float(size[0]), float(size[1])
    return float(size[1 - axis]), float(size[2])  # +-x faces: y wide; +-y faces: x wide; both z high


class ObjectSpec(_Strict):
    """A tracked object of the task (an AprilTag-marked block)."""

    key: Annotated[str, Field(min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")]
    type: Literal["block"] = "block"
    name: str | None = None
    size: Vec3
    color: Quat
    mass: Positive = 0.05
    friction: Positive = 1.0
    apriltag_id: Annotated[int, Field(ge=0)]
    tag_size: Positive | None = Field(
        default=None, description="edge of the tag's black square on the top face (m); default 3/4 of the face"
    )
    tags: list[FaceTagSpec] = Field(
        default=[], description="further tags, one per other face (apriltag_id is the one on the top face, +z)")
    pose: PoseSpec
    randomize: Randomization = Randomization()

    _c = field_validator("color")(classmethod(lambda cls, c: _check_color(c)))

    @field_validator("size")
    @classmethod
    def _positive(cls, v: list[float]) -> list[float]:
        if any(x <= 0 for x in v):
            raise ValueError("every size must be > 0")
        return v

    @model_validator(mode="after")
    def _tag_fits(self) -> "ObjectSpec":
        face = min(self.size[0], self.size[1])
        if self.tag_size is not None and self.tag_size > face:
            raise ValueError(f"tag_size {self.tag_size} m is larger than the top face ({face} m)")
        faces = ["+z"] + [t.face for t in self.tags]
        if len(set(faces)) != len(faces):
            raise ValueError(f"tags: one tag per face (the top face +z carries apriltag_id), got faces {faces}")
        for i, t in enumerate(self.tags):
            edge = min(face_extent(self.size, t.face))
            if t.size is not None and t.size > edge:
                raise ValueError(f"tags.{i}: size {t.size} m is larger than face {t.face} ({edge} m)")
        return self

    @property
    def tag_ids(self) -> list[int]:
        """Every tag id of the object: apriltag_id first, then those of `tags`."""
        return [self.apriltag_id, *(t.id for t in self.tags)]

    @property
    def display_name(self) -> str:
        """Human name, defaulting to the key."""
        return self.name or self.key


class TargetSpec(_Strict):
    """A target region, shown as a translucent block; not a physical body."""

    key: Annotated[str, Field(min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")]
    type: Literal["block"] = "block"
    name: str | None = None
    size: Vec3
    color: Quat
    pose: PoseSpec
    randomize: Randomization = Randomization()
    relative_to: str | None = Field(default=None, description="another target's key; pose is then an offset from it")

    _c = field_validator("color")(classmethod(lambda cls, c: _check_color(c)))


class NearCondition(_Strict):
    """Object's centre within `tolerance` m of the target's centre."""

    type: Literal["near"] = "near"
    object: str
    target: str
    tolerance: Positive = 0.05


class OnTopCondition(_Strict):
    """Object rests on `base`: above it by about the sum of half-heights, horizontally over it."""

    type: Literal["on_top"] = "on_top"
    object: str
    base: str
    tolerance: Positive = 0.02


SuccessCondition = Annotated[NearCondition | OnTopCondition, Field(discriminator="type")]


class HalfSpace(_Strict):
    """Points p with normal . p <= offset are inside."""

    normal: Vec3
    offset: float


class BoxSpec(_Strict):
    """Axis-aligned box: min and max corners (m)."""

    min: Vec3
    max: Vec3

    @model_validator(mode="after")
    def _ordered(self) -> "BoxSpec":
        if any(lo >= hi for lo, hi in zip(self.min, self.max)):
            raise ValueError("box min must be below max on every axis")
        return self


class WorkspaceSpec(_Strict):
    """The workspace walls: a box, extra half-spaces, or both (intersection)."""

    box: BoxSpec | None = None
    half_spaces: list[HalfSpace] = []
    ee_vertices: list[Vec3] | None = Field(default=None, description="bounding polytope of the hand, EE frame")
    finger_vertices: list[Vec3] | None = Field(
        default=None, description="finger points in EE frame at zero opening; y is spread by half the width"
    )

    @model_validator(mode="after")
    def _some_walls(self) -> "WorkspaceSpec":
        if self.box is None and not self.half_spaces:
            raise ValueError("workspace needs a box or half_spaces")
        return self

    def contains(self, point: np.ndarray, margin: float = 0.0) -> bool:
        """True when the point is inside every wall (by at least margin)."""
        p = np.asarray(point, dtype=float)
        if self.box is not None:
            if np.any(p < np.asarray(self.box.min) + margin) or np.any(p > np.asarray(self.box.max) - margin):
                return False
        for h in self.half_spaces:
            n = np.asarray(h.normal, dtype=float)
            if float(n @ p) > h.offset - margin * np.linalg.norm(n):
                return False
        return True


class SafetySpec(_Strict):
    """Safety limits applied to every goal before it reaches a backend."""

    mode: Literal["reject", "clamp"] = "reject"
    max_linear_speed: Positive = 1.0
    max_angular_speed_deg: Positive = 180.0
    max_gripper_speed: Positive = 0.2
    jump_threshold: Positive = 0.15
    reengage_distance: Positive = 0.03
    jump_angle_deg: Positive = 60.0
    reengage_angle_deg: Positive = 30.0
    max_step_dt: Positive = 0.1
    link_timeout: Positive = 0.25


# --- robot and cameras: one settings model per backend / camera kind, chosen by its tag ---


@lru_cache(maxsize=None)
def _tagged_union(models: tuple[type[BaseModel], ...], tag: str) -> TypeAdapter:
    return TypeAdapter(Annotated[Union[models], Field(discriminator=tag)])


def _by_tag(tag: str, models: Callable[[], tuple[type[BaseModel], ...]], default: str | None = None) -> WrapValidator:
    """Validate with the registered model whose `tag` field matches; the registry is asked at each validation."""

    def validate(value: Any, _handler: Any) -> Any:
        known = models()
        if type(value) in known:
            return value
        if isinstance(value, BaseModel):  # e.g. a plain CameraSpec: validated as its kind's model
            value = value.model_dump()
        if default is not None and isinstance(value, dict) and tag not in value:
            value = {tag: default, **value}
        return _tagged_union(known, tag).validate_python(value)

    return WrapValidator(validate)


RobotSpec = RobotSettings  # the type of Recipe.robot: the settings model of the backend it names
_Robot = Annotated[SerializeAsAny[RobotSettings], _by_tag("backend", backend_settings_models)]
_Hand = Annotated[SerializeAsAny[HandSpec], _by_tag("kind", hand_settings_models)]


class CameraSpec(_Strict):
    """A camera: pinhole intrinsics from width, height and vertical field of view, and its pose.

    `kind` says what provides its frames; a recipe's cameras are validated by the model
    registered for their kind (`register_camera_kind`).
    """

    name: Annotated[str, Field(min_length=1, pattern=r"^[A-Za-z0-9_]+$")]
    kind: str = "sim"
    width: Annotated[int, Field(gt=0, le=4096)] = 320
    height: Annotated[int, Field(gt=0, le=4096)] = 240
    fov_deg: Annotated[float, Field(gt=1, lt=179)] = 60.0
    fps: Positive = 15.0
    position: Vec3
    look_at: Vec3
    up: Vec3 = [0.0, 0.0, 1.0]
    record: bool = Field(default=True, description="record its frames; false: a camera for tag detection only")
    mount: Literal["world", "ee"] = Field(
        default="world", description="world: a static camera; ee: a wrist camera, position / look_at / up in the "
        "end-effector frame (it moves with the hand)")
    detect: bool | None = Field(
        default=None, description="search its frames for tags; null: when it sees every object's tag at the "
        "recipe poses (static cameras only; a wrist camera's view moves, so it detects with detect: true)")

    @model_validator(mode="before")
    @classmethod
    def _no_device(cls, data: Any) -> Any:
        # Recipes stored in recordings before camera kinds were registered have `device: null`.
        if isinstance(data, dict) and "device" in data and data["device"] is None:
            data = {k: v for k, v in data.items() if k != "device"}
        return data


class SimCameraSpec(CameraSpec):
    """A camera rendered by the sim (pybullet) from the scene, in its own process."""

    kind: Literal["sim"] = "sim"


@dataclass(frozen=True)
class CameraKind:
    """A registered camera kind: its settings model, and whether the sim renders it."""

    kind: str
    settings_model: type[CameraSpec]
    simulated: bool = False


_CAMERA_KINDS: dict[str, CameraKind] = {}


def register_camera_kind(kind: str, settings_model: type[CameraSpec], *, simulated: bool = False) -> None:
    """Make `kind` a camera kind recipes may name; its model's `kind` must be `Literal[kind]`.

    Register a kind together with its implementation: a kind nothing can provide frames
    for must fail at load, not be left out of the recording.
    """
    field = settings_model.model_fields.get("kind")
    if not issubclass(settings_model, CameraSpec) or field is None or get_args(field.annotation) != (kind,):
        raise ValueError(f"camera kind {kind!r}: the settings model must subclass CameraSpec with kind: Literal[{kind!r}]")
    _CAMERA_KINDS[kind] = CameraKind(kind, settings_model, simulated)


def camera_kind(kind: str) -> CameraKind:
    """The registration of camera kind `kind` (KeyError if none)."""
    return _CAMERA_KINDS[kind]


def camera_kinds() -> list[str]:
    """The camera kinds recipes may name, sorted."""
    return sorted(_CAMERA_KINDS)


def _camera_models() -> tuple[type[CameraSpec], ...]:
    return tuple(_CAMERA_KINDS[k].settings_model for k in sorted(_CAMERA_KINDS))


class OpenCVCameraSpec(CameraSpec):
    """A USB webcam, a video file or a stream, read through cv2.VideoCapture (vision/cameras/opencv_camera.py).

    `camera_matrix` / `dist_coeffs`: from a calibration (OpenCV convention); without them
    the intrinsics are the nominal pinhole of `fov_deg`, as for a sim camera.
    """

    kind: Literal["opencv"] = "opencv"
    device: int | str = Field(description="device index (/dev/videoN) or a video file / stream URL")
    camera_matrix: list[list[float]] | None = None
    dist_coeffs: list[float] = [0.0] * 5

    @field_validator("camera_matrix")
    @classmethod
    def _three_by_three(cls, k: list[list[float]] | None) -> list[list[float]] | None:
        if k is not None and (len(k) != 3 or any(len(row) != 3 for row in k)):
            raise ValueError("camera_matrix must be 3x3")
        return k


class RealSenseCameraSpec(CameraSpec):
    """An Intel RealSense colour stream (vision/cameras/realsense_camera.py); intrinsics: the device's."""

    kind: Literal["realsense"] = "realsense"
    serial_number: str | None = None  # None: the only device plugged in
    fps: Positive = 30.0


# Their implementations: sim/camera_process.py (sim), vision/hardware.py (opencv, realsense).
register_camera_kind("sim", SimCameraSpec, simulated=True)
register_camera_kind("opencv", OpenCVCameraSpec)
register_camera_kind("realsense", RealSenseCameraSpec)
_Camera = Annotated[SerializeAsAny[CameraSpec], _by_tag("kind", _camera_models, default="sim")]


class RatesSpec(_Strict):
    """Loop rates (Hz)."""

    headset_hz: Positive = 90.0
    control_hz: Positive = 90.0
    record_fps: Positive = 30.0
    physics_hz: Annotated[float, Field(ge=240)] = 240.0
    scene_tick_hz: Positive = 30.0
    # a cap on what the station sends the headset (bits/s; None: no cap), link/bandwidth.py
    scene_bandwidth_bits: Annotated[float, Field(ge=100_000)] | None = None


FiveFloats = Annotated[list[float], Field(min_length=5, max_length=5)]


class OpenVRSpec(_Strict):
    """How the reference headset app's text protocol maps to this station (docs/protocol.md, part 2)."""

    origin: Vec3 = list(DEFAULT_ORIGIN)  # world position of the app's Unity origin (m)
    finger_open_angles: FiveFloats = list(REFERENCE_OPEN_ANGLES)  # the app's angle (rad) of an open finger
    finger_closed_angles: FiveFloats = list(REFERENCE_CLOSED_ANGLES)  # ... and of a closed one

    @model_validator(mode="after")
    def _calibration(self) -> "OpenVRSpec":
        FingerCalibration(tuple(self.finger_open_angles), tuple(self.finger_closed_angles))  # ValueError if bad
        return self

    def fingers(self) -> FingerCalibration:
        """The finger calibration of the app's angles."""
        return FingerCalibration(tuple(self.finger_open_angles), tuple(self.finger_closed_angles))


class EpisodeSpec(_Strict):
    """Episode time limit and reset time (s)."""

    time_limit_s: Positive = 60.0
    reset_time_s: NonNegative = 1.0


class Recipe(_Strict):
    """A whole task recipe."""

    name: Annotated[str, Field(min_length=1, pattern=r"^[A-Za-z0-9_]+$")]
    task: Annotated[str, Field(min_length=1, description="the task sentence used in datasets")]
    robot: _Robot
    workspace: WorkspaceSpec
    safety: SafetySpec = SafetySpec()
    table_height: float = 0.0
    objects: list[ObjectSpec]
    targets: list[TargetSpec] = []
    success: list[SuccessCondition]
    cameras: list[_Camera] = []
    rates: RatesSpec = RatesSpec()
    episode: EpisodeSpec = EpisodeSpec()
    openvr: OpenVRSpec = OpenVRSpec()
    hand: _Hand | None = Field(default=None, description="a five-finger hand the finger bends drive (docs/hardware.md)")
    source: str | None = Field(default=None, description="file the recipe was loaded from (filled in by load)")

    @model_validator(mode="after")
    def _consistent(self) -> "Recipe":
        keys = [o.key for o in self.objects] + [t.key for t in self.targets]
        dupes = {k for k in keys if keys.count(k) > 1}
        if dupes:
            raise ValueError(f"duplicate object/target keys: {sorted(dupes)}")
        tags = [i for o in self.objects for i in o.tag_ids]
        if len(set(tags)) != len(tags):
            raise ValueError(f"tag ids (apriltag_id and tags) must be unique across the objects: {sorted(tags)}")
        objs = {o.key for o in self.objects}
        targets = {t.key for t in self.targets}
        for i, cond in enumerate(self.success):
            if cond.object not in objs:
                raise ValueError(f"success.{i}.object: unknown object {cond.object!r}")
            other = cond.target if isinstance(cond, NearCondition) else cond.base
            if other not in objs | targets:
                raise ValueError(f"success.{i}: unknown key {other!r}")
        for t in self.targets:
            if t.relative_to is not None and t.relative_to not in targets:
                raise ValueError(f"targets.{t.key}.relative_to: unknown target {t.relative_to!r}")
        for i, o in enumerate(self.objects):
            if not self.workspace.contains(o.pose.position):
                raise ValueError(
                    f"objects.{i}.pose.position: object {o.key!r} starts at {o.pose.position}, outside the workspace walls"
                )
        return self

    def object(self, key: str) -> ObjectSpec:
        """The object with this key."""
        for o in self.objects:
            if o.key == key:
                return o
        raise KeyError(key)

    def target(self, key: str) -> TargetSpec:
        """The target with this key."""
        for t in self.targets:
            if t.key == key:
                return t
        raise KeyError(key)

    @property
    def object_keys(self) -> list[str]:
        """Object keys in recipe order (the fixed order used in datasets)."""
        return [o.key for o in self.objects]

    def to_yaml(self) -> str:
        """The recipe as YAML (what is stored in recordings)."""
        return yaml.safe_dump(self.model_dump(mode="json", exclude={"source"}), sort_keys=False)


def _location(loc: tuple) -> list:
    """The error's field path without the tag pydantic adds inside a tagged union (robot.sim_panda.x -> robot.x)."""
    parts = list(loc)
    if len(parts) >= 2 and parts[0] == "robot" and parts[1] in backend_names():
        del parts[1]
    elif len(parts) >= 2 and parts[0] == "hand" and parts[1] in hand_kinds():
        del parts[1]
    elif len(parts) >= 3 and parts[0] == "cameras" and isinstance(parts[1], int) and parts[2] in _CAMERA_KINDS:
        del parts[2]
    return parts


def _tag_message(parts: list, e: dict) -> tuple[list, str] | None:
    """A clear message for a backend / camera kind that is missing or not registered."""
    if e["type"] not in ("union_tag_invalid", "union_tag_not_found"):
        return None
    if parts == ["robot"]:
        field, what, known = "backend", "robot backend", backend_names()
    elif parts == ["hand"]:
        field, what, known = "kind", "hand kind", hand_kinds()
    elif len(parts) == 2 and parts[0] == "cameras":
        field, what, known = "kind", "camera kind", camera_kinds()
    else:
        return None
    listed = ", ".join(known)
    if e["type"] == "union_tag_not_found":
        return parts + [field], f"field required (missing); one of: {listed}"
    tag = (e.get("ctx") or {}).get("tag")
    return parts + [field], f"no {what} {tag!r} is implemented (registered: {listed})"


def _format_errors(source: str, err: ValidationError) -> str:
    lines = [f"{source}: invalid recipe"]
    for e in err.errors():
        parts = _location(e["loc"])
        msg = e["msg"]
        tagged = _tag_message(parts, e)
        if tagged is not None:
            parts, msg = tagged
        elif e["type"] == "missing":
            msg = "field required (missing)"
        elif e["type"] == "extra_forbidden":
            msg = "unknown field"
        loc = ".".join(str(p) for p in parts) or "(top level)"
        lines.append(f"  {loc}: {msg}")
    return "\n".join(lines)


def parse_recipe(data: object, source: str = "<recipe>") -> Recipe:
    """Validate a mapping (e.g. parsed YAML) as a Recipe; raises RecipeError."""
    if not isinstance(data, dict):
        raise RecipeError(f"{source}: a recipe must be a YAML mapping, got {type(data).__name__}")
    try:
        recipe = Recipe.model_validate({**data, "source": source})
    except ValidationError as err:
        raise RecipeError(_format_errors(source, err)) from None
    return recipe


def recipe_from_yaml(text: str, source: str = "<recipe>") -> Recipe:
    """Parse and validate a recipe from YAML text."""
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as err:
        raise RecipeError(f"{source}: not valid YAML: {err}") from None
    return parse_recipe(data, source)


@dataclass(frozen=True)
class RecipeLocation:
    """A recipe file found on the search path, and which part of the path gave it."""

    name: str
    path: Path
    origin: str  # "--recipes", "$DEMOCOLLECT_RECIPES" or "built-in"


def recipe_search_path(extra_dirs: Iterable[str | Path] = ()) -> list[tuple[Path, str]]:
    """The folders searched for task names, first match wins, each with its origin."""
    dirs: list[tuple[Path, str]] = [(Path(d), "--recipes") for d in extra_dirs]
    env = os.environ.get(RECIPES_ENV, "")
    dirs += [(Path(d), f"${RECIPES_ENV}") for d in env.split(os.pathsep) if d]
    dirs.append((RECIPES_DIR, "built-in"))
    return dirs


def available_recipes(extra_dirs: Iterable[str | Path] = ()) -> list[RecipeLocation]:
    """Every task name on the search path (the first file of each name), sorted by name."""
    found: dict[str, RecipeLocation] = {}
    for folder, origin in recipe_search_path(extra_dirs):
        if not folder.is_dir():
            continue
        for path in sorted([*folder.glob("*.yaml"), *folder.glob("*.yml")]):
            found.setdefault(path.stem, RecipeLocation(path.stem, path, origin))
    return sorted(found.values(), key=lambda r: r.name)


def _looks_like_path(name: str) -> bool:
    return name.endswith((".yaml", ".yml")) or os.sep in name or "/" in name


def find_recipe(name_or_path: str | Path, extra_dirs: Sequence[str | Path] = ()) -> Path:
    """The file for a task name (searched) or a path (taken as given); raises RecipeError."""
    text = str(name_or_path)
    if isinstance(name_or_path, Path) or _looks_like_path(text):
        path = Path(text).expanduser()
        if not path.is_file():
            raise RecipeError(f"{path}: no such recipe file")
        return path
    for folder, _origin in recipe_search_path(extra_dirs):
        for suffix in (".yaml", ".yml"):
            path = folder / f"{text}{suffix}"
            if path.is_file():
                return path
    known = ", ".join(r.name for r in available_recipes(extra_dirs)) or "none"
    raise RecipeError(f"no recipe named {text!r} (known tasks: {known}; or pass a path to a YAML file)")


def load_recipe(name_or_path: str | Path, extra_dirs: Sequence[str | Path] = ()) -> Recipe:
    """Load a recipe by task name (searched, see the module docstring) or by path."""
    path = find_recipe(name_or_path, extra_dirs)
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as err:
        raise RecipeError(f"{path}: cannot read recipe: {err}") from None
    return recipe_from_yaml(text, str(path))
