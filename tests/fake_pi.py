"""A fake of the reference rig's Raspberry Pi hand, on loopback.

Does what the Pi script does (TeleoperationUnity's "Five Fingered Hand Pi Script"): reads
goal datagrams of five tab-terminated angles, maps each to a finger percentage between its
calibrated angles, counts the goals, and sends the count as decimal text back to the
station every millisecond - to the address the goals come from (the station sends and
listens on its port 8011).
"""

from __future__ import annotations

import socket
import threading

import numpy as np

OPEN_ANGLES = np.array([1, 0.5, 0.5, 0.5, 0.5])
CLOSED_ANGLES = np.array([2, 3.2, 3.2, 3.2, 3.2])


class FakePi:
    def __init__(self) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.001)
        self.address = self.sock.getsockname()
        self.raw: list[bytes] = []
        self.portions: list[np.ndarray] = []
        self.count = 0
        self._station: tuple[str, int] | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            if self._station is not None:
                self.sock.sendto(str(self.count).encode(), self._station)
            try:
                data, addr = self.sock.recvfrom(1024)
            except (TimeoutError, socket.timeout):
                continue
            except OSError:
                return
            self._station = addr
            self.raw.append(data)
            angles = np.array([float(a) for a in data.decode()[:-1].split("\t")])  # as the Pi script parses
            self.portions.append(np.clip((angles - CLOSED_ANGLES) / (OPEN_ANGLES - CLOSED_ANGLES), 0, 1))
            self.count += 1

    def close(self) -> None:
        self._stop.set()
        self._thread.join(2)
        self.sock.close()
