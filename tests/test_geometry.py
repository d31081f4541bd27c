"""Quaternions, poses and the one world <-> Unity frame change."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from democollect.geometry import (
    Pose,
    matrix_to_quat,
    quat_angle,
    quat_from_axis_angle,
    quat_from_euler,
    quat_to_matrix,
    slerp,
    unity_angular_to_world,
    unity_to_world,
    unity_vector_to_world,
    world_angular_to_unity,
    world_to_unity,
    world_vector_to_unity,
)

finite = st.floats(-2.0, 2.0, allow_nan=False)
quats = st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4).filter(lambda q: np.linalg.norm(q) > 0.1)


@settings(max_examples=200, deadline=None)
@given(quats)
def test_matrix_round_trip(q) -> None:
    q = np.asarray(q) / np.linalg.norm(q)
    assert quat_angle(matrix_to_quat(quat_to_matrix(q)), q) < 1e-6


@settings(max_examples=200, deadline=None)
@given(st.lists(finite, min_size=3, max_size=3), quats)
def test_unity_round_trip_and_handedness(p, q) -> None:
    pose = Pose(p, q)
    back = unity_to_world(world_to_unity(pose))
    assert np.allclose(back.position, pose.position) and pose.angle_to(back) < 1e-6
    # A rotation maps to the conjugated rotation: R_u = M R_w M^T, with M the axis map.
    m = np.array([[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
    r_u = quat_to_matrix(world_to_unity(pose).orientation)
    assert np.allclose(r_u, m @ quat_to_matrix(pose.orientation) @ m.T, atol=1e-9)


def test_unity_axes() -> None:
    # world x forward -> Unity z forward; world z up -> Unity y up; world y left -> Unity -x.
    assert np.allclose(world_vector_to_unity([1, 0, 0]), [0, 0, 1])
    assert np.allclose(world_vector_to_unity([0, 0, 1]), [0, 1, 0])
    assert np.allclose(world_vector_to_unity([0, 1, 0]), [-1, 0, 0])
    assert np.allclose(unity_vector_to_world(world_vector_to_unity([0.3, -0.2, 0.5])), [0.3, -0.2, 0.5])
    # Yawing left (counter-clockwise seen from above, right-handed) is a negative rotation about
    # Unity's y in a left-handed frame's convention -> the angular velocity flips sign.
    assert np.allclose(world_angular_to_unity([0, 0, 1.0]), [0, -1.0, 0])
    assert np.allclose(unity_angular_to_world(world_angular_to_unity([0.1, 0.2, 0.3])), [0.1, 0.2, 0.3])


def test_pose_compose_inverse() -> None:
    a = Pose([0.1, 0.2, 0.3], quat_from_euler(0.1, -0.4, 1.2))
    ident = a.compose(a.inverse())
    assert np.allclose(ident.position, 0, atol=1e-12) and quat_angle(ident.orientation, [0, 0, 0, 1]) < 1e-9


def test_slerp_endpoints_and_midpoint() -> None:
    a = quat_from_axis_angle([0, 0, 1], 0.0)
    b = quat_from_axis_angle([0, 0, 1], np.pi / 2)
    assert quat_angle(slerp(a, b, 0.0), a) < 1e-9 and quat_angle(slerp(a, b, 1.0), b) < 1e-9
    assert abs(quat_angle(slerp(a, b, 0.5), a) - np.pi / 4) < 1e-9


def test_quat_angles_is_quat_angle_row_by_row() -> None:
    from democollect.geometry import quat_angle, quat_angles

    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(50, 4)), rng.normal(size=(50, 4))
    b[0] = -a[0]  # q and -q: the same rotation
    np.testing.assert_allclose(quat_angles(a, b), [quat_angle(x, y) for x, y in zip(a, b)], atol=1e-12)
    assert quat_angles(a, b)[0] < 1e-6
