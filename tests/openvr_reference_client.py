"""A headset client that speaks the reference Unity app's text protocol, for tests.

Written from the format as issue 13 describes it (the app's C# and Python sources), and
deliberately independent of democollect.link: it parses and formats the bytes itself, with
the reference station's own frame maps. It does what the app does: binds a UDP socket,
sends its frames from it, skips a message whose index equals the previous one, keeps an
inventory of created objects and reports keys it got updates for but lacks as unknown.
"""

from __future__ import annotations

import socket
from dataclasses import dataclass, field

ORIGIN_X = 0.6  # the Unity origin sat 0.6 m in front of the robot base


def robot_to_unity(p: tuple[float, float, float]) -> tuple[float, float, float]:
    """The reference Python's map of a robot-frame position: (x, y, z) -> (-y, z, x - 0.6)."""
    x, y, z = p
    return (-y, z, x - ORIGIN_X)


def unity_to_robot(u: tuple[float, float, float]) -> tuple[float, float, float]:
    """Back: Unity (x, y, z) -> robot (z + 0.6, -x, y)."""
    x, y, z = u
    return (z + ORIGIN_X, -x, y)


def unity_quat_to_robot(q: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
    """Unity quaternion (x, y, z, w) -> robot (-z, x, -y, w)."""
    x, y, z, w = q
    return (-z, x, -y, w)


def f5(values) -> str:  # type: ignore[no-untyped-def]
    """Unity's Vector3/Quaternion.ToString("F5"): parenthesised, ", " between, five decimals."""
    return "(" + ", ".join(f"{v:.5f}" for v in values) + ")"


def _vec(text: str) -> tuple[float, ...]:
    return tuple(float(v) for v in text.split(","))


@dataclass
class Received:
    """One station message as the client parsed it."""

    index: int
    deletes: list[str] = field(default_factory=list)
    creates: dict[str, tuple[str, tuple[float, ...], tuple[float, ...]]] = field(default_factory=dict)  # key: type, size, rgba
    objects: dict[str, tuple[tuple[float, ...], ...]] = field(default_factory=dict)  # key: pos, vel, rot, avel (Unity)
    hand: tuple[tuple[float, ...], tuple[float, ...], float] | None = None  # pos, rot (Unity), width
    size: int = 0


def parse_station_message(data: bytes) -> Received:
    """Parse one station datagram; AssertionError on anything out of format."""
    lines = data.decode("utf-8").split("\n")
    msg = Received(int(lines[0]), size=len(data))
    for line in lines[1:]:
        f = line.split("\t")
        if f[0] == "_deleteItem":
            assert len(f) == 2, line
            msg.deletes.append(f[1])
        elif f[0] == "_newItem":
            assert len(f) == 5, line
            size, rgba = _vec(f[3]), _vec(f[4])
            assert len(size) == 3 and len(rgba) == 4, line
            assert all(0 <= c <= 255 and c == int(c) for c in rgba[:3]) and 0 <= rgba[3] <= 1, line
            msg.creates[f[2]] = (f[1], size, rgba)
        elif f[0] == "_hand":
            assert len(f) == 4, line
            pos, rot = _vec(f[1]), _vec(f[2])
            assert len(pos) == 3 and len(rot) == 4, line
            msg.hand = (pos, rot, float(f[3]))
        else:
            assert len(f) == 5 and not f[0].startswith("_"), line
            pos, vel, rot, avel = (_vec(x) for x in f[1:])
            assert (len(pos), len(vel), len(rot), len(avel)) == (3, 3, 4, 3), line
            msg.objects[f[0]] = (pos, vel, rot, avel)
    assert msg.hand is not None, "every station message ends with a _hand line"
    return msg


class ReferenceClient:
    """The app's side of the link over real UDP."""

    def __init__(self, station: tuple[str, int]) -> None:
        self.station = station
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.002)
        self.inventory: dict[str, tuple] = {}
        self.unknown: list[str] = []
        self.previous_index = "0"
        self.messages: list[Received] = []
        self.skipped_same_index = 0

    def send(self, position: tuple[float, float, float], rotation: tuple[float, float, float, float],
             finger_line: str) -> bytes:
        """One frame: inventory, unknown, goal pose (Unity, F5), finger line."""
        text = ("_inventory" + "".join("\t" + k for k in self.inventory) + "\n"
                + "_unknown" + "".join("\t" + k for k in self.unknown) + "\n"
                + f5(position) + "\t" + f5(rotation) + "\n" + finger_line)
        data = text.encode("utf-8")
        self.sock.sendto(data, self.station)
        return data

    def receive(self) -> list[Received]:
        """Every datagram waiting, applied as the app applies the latest: deletes, creates, updates."""
        got = []
        while True:
            try:
                data, _ = self.sock.recvfrom(65535)
            except (TimeoutError, BlockingIOError, socket.timeout):
                return got
            index = data.split(b"\n", 1)[0].decode()
            if index == self.previous_index:
                self.skipped_same_index += 1
                continue
            self.previous_index = index
            msg = parse_station_message(data)
            for k in msg.deletes:
                self.inventory.pop(k, None)
                if k in self.unknown:
                    self.unknown.remove(k)
            for k, c in msg.creates.items():
                self.inventory[k] = c
                while k in self.unknown:
                    self.unknown.remove(k)
            for k in msg.objects:
                if k not in self.inventory and k not in self.unknown:
                    self.unknown.append(k)
            self.messages.append(msg)
            got.append(msg)

    def close(self) -> None:
        self.sock.close()
