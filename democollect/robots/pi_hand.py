"""The reference rig's five-finger hand: a Raspberry Pi reached over UDP (implements robots.base.Hand).

As the reference set-up has it (TeleoperationUnity's "Five Fingered Hand Pi Script"): the
station sends the five finger angles (rad; thumb, index, middle, ring, little), each
followed by a tab, as one UTF-8 datagram to the Pi's port 8010; the Pi sends back, about
every millisecond, the count of goal datagrams it has received, as decimal text, to the
station's port 8011; it maps each angle to a finger percentage between its calibrated
open and closed angles itself.

Our bends (0 open .. 1 closed) become angles with the recipe's calibration:
angle = open + bend * (closed - open), so with the Pi's own calibration in the recipe the
Pi gets exactly the angles the headset app measured. The Pi reports no finger positions:
`get_finger_bends` is the latest goal. Nothing here blocks: sends are fire-and-forget and
the counter is read from whatever datagrams are waiting.
"""

from __future__ import annotations

import socket
from typing import Any

import numpy as np

# The Pi script's OPEN_ANGLES / CLOSED_ANGLES (rad), the reference rig's calibration.
PI_OPEN_ANGLES = (1.0, 0.5, 0.5, 0.5, 0.5)
PI_CLOSED_ANGLES = (2.0, 3.2, 3.2, 3.2, 3.2)


def angles_message(angles: np.ndarray) -> bytes:
    """The Pi's goal datagram: five angles, five decimals, each followed by a tab."""
    return "".join(f"{float(a):.5f}\t" for a in angles).encode("utf-8")


class PiHand:
    """The five-finger hand on a Raspberry Pi; see the module docstring.

    `address`, `angles_port`: the Pi; `counter_host`, `counter_port`: where this station
    listens for the Pi's counter. `counter` is the Pi's latest count (None: not heard yet),
    `sent` the goals sent; `send_errors` and `bad_counter` count what went wrong (dropped).
    """

    def __init__(self, address: str, angles_port: int = 8010, counter_host: str = "0.0.0.0", counter_port: int = 8011,
                 open_angles: tuple[float, ...] = PI_OPEN_ANGLES, closed_angles: tuple[float, ...] = PI_CLOSED_ANGLES,
                 deadband_rad: float = 0.0) -> None:
        o, c = np.asarray(open_angles, dtype=float), np.asarray(closed_angles, dtype=float)
        if o.shape != (5,) or c.shape != (5,) or np.any(np.abs(c - o) < 1e-6):
            raise ValueError("the Pi hand needs 5 open and 5 closed angles, each pair different")
        self.target = (address, int(angles_port))
        self.open_angles, self.closed_angles = o, c
        self.deadband_rad = float(deadband_rad)
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self._sock.setblocking(False)
            self._sock.bind((counter_host, int(counter_port)))
        except OSError:
            self._sock.close()
            raise
        self._bends = np.zeros(5)
        self._last_angles: np.ndarray | None = None
        self.counter: int | None = None
        self.sent = 0
        self.send_errors = 0
        self.bad_counter = 0

    @property
    def counter_address(self) -> tuple[str, int]:
        """Where the counter is read (the real port when 0 was asked for)."""
        host, port = self._sock.getsockname()[:2]
        return host, port

    def angles(self, bends: np.ndarray) -> np.ndarray:
        """The angles (rad) sent for bends, clipped to 0..1."""
        return self.open_angles + np.clip(bends, 0.0, 1.0) * (self.closed_angles - self.open_angles)

    def set_finger_bends(self, bends: np.ndarray) -> None:
        """Goal bends (5,), thumb..little, 0 open .. 1 closed: sent to the Pi at once. NaN refused."""
        b = np.asarray(bends, dtype=float).reshape(-1)
        if b.shape != (5,) or not np.isfinite(b).all():
            raise ValueError(f"finger bends must be 5 finite numbers, got {bends!r}")
        angles = self.angles(b)
        self._bends = np.clip(b, 0.0, 1.0)
        self.read_counter()
        if self._last_angles is not None and np.max(np.abs(angles - self._last_angles)) <= self.deadband_rad:
            return
        try:
            self._sock.sendto(angles_message(angles), self.target)
        except OSError:
            self.send_errors += 1  # a lost goal: the next one replaces it
            return
        self._last_angles = angles
        self.sent += 1

    def get_finger_bends(self) -> np.ndarray:
        """The latest goal bends (the Pi reports no positions)."""
        self.read_counter()
        return self._bends.copy()

    def read_counter(self) -> int | None:
        """Take every counter datagram waiting; the latest count (None: none heard yet)."""
        while True:
            try:
                data, _ = self._sock.recvfrom(256)
            except (BlockingIOError, InterruptedError):
                return self.counter
            except OSError:  # e.g. an ICMP error for an earlier send
                continue
            try:
                self.counter = int(data.decode("ascii").strip())
            except (UnicodeDecodeError, ValueError):
                self.bad_counter += 1

    def status(self) -> dict[str, Any]:
        """Counters for the recording and the status view."""
        return {"sent": self.sent, "counter": self.counter, "send_errors": self.send_errors, "bad_counter": self.bad_counter}

    def close(self) -> None:
        """Close the socket (the fingers stay where they are)."""
        self._sock.close()
