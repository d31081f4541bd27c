"""Property tests of the safety guarantees over random goal sequences.

Hypothesis draws a seed (and the mode); numpy generates the sequence from it - random
workspaces (boxes, tilted half-spaces), polytopes, speed limits, and an operator whose
goals wander across the walls, turn, open and close the gripper, jump, go silent, pause and
come back. Every command the filter exposes is then checked with independent arithmetic
(rotation matrices and walls computed here from the recipe fields, not by the safety code).
Across the tests below that is 10,500 random sequences.
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from democollect.geometry import Pose
from democollect.recipes import SafetySpec, WorkspaceSpec
from democollect.safety import PANDA_FINGER_VERTICES, PANDA_HAND_VERTICES, Config, SafetyFilter

SEEDS = st.integers(0, 2**32 - 1)
MODES = st.sampled_from(["reject", "clamp"])
SETTINGS = dict(deadline=None, suppress_health_check=[HealthCheck.too_slow], database=None)
GRIPPER_MAX = 0.08


# -- independent checking ------------------------------------------------------------------------


def rotation_matrices(q: np.ndarray) -> np.ndarray:
    """(k, 3, 3) from (k, 4) unit quaternions (x, y, z, w), the textbook formula, written out here."""
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    x, y, z, w = q.T
    r = np.empty((len(q), 3, 3))
    r[:, 0] = np.stack([1 - 2 * (y**2 + z**2), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=1)
    r[:, 1] = np.stack([2 * (x * y + w * z), 1 - 2 * (x**2 + z**2), 2 * (y * z - w * x)], axis=1)
    r[:, 2] = np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x**2 + y**2)], axis=1)
    return r


def rotation_angles(q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
    """Angles (k,) of the rotations q0_i -> q1_i."""
    d = np.abs(np.sum(q0 * q1, axis=1)) / (np.linalg.norm(q0, axis=1) * np.linalg.norm(q1, axis=1))
    return 2.0 * np.arccos(np.clip(d, -1.0, 1.0))


class Checker:
    """The recipe's walls and polytope, evaluated without the safety package."""

    def __init__(self, spec: WorkspaceSpec) -> None:
        hand = PANDA_HAND_VERTICES if spec.ee_vertices is None else spec.ee_vertices
        self.hand = np.array(hand, float).reshape(-1, 3)
        fingers = PANDA_FINGER_VERTICES if spec.finger_vertices is None else spec.finger_vertices
        self.fingers = np.array(fingers, float).reshape(-1, 3)
        self.lo = np.array(spec.box.min) if spec.box else None
        self.hi = np.array(spec.box.max) if spec.box else None
        self.n = np.array([h.normal for h in spec.half_spaces], float).reshape(-1, 3)
        self.o = np.array([h.offset for h in spec.half_spaces], float)

    def points(self, pos: np.ndarray, quats: np.ndarray, widths: np.ndarray) -> np.ndarray:
        """World points (k, n, 3) of k configurations."""
        k = len(pos)
        f = np.repeat(self.fingers[None], k, axis=0)
        f[:, :, 1] += np.sign(self.fingers[:, 1])[None, :] * widths[:, None] / 2.0
        local = np.concatenate([np.repeat(self.hand[None], k, axis=0), f], axis=1)
        return np.einsum("kij,knj->kni", rotation_matrices(quats), local) + pos[:, None, :]

    def distances(self, pts: np.ndarray) -> np.ndarray:
        """(k, n, walls) signed distances (m, > 0 outside): box faces (min then max per axis), then half-spaces."""
        parts = []
        if self.lo is not None:
            parts += [self.lo - pts, pts - self.hi]
        if len(self.n):
            norm = np.linalg.norm(self.n, axis=1)
            parts.append(pts @ (self.n / norm[:, None]).T - self.o / norm)
        return np.concatenate(parts, axis=2)

    def excess(self, pts: np.ndarray) -> np.ndarray:
        """(k,) how far (m) the worst point of each configuration is outside the walls (<= 0 inside)."""
        return self.distances(pts).max(axis=(1, 2))


# -- random set-ups -------------------------------------------------------------------------------


