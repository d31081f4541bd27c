"""Build Foxglove well-known messages (JSON form) from plain station data. Pure functions.

With `/tf` (foxglove.FrameTransforms) and `/scene` (foxglove.SceneUpdate) a recording
opens in Foxglove's 3D panel as a scene: frames `world`, `ee`, `object/<key>` and
`camera/<name>`, a cube per object and the gripper's two fingers.

Poses are accepted as `geometry.Pose`, as {"position": [x, y, z], "orientation":
[x, y, z, w]} or as a flat [x, y, z, qx, qy, qz, qw]. Times are int64 ns.
Image bytes are left as bytes: the recorder's encoder writes them as base64, the JSON
form of Foxglove's `bytes` fields.
"""

from __future__ import annotations

import base64
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np
import orjson

from democollect.geometry import Pose

WORLD_FRAME = "world"
EE_FRAME = "ee"

PoseLike = Pose | Mapping[str, Any] | Sequence[float] | np.ndarray

# Foxglove.SceneEntityDeletionType.MATCHING_ID
_DELETE_MATCHING_ID = 0
_IDENTITY_POSE = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
_PRIMITIVE_FIELDS = ("arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models")


def object_frame(key: str) -> str:
    """Frame id of a tracked object."""
    return f"object/{key}"


def camera_frame(name: str) -> str:
    """Frame id of a camera (optical frame: +x right, +y down, +z into the image)."""
    return f"camera/{name}"


def object_entity_id(key: str) -> str:
    """SceneEntity id of a tracked object's cube."""
    return f"object/{key}"


