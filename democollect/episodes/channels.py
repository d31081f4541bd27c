"""The recorded topics, their schemas (schemas/mcap/*.json) and the JSON message encoding.

Every message is JSON (orjson) with `jsonschema` schema encoding, the combination
Foxglove reads natively. The encoder accepts what the station has at hand: numpy arrays
and scalars, `geometry.Pose` and other dataclasses (serialised field by field, so a
`Pose` becomes {"position": [...], "orientation": [...]}), bytes, which become base64
text as Foxglove's JSON encoding of `bytes` fields expects, and objects with a `to_message()`,
which is called then (a message built off the loop thread, in the recorder's writer).
"""

from __future__ import annotations

import base64
import binascii
import re
from functools import lru_cache
from typing import Any

import numpy as np
import orjson

from democollect.link.object_rows import ROW_FLOATS
from democollect.resources import schemas_dir

SCHEMA_DIR = schemas_dir() / "mcap"

MESSAGE_ENCODING = "json"
SCHEMA_ENCODING = "jsonschema"
PROFILE = ""  # no ROS profile: plain JSON messages

# Metadata record names. MCAP metadata is string -> string.
EPISODE_METADATA = "democollect.episode"
RECOVERY_METADATA = "democollect.recovery"
# Known when the recording opens (written at open, so they survive a crash) ...
START_FIELDS = (
    "recipe",
    "task",
    "task_sentence",
    "operator",
    "seed",
    "democollect_version",
    "backend",
    "headset",
    "headset_protocol",  # v1 or openvr (what the headset spoke when the episode started)
    "link_security",  # paired, openvr bound to an address, or insecure (never the pairing code)
    "start_time_ns",
)
# ... and only at close (written with the start fields in a final record).
STOP_FIELDS = ("stop_time_ns", "label")

HEADSET_GOAL = "/headset/goal"
ROBOT_COMMAND = "/robot/command"
ROBOT_STATE = "/robot/state"
HAND_COMMAND = "/hand/command"
OBJECT_STATES = "/objects/state"
OBJECT_LIFECYCLE = "/objects/lifecycle"
OBJECT_DETECTIONS = "/objects/detections"
SAFETY_DECISION = "/safety/decision"
LINK_EVENT = "/link/event"
LINK_STATS = "/link/stats"
EPISODE_EVENT = "/episode/event"
TF = "/tf"
SCENE = "/scene"
SIM_SNAPSHOT = "/sim/snapshot"

# Fixed topic -> schema name (the file schemas/mcap/<name>.json).
TOPIC_SCHEMAS: dict[str, str] = {
    HEADSET_GOAL: "democollect.HeadsetGoal",
    ROBOT_COMMAND: "democollect.RobotCommand",
    ROBOT_STATE: "democollect.RobotState",
    HAND_COMMAND: "democollect.HandCommand",
    OBJECT_STATES: "democollect.ObjectStates",
    OBJECT_LIFECYCLE: "democollect.ObjectLifecycle",
    OBJECT_DETECTIONS: "democollect.ObjectDetections",
    SAFETY_DECISION: "democollect.SafetyDecision",
    LINK_EVENT: "democollect.LinkEvent",
    LINK_STATS: "democollect.LinkStats",
    EPISODE_EVENT: "democollect.EpisodeEvent",
    TF: "foxglove.FrameTransforms",
    SCENE: "foxglove.SceneUpdate",
    SIM_SNAPSHOT: "democollect.SimSnapshot",
}

_CAMERA_NAME = r"[A-Za-z0-9_.-]+"
_CAMERA_TOPIC = re.compile(rf"^/camera/({_CAMERA_NAME})/(image|calibration)$")
_CAMERA_SCHEMAS = {"image": "foxglove.CompressedImage", "calibration": "foxglove.CameraCalibration"}


class UnknownTopicError(ValueError):
    """A topic that is not part of the recording contract."""


def camera_image_topic(camera: str) -> str:
    """Topic of a camera's JPEG frames, `/camera/<name>/image`."""
    return _camera_topic(camera, "image")


def camera_calibration_topic(camera: str) -> str:
    """Topic of a camera's calibration, `/camera/<name>/calibration`."""
    return _camera_topic(camera, "calibration")


def _camera_topic(camera: str, kind: str) -> str:
    if not re.fullmatch(_CAMERA_NAME, camera):
        raise ValueError(f"camera name {camera!r} must match {_CAMERA_NAME}")
    return f"/camera/{camera}/{kind}"


def schema_name(topic: str) -> str:
    """The schema name of a recorded topic; raises UnknownTopicError for any other topic."""
    name = TOPIC_SCHEMAS.get(topic)
    if name is not None:
        return name
    m = _CAMERA_TOPIC.match(topic)
    if m:
        return _CAMERA_SCHEMAS[m.group(2)]
    known = ", ".join([*TOPIC_SCHEMAS, "/camera/<name>/image", "/camera/<name>/calibration"])
    raise UnknownTopicError(f"topic {topic!r} is not a recorded topic (known: {known})")


def schema_names() -> list[str]:
    """Every schema name the recording uses."""
    return sorted({*TOPIC_SCHEMAS.values(), *_CAMERA_SCHEMAS.values()})