def pick(rng: np.random.Generator, values: list[float], p: list[float]) -> float:
    """rng.choice for a few plain values (much cheaper)."""
    u, acc = rng.random(), 0.0
    for v, w in zip(values, p):
        acc += w
        if u < acc:
            return v
    return values[-1]


def random_quat(rng: np.random.Generator) -> np.ndarray:
    q = rng.normal(size=4)
    return q / np.linalg.norm(q)


def axis_angle(rng: np.random.Generator, angle: float) -> np.ndarray:
    x, y, z = rng.normal(size=3).tolist()
    k = math.sin(angle / 2) / math.sqrt(x * x + y * y + z * z)
    return np.array([x * k, y * k, z * k, math.cos(angle / 2)])


def qmul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array(
        [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
         aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz]
    )


def random_setup(rng: np.random.Generator) -> tuple[WorkspaceSpec, np.ndarray, float]:
    """A workspace spec (box, maybe a tilted wall, maybe a custom polytope), its centre, and the polytope radius."""
    data: dict = {}
    if rng.random() < 0.2:  # another end-effector: random points
        data["ee_vertices"] = (rng.uniform(-0.1, 0.1, size=(int(rng.integers(1, 9)), 3))).tolist()
        fingers = rng.uniform(-0.05, 0.05, size=(int(rng.integers(0, 5)), 3))
        fingers[:, 1] = np.where(fingers[:, 1] >= 0, 1, -1) * (np.abs(fingers[:, 1]) + 0.002)
        data["finger_vertices"] = fingers.tolist()
        hand, fng = np.array(data["ee_vertices"]), fingers
    else:
        hand, fng = PANDA_HAND_VERTICES, PANDA_FINGER_VERTICES
    spread = fng + np.c_[np.zeros(len(fng)), np.sign(fng[:, 1]) * GRIPPER_MAX / 2, np.zeros(len(fng))]
    radius = float(np.max(np.linalg.norm(np.concatenate([hand, spread]), axis=1)))
    size = rng.uniform(2 * radius + 0.02, 2 * radius + 0.5, size=3)
    lo = rng.uniform([0.2, -0.4, -0.05], [0.5, -0.1, 0.1])
    centre = lo + size / 2
    data["box"] = {"min": lo.tolist(), "max": (lo + size).tolist()}
    if rng.random() < 0.4:  # a tilted wall, at least radius + 1 cm from the centre
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        scale = rng.uniform(0.5, 3.0)  # normals need not be unit length
        offset = float(n @ centre) + rng.uniform(radius + 0.01, radius + 0.2)
        data["half_spaces"] = [{"normal": (n * scale).tolist(), "offset": offset * scale}]
    return WorkspaceSpec.model_validate(data), centre, radius


def random_safety(rng: np.random.Generator, mode: str) -> SafetySpec:
    return SafetySpec(
        mode=mode,
        max_linear_speed=float(rng.uniform(0.05, 2.0)),
        max_angular_speed_deg=float(rng.uniform(20.0, 360.0)),
        max_gripper_speed=float(rng.uniform(0.02, 0.5)),
        jump_threshold=float(rng.uniform(0.05, 0.3)),
        reengage_distance=float(rng.uniform(0.01, 0.05)),
        link_timeout=float(rng.uniform(0.1, 0.5)),
    )