def time_msg(t_ns: int) -> dict[str, int]:
    """Foxglove time {sec, nsec} of a non-negative int64 ns timestamp."""
    t_ns = int(t_ns)
    if t_ns < 0:
        raise ValueError(f"timestamp {t_ns} ns is negative; Foxglove times are unsigned")
    return {"sec": t_ns // 1_000_000_000, "nsec": t_ns % 1_000_000_000}


def pose_parts(pose: PoseLike) -> tuple[list[float], list[float]]:
    """(position [3], orientation [4]) of any accepted pose form."""
    if isinstance(pose, Pose):
        return [float(v) for v in pose.position], [float(v) for v in pose.orientation]
    if isinstance(pose, Mapping):
        p, q = pose["position"], pose["orientation"]
    else:
        flat = np.asarray(pose, dtype=float).reshape(-1)
        if flat.shape != (7,):
            raise ValueError(f"a flat pose has 7 numbers [x, y, z, qx, qy, qz, qw], got {flat.shape[0]}")
        p, q = flat[:3], flat[3:]
    p = [float(v) for v in p]
    q = [float(v) for v in q]
    if len(p) != 3 or len(q) != 4:
        raise ValueError(f"pose needs 3 position and 4 orientation values, got {len(p)} and {len(q)}")
    return p, q


def _vector3(v: Sequence[float]) -> dict[str, float]:
    x, y, z = (float(c) for c in v)
    return {"x": x, "y": y, "z": z}


def _quaternion(q: Sequence[float]) -> dict[str, float]:
    x, y, z, w = (float(c) for c in q)
    return {"x": x, "y": y, "z": z, "w": w}


def _color(c: Sequence[float]) -> dict[str, float]:
    r, g, b, a = (float(v) for v in c)
    return {"r": r, "g": g, "b": b, "a": a}


def _foxglove_pose(pose: PoseLike) -> dict[str, Any]:
    p, q = pose_parts(pose)
    return {"position": _vector3(p), "orientation": _quaternion(q)}


def frame_transform(t_ns: int, parent: str, child: str, pose: PoseLike) -> dict[str, Any]:
    """One foxglove.FrameTransform: `pose` is the child frame's pose in the parent frame."""
    p, q = pose_parts(pose)
    return {
        "timestamp": time_msg(t_ns),
        "parent_frame_id": parent,
        "child_frame_id": child,
        "translation": _vector3(p),
        "rotation": _quaternion(q),
    }


def frame_transforms(
    t_ns: int,
    ee_pose: PoseLike | None = None,
    objects: Mapping[str, PoseLike] | Iterable[Any] = (),
    cameras: Mapping[str, PoseLike] | None = None,
    world_frame: str = WORLD_FRAME,
) -> dict[str, Any]:
    """A foxglove.FrameTransforms message: world -> ee, world -> object/<key>, world -> camera/<name>.

    `objects` is a mapping key -> pose, or an iterable of things with `.key` and `.pose`
    (such as vision.base.ObjectState) or of dicts with "key" and "pose".
    """
    transforms = []
    if ee_pose is not None:
        transforms.append(frame_transform(t_ns, world_frame, EE_FRAME, ee_pose))
    for key, pose in _keyed_poses(objects):
        transforms.append(frame_transform(t_ns, world_frame, object_frame(key), pose))
    for name, pose in (cameras or {}).items():
        transforms.append(frame_transform(t_ns, world_frame, camera_frame(name), pose))
    return {"transforms": transforms}


def _keyed_poses(objects: Mapping[str, PoseLike] | Iterable[Any]) -> list[tuple[str, PoseLike]]:
    if isinstance(objects, Mapping):
        return [(str(k), v) for k, v in objects.items()]
    out = []
    for o in objects:
        if isinstance(o, Mapping):
            out.append((str(o["key"]), o["pose"]))
        else:
            out.append((str(o.key), o.pose))
    return out


def _entity(t_ns: int, entity_id: str, frame_id: str, cubes: list[dict[str, Any]], *, frame_locked: bool,
            metadata: Mapping[str, str] | None = None) -> dict[str, Any]:
    entity: dict[str, Any] = {
        "timestamp": time_msg(t_ns),
        "frame_id": frame_id,
        "id": entity_id,
        "lifetime": {"sec": 0, "nsec": 0},  # stays until replaced or deleted
        "frame_locked": frame_locked,
        "metadata": [{"key": str(k), "value": str(v)} for k, v in (metadata or {}).items()],
    }
    for name in _PRIMITIVE_FIELDS:  # SceneEntity requires every primitive list
        entity[name] = []
    entity["cubes"] = cubes
    return entity


def cube_entity(
    t_ns: int,
    key: str,
    pose: PoseLike,
    size: Sequence[float],
    color: Sequence[float],
    name: str | None = None,
    frame_id: str = WORLD_FRAME,
    frame_locked: bool = False,
) -> dict[str, Any]:
    """A foxglove.SceneEntity holding one cube for an object (pose in `frame_id`, size m, RGBA 0..1;
    `frame_locked`: it follows `frame_id` as /tf moves it)."""
    cube = {"pose": _foxglove_pose(pose), "size": _vector3(size), "color": _color(color)}
    meta = {"key": key} | ({"name": name} if name else {})
    return _entity(t_ns, object_entity_id(key), frame_id, [cube], frame_locked=frame_locked, metadata=meta)


def gripper_entity(
    t_ns: int,
    width: float,
    finger_size: Sequence[float] = (0.02, 0.012, 0.045),
    color: Sequence[float] = (0.85, 0.85, 0.85, 1.0),
) -> dict[str, Any]:
    """The gripper's two fingers, drawn in the `ee` frame (locked to it, so /tf moves them).

    Assumes the Panda hand convention: the ee frame sits at the fingertip centre, the
    fingers open along its y axis and extend back along -z.
    """
    fx, fy, fz = (float(v) for v in finger_size)
    offset = max(0.0, float(width)) / 2.0 + fy / 2.0
    cubes = [
        {
            "pose": {"position": _vector3((0.0, side * offset, -fz / 2.0)), "orientation": _quaternion((0, 0, 0, 1))},
            "size": _vector3((fx, fy, fz)),
            "color": _color(color),
        }
        for side in (1.0, -1.0)
    ]
    return _entity(t_ns, "gripper", EE_FRAME, cubes, frame_locked=True, metadata={"width_m": f"{float(width):.4f}"})


def scene_update(
    t_ns: int,
    objects: Iterable[Mapping[str, Any]] = (),
    deleted_keys: Iterable[str] = (),
    gripper_width: float | None = None,
    frame_id: str = WORLD_FRAME,
) -> dict[str, Any]:
    """A foxglove.SceneUpdate: a cube entity per object, deletions for keys that left, the gripper.

    Each object is a mapping with "key", "pose", "size" [3], "color" [4] and optionally
    "name" (a recipe object plus its current pose). A cube for an existing key replaces it.
    """
    entities = [
        cube_entity(t_ns, str(o["key"]), o["pose"], o["size"], o["color"], o.get("name"), frame_id) for o in objects
    ]
    return scene_update_of(t_ns, entities, deleted_keys, gripper_width)


def scene_update_of(t_ns: int, entities: list[dict[str, Any]], deleted_keys: Iterable[str] = (),
                    gripper_width: float | None = None) -> dict[str, Any]:
    """A foxglove.SceneUpdate of ready `entities`, deletions for `deleted_keys`, and the gripper."""
    entities = list(entities)
    if gripper_width is not None:
        entities.append(gripper_entity(t_ns, gripper_width))
    deletions = [
        {"timestamp": time_msg(t_ns), "type": _DELETE_MATCHING_ID, "id": object_entity_id(str(k))} for k in deleted_keys
    ]
    return {"deletions": deletions, "entities": entities}


def compressed_image(t_ns: int, frame_id: str, data: bytes, format: str = "jpeg") -> dict[str, Any]:
    """A foxglove.CompressedImage (data stays bytes here; recorded as base64)."""
    return {"timestamp": time_msg(t_ns), "frame_id": frame_id, "data": bytes(data), "format": format}


def camera_calibration(
    t_ns: int,
    frame_id: str,
    width: int,
    height: int,
    K: Sequence[float] | np.ndarray,
    D: Sequence[float] = (),
    distortion_model: str = "plumb_bob",
    R: Sequence[float] | np.ndarray | None = None,
    P: Sequence[float] | np.ndarray | None = None,
) -> dict[str, Any]:
    """A foxglove.CameraCalibration; K is 3x3 (or 9 numbers, row-major). R defaults to identity, P to [K | 0]."""
    k = np.asarray(K, dtype=float).reshape(3, 3)
    r = np.eye(3) if R is None else np.asarray(R, dtype=float).reshape(3, 3)
    p = np.hstack([k, np.zeros((3, 1))]) if P is None else np.asarray(P, dtype=float).reshape(3, 4)
    return {
        "timestamp": time_msg(t_ns),
        "frame_id": frame_id,
        "width": int(width),
        "height": int(height),
        "distortion_model": distortion_model,
        "D": [float(v) for v in D],
        "K": k.reshape(-1).tolist(),
        "R": r.reshape(-1).tolist(),
        "P": p.reshape(-1).tolist(),
    }


def image_data(message: Mapping[str, Any]) -> bytes:
    """The image bytes of a CompressedImage message, as built here or as read back (base64)."""
    data = message["data"]
    if isinstance(data, str):
        return base64.b64decode(data)
    return bytes(data)


# --- a scene tracked as one array (vision.object_table.ObjectTable): no per-object numpy ---


class _TransformsJson:
    """The transforms of a table's objects as JSON, for up to a few hundred objects in a few C calls: the numbers
    printed by one `orjson.dumps` of the rows, split once and spliced into a byte template made once per
    key list (`%b` where each number goes). No dict per object: this runs in the recorder's writer thread,
    which holds the interpreter lock the loop thread needs (docs/recording.md)."""

    def __init__(self) -> None:
        self._made: tuple[list[str], str, bytes] = ([], "", b"")  # (keys, world frame, template): one tuple, for threads

    def __call__(self, t_ns: int, keys: Sequence[str], rows: np.ndarray, world_frame: str = WORLD_FRAME) -> bytes:
        """The JSON array of the foxglove.FrameTransforms world -> object/<key> of each key, from its row
        (position 3, quaternion 4, ...): what `frame_transform` gives for each, fields in another order."""
        if not len(keys):
            return b"[]"
        made = self._made
        if made[1] != world_frame or made[0] != keys:
            made = self._made = (list(keys), world_frame, self._template(keys, world_frame))
        ts = orjson.dumps(time_msg(t_ns))
        numbers = orjson.dumps(np.ascontiguousarray(rows[:, 0:7], dtype=float).ravel(), option=orjson.OPT_SERIALIZE_NUMPY)
        pieces = numbers[1:-1].split(b",")  # 7 a row; then interleaved with the timestamp, 8 a row
        args = [ts] * (8 * len(keys))
        for j in range(7):
            args[j + 1::8] = pieces[j::7]
        return made[2] % tuple(args)

    @staticmethod
    def _template(keys: Sequence[str], world_frame: str) -> bytes:
        parent = orjson.dumps(world_frame).replace(b"%", b"%%")
        one = []
        for k in keys:
            child = orjson.dumps(object_frame(k)).replace(b"%", b"%%")
            one.append(b'{"timestamp":%b,"parent_frame_id":' + parent + b',"child_frame_id":' + child +
                       b',"translation":{"x":%b,"y":%b,"z":%b},"rotation":{"x":%b,"y":%b,"z":%b,"w":%b}}')
        return b"[" + b",".join(one) + b"]"


_transforms_json = _TransformsJson()


class TableFrameTransforms:
    """The foxglove.FrameTransforms of the ee, a table's objects and the cameras, built when it is
    encoded (`to_message`, which channels.encode_message calls: in the recorder's writer thread)
    rather than on the loop thread. `rows` (n, 7 or more) must not change afterwards."""

    __slots__ = ("t_ns", "ee_pose", "keys", "rows", "cameras")

    def __init__(self, t_ns: int, ee_pose: PoseLike | None, keys: Sequence[str], rows: np.ndarray,
                 cameras: Mapping[str, PoseLike] | None = None) -> None:
        self.t_ns, self.ee_pose, self.keys, self.rows, self.cameras = t_ns, ee_pose, keys, rows, cameras or {}

    def to_message(self) -> dict[str, Any]:
        """The message, as `frame_transforms` gives it (ee, then the objects, then the cameras), with
        the objects' transforms as pre-encoded JSON (an orjson.Fragment: only orjson encodes it)."""
        others = frame_transforms(self.t_ns, self.ee_pose, (), self.cameras)["transforms"]
        at = 0 if self.ee_pose is None else 1
        parts = [orjson.dumps(t, option=orjson.OPT_SERIALIZE_NUMPY) for t in others]
        objects = _transforms_json(self.t_ns, self.keys, self.rows)
        if objects != b"[]":
            parts[at:at] = [objects[1:-1]]
        return {"transforms": orjson.Fragment(b"[" + b",".join(parts) + b"]")}


class TableCubes:
    """The cube entities of a table's objects, each drawn in its object's frame (`object/<key>`,
    locked to it, so /tf moves it) - an entity that never changes, so its JSON is made once per key
    and a message of 500 objects costs 500 look-ups and a join. The identity pose keeps the cube
    where `cube_entity` in the world frame would put it."""

    def __init__(self) -> None:
        self._encoded: dict[str, bytes] = {}

    def encoded(self, t_ns: int, keys: Sequence[str], described: Mapping[str, Any]) -> bytes:
        """The JSON of a cube entity for each key in `described` (key -> a descriptor with `size`,
        `color`, `name`, such as link.messages.ObjectDescriptor), comma-separated (the inside of a
        JSON array); `t_ns` stamps the entities first seen now."""
        out = []
        cache = self._encoded
        for k in keys:
            entity = cache.get(k)
            if entity is None:
                d = described.get(k)
                if d is None:
                    continue
                entity = cache[k] = orjson.dumps(cube_entity(t_ns, k, _IDENTITY_POSE, d.size, d.color, d.name or None,
                                                             object_frame(k), frame_locked=True))
            out.append(entity)
        return b",".join(out)

    def forget(self, keys: Iterable[str]) -> None:
        """Drop the entities of keys that left the scene."""
        for k in keys:
            self._encoded.pop(k, None)


class TableSceneUpdate:
    """The foxglove.SceneUpdate of a table's objects: their cube entities as ready JSON
    (`TableCubes.encoded`), the deletions and the gripper, as `scene_update_of` gives them. The
    gripper's entity is made when the message is encoded (`to_message`, in the recorder's writer
    thread); the cubes' bytes are only spliced in (an orjson.Fragment: only orjson encodes it)."""

    __slots__ = ("t_ns", "cubes_json", "deleted_keys", "gripper_width")

    def __init__(self, t_ns: int, cubes_json: bytes, deleted_keys: Sequence[str] = (),
                 gripper_width: float | None = None) -> None:
        self.t_ns, self.cubes_json, self.deleted_keys, self.gripper_width = t_ns, cubes_json, deleted_keys, gripper_width

    def to_message(self) -> dict[str, Any]:
        """The message: the cubes, then the gripper (if any); deletions of `deleted_keys`."""
        message = scene_update_of(self.t_ns, [], self.deleted_keys, self.gripper_width)
        parts = [self.cubes_json] if self.cubes_json else []
        parts += [orjson.dumps(e) for e in message["entities"]]
        message["entities"] = orjson.Fragment(b"[" + b",".join(parts) + b"]")
        return message
