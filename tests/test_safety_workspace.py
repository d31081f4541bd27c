"""Workspace walls, the end-effector polytope, wall checks, clamping, motion limits, deadman."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from democollect.geometry import Pose, quat_from_axis_angle, quat_from_euler, quat_multiply
from democollect.recipes import SafetySpec, WorkspaceSpec, load_recipe
from democollect.safety import (
    PANDA_FINGER_VERTICES,
    PANDA_HAND_VERTICES,
    Config,
    Deadman,
    EEPolytope,
    JumpRule,
    MotionLimits,
    WallGuard,
    Workspace,
)

DOWN = quat_from_euler(math.pi, 0.0, 0.0)  # gripper pointing at the table
BOX = WorkspaceSpec.model_validate({"box": {"min": [0.35, -0.25, 0.0], "max": [0.85, 0.25, 0.92]}})


def guard(spec: WorkspaceSpec = BOX) -> WallGuard:
    return WallGuard(Workspace.from_spec(spec), EEPolytope.from_spec(spec))


# -- workspace ----------------------------------------------------------------------------


def test_box_walls_order_and_names() -> None:
    ws = Workspace.from_spec(BOX)
    assert ws.names == ["box.x_min", "box.x_max", "box.y_min", "box.y_max", "box.z_min", "box.z_max"]
    pts = np.array([[0.5, 0.0, 0.5], [0.3, 0.0, 0.5], [0.5, 0.3, 1.0]])
    verts, walls = ws.violations(pts)
    assert verts == [1, 2] and walls == [0, 3, 5]
    assert ws.contains(pts[0]) and not ws.contains(pts)
    assert np.allclose(ws.signed_distances(pts[1]), [0.05, -0.55, -0.25, -0.25, -0.5, -0.42])


def test_half_spaces_are_normalised_and_follow_the_box() -> None:
    spec = WorkspaceSpec.model_validate(
        {"box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "half_spaces": [{"normal": [0, 0, 2], "offset": 1.0}]}
    )
    ws = Workspace.from_spec(spec)
    assert len(ws) == 7 and ws.names[6] == "half_spaces.0"
    assert np.allclose(ws.normals[6], [0, 0, 1]) and ws.offsets[6] == pytest.approx(0.5)
    assert ws.contains([0.5, 0.5, 0.49]) and not ws.contains([0.5, 0.5, 0.51])
    assert ws.violations([[0.5, 0.5, 0.6]]) == ([0], [6])


def test_half_spaces_only_and_bad_walls() -> None:
    spec = WorkspaceSpec.model_validate({"half_spaces": [{"normal": [1, 1, 0], "offset": 0.0}]})
    ws = Workspace.from_spec(spec)
    assert ws.contains([-1, 0.5, 3]) and not ws.contains([1, 0.5, 0])
    with pytest.raises(ValueError, match="zero normal"):
        Workspace(np.array([[0.0, 0, 0]]), np.array([1.0]))
    with pytest.raises(ValueError, match="finite"):
        Workspace(np.array([[1.0, 0, 0]]), np.array([np.nan]))


# -- end-effector polytope ------------------------------------------------------------------


def test_default_panda_polytope_and_finger_spread() -> None:
    poly = EEPolytope.panda()
    assert poly.n == 12
    v0, v8 = poly.local_vertices(0.0), poly.local_vertices(0.08)
    assert np.array_equal(v0[:8], PANDA_HAND_VERTICES) and np.array_equal(v8[:8], PANDA_HAND_VERTICES)
    assert np.allclose(np.abs(v0[8:, 1]), 0.015) and np.allclose(np.abs(v8[8:, 1]), 0.055)
    assert np.array_equal(np.sign(v8[8:, 1]), np.sign(PANDA_FINGER_VERTICES[:, 1]))
    # world frame: pointing down at (0.5, 0, 0.3), fingertips are below the grasp point, the hand above
    w = poly.vertices_world(Pose([0.5, 0.0, 0.3], DOWN), 0.04)
    assert np.allclose(w[8:, 2], 0.3 - 0.011) and np.allclose(w[:8, 2].max(), 0.3 + 0.131)
    assert poly.radius(0.08) == pytest.approx(float(np.linalg.norm([0.032, 0.105, 0.131])))
    rng = np.random.default_rng(1)
    for _ in range(50):  # the cheap bound used for path search is an upper bound
        custom = EEPolytope(rng.uniform(-0.1, 0.1, (3, 3)), rng.uniform(0.01, 0.2, (2, 3)))
        w = float(rng.uniform(0, 0.1))
        assert custom.radius_bound(w) >= custom.radius(w) - 1e-15


def test_polytope_from_spec_defaults_and_overrides() -> None:
    assert EEPolytope.from_spec(BOX).n == 12
    spec = WorkspaceSpec.model_validate(
        {"box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "ee_vertices": [[0, 0, -0.1], [0, 0, 0.0]], "finger_vertices": []}
    )
    assert EEPolytope.from_spec(spec).n == 2
    with pytest.raises(ValueError, match="y must be non-zero"):
        EEPolytope(PANDA_HAND_VERTICES, [[0.0, 0.0, 0.01]])
    with pytest.raises(ValueError, match="at least one point"):
        EEPolytope([], [])


def _obj_vertices(path: Path) -> np.ndarray:
    lines = [line for line in path.read_text().splitlines() if line.startswith("v ")]
    return np.array([[float(x) for x in line.split()[1:4]] for line in lines])


@pytest.mark.parametrize("tcp_offset", [0.1034, 0.105])
def test_default_polytope_bounds_the_urdf_hand_and_fingers(tcp_offset: float) -> None:
    """The default points bound pybullet's Panda hand and finger meshes: for every wall direction,
    no mesh point reaches further than the polytope (the hull contains the meshes)."""
    pybullet_data = pytest.importorskip("pybullet_data")
    meshes = Path(pybullet_data.getDataPath()) / "franka_panda" / "meshes" / "collision"
    hand, finger = _obj_vertices(meshes / "hand.obj"), _obj_vertices(meshes / "finger.obj")
    rng = np.random.default_rng(0)
    dirs = rng.normal(size=(4000, 3))
    dirs = np.concatenate([dirs / np.linalg.norm(dirs, axis=1, keepdims=True), np.eye(3), -np.eye(3)])
    poly = EEPolytope.panda()
    for width in (0.0, 0.02, 0.04, 0.08):
        q = width / 2.0  # each finger joint opens by half the width (panda.urdf: axis +-y, limit 0.04)
        left = finger + [0.0, q, 0.0584]  # finger joints at 0.0584 m along the hand's z
        right = finger * [-1.0, -1.0, 1.0] + [0.0, -q, 0.0584]  # the right finger mesh is turned by pi about z
        mesh = np.concatenate([hand, left, right]) - [0.0, 0.0, tcp_offset]  # hand frame -> EE frame
        support_mesh = (mesh @ dirs.T).max(axis=0)
        support_poly = (poly.local_vertices(width) @ dirs.T).max(axis=0)
        assert np.all(support_mesh <= support_poly + 1e-9), f"width {width}: mesh reaches outside the polytope"


# -- wall checks and clamping -------------------------------------------------------------------


def test_check_lists_violating_points_and_walls() -> None:
    g = guard()
    assert g.check(Pose([0.6, 0.0, 0.3], DOWN), 0.04).safe
    # fingertips 1 cm below the table: the four finger points break the floor (wall 4)
    chk = g.check(Pose([0.6, 0.0, 0.0], DOWN), 0.04)
    assert not chk.safe and chk.vertex_indices == [8, 9, 10, 11] and chk.wall_indices == [4]
    assert np.allclose(chk.violating_points[:, 2], -0.011) and chk.worst == pytest.approx(0.011)


def test_rotation_alone_swings_the_hand_through_a_wall() -> None:
    g = guard()
    # 4 cm from the x_max wall the hand fits across x (half-width 3.2 cm) but not along it (10.5 cm)
    pose = Pose([0.80, 0.0, 0.3], DOWN)
    assert g.check(pose, 0.0).safe
    turned = Pose(pose.position, quat_from_euler(math.pi, 0.0, math.pi / 2))
    chk = g.check(turned, 0.0)
    assert not chk.safe and chk.wall_indices == [1]


def test_opening_the_gripper_alone_can_cross_a_wall() -> None:
    g = guard()
    # pointing down, rolled 30 deg about the EE x axis, 3 cm above the table: closed, the hand's
    # corner is lowest (2.1 cm below the grasp point); open, a fingertip reaches 3.7 cm down
    tilted = quat_multiply(DOWN, quat_from_axis_angle([1, 0, 0], math.radians(30)))
    pose = Pose([0.6, 0.0, 0.03], tilted)
    assert g.check(pose, 0.0).safe
    chk = g.check(pose, 0.08)
    assert not chk.safe and chk.wall_indices == [4] and all(i >= 8 for i in chk.vertex_indices)
    assert chk.worst == pytest.approx(0.011 * math.cos(math.radians(30)) + 0.055 * 0.5 - 0.03, abs=1e-9)


def test_clamp_translation_matches_the_exact_exit() -> None:
    g = guard()
    start = Config.from_pose(Pose([0.6, 0.0, 0.3], DOWN), 0.04)
    goal = Config.from_pose(Pose([1.0, 0.1, 0.2], DOWN), 0.04)
    res = g.clamp(start, goal)
    # exact: the hand's +x points (x + 0.032) reach 0.85 when x = 0.818
    exact = (0.818 - 0.6) / 0.4
    travel = float(np.linalg.norm(goal.p - start.p))
    assert res.blocked and res.walls == [1]
    assert 0.0 <= (exact - res.fraction) * travel < 1e-3
    assert g.is_safe(res.config)


def test_slide_moves_along_the_wall() -> None:
    g = guard()
    start = Config.from_pose(Pose([0.80, -0.1, 0.3], DOWN), 0.04)
    goal = Config.from_pose(Pose([0.90, 0.0, 0.3], DOWN), 0.04)  # into x_max, and sideways along y
    clamped, slid = g.clamp(start, goal), g.slide(start, goal)
    assert clamped.config.p[1] == pytest.approx(-0.082, abs=1e-3)  # the plain clamp stops at the wall ...
    assert slid.config.p[1] == pytest.approx(0.0, abs=1e-9)  # ... the slide keeps the sideways motion
    assert slid.config.p[0] == pytest.approx(0.818, abs=1e-3) and g.is_safe(slid.config)


def test_slide_into_a_corner_stops_within_a_millimetre_of_both_walls() -> None:
    g = guard()
    start = Config.from_pose(Pose([0.80, 0.10, 0.3], DOWN), 0.04)
    goal = Config.from_pose(Pose([0.95, 0.40, 0.3], DOWN), 0.04)
    res = g.slide(start, goal)
    d = g.distances_one(res.config).max(axis=0)
    assert g.is_safe(res.config)
    assert -1e-3 < d[1] <= 0 and -1e-3 < d[3] <= 0  # x_max and y_max


# -- motion limits -------------------------------------------------------------------------------


def test_speed_limits_cut_a_step_and_keep_position_and_rotation_together() -> None:
    lim = MotionLimits(1.0, math.radians(90.0), 0.1)
    a = Config(np.zeros(3), np.array([0.0, 0, 0, 1]), 0.0)
    b = Config(np.array([0.1, 0, 0]), quat_from_axis_angle([0, 0, 1], math.radians(30)), 0.08)
    end, limited = lim.step(a, b, 0.01)
    assert limited
    angle_frac = math.radians(90 * 0.01) / math.radians(30)  # the rotation limit binds: 0.03
    assert np.allclose(end.p, [0.1 * angle_frac, 0, 0]) and end.w == pytest.approx(0.001)
    assert lim.step(a, b, 1.0)[0].p[0] == pytest.approx(0.1 * 0.1 * 9 / 3)  # dt capped at max_step_dt
    near = Config(np.array([0.001, 0, 0]), a.q, 0.0)
    assert lim.step(a, near, 0.01) == (near, False)


def test_limits_and_jump_rule_from_spec() -> None:
    spec = SafetySpec(max_linear_speed=0.5, max_angular_speed_deg=90, max_gripper_speed=0.1, jump_threshold=0.1)
    lim = MotionLimits.from_spec(spec)
    assert lim.max_angular_speed == pytest.approx(math.pi / 2) and lim.max_linear_speed == 0.5
    rule = JumpRule.from_spec(spec)
    a = Config(np.zeros(3), np.array([0.0, 0, 0, 1]), 0.0)
    assert rule.jump(Config(np.array([0.11, 0, 0]), a.q, 0.0), a)[0]
    assert not rule.jump(Config(np.array([0.09, 0, 0]), a.q, 0.0), a)[0]
    assert rule.jump(Config(a.p, quat_from_axis_angle([1, 0, 0], math.radians(70)), 0.0), a)[0]
    assert rule.near(Config(np.array([0.02, 0, 0]), a.q, 0.08), a)[0]
    assert not rule.near(Config(np.array([0.04, 0, 0]), a.q, 0.0), a)[0]
    with pytest.raises(ValueError):
        MotionLimits(0.0, 1.0, 1.0)


def test_stack_blocks_recipe_builds() -> None:
    recipe = load_recipe("stack_blocks")
    ws = Workspace.from_spec(recipe.workspace)
    assert len(ws) == 6 and ws.contains([0.6, 0.0, 0.5])


# -- deadman ----------------------------------------------------------------------------------


def test_deadman_fires_once_per_silence() -> None:
    d = Deadman(0.25)
    d.arm(0.0)
    assert not d.fire(0.25) and d.fire(0.2501) and not d.fire(1.0) and d.tripped
    assert d.feed(1.0) == pytest.approx(1.0) and not d.tripped
    assert not d.fire(1.2) and d.fire(1.3)
    with pytest.raises(ValueError):
        Deadman(0.0)