def run_operator(seed: int, mode: str, steps: int) -> tuple[SafetyFilter, Checker, SafetySpec, dict[str, np.ndarray]]:
    """A random operator drives a filter; every exposed command is recorded with its time."""
    rng = np.random.default_rng(seed)
    spec, centre, radius = random_setup(rng)
    safety = random_safety(rng, mode)
    f = SafetyFilter(spec, safety, GRIPPER_MAX)
    start = Pose(centre + rng.uniform(-0.005, 0.005, 3), random_quat(rng))
    t = float(rng.uniform(0, 100))
    f.reset(start, float(rng.uniform(0, GRIPPER_MAX)), t)
    gp, gq, gw = start.position.copy(), start.orientation.copy(), f.command[1]
    attractor = centre + rng.uniform(-1, 1, 3) * (radius + 0.25)
    rec_t, rec_p, rec_q, rec_w = [t], [start.position], [start.orientation], [f.command[1]]
    for i in range(steps):
        u = rng.random()
        if u < 0.08:
            t += pick(rng, [0.0, rng.uniform(0.001, 0.05)], [0.5, 0.5])
            f.set_paused(rng.random() < 0.5, t)
        elif u < 0.3:
            t += pick(rng, [0.0, rng.uniform(0.0005, 0.03), rng.uniform(0.1, 0.8)], [0.1, 0.8, 0.1])
            f.tick(t)
        else:
            t += pick(rng, [0.0, rng.uniform(0.001, 0.03), rng.uniform(0.2, 1.0)], [0.1, 0.82, 0.08])
            if f.state != "engaged" and rng.random() < 0.5:  # the operator brings the controller back
                cp, cw = f.command
                gp = cp.position + rng.uniform(-1, 1, 3) * f.jumps.reengage_distance * 0.5
                gq, gw = qmul(cp.orientation, axis_angle(rng, rng.uniform(0, f.jumps.reengage_angle * 0.9))), cw
            else:
                scale = pick(rng, [0.003, 0.02, 0.08, 0.3], [0.4, 0.35, 0.2, 0.05])
                if rng.random() < 0.3:
                    attractor = centre + rng.uniform(-1, 1, 3) * (radius + 0.25)
                gp = gp + 0.3 * (attractor - gp) * rng.random() + rng.normal(0, scale, 3)
                angle = pick(rng, [0.02, 0.3, 1.0, 3.0], [0.4, 0.35, 0.2, 0.05]) * rng.random()
                gq = qmul(gq, axis_angle(rng, angle))
                if rng.random() < 0.9:  # widths beyond 0..max are sent too: they are rejected, never applied
                    gw = float(np.clip(gw + rng.normal(0, 0.02), -0.02, 0.12))
                else:
                    gw = float(rng.uniform(-0.02, 0.12))
            if rng.random() < 0.02:
                f.on_goal(Pose([math.nan, 0.0, 0.0]), gw, t, i)
            else:
                f.on_goal(Pose(gp, gq), gw, t, i)
        pose, width = f.command
        rec_t.append(t)
        rec_p.append(pose.position)
        rec_q.append(pose.orientation)
        rec_w.append(width)
    rec = {"t": np.array(rec_t), "p": np.array(rec_p), "q": np.array(rec_q), "w": np.array(rec_w)}
    return f, Checker(spec), safety, rec


# -- the properties ------------------------------------------------------------------------------


@settings(max_examples=5000, **SETTINGS)
@given(seed=SEEDS, mode=MODES)
def test_every_command_is_inside_and_within_the_speed_limits(seed: int, mode: str) -> None:
    """No command ever has a polytope point outside the workspace, and every command is
    reachable from the one before at the linear, angular and gripper speed limits."""
    _, checker, safety, rec = run_operator(seed, mode, steps=8)
    excess = checker.excess(checker.points(rec["p"], rec["q"], rec["w"]))
    assert np.all(excess <= 0.0), f"command outside the walls by {excess.max():.3e} m at step {int(np.argmax(excess))}"
    dt = np.diff(rec["t"])
    assert np.all(dt >= 0)
    moved = np.linalg.norm(np.diff(rec["p"], axis=0), axis=1)
    turned = rotation_angles(rec["q"][:-1], rec["q"][1:])
    opened = np.abs(np.diff(rec["w"]))
    assert np.all(moved <= safety.max_linear_speed * dt + 1e-9), "linear speed limit broken"
    assert np.all(turned <= math.radians(safety.max_angular_speed_deg) * dt + 1e-6), "angular speed limit broken"
    assert np.all(opened <= safety.max_gripper_speed * dt + 1e-12), "gripper speed limit broken"
    assert np.all((rec["w"] >= 0) & (rec["w"] <= GRIPPER_MAX))


