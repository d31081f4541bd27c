"""Put event-timed streams on one fixed-fps grid: the resampling rules of docs/export.md.

Everything here works on plain arrays: sample times as sorted int64 nanoseconds and
values as float arrays with one row per sample. Three rules:

- sample and hold (`hold`): the latest sample at or before the frame time — the command
  in force, the camera frame last received;
- interpolation (`interpolate_vectors`, `interpolate_quats`): between the two samples
  bracketing the frame time when both are within the tolerance of it (positions and
  other vectors linearly, orientations by geometry.slerp, vectorised), otherwise the
  nearest sample;
- staleness: a frame whose sample(s) lie further from it than the tolerance is flagged
  `stale` (the value is still filled in, with the nearest sample, so arrays stay whole).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


NS_PER_S = 1_000_000_000


@dataclass(frozen=True)
class Sampled:
    """Values of one stream at the frame times.

    values: (n_frames, d) resampled values.
    age_ns: (n_frames,) how far the sample(s) used lie from the frame time (ns; for an
        interpolation the farther of the two).
    stale: (n_frames,) True where age_ns exceeds the tolerance or no sample qualifies.
    """

    values: np.ndarray
    age_ns: np.ndarray
    stale: np.ndarray


@dataclass(frozen=True)
class Held:
    """Sample-and-hold indices at the frame times.

    index: (n_frames,) index of the latest sample at or before each frame time; -1 where
        none exists yet.
    age_ns: (n_frames,) frame time minus that sample's time (ns); where index is -1, the
        time until the first sample.
    stale: (n_frames,) True where index is -1 or age_ns exceeds the tolerance.
    """

    index: np.ndarray
    age_ns: np.ndarray
    stale: np.ndarray


@dataclass(frozen=True)
class Brackets:
    """Which samples make up each frame: value = (1 - w) * v[i0] + w * v[i1]."""

    i0: np.ndarray
    i1: np.ndarray
    w: np.ndarray
    age_ns: np.ndarray
    stale: np.ndarray


def seconds_to_ns(seconds: float) -> int:
    """A duration in seconds as int64 nanoseconds."""
    return int(round(float(seconds) * NS_PER_S))


def frame_times(start_ns: int, stop_ns: int, fps: float) -> np.ndarray:
    """Frame times start, start + 1/fps, ... up to and including stop (int64 ns).

    Frame k is at start_ns + round(k * 1e9 / fps), so the grid does not drift for fps
    that do not divide 1e9. Empty when stop < start.
    """
    if not fps > 0:
        raise ValueError(f"fps must be > 0, got {fps}")
    start_ns, stop_ns = int(start_ns), int(stop_ns)
    if stop_ns < start_ns:
        return np.zeros(0, dtype=np.int64)
    n = int(np.floor((stop_ns - start_ns) * fps / NS_PER_S + 1e-9)) + 1
    k = np.arange(n, dtype=np.float64)
    times = start_ns + np.round(k * (NS_PER_S / fps)).astype(np.int64)
    return times[times <= stop_ns]


def _check_times(times: np.ndarray) -> np.ndarray:
    times = np.asarray(times, dtype=np.int64).reshape(-1)
    if times.size and np.any(np.diff(times) < 0):
        raise ValueError("sample times must be sorted ascending")
    return times


def hold(times: np.ndarray, grid: np.ndarray, tolerance_ns: int) -> Held:
    """Sample and hold: for each frame time, the latest sample at or before it."""
    times = _check_times(times)
    grid = np.asarray(grid, dtype=np.int64)
    if times.size == 0:
        return Held(np.full(grid.shape, -1), np.zeros(grid.shape, dtype=np.int64), np.ones(grid.shape, dtype=bool))
    index = np.searchsorted(times, grid, side="right") - 1
    before = index < 0
    age = np.where(before, times[0] - grid, grid - times[np.maximum(index, 0)])
    stale = before | (age > tolerance_ns)
    return Held(index, age.astype(np.int64), stale)


def hold_values(times: np.ndarray, values: np.ndarray, grid: np.ndarray, tolerance_ns: int) -> Sampled:
    """Sample-and-hold values; before the first sample the first sample is used (and flagged stale)."""
    values = _as_rows(values, len(times))
    h = hold(times, grid, tolerance_ns)
    if values.shape[0] == 0:
        return Sampled(np.zeros((len(grid), values.shape[1])), h.age_ns, h.stale)
    return Sampled(values[np.maximum(h.index, 0)], h.age_ns, h.stale)


def brackets(times: np.ndarray, grid: np.ndarray, tolerance_ns: int) -> Brackets:
    """The interpolation rule: bracketing samples when both are within tolerance, else the nearest.

    For a frame time t, a is the last sample at or before t and b the first at or after
    it (a == b when a sample falls exactly on t). If both exist and lie within
    `tolerance_ns` of t, the frame interpolates between them; otherwise it takes the
    nearer of the two, and is stale when that one is further than the tolerance.
    """
    times = _check_times(times)
    grid = np.asarray(grid, dtype=np.int64)
    n = times.size
    if n == 0:
        z = np.zeros(grid.shape, dtype=np.int64)
        return Brackets(z, z, np.zeros(grid.shape), z, np.ones(grid.shape, dtype=bool))
    a = np.searchsorted(times, grid, side="right") - 1  # last <= t
    b = np.searchsorted(times, grid, side="left")  # first >= t
    has_a = a >= 0
    has_b = b < n
    a_c = np.clip(a, 0, n - 1)
    b_c = np.clip(b, 0, n - 1)
    big = np.iinfo(np.int64).max
    da = np.where(has_a, grid - times[a_c], big)
    db = np.where(has_b, times[b_c] - grid, big)
    both = has_a & has_b & (da <= tolerance_ns) & (db <= tolerance_ns)
    span = np.where(both, times[b_c] - times[a_c], 1)
    w = np.where(both & (span > 0), da / np.maximum(span, 1), 0.0)
    nearest = np.where(da <= db, a_c, b_c)
    i0 = np.where(both, a_c, nearest)
    i1 = np.where(both, b_c, nearest)
    w = np.where(both, w, 0.0)
    age = np.where(both, np.maximum(da, db), np.minimum(da, db))
    stale = ~both & (age > tolerance_ns)
    return Brackets(i0, i1, w, age.astype(np.int64), stale)


def interpolate_vectors(times: np.ndarray, values: np.ndarray, grid: np.ndarray, tolerance_ns: int) -> Sampled:
    """Linear interpolation of vector samples (positions, widths, joint angles)."""
    values = _as_rows(values, len(times))
    br = brackets(times, grid, tolerance_ns)
    if values.shape[0] == 0:
        return Sampled(np.zeros((len(grid), values.shape[1])), br.age_ns, br.stale)
    v0, v1 = values[br.i0], values[br.i1]
    out = v0 + br.w[:, None] * (v1 - v0)
    return Sampled(out, br.age_ns, br.stale)


def interpolate_quats(times: np.ndarray, quats: np.ndarray, grid: np.ndarray, tolerance_ns: int) -> Sampled:
    """Slerp between bracketing orientation samples (x, y, z, w); sign kept continuous (see `continuous_quats`)."""
    quats = _as_rows(quats, len(times))
    br = brackets(times, grid, tolerance_ns)
    if quats.shape[0] == 0:
        return Sampled(np.tile([0.0, 0.0, 0.0, 1.0], (len(grid), 1)), br.age_ns, br.stale)
    same = (br.i0 == br.i1) | (br.w == 0.0)
    out = quats[br.i0] / np.linalg.norm(quats[br.i0], axis=1, keepdims=True)
    mixed = ~same
    if mixed.any():
        out[mixed] = slerp_rows(quats[br.i0[mixed]], quats[br.i1[mixed]], br.w[mixed])
    # Start in the hemisphere of the sample the first frame came from.
    reference = quats[br.i0[0]] if len(grid) else None
    return Sampled(continuous_quats(out, reference), br.age_ns, br.stale)


def slerp_rows(a: np.ndarray, b: np.ndarray, t: np.ndarray) -> np.ndarray:
    """`geometry.slerp` row by row, vectorised: (n, 4), (n, 4), (n,) -> (n, 4).

    The same definition — shortest path, the normalised linear blend when the two are
    within ~1.8 deg (dot > 0.9995), results normalised with w >= 0 — without a Python
    call per frame (tests/test_resample.py checks it against geometry.slerp).
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    t = np.asarray(t, dtype=float).reshape(-1, 1)
    a = _canonical_rows(a)
    b = _canonical_rows(b)
    d = np.sum(a * b, axis=1, keepdims=True)
    b = np.where(d < 0, -b, b)
    d = np.abs(d)
    near = d > 0.9995
    theta = np.arccos(np.clip(d, -1.0, 1.0))
    sin = np.where(near, 1.0, np.sin(theta))
    wa = np.where(near, 1.0 - t, np.sin((1.0 - t) * theta) / sin)
    wb = np.where(near, t, np.sin(t * theta) / sin)
    return _canonical_rows(wa * a + wb * b)


