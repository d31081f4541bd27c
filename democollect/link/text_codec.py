"""The reference system's text protocol (OpenVR / TeleoperationUnity), for comparison benchmarks.

Station -> headset, one UTF-8 datagram, lines separated by "\\n":

    <message index>
    _deleteItem<TAB><key>                                        one per delete
    _newItem<TAB><type><TAB><key><TAB><sx>,<sy>,<sz><TAB><r>,<g>,<b>,<a>   one per create (RGB 0..255, A 0..1)
    <key><TAB><px>,<py>,<pz><TAB><vx>,<vy>,<vz><TAB><qx>,<qy>,<qz>,<qw><TAB><wx>,<wy>,<wz>   one per object
    _hand<TAB><px>,<py>,<pz><TAB><qx>,<qy>,<qz>,<qw><TAB><width>

Headset -> station, four lines:

    _inventory<TAB><key><TAB>...
    _unknown<TAB><key><TAB>...
    (<x>, <y>, <z>)<TAB>(<qx>, <qy>, <qz>, <qw>)              Unity's Vector3/Quaternion.ToString("F5")
    <half width><TAB>            or five finger bends, each followed by a tab

Numbers as Python's str(float) one way and Unity's "F5" the other, all in the Unity frame;
the reference app sends half the gripper width (one finger's travel). The text protocol
has no buttons, controller pose, goal feedback, episode status, session or sender time:
those fields decode to their defaults, and a message that does not fit one 64 KB datagram
cannot be sent at all (which is where the reference broke, at about 240 objects).
"""

from __future__ import annotations

import numpy as np

from democollect.link.codec import CodecError, from_wire_frame, rows_to_poses, to_wire_frame
from democollect.link.messages import HeadsetFrame, ObjectCreate, ObjectDescriptor, ObjectUpdate, StationUpdate

MAX_DATAGRAM = 65507  # the largest UDP payload over IPv4


def _check_key(k: str) -> str:
    if "\t" in k or "\n" in k or k.startswith("_") or k == "":
        raise ValueError(f"key {k!r} cannot travel in the text protocol (tab, newline, leading '_' or empty)")
    return k


def _nums(values: list[float]) -> str:
    return ",".join(map(str, values))


def encode_station_update_text(m: StationUpdate) -> bytes:
    """The reference station's text for a StationUpdate (message index = seq)."""
    n = len(m.objects)
    h = m.hand_pose
    rows = [np.concatenate((h.position, h.orientation, np.zeros(6)))]
    rows += [np.concatenate((o.pose.position, o.pose.orientation, o.velocity, o.angular_velocity)) for o in m.objects]
    u = to_wire_frame(np.array(rows).reshape(n + 1, 13)).tolist()
    lines = [str(m.seq)]
    lines += [f"_deleteItem\t{_check_key(k)}" for k in m.deletes]
    for c in m.creates:
        d = c.descriptor
        rgb = [round(x * 255) for x in d.color[:3]]
        lines.append(f"_newItem\t{d.type}\t{_check_key(c.key)}\t{_nums(list(d.size))}\t{_nums([*rgb, d.color[3]])}")
    for o, r in zip(m.objects, u[1:]):
        lines.append(f"{_check_key(o.key)}\t{_nums(r[0:3])}\t{_nums(r[7:10])}\t{_nums(r[3:7])}\t{_nums(r[10:13])}")
    lines.append(f"_hand\t{_nums(u[0][0:3])}\t{_nums(u[0][3:7])}\t{m.gripper_width}")
    return "\n".join(lines).encode("utf-8")


def _floats(text: str, n: int, what: str) -> list[float]:
    try:
        v = [float(x) for x in text.strip("()").split(",")]
    except ValueError:
        raise CodecError(f"{what}: not numbers: {text[:40]!r}") from None
    if len(v) != n:
        raise CodecError(f"{what}: {len(v)} numbers, expected {n}")
    return v


