"""The reference headset app's text protocol ("openvr": Abraham190137/TeleoperationUnity).

One UTF-8 datagram per message; lines split by "\\n", fields by "\\t", vector components
by ",". Byte by byte, with an example each way: docs/protocol.md, part 2.

Station -> headset:

    <message index>                                  the app skips a message whose index equals the last one
    _deleteItem<TAB><key>                            one per delete
    _newItem<TAB>block<TAB><key><TAB><sx>,<sy>,<sz><TAB><r>,<g>,<b>,<a>   RGB 0..255, alpha 0..1
    <key><TAB><px>,<py>,<pz><TAB><vx>,<vy>,<vz><TAB><qx>,<qy>,<qz>,<qw><TAB><wx>,<wy>,<wz>
    _hand<TAB><px>,<py>,<pz><TAB><qx>,<qy>,<qz>,<qw><TAB><width>

Headset -> station, four lines:

    _inventory<TAB><key><TAB>...
    _unknown<TAB><key><TAB>...
    (<x>, <y>, <z>)<TAB>(<qx>, <qy>, <qz>, <qw>)     Unity's Vector3 / Quaternion .ToString("F5")
    <half width><TAB>       or five finger angles (rad) each followed by a tab, or nothing

Everything on the wire is in the Unity frame (left-handed, y up) with its origin at
`origin`, a world-frame point (the reference rig: 0.6 m in front of the robot base); the
axes and the maps are those of the v1 codec (`codec.to_wire_frame`). The text protocol has
no buttons, pause, session, sequence numbers, sender time or goal feedback: the endpoint
(openvr_endpoint.py) supplies what a HeadsetFrame needs of those.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

import numpy as np

from democollect.geometry import Pose
from democollect.link.codec import CodecError, from_wire_frame, normalise_quaternions, rows_to_poses, to_wire_frame
from democollect.link.key_blocks import KeyBlockCache
from democollect.link.messages import ObjectCreate, ObjectDescriptor, StationUpdate
from democollect.link.object_rows import ObjectRows, keys_of, rows_of

MAX_DATAGRAM = 65507  # the largest UDP payload over IPv4: the app receives one datagram per message
DEFAULT_ORIGIN = (0.6, 0.0, 0.0)  # world position of the app's Unity origin on the reference rig


def key_ok(key: str) -> bool:
    """Whether a key can travel in the text protocol: not empty, no tab or newline, no leading '_' (the app's commands)."""
    return bool(key) and not key.startswith("_") and "\t" not in key and "\n" not in key


def num(x: float) -> str:
    """A number as the station writes it: up to 6 significant digits, never '-0'."""
    x = float(x) + 0.0  # -0.0 + 0.0 is 0.0
    text = f"{x:.6g}"
    return "0" if text == "-0" else text


def _nums(values) -> str:  # type: ignore[no-untyped-def]
    return ",".join(num(v) for v in values)


# ---------------------------------------------------------------- station -> headset


def wire_rows(m: StationUpdate, origin: tuple[float, float, float] = DEFAULT_ORIGIN) -> np.ndarray:
    """(1 + n, 13) wire-frame rows: the hand (zero velocities), then every object of `m`."""
    h = m.hand_pose
    hand = np.concatenate((h.position, h.orientation, np.zeros(6)))
    return to_wire_frame(np.vstack((hand, rows_of(m.objects))), origin)


_OBJECT_FMT = "%s\t%.6g,%.6g,%.6g\t%.6g,%.6g,%.6g\t%.6g,%.6g,%.6g,%.6g\t%.6g,%.6g,%.6g"
_APP_ORDER = [0, 1, 2, 7, 8, 9, 3, 4, 5, 6, 10, 11, 12]  # position, velocity, quaternion, angular velocity


def object_line_maker(keys: list[str], rows: np.ndarray) -> Callable[[int], str]:
    """A function of i giving object i's update line, from `keys` and their wire rows (n, 13):
    position, quaternion, velocity, angular velocity; numbers as `num` writes them."""
    cols = (np.asarray(rows, dtype=float).reshape(-1, 13)[:, _APP_ORDER] + 0.0).tolist()
    return lambda i: _OBJECT_FMT % (keys[i], *cols[i])


def object_lines(keys: list[str], rows: np.ndarray, order: Iterable[int]) -> list[str]:
    """The update lines of objects `order` (indices into `keys` and `rows`), one per object."""
    line = object_line_maker(keys, rows)
    return [line(i) for i in order]


def create_line(c: ObjectCreate) -> str:
    """The `_newItem` line of a create (RGB scaled to 0..255)."""
    d = c.descriptor
    rgb = [str(int(round(min(max(x, 0.0), 1.0) * 255))) for x in d.color[:3]]
    return f"_newItem\t{d.type}\t{c.key}\t{_nums(d.size)}\t{','.join(rgb)},{num(d.color[3])}"


def hand_line(row: np.ndarray, width: float) -> str:
    """The `_hand` line: position, quaternion, full gripper width."""
    return f"_hand\t{_nums(row[0:3])}\t{_nums(row[3:7])}\t{num(width)}"


def encode_station_update_text(m: StationUpdate, index: int,
                               origin: tuple[float, float, float] = DEFAULT_ORIGIN) -> bytes:
    """The whole update as one message (no budget: see openvr_endpoint for that). Keys that
    cannot travel (key_ok) are left out."""
    rows = wire_rows(m, origin)
    lines = [str(int(index))]
    lines += [f"_deleteItem\t{k}" for k in m.deletes if key_ok(k)]
    lines += [create_line(c) for c in m.creates if key_ok(c.key)]
    keys = keys_of(m.objects)
    sent = [i for i, k in enumerate(keys) if key_ok(k)]
    lines += object_lines(keys, rows[1:], sent)
    lines.append(hand_line(rows[0], m.gripper_width))
    return "\n".join(lines).encode("utf-8")


def _floats(text: str, n: int, what: str) -> list[float]:
    try:
        v = [float(x) for x in text.strip().strip("()").split(",")]
    except ValueError:
        raise CodecError(f"{what}: not numbers: {text[:40]!r}") from None
    if len(v) != n:
        raise CodecError(f"{what}: {len(v)} numbers, expected {n}")
    if not all(map(math.isfinite, v)):
        raise CodecError(f"{what}: non-finite value")
    return v


def decode_station_update_text(data: bytes, origin: tuple[float, float, float] = DEFAULT_ORIGIN) -> tuple[int, StationUpdate]:
    """(message index, StationUpdate) from the station's text; raises CodecError.

    The update has no goal feedback or episode status (the protocol has none).
    """
    try:
        lines = data.decode("utf-8").split("\n")
        index = int(lines[0])
    except (UnicodeDecodeError, ValueError):
        raise CodecError("not a station text message (the first line must be the message index)") from None
    keys: list[str] = []
    numbers: list[str] = []  # every object line's 13 numbers, as text, converted at once below
    hand_row: list[float] | None = None
    width = 0.0
    creates, deletes = [], []
    for line in lines[1:]:
        f = line.split("\t")
        if f[0] == "_deleteItem" and len(f) == 2:
            deletes.append(f[1])
        elif f[0] == "_newItem" and len(f) == 5:
            size = _floats(f[3], 3, "size")
            r, g, b, a = _floats(f[4], 4, "colour")
            creates.append(ObjectCreate(f[2], ObjectDescriptor(f[1], tuple(size), (r / 255, g / 255, b / 255, a))))  # type: ignore[arg-type]
        elif f[0] == "_hand" and len(f) == 4:
            hand_row = _floats(f[1], 3, "hand position") + _floats(f[2], 4, "hand rotation") + [0.0] * 6
            width = _floats(f[3], 1, "width")[0]
        elif len(f) == 5 and key_ok(f[0]):
            keys.append(f[0])
            numbers += f[1:]
        else:
            raise CodecError(f"unreadable line {line[:40]!r}")
    if hand_row is None:
        raise CodecError("no _hand line")
    app = _object_numbers(numbers, len(keys))
    rows = app[:, [0, 1, 2, 6, 7, 8, 9, 3, 4, 5, 10, 11, 12]]  # the app's order -> position, quaternion, velocity, angular
    w = from_wire_frame(np.vstack((hand_row, rows)), origin)
    (hand,) = rows_to_poses(w[:1])
    normalise_quaternions(w[1:])
    return index, StationUpdate(hand_pose=hand, gripper_width=width, objects=ObjectRows(keys, w[1:]), creates=creates,
                                deletes=deletes)


def _object_numbers(fields: list[str], n: int) -> np.ndarray:
    """(n, 13) numbers of n object lines (their four fields each, in `fields`), in the app's order."""
    if not n:
        return np.zeros((0, 13))
    text = ",".join(fields)
    try:
        v = np.array(text.split(","), dtype=float)
    except ValueError:
        raise CodecError("an object line holds something that is not a number") from None
    if v.size != 13 * n or [x.count(",") for x in fields] != [2, 2, 3, 2] * n:
        raise CodecError("an object line must hold 3 + 3 + 4 + 3 numbers (position, velocity, rotation, angular)")
    if not np.isfinite(v).all():
        raise CodecError("an object line with a non-finite number")
    return v.reshape(n, 13)


# ---------------------------------------------------------------- headset -> station


@dataclass
class AppFrame:
    """What one headset text message says (world frame)."""

    goal_pose: Pose
    known_keys: list[str] = field(default_factory=list)
    unknown_keys: list[str] = field(default_factory=list)
    half_width: float | None = None  # controller mode: the goal half-opening (m)
    finger_angles: np.ndarray | None = None  # hand-tracking mode: (5,) rad, thumb .. little


def _f5(values) -> str:  # type: ignore[no-untyped-def]
    return "(" + ", ".join(f"{x:.5f}" for x in values) + ")"


def encode_headset_text(frame: AppFrame, origin: tuple[float, float, float] = DEFAULT_ORIGIN) -> bytes:
    """The app's message for a goal, its keys and its finger line (as the app writes it)."""
    g = frame.goal_pose
    u = to_wire_frame(np.concatenate((g.position, g.orientation)).reshape(1, 7), origin)[0]
    if frame.finger_angles is not None:
        grip = "".join(f"{a:.5f}\t" for a in frame.finger_angles)
    elif frame.half_width is not None:
        grip = f"{frame.half_width:.5f}\t"
    else:
        grip = ""
    inventory = _INVENTORY.encoded(list(frame.known_keys), _tabbed)
    unknown = _tabbed(frame.unknown_keys)
    return b"_inventory" + inventory + b"\n_unknown" + unknown + f"\n{_f5(u[0:3])}\t{_f5(u[3:7])}\n{grip}".encode("utf-8")


def _tabbed(keys: Iterable[str]) -> bytes:
    return "".join("\t" + k for k in keys if key_ok(k)).encode("utf-8")


_INVENTORY = KeyBlockCache()  # the app lists the same keys frame after frame (key_blocks.py)


def decode_headset_text(data: bytes, origin: tuple[float, float, float] = DEFAULT_ORIGIN) -> AppFrame:
    """An AppFrame from the app's text; raises CodecError."""
    try:
        lines = data.decode("utf-8").split("\n")
    except UnicodeDecodeError:
        raise CodecError("headset text is not UTF-8") from None
    if len(lines) != 4:
        raise CodecError(f"headset text has {len(lines)} lines, expected 4")
    inventory, unknown, pose, grip = lines
    inv, unk = inventory.split("\t"), unknown.split("\t")
    if inv[0] != "_inventory" or unk[0] != "_unknown":
        raise CodecError("missing _inventory / _unknown line")
    parts = pose.split("\t")
    if len(parts) != 2:
        raise CodecError("pose line must be (position)<TAB>(rotation)")
    row = np.array([_floats(parts[0], 3, "goal position") + _floats(parts[1], 4, "goal rotation")])
    (goal,) = rows_to_poses(from_wire_frame(row, origin))
    values = [x for x in grip.split("\t") if x.strip() != ""]
    numbers = _floats(",".join(values), len(values), "finger line") if values else []
    frame = AppFrame(goal, [k for k in inv[1:] if k], [k for k in unk[1:] if k])
    if len(numbers) == 1:
        frame.half_width = numbers[0]
    elif len(numbers) == 5:
        frame.finger_angles = np.array(numbers)
    elif numbers:
        raise CodecError(f"finger line has {len(numbers)} numbers (1 half width or 5 finger angles)")
    return frame


def station_text_fits(m: StationUpdate, origin: tuple[float, float, float] = DEFAULT_ORIGIN) -> bool:
    """Whether the whole update fits one datagram (else the endpoint sends it in parts)."""
    return len(encode_station_update_text(m, 1, origin)) <= MAX_DATAGRAM