def _canonical_rows(q: np.ndarray) -> np.ndarray:
    """normalize_quat per row: unit length, w >= 0."""
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    return np.where(q[:, 3:4] < 0, -q, q)


def continuous_quats(quats: np.ndarray, reference: np.ndarray | None = None) -> np.ndarray:
    """Flip signs so each quaternion lies in the hemisphere of the one before it.

    q and -q are the same rotation; a learner sees a jump where the sign flips, so a
    dataset keeps the sign continuous along the episode. The first quaternion takes the
    sign of `reference` (e.g. the recorded sample) when given. Rows are also normalised.
    """
    q = np.array(quats, dtype=float).reshape(-1, 4)
    if q.shape[0] == 0:
        return q
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    prev = np.asarray(reference, dtype=float) if reference is not None else q[0]
    for k in range(q.shape[0]):
        if float(np.dot(q[k], prev)) < 0.0:
            q[k] = -q[k]
        prev = q[k]
    return q


def hemisphere_quats(quats: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """Flip signs so each quaternion lies in the hemisphere of `reference` (dot >= 0); rows normalised.

    q and -q are the same rotation. Unlike `continuous_quats` the rule depends on the
    quaternion alone, not on the ones before it, so every frame of every episode (and
    the gym env's observation) follows the same rule. `reference` is (4,) or one per row.
    """
    q = np.array(quats, dtype=float).reshape(-1, 4)
    if q.shape[0] == 0:
        return q
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    ref = np.broadcast_to(np.asarray(reference, dtype=float).reshape(-1, 4), q.shape)
    flip = np.sum(q * ref, axis=1) < 0.0
    q[flip] = -q[flip]
    return q


def _as_rows(values: np.ndarray, n: int) -> np.ndarray:
    v = np.asarray(values, dtype=float)
    if v.ndim == 1:
        v = v.reshape(n, -1) if n else v.reshape(0, 1)
    if v.shape[0] != n:
        raise ValueError(f"{n} sample times but {v.shape[0]} value rows")
    return v
