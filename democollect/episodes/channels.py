"""The recorded topics, their schemas (schemas/mcap/*.json) and the JSON message encoding.

Every message is JSON (orjson) with `jsonschema` schema encoding, the combination
Foxglove reads natively. The encoder accepts what the station has at hand: numpy arrays
and scalars, `geometry.Pose` and other dataclasses (serialised field by field, so a
`Pose` becomes {"position": [...], "orientation": [...]}), bytes, which become base64
text as Foxglove's JSON encoding of `bytes` fields expects, and objects with a `to_message()`,
which is called then (a message built off the loop thread, in the recorder's writer).

One exception, in files only: the packed /objects/state of a scene tracked as one array
(thousands of objects, streams.pack_object_rows) is CBOR, the MCAP registry's binary
JSON, on a channel of its own (message encoding "cbor", no schema): the same {keys, packed}
map with `packed` as raw bytes, where JSON needs base64 (a third more bytes to write and
compress, about 1 ms a tick of interpreter-bound work at 10,000 objects). `encode_record`
gives each message's encoding and bytes; `decode_record` reads either.
"""

from __future__ import annotations

import base64
import binascii
import re
from functools import lru_cache
from typing import Any

import cbor2
import numpy as np
import orjson

from democollect.link.object_rows import ROW_FLOATS
from democollect.resources import schemas_dir

SCHEMA_DIR = schemas_dir() / "mcap"

MESSAGE_ENCODING = "json"
PACKED_ENCODING = "cbor"  # the packed /objects/state in files (see the module docstring)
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
    if callable(to_message):  # a message built when encoded (foxglove.TableFrameTransforms, TableSceneUpdate)
        return to_message()
    raise TypeError(f"cannot encode {type(obj).__name__} as JSON")


def encode_message(message: Any) -> bytes:
    """JSON bytes of a message (orjson; numpy, dataclasses and bytes as described above).

    Raises TypeError for a value that has no JSON form. NaN and infinities become null.
    A packed /objects/state ({"keys": list, "packed": bytes}) takes `_encode_packed_states`.
    """
    keys = _packed_keys(message)
    if keys is not None:
        return _encode_packed_states(keys, message["packed"])
    return _json(message)


def _json(message: Any) -> bytes:
    return orjson.dumps(message, default=_default, option=orjson.OPT_SERIALIZE_NUMPY)


def encode_record(message: Any) -> tuple[str, bytes]:
    """(message encoding, bytes) of a message as a recording keeps it: CBOR for a packed
    /objects/state, JSON (`encode_message`) for everything else."""
    keys = _packed_keys(message)
    if keys is not None:
        return PACKED_ENCODING, _cbor_packed_states(keys, message["packed"])
    return MESSAGE_ENCODING, _json(message)


def decode_record(encoding: str, data: bytes) -> Any:
    """The message of a recorded MCAP message in `encoding` ("json" or "cbor"); ValueError for others."""
    if encoding == MESSAGE_ENCODING:
        return decode_message(data)
    if encoding == PACKED_ENCODING:
        return cbor2.loads(data)
    raise ValueError(f"message encoding {encoding!r} is not democollect's (json, or cbor for packed states)")


def _packed_keys(message: Any) -> list[str] | None:
    """The key list of a packed /objects/state ({"keys": list, "packed": bytes}), else None."""
    if type(message) is dict and len(message) == 2 and type(message.get("packed")) is bytes:
        keys = message.get("keys")
        if type(keys) is list:
            return keys
    return None


class _KeysOnce:
    """The encoding of the last key list seen, kept with that list (so its id stays its own):
    the scene's key list is a new list whenever an object comes or goes (streams.pack_object_rows),
    so 10,000 keys are encoded once per change, not at every tick."""

    def __init__(self, encode: Any) -> None:
        self._encode = encode
        self._last: tuple[list[str], bytes] | None = None

    def __call__(self, keys: list[str]) -> bytes:
        last = self._last
        if last is None or last[0] is not keys:
            last = self._last = (keys, self._encode(keys))
        return last[1]


_keys_json = _KeysOnce(orjson.dumps)
_keys_cbor = _KeysOnce(cbor2.dumps)


def _cbor_packed_states(keys: list[str], packed: bytes) -> bytes:
    """The CBOR of a packed /objects/state, as `cbor2.dumps` gives it (a map of "keys", an array
    of text, and "packed", a byte string): the keys' CBOR reused while the key list is the same
    list object, the rows copied once."""
    return b"".join((b"\xa2\x64keys", _keys_cbor(keys), b"\x66packed", _cbor_bytes_head(len(packed)), packed))


def _cbor_bytes_head(n: int) -> bytes:
    """The head of a CBOR byte string of `n` bytes (major type 2, the shortest length form)."""
    if n < 24:
        return bytes((0x40 | n,))
    for info, size in ((24, 1), (25, 2), (26, 4), (27, 8)):
        if n < 1 << (8 * size):
            return bytes((0x40 | info,)) + n.to_bytes(size, "big")
    raise ValueError(f"{n} bytes do not fit a CBOR byte string")


def _encode_packed_states(keys: list[str], packed: bytes) -> bytes:
    """The JSON of a packed /objects/state, as `orjson.dumps` gives it: the keys' JSON reused while
    the key list is the same list object, the rows one base64 call; no Python work per object."""
    keys_json = _keys_json(keys)
    view = memoryview(packed)
    # base64 in pieces (a multiple of 3 bytes each, so the pieces join into the whole's base64): each
    # call is short, and the loop thread waiting for the interpreter lock gets it between them
    pieces = [binascii.b2a_base64(view[i:i + _B64_PIECE], newline=False) for i in range(0, len(view), _B64_PIECE)]
    return b"".join((b'{"keys":', keys_json, b',"packed":"', *pieces, b'"}'))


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
    ({key, pose, velocity, angular_velocity, visible}); KeyError / TypeError / ValueError if malformed.
    `packed` is bytes as a file's CBOR has it, or base64 text as JSON has it (the live view)."""
    if "packed" not in message:
        return list(message["objects"])
    keys = message["keys"]
    packed = message["packed"]
    if not isinstance(packed, bytes):
        packed = base64.b64decode(packed, validate=True)
    rows = np.frombuffer(packed, dtype="<f4").astype(float)
    rows = rows.reshape(len(keys), ROW_FLOATS).tolist()
    return [{"key": k, "pose": {"position": r[0:3], "orientation": r[3:7]}, "velocity": r[7:10],
             "angular_velocity": r[10:13], "visible": True} for k, r in zip(keys, rows)]

