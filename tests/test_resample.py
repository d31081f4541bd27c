"""The resampling rules on plain arrays: grid, sample and hold, interpolation, slerp, staleness."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from democollect.export.resample import (
    brackets,
    continuous_quats,
    frame_times,
    hold,
    hold_values,
    interpolate_quats,
    interpolate_vectors,
    seconds_to_ns,
    slerp_rows,
)
from democollect.geometry import normalize_quat, quat_angle, quat_from_axis_angle, quat_multiply, slerp

MS = 1_000_000
T0 = 1_700_000_000_000_000_000


def test_frame_times_fixed_rate_without_drift() -> None:
    grid = frame_times(T0, T0 + 2_000 * MS, 30)
    assert grid.dtype == np.int64
    assert grid.size == 61  # both ends included
    assert grid[0] == T0 and grid[-1] == T0 + 2_000 * MS
    # Frame k sits at round(k * 1e9 / fps): no accumulated rounding error.
    k = np.arange(grid.size)
    assert np.array_equal(grid - T0, np.round(k * 1e9 / 30).astype(np.int64))


def test_frame_times_edges() -> None:
    assert frame_times(T0, T0 - 1, 30).size == 0
    assert frame_times(T0, T0, 30).tolist() == [T0]
    assert frame_times(T0, T0 + 33 * MS, 30).size == 1  # 33 ms < one period
    assert frame_times(T0, T0 + 34 * MS, 30).size == 2
    with pytest.raises(ValueError):
        frame_times(T0, T0 + 1, 0)


def test_hold_takes_latest_at_or_before() -> None:
    times = np.array([10, 20, 30]) * MS
    values = np.array([[1.0], [2.0], [3.0]])
    grid = np.array([5, 10, 19, 20, 29, 31, 100]) * MS
    h = hold(times, grid, tolerance_ns=50 * MS)
    assert h.index.tolist() == [-1, 0, 0, 1, 1, 2, 2]
    assert h.stale.tolist() == [True, False, False, False, False, False, True]  # before first; 70 ms old
    assert h.age_ns.tolist() == [5 * MS, 0, 9 * MS, 0, 9 * MS, 1 * MS, 70 * MS]
    v = hold_values(times, values, grid, 50 * MS)
    assert v.values[:, 0].tolist() == [1.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0]


def test_hold_never_interpolates_a_step() -> None:
    # A command that jumps stays at the old value until the new one is sent.
    times = np.array([0, 100]) * MS
    values = np.array([[0.0], [1.0]])
    v = hold_values(times, values, np.array([99]) * MS, 200 * MS)
    assert v.values[0, 0] == 0.0


def test_interpolation_linear_between_brackets() -> None:
    times = np.array([0, 10, 20]) * MS
    values = np.array([[0.0, 10.0], [1.0, 20.0], [3.0, 0.0]])
    grid = np.array([0, 5, 10, 15, 20]) * MS
    s = interpolate_vectors(times, values, grid, 20 * MS)
    assert np.allclose(s.values, [[0, 10], [0.5, 15], [1, 20], [2, 10], [3, 0]])
    assert not s.stale.any()
    assert s.age_ns.tolist() == [0, 5 * MS, 0, 5 * MS, 0]


def test_interpolation_nearest_when_one_side_is_beyond_tolerance() -> None:
    times = np.array([0, 100]) * MS
    values = np.array([[0.0], [1.0]])
    grid = np.array([10, 50, 95, 130, 200]) * MS
    s = interpolate_vectors(times, values, grid, 20 * MS)
    # 10 ms: the 0 ms sample is within tolerance, the 100 ms one is not -> nearest, fresh.
    # 50 ms: both 50 ms away -> nearest (the earlier on a tie), stale.
    # 95 ms: nearest is 100 ms. 130 ms: 30 ms past the last -> stale. 200 ms: stale.
    assert s.values[:, 0].tolist() == [0.0, 0.0, 1.0, 1.0, 1.0]
    assert s.stale.tolist() == [False, True, False, True, True]
    assert s.age_ns.tolist() == [10 * MS, 50 * MS, 5 * MS, 30 * MS, 100 * MS]


def test_no_samples_is_all_stale() -> None:
    s = interpolate_vectors(np.zeros(0, dtype=np.int64), np.zeros((0, 3)), np.array([0, 1]), 10)
    assert s.values.shape == (2, 3) and s.stale.all()
    h = hold(np.zeros(0, dtype=np.int64), np.array([0, 1]), 10)
    assert h.stale.all() and (h.index == -1).all()


def test_unsorted_times_are_refused() -> None:
    with pytest.raises(ValueError, match="sorted"):
        brackets(np.array([2, 1]), np.array([1]), 10)


def test_quaternion_slerp_matches_geometry() -> None:
    a = quat_from_axis_angle([0, 0, 1], 0.0)
    b = quat_from_axis_angle([0, 0, 1], 1.0)
    times = np.array([0, 10]) * MS
    s = interpolate_quats(times, np.array([a, b]), np.array([0, 2, 5, 10]) * MS, 20 * MS)
    for q, w in zip(s.values, [0.0, 0.2, 0.5, 1.0]):
        assert quat_angle(q, slerp(a, b, w)) < 1e-9
        assert quat_angle(q, a) == pytest.approx(w * 1.0, abs=1e-9)  # constant angular speed
    assert np.allclose(np.linalg.norm(s.values, axis=1), 1.0)


def test_quaternion_signs_continuous_across_w_flip() -> None:
    # Gripper pointing down and turning: recorded with w >= 0, the sign flips when w crosses 0.
    down = np.array([1.0, 0.0, 0.0, 0.0])
    recorded = np.array(
        [normalize_quat(quat_multiply(quat_from_axis_angle([1, 0, 0], a), down)) for a in np.linspace(-0.2, 0.2, 9)]
    )
    assert np.any(np.sum(recorded[1:] * recorded[:-1], axis=1) < 0)  # the recording flips sign
    times = np.arange(9) * 10 * MS
    s = interpolate_quats(times, recorded, np.arange(0, 81, 5) * MS, 20 * MS)
    dots = np.sum(s.values[1:] * s.values[:-1], axis=1)
    assert np.all(dots > 0.99)  # continuous
    # Same rotations as the recording at the sample times, first frame in its hemisphere.
    assert np.allclose(s.values[0], recorded[0])
    for k in range(9):
        assert quat_angle(s.values[2 * k], recorded[k]) < 1e-6


def test_continuous_quats_follows_reference() -> None:
    q = np.array([[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, -1.0]])
    out = continuous_quats(q, reference=np.array([0.0, 0.0, 0.0, -1.0]))
    assert out.tolist() == [[0, 0, 0, -1], [0, 0, 0, -1]]


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.integers(0, 500), min_size=2, max_size=30, unique=True),
    st.lists(st.floats(-5, 5, allow_nan=False), min_size=30, max_size=30),
    st.integers(1, 200),
)
def test_interpolated_values_stay_within_bracketing_samples(ts, vs, tol_ms) -> None:
    times = np.array(sorted(ts), dtype=np.int64) * MS
    values = np.array(vs[: len(times)]).reshape(-1, 1)
    grid = frame_times(0, 520 * MS, 50)
    s = interpolate_vectors(times, values, grid, tol_ms * MS)
    br = brackets(times, grid, tol_ms * MS)
    lo = np.minimum(values[br.i0, 0], values[br.i1, 0])
    hi = np.maximum(values[br.i0, 0], values[br.i1, 0])
    assert np.all(s.values[:, 0] >= lo - 1e-9) and np.all(s.values[:, 0] <= hi + 1e-9)
    # A frame is fresh exactly when its samples are all within tolerance.
    assert np.array_equal(s.stale, s.age_ns > tol_ms * MS)
    # Samples used are never further away than the nearest sample by more than the tolerance.
    nearest = np.min(np.abs(grid[:, None] - times[None, :]), axis=1)
    assert np.all(s.age_ns >= nearest)
    assert np.all((s.age_ns == nearest) | (s.age_ns <= tol_ms * MS))


def test_seconds_to_ns() -> None:
    assert seconds_to_ns(0.05) == 50 * MS
    assert seconds_to_ns(1) == 1_000_000_000


@settings(max_examples=200, deadline=None)
@given(
    st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4).filter(lambda q: np.linalg.norm(q) > 0.1),
    st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4).filter(lambda q: np.linalg.norm(q) > 0.1),
    st.floats(0, 1),
    st.booleans(),
)
def test_vectorised_slerp_is_geometry_slerp(a, b, t, near) -> None:
    a = np.asarray(a)
    if near:  # within the linear-blend threshold of geometry.slerp
        b = a + 0.01 * np.asarray(b)
    want = slerp(a, np.asarray(b), t)
    got = slerp_rows(a[None], np.asarray(b)[None], np.array([t]))[0]
    np.testing.assert_allclose(got, want, atol=1e-12)