@settings(max_examples=1700, **SETTINGS)
@given(seed=SEEDS, mode=MODES)
def test_a_rotation_alone_that_swings_a_point_through_a_wall_is_caught(seed: int, mode: str) -> None:
    """Same position and width, only turned: when the turned polytope crosses a wall the goal is
    refused (reject) or stopped short (clamp), and no command ever crosses it."""
    rng = np.random.default_rng(seed)
    spec, centre, _ = random_setup(rng)
    checker = Checker(spec)
    f = SafetyFilter(spec, random_safety(rng, mode), GRIPPER_MAX)
    width = float(rng.uniform(0, GRIPPER_MAX))
    q0 = random_quat(rng)
    q1 = qmul(q0, axis_angle(rng, rng.uniform(0.05, 0.95) * f.jumps.jump_angle))
    wall = int(rng.integers(0, 6))  # one of the box walls
    axis, sign = wall // 2, (-1.0 if wall % 2 == 0 else 1.0)
    reach = [  # how far the polytope reaches towards that wall from the EE origin, before and after the turn
        float((checker.points(np.zeros((1, 3)), q[None], np.array([width]))[0][:, axis] * sign).max()) for q in (q0, q1)
    ]
    if reach[1] < reach[0]:  # make the turn the one that reaches further towards the wall
        q0, q1, reach = q1, q0, reach[::-1]
    if reach[1] - reach[0] < 1e-3:
        return  # this turn does not move any point towards that wall
    box_face = (spec.box.max if sign > 0 else spec.box.min)[axis]
    pos = centre.copy()
    pos[axis] = box_face - sign * float(rng.uniform(reach[0] + 1e-4, reach[1] - 1e-4))
    start, goal = Pose(pos, q0), Pose(pos, q1)
    if checker.excess(checker.points(pos[None], q0[None], np.array([width])))[0] > 0:
        return  # the tilted wall is in the way of the start pose
    t = 1.0
    f.reset(start, width, t)
    assert f.on_goal(start, width, t + 0.001, 0).outcome == "reengaged"
    d = f.on_goal(goal, width, t + 0.002, 1)
    assert d.outcome in ("rejected_wall", "clamped"), d.reason
    assert wall in d.violated_walls or len(spec.half_spaces) and d.violated_walls
    ps, qs, ws = [], [], []
    for k in range(12):
        f.tick(t + 0.01 * (k + 1))
        p, w = f.command
        ps.append(p.position)
        qs.append(p.orientation)
        ws.append(w)
    assert np.all(checker.excess(checker.points(np.array(ps), np.array(qs), np.array(ws))) <= 0.0)


@settings(max_examples=1700, **SETTINGS)
@given(seed=SEEDS)
def test_clamp_stays_inside_and_reaches_the_wall_within_a_millimetre(seed: int) -> None:
    """From a safe start towards an unsafe goal (moved, turned, opened - any mix), the clamp stops at a
    safe configuration with some point within 1 mm of a wall; for moves without turning it is the
    first crossing of the straight path, to 1 mm."""
    rng = np.random.default_rng(seed)
    spec, centre, radius = random_setup(rng)
    checker = Checker(spec)
    f = SafetyFilter(spec, SafetySpec(mode="clamp"), GRIPPER_MAX)
    start = Config(centre + rng.uniform(-0.01, 0.01, 3), random_quat(rng), float(rng.uniform(0, GRIPPER_MAX)))
    turn = rng.random() < 0.6
    gq = qmul(start.q, axis_angle(rng, rng.uniform(0, math.pi))) if turn else start.q
    gp = centre + rng.uniform(-1, 1, 3) * (radius + 0.4)
    same_width = not turn and rng.random() < 0.5
    goal = Config(gp, gq / np.linalg.norm(gq), start.w if same_width else float(rng.uniform(0, GRIPPER_MAX)))

    def excess(c: Config) -> float:
        return float(checker.excess(checker.points(c.p[None], c.q[None], np.array([c.w])))[0])

    if excess(start) > 0 or excess(goal) <= 0:
        return
    res = f.guard.clamp(start, goal)
    assert res.blocked and excess(res.config) <= 0.0
    assert excess(res.config) > -1e-3, "clamp stopped more than 1 mm before any wall"
    if not turn:  # straight path: every point moves linearly, so its first crossing is exact
        d0, d1 = (checker.distances(checker.points(c.p[None], c.q[None], np.array([c.w])))[0] for c in (start, goal))
        crossing = d1 > 0
        first_out = float(np.min(-d0[crossing] / (d1[crossing] - d0[crossing])))
        travel = float(np.linalg.norm(goal.p - start.p) + abs(goal.w - start.w) / 2)
        assert res.fraction <= first_out + 1e-12 and (first_out - res.fraction) * travel < 1e-3
    # what the filter's clamp mode does: clamp, then slide along the wall(s) that stopped it
    slid = f.guard.slide(start, goal)
    assert excess(slid.config) <= 0.0
    assert np.linalg.norm(slid.config.p - goal.p) <= np.linalg.norm(res.config.p - goal.p) + 1e-12
    if same_width:
        assert excess(slid.config) > -1e-3, "slide left the wall"