def decode_station_update_text(data: bytes) -> StationUpdate:
    """A StationUpdate from the reference station's text; raises CodecError."""
    try:
        lines = data.decode("utf-8").split("\n")
        seq = int(lines[0])
    except (UnicodeDecodeError, ValueError):
        raise CodecError("not a reference station message (first line must be the message index)") from None
    keys: list[str] = []
    rows: list[list[float]] = []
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
            desc = ObjectDescriptor(f[1], tuple(size), (r / 255, g / 255, b / 255, a))  # type: ignore[arg-type]
            creates.append(ObjectCreate(f[2], desc))
        elif f[0] == "_hand" and len(f) == 4:
            hand_row = _floats(f[1], 3, "hand position") + _floats(f[2], 4, "hand rotation") + [0.0] * 6
            width = _floats(f[3], 1, "width")[0]
        elif len(f) == 5 and not f[0].startswith("_"):
            pos, vel = _floats(f[1], 3, "position"), _floats(f[2], 3, "velocity")
            rot, avel = _floats(f[3], 4, "rotation"), _floats(f[4], 3, "angular velocity")
            keys.append(f[0])
            rows.append(pos + rot + vel + avel)
        else:
            raise CodecError(f"unreadable line {line[:40]!r}")
    if hand_row is None:
        raise CodecError("no _hand line")
    w = from_wire_frame(np.array([hand_row, *rows]))
    hand, *poses = rows_to_poses(w)
    if not np.isfinite(w).all() or not np.isfinite(width):
        raise CodecError("non-finite value")
    objects = [ObjectUpdate(k, p, w[i, 7:10], w[i, 10:13]) for i, (k, p) in enumerate(zip(keys, poses), 1)]
    m = StationUpdate(hand_pose=hand, gripper_width=width, objects=objects, creates=creates, deletes=deletes)
    m.seq = seq
    return m


def _f5(values: list[float]) -> str:
    return "(" + ", ".join(f"{x:.5f}" for x in values) + ")"


def encode_headset_frame_text(m: HeadsetFrame) -> bytes:
    """The reference headset app's text for a HeadsetFrame (goal, width or bends, keys)."""
    g = m.goal_pose
    u = to_wire_frame(np.concatenate((g.position, g.orientation)).reshape(1, 7))[0].tolist()
    if m.finger_bends is not None:
        grip = "".join(f"{b:.5f}\t" for b in m.finger_bends)
    else:
        grip = f"{m.gripper_width / 2:.5f}\t"
    inventory = "".join("\t" + _check_key(k) for k in m.known_keys)
    unknown = "".join("\t" + _check_key(k) for k in m.unknown_keys)
    return f"_inventory{inventory}\n_unknown{unknown}\n{_f5(u[0:3])}\t{_f5(u[3:7])}\n{grip}".encode("utf-8")


def decode_headset_frame_text(data: bytes) -> HeadsetFrame:
    """A HeadsetFrame from the reference headset app's text; raises CodecError."""
    try:
        inventory, unknown, pose, grip = data.decode("utf-8").split("\n")
    except (UnicodeDecodeError, ValueError):
        raise CodecError("not a reference headset message (four lines expected)") from None
    inv, unk = inventory.split("\t"), unknown.split("\t")
    if inv[0] != "_inventory" or unk[0] != "_unknown":
        raise CodecError("missing _inventory / _unknown line")
    parts = pose.split("\t")
    if len(parts) != 2:
        raise CodecError("pose line must be (position)<TAB>(rotation)")
    row = np.array([_floats(parts[0], 3, "goal position") + _floats(parts[1], 4, "goal rotation")])
    (goal,) = rows_to_poses(from_wire_frame(row))
    g = [x for x in grip.split("\t") if x != ""]
    values = _floats(",".join(g), len(g), "gripper") if g else []
    if len(values) == 1:
        width, bends = 2 * values[0], None
    elif len(values) == 5:
        width, bends = 0.0, np.array(values)
    else:
        raise CodecError(f"gripper line has {len(values)} numbers (1 width or 5 finger bends)")
    if not np.isfinite(values).all():
        raise CodecError("non-finite gripper value")
    return HeadsetFrame(goal_pose=goal, gripper_width=width, finger_bends=bends, known_keys=inv[1:], unknown_keys=unk[1:])


def station_text_fits(m: StationUpdate) -> bool:
    """Whether the reference protocol could send this update at all (one datagram)."""
    return len(encode_station_update_text(m)) <= MAX_DATAGRAM