@lru_cache(maxsize=None)
def schema_bytes(name: str) -> bytes:
    """The JSON Schema text of `name`, as stored in the MCAP Schema record."""
    path = SCHEMA_DIR / f"{name}.json"
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise FileNotFoundError(f"schema {name!r} not found: expected {path}") from None
    orjson.loads(data)  # fail here, not in a viewer, if the file is broken
    return data


def load_schema(name: str) -> dict[str, Any]:
    """The JSON Schema of `name` as a dict (a fresh copy)."""
    return orjson.loads(schema_bytes(name))


def _default(obj: Any) -> Any:
    # orjson handles dataclasses, C-contiguous numpy arrays and numpy scalars itself.
    if isinstance(obj, (bytes, bytearray, memoryview)):
        return base64.b64encode(obj).decode("ascii")
    if isinstance(obj, np.ndarray):
        return obj.tolist()  # non-contiguous or exotic dtype
    if isinstance(obj, (set, frozenset)):
        return sorted(obj)
    to_message = getattr(obj, "to_message", None)
    if callable(to_message):  # a message built when encoded (foxglove.TableFrameTransforms)
        return to_message()
    raise TypeError(f"cannot encode {type(obj).__name__} as JSON")


def encode_message(message: Any) -> bytes:
    """JSON bytes of a message (orjson; numpy, dataclasses and bytes as described above).

    Raises TypeError for a value that has no JSON form. NaN and infinities become null.
    A packed /objects/state ({"keys": list, "packed": bytes}) takes `_encode_packed_states`.
    """
    if type(message) is dict and len(message) == 2 and type(message.get("packed")) is bytes:
        keys = message.get("keys")
        if type(keys) is list:
            return _encode_packed_states(keys, message["packed"])
    return orjson.dumps(message, default=_default, option=orjson.OPT_SERIALIZE_NUMPY)


# The JSON of the last key list seen, and that list (kept so its id stays its own): the
# scene's key list is a new list whenever an object comes or goes (streams.pack_object_rows),
# so 10,000 keys are encoded once per change, not at every tick.
_packed_keys_cache: tuple[list[str], bytes] | None = None


def _encode_packed_states(keys: list[str], packed: bytes) -> bytes:
    """The JSON of a packed /objects/state, as `orjson.dumps` gives it: the keys' JSON reused while
    the key list is the same list object, the rows one base64 call; no Python work per object."""
    global _packed_keys_cache
    cached = _packed_keys_cache
    if cached is None or cached[0] is not keys:
        cached = _packed_keys_cache = (keys, orjson.dumps(keys))
    view = memoryview(packed)
    # base64 in pieces (a multiple of 3 bytes each, so the pieces join into the whole's base64): each
    # call is short, and the loop thread waiting for the interpreter lock gets it between them
    pieces = [binascii.b2a_base64(view[i:i + _B64_PIECE], newline=False) for i in range(0, len(view), _B64_PIECE)]
    return b"".join((b'{"keys":', cached[1], b',"packed":"', *pieces, b'"}'))


_B64_PIECE = 3 * 16_384  # bytes of rows per base64 call (about 0.05 ms)


def decode_message(data: bytes) -> Any:
    """The message dict of JSON bytes read from a recording."""
    return orjson.loads(data)


@lru_cache(maxsize=None)
def _validator(name: str) -> Any:
    import jsonschema  # only needed to validate (tests, debugging), not to record

    schema = load_schema(name)
    cls = jsonschema.validators.validator_for(schema, default=jsonschema.Draft202012Validator)
    cls.check_schema(schema)
    return cls(schema)


def validate_message(topic: str, message: Any) -> None:
    """Check a message, as it lands in the file (encoded then decoded), against its topic's schema.

    Raises ValueError naming the topic, the field path and the problem. Needs `jsonschema`.
    """
    name = schema_name(topic)
    decoded = decode_message(encode_message(message))
    errors = sorted(_validator(name).iter_errors(decoded), key=lambda e: list(e.absolute_path))
    if errors:
        e = errors[0]
        where = ".".join(str(p) for p in e.absolute_path) or "(message)"
        raise ValueError(f"{topic} ({name}): {where}: {e.message}" + (f" (+{len(errors) - 1} more)" if len(errors) > 1 else ""))


# /objects/state of a scene tracked as one array (thousands of objects) is packed: `keys`
# and `packed`, n rows of ROW_FLOATS little-endian float32 in base64 (streams.object_states).


def object_state_entries(message: Any) -> list[dict[str, Any]]:
    """The entries of an /objects/state message, either form, as the list form has them
    ({key, pose, velocity, angular_velocity, visible}); KeyError / TypeError / ValueError if malformed."""
    if "packed" not in message:
        return list(message["objects"])
    keys = message["keys"]
    rows = np.frombuffer(base64.b64decode(message["packed"], validate=True), dtype="<f4").astype(float)
    rows = rows.reshape(len(keys), ROW_FLOATS).tolist()
    return [{"key": k, "pose": {"position": r[0:3], "orientation": r[3:7]}, "velocity": r[7:10],
             "angular_velocity": r[10:13], "visible": True} for k, r in zip(keys, rows)]

