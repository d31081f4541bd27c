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
    """Row-wise Hamilton products a * b of (n, 4) quaternions (x, y, z, w)."""
    ax, ay, az, aw = a.T
    bx, by, bz, bw = b.T
    return np.stack((aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw,
                     aw * bw - ax * bx - ay * by - az * bz), axis=1)


class KinematicScene:
    """Blocks moving in the box `low`..`high` (world, m); `spawn` adds them, `update` moves them."""

    def __init__(self, low: np.ndarray, high: np.ndarray, seed: int = 0) -> None:
        self.low, self.high = np.asarray(low, dtype=float), np.asarray(high, dtype=float)
        self._rng = np.random.default_rng(seed)
        self.keys: list[str] = []
        self.descriptors: dict[str, ObjectDescriptor] = {}
        self._rows = np.zeros((0, 13))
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
        self._rows = np.vstack((self._rows, rows))
        return new

    def update(self, now_s: float) -> ObjectTable:
        """Move every block to time `now_s` and give their states."""
        if self._t is not None and now_s > self._t:
            self._advance(now_s - self._t)
        self._t = now_s
        return ObjectTable(self.keys, self._rows.copy())

    def _advance(self, dt: float) -> None:
        r = self._rows
        p, v = r[:, 0:3], r[:, 7:10]  # views: moved in place
        p += v * dt
        # bounce off the box's walls (the few blocks outside it)
        rows, axes = np.nonzero((p < self.low) | (p > self.high))
        if rows.size:
            lim = np.where(p[rows, axes] < self.low[axes], self.low[axes], self.high[axes])
            p[rows, axes] = 2 * lim - p[rows, axes]
            v[rows, axes] = -v[rows, axes]
        # turn by angular velocity w (world axes) for dt: q <- exp(w dt / 2) * q
        w = r[:, 10:13]
        speed = np.sqrt(np.einsum("ij,ij->i", w, w))
        half = speed * (dt / 2)
        turn = np.empty((len(r), 4))
        turn[:, 0:3] = w * (np.sin(half) / np.maximum(speed, 1e-12))[:, None]
        turn[:, 3] = np.cos(half)
        q = _quat_multiply(turn, r[:, 3:7])
        r[:, 3:7] = q / np.sqrt(np.einsum("ij,ij->i", q, q))[:, None]