@settings(max_examples=1700, **SETTINGS)
@given(seed=SEEDS, mode=MODES)
def test_rate_limited_approach_keeps_the_limits_and_arrives(seed: int, mode: str) -> None:
    """A goal that is no jump is approached within the limits on ticks of random length, and reached."""
    rng = np.random.default_rng(seed)
    spec, centre, radius = random_setup(rng)
    checker = Checker(spec)
    safety = random_safety(rng, mode)
    f = SafetyFilter(spec, safety, GRIPPER_MAX)
    q0 = random_quat(rng)
    start = Pose(centre, q0)
    # within 1 cm of the centre every orientation fits (the centre is radius + 1 cm inside), so
    # the goal and the whole way to it are safe; the goal is at most `budget` seconds away
    budget = float(rng.uniform(0.02, 0.3))
    offset = rng.uniform(-1, 1, 3)
    reach = min(0.0055, safety.jump_threshold / 2, safety.max_linear_speed * budget)
    offset *= rng.random() * reach / np.abs(offset).max()
    angle = float(rng.random() * min(0.9 * f.jumps.jump_angle, math.radians(safety.max_angular_speed_deg) * budget))
    goal = Pose(centre + offset, qmul(q0, axis_angle(rng, angle)))
    w0 = float(rng.uniform(0.0, GRIPPER_MAX))  # widths out of range are rejected (test_safety_filter.py)
    w1 = min(max(w0 + float(rng.uniform(-1, 1)) * safety.max_gripper_speed * budget, 0.0), GRIPPER_MAX)
    f.reset(start, w0, 0.0)
    f.on_goal(start, w0, 0.0, 0)
    d = f.on_goal(goal, w1, 0.0, 1)
    assert d.outcome in ("accepted", "limited"), d.reason
    w1c = min(max(w1, 0.0), GRIPPER_MAX)
    times, ps, qs, ws = [], [], [], []

    def record(t: float) -> None:
        pose, width = f.command
        times.append(t)
        ps.append(pose.position)
        qs.append(pose.orientation)
        ws.append(width)

    t = 0.0
    record(t)
    while t < budget + 0.05:
        t += float(rng.uniform(0.0, 0.04))
        f.on_goal(goal, w1, t, 2)  # the goal keeps arriving (gaps < 0.1 s: the link stays up)
        record(t)
        if rng.random() < 0.5:
            t += float(rng.uniform(0.0, 0.04))
            f.tick(t)
            record(t)
    tt, pp, qq, ww = np.array(times), np.array(ps), np.array(qs), np.array(ws)
    dt = np.diff(tt)
    assert np.all(np.linalg.norm(np.diff(pp, axis=0), axis=1) <= safety.max_linear_speed * dt + 1e-9)
    assert np.all(rotation_angles(qq[:-1], qq[1:]) <= math.radians(safety.max_angular_speed_deg) * dt + 1e-6)
    assert np.all(np.abs(np.diff(ww)) <= safety.max_gripper_speed * dt + 1e-12)
    assert np.all(checker.excess(checker.points(pp, qq, ww)) <= 0.0)
    assert f.state == "engaged"
    assert np.allclose(pp[-1], goal.position, atol=1e-9) and ww[-1] == w1c
    assert rotation_angles(qq[-1:], goal.orientation[None])[0] < 1e-6
