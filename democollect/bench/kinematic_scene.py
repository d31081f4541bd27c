"""The overload test's scene: blocks that appear at random and move without physics.

As the reference paper's test: each block gets a random colour, location, velocity and
angular velocity, and moves on its own (a kinematic scene: straight lines, bouncing off
the walls of a box, turning at a constant rate). It is an `ObjectTracker`: `update(now)`
gives every block's state as an `ObjectTable`, 10,000 blocks in a few numpy calls.
"""

from __future__ import annotations

import numpy as np

from democollect.link.messages import ObjectDescriptor
from democollect.vision.object_table import ObjectTable

BLOCK_SIZE = (0.04, 0.04, 0.04)
SPEED_M_S = (0.02, 0.2)  # a block's speed is drawn from this range ...
SPIN_RAD_S = 1.0  # ... and each component of its angular velocity from +- this
_DIGITS = "0123456789abcdefghijklmnopqrstuvwxyz"


def block_key(i: int) -> str:
    """`o` and i in base 36: short keys (`o7ps` is block 10,000), since the reference app's frame lists
    every key in one datagram."""
    text = ""
    while True:
        i, r = divmod(i, 36)
        text = _DIGITS[r] + text
        if i == 0:
            return "o" + text


def _quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton products a * b of quaternions stored as columns: (4, n) arrays of x, y, z, w rows."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.stack((aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw,
                     aw * bw - ax * bx - ay * by - az * bz))


class KinematicScene:
    """Blocks moving in the box `low`..`high` (world, m); `spawn` adds them, `update` moves them."""

    def __init__(self, low: np.ndarray, high: np.ndarray, seed: int = 0) -> None:
        self.low, self.high = np.asarray(low, dtype=float), np.asarray(high, dtype=float)
        self._rng = np.random.default_rng(seed)
        self.keys: list[str] = []
        self.descriptors: dict[str, ObjectDescriptor] = {}
        # The state by component, (13, n): each of position, quaternion, velocity and angular
        # velocity is a contiguous row, so moving 10,000 blocks is a few whole-row numpy calls
        # (on (n, 13) rows every column is strided: about five times slower).
        self._cols = np.zeros((13, 0))
        self._t: float | None = None

    def __len__(self) -> int:
        return len(self.keys)

    def spawn(self, n: int = 1) -> list[str]:
        """Add `n` blocks at random places, moving and turning at random; their keys."""
        rng = self._rng
        rows = np.zeros((n, 13))
        rows[:, 0:3] = rng.uniform(self.low, self.high, size=(n, 3))
        q = rng.normal(size=(n, 4))
        rows[:, 3:7] = q / np.linalg.norm(q, axis=1, keepdims=True)
        direction = rng.normal(size=(n, 3))
        direction /= np.linalg.norm(direction, axis=1, keepdims=True)
        rows[:, 7:10] = direction * rng.uniform(*SPEED_M_S, size=(n, 1))
        rows[:, 10:13] = rng.uniform(-SPIN_RAD_S, SPIN_RAD_S, size=(n, 3))
        start = len(self.keys)
        new = [block_key(start + j) for j in range(n)]
        for k in new:
            self.descriptors[k] = ObjectDescriptor("block", BLOCK_SIZE, (*rng.uniform(0.0, 1.0, 3), 1.0))
        self.keys = self.keys + new  # a new list: consumers cache by the list they were given
        self._cols = np.hstack((self._cols, rows.T))
        return new

    def update(self, now_s: float) -> ObjectTable:
        """Move every block to time `now_s` and give their states."""
        if self._t is not None and now_s > self._t:
            self._advance(now_s - self._t)
        self._t = now_s
        return ObjectTable(self.keys, np.ascontiguousarray(self._cols.T))

    def _advance(self, dt: float) -> None:
        c = self._cols
        p, v = c[0:3], c[7:10]  # views: moved in place
        p += v * dt
        # bounce off the box's walls (the few blocks outside it)
        low, high = self.low[:, None], self.high[:, None]
        axes, rows = np.nonzero((p < low) | (p > high))
        if rows.size:
            lim = np.where(p[axes, rows] < low[axes, 0], low[axes, 0], high[axes, 0])
            p[axes, rows] = 2 * lim - p[axes, rows]
            v[axes, rows] = -v[axes, rows]
        # turn by angular velocity w (world axes) for dt: q <- exp(w dt / 2) * q
        w = c[10:13]
        speed = np.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
        half = speed * (dt / 2)
        turn = np.empty((4, c.shape[1]))
        turn[0:3] = w * (np.sin(half) / np.maximum(speed, 1e-12))
        turn[3] = np.cos(half)
        q = _quat_multiply(turn, c[3:7])
        c[3:7] = q / np.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
