"""Synthetic recorded episodes with known streams, for the export's tests and benchmark.

`write_synthetic_episode` records a real MCAP file with the episode Recorder, following
the recording contract: `/headset/goal`, `/robot/command` and `/robot/state` at ~90 Hz
with timing jitter, `/objects/state` at ~30 Hz (the recipe's objects, and its targets as
static objects, as the station records them), a camera's JPEG frames at ~15 Hz,
`/episode/event` and `/link/stats`. The values are smooth functions of time (the hand
sweeps and turns about a downward-pointing orientation, so quaternion w crosses 0 and
the w >= 0 convention of recorded poses flips the sign, as on a real robot), and every
recorded sample is returned in `SyntheticTruth` so a test can check resampled values.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from democollect import __version__
from democollect.episodes.channels import (
    EPISODE_EVENT,
    HEADSET_GOAL,
    LINK_STATS,
    OBJECT_STATES,
    ROBOT_COMMAND,
    ROBOT_STATE,
    camera_image_topic,
)
from democollect.episodes.foxglove import compressed_image
from democollect.episodes.recorder import Recorder
from democollect.geometry import Pose, normalize_quat, quat_from_axis_angle, quat_multiply
from democollect.link.stats import RECORDED_COUNTERS
from democollect.recipes import Recipe, load_recipe

T0_NS = 1_700_000_000_000_000_000  # a realistic wall-clock epoch (ns)
DOWN = np.array([1.0, 0.0, 0.0, 0.0])  # gripper pointing down: 180 deg about x


@dataclass(frozen=True)
class SyntheticSpec:
    """What to record. Times in seconds from the episode start."""

    duration_s: float = 3.0
    state_hz: float = 90.0
    command_hz: float = 90.0
    objects_hz: float = 30.0
    camera_hz: float = 15.0  # 0: no camera
    camera: str = "front"
    width: int = 320
    height: int = 240
    textured: bool = False  # False: flat grey frames whose level encodes the frame number
    label: str | None = "success"
    jitter_s: float = 0.002
    seed: int = 0
    # (topic, from_s, to_s): messages of `topic` in that interval are not recorded.
    gaps: tuple[tuple[str, float, float], ...] = ()
    pause: tuple[float, float] | None = None  # no commands, pause/resume events
    hidden: tuple[str, float, float] | None = ("block_2", 1.0, 1.6)  # (key, from, to): visible False
    absent: tuple[str, float, float] | None = None  # (key, from, to): left out of /objects/state
    bad_state_every: int = 0  # every n-th /robot/state message is malformed (a joint short): not in the truth
    targets: bool = True  # the recipe's targets in every /objects/state update (at target_poses)


@dataclass
class SyntheticTruth:
    """Every recorded sample (log times int64 ns) and the episode's metadata."""

    path: Path
    recipe: Recipe
    start_ns: int
    stop_ns: int
    state_t: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    state: np.ndarray = field(default_factory=lambda: np.zeros((0, 15)))  # ee pos, quat, width, joints (the recipe's)
    command_t: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    command: np.ndarray = field(default_factory=lambda: np.zeros((0, 8)))  # pos, quat, width
    objects_t: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    objects: list[dict[str, tuple[np.ndarray, bool]]] = field(default_factory=list)  # key -> (pose 7, visible)
    camera_t: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    camera_level: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # grey level of each frame
    targets: dict[str, np.ndarray] = field(default_factory=dict)  # key -> pose 7, recorded in every update


def ee_position(t: float) -> np.ndarray:
    """Hand position (m) at t seconds."""
    return np.array([0.55 + 0.08 * np.sin(1.3 * t), 0.1 * np.cos(0.9 * t), 0.2 + 0.05 * np.sin(2.1 * t)])


def ee_orientation(t: float) -> np.ndarray:
    """Hand orientation: down, turned about z and tilted about y by a small oscillating angle (w >= 0)."""
    yaw = quat_from_axis_angle([0, 0, 1], 0.6 * np.sin(0.7 * t))
    tilt = quat_from_axis_angle([0, 1, 0], 0.15 * np.sin(2.5 * t))
    return normalize_quat(quat_multiply(yaw, quat_multiply(tilt, DOWN)))


def gripper_width(t: float, duration: float) -> float:
    """Open, then closing at mid-episode (a ramp, so holds and interpolation differ)."""
    return float(np.clip(0.08 - 0.06 * (t - duration / 2) / 0.3, 0.02, 0.08))


PANDA_HOME = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])


def joints(t: float, n: int = 7) -> np.ndarray:
    """n joint angles (rad): about the Panda's home for its 7 joints, about 0 for another arm."""
    home = PANDA_HOME if n == 7 else np.zeros(n)
    return home + 0.2 * np.sin(t * (0.5 + 0.1 * np.arange(n)))


def object_pose(key: str, t: float, duration: float) -> np.ndarray:
    """block_1 slides and turns after mid-episode; others rest. [x, y, z, qx, qy, qz, qw]."""
    if key == "block_1":
        s = max(0.0, t - duration / 2)
        q = quat_from_axis_angle([0, 0, 1], 0.8 * s)
        return np.concatenate([[0.5 + 0.05 * s, 0.12, 0.02], normalize_quat(q)])
    return np.array([0.5, -0.12, 0.02, 0.0, 0.0, 0.0, 1.0])


def target_poses(recipe: Recipe, seed: int) -> dict[str, np.ndarray]:
    """Each target's pose [x, y, z, qx, qy, qz, qw]: the recipe's (relative_to resolved), moved off it in x, y.

    The move (1 cm + 2 mm per seed in x, -5 mm in y) keeps the recorded targets apart from
    the recipe's nominal ones, so a test can tell which it got.
    """
    specs = {t.key: t for t in recipe.targets}
    shift = Pose([0.01 + 0.002 * seed, -0.005, 0.0])
    out: dict[str, Pose] = {}

    def resolve(key: str) -> Pose:
        if key not in out:
            spec = specs[key]
            local = spec.pose.to_pose()
            out[key] = shift.compose(local) if spec.relative_to is None else resolve(spec.relative_to).compose(local)
        return out[key]

    return {k: np.concatenate([resolve(k).position, resolve(k).orientation]) for k in specs}


def camera_level(i: int) -> int:
    """Grey level of camera frame i: ten levels 20 apart, so neighbours are easy to tell apart."""
    return 30 + 20 * (i % 10)


def camera_image(i: int, t: float, width: int, height: int, textured: bool, rng: np.random.Generator) -> np.ndarray:
    """BGR frame i: flat grey at camera_level(i), or a textured scene (gradient, moving blocks, noise)."""
    if not textured:
        return np.full((height, width, 3), camera_level(i), dtype=np.uint8)
    y, x = np.mgrid[0:height, 0:width]
    img = np.empty((height, width, 3), dtype=np.uint8)
    img[..., 0] = (80 + 60 * x / width).astype(np.uint8)
    img[..., 1] = (90 + 50 * y / height).astype(np.uint8)
    img[..., 2] = 110
    for k, colour in enumerate(((40, 40, 220), (220, 60, 40))):
        cx = int(width * (0.3 + 0.4 * k + 0.1 * np.sin(t + k)))
        cy = int(height * (0.5 + 0.2 * np.cos(0.7 * t + k)))
        cv2.rectangle(img, (cx - 18, cy - 18), (cx + 18, cy + 18), colour, -1)
    noise = rng.integers(-6, 7, size=img.shape, dtype=np.int16)
    return np.clip(img.astype(np.int16) + noise, 0, 255).astype(np.uint8)


def _pose_dict(v: np.ndarray) -> dict[str, list[float]]:
    return {"position": [float(x) for x in v[:3]], "orientation": [float(x) for x in v[3:7]]}


def _times(hz: float, duration: float, jitter: float, rng: np.random.Generator) -> np.ndarray:
    """Sample times (s) at about `hz`, jittered, sorted, within [0, duration]."""
    if hz <= 0:
        return np.zeros(0)
    base = np.arange(0.0, duration + 1e-9, 1.0 / hz)
    t = base + rng.uniform(-jitter, jitter, size=base.size)
    return np.sort(np.clip(t, 0.0, duration))


def write_synthetic_episode(
    path: str | Path,
    spec: SyntheticSpec = SyntheticSpec(),
    recipe: Recipe | None = None,
    index: int = 0,
) -> SyntheticTruth:
    """Record one synthetic episode to `path` (a new .mcap file) and return what was recorded."""
    recipe = recipe or load_recipe("stack_blocks")
    rng = np.random.default_rng(spec.seed)
    d = spec.duration_s
    start_ns = T0_NS + index * 100 * 1_000_000_000
    stop_ns = start_ns + int(round(d * 1e9))

    def ns(t: float) -> int:
        return start_ns + int(round(t * 1e9))

    def kept(topic: str, t: float) -> bool:
        if any(topic == g[0] and g[1] <= t < g[2] for g in spec.gaps):
            return False
        if topic == ROBOT_COMMAND and spec.pause is not None and spec.pause[0] <= t < spec.pause[1]:
            return False
        return True

    # (log_time_ns, order, topic, message): merged into log-time order before recording.
    events: list[tuple[int, int, str, dict]] = []
    truth = SyntheticTruth(Path(path), recipe, start_ns, stop_ns)

    st_t, st_v = [], []
    n = recipe.robot.n_joints  # the joints of the recipe's backend
    for i, t in enumerate(_times(spec.state_hz, d, spec.jitter_s, rng)):
        if not kept(ROBOT_STATE, t):
            continue
        v = np.concatenate([ee_position(t), ee_orientation(t), [gripper_width(t, d)], joints(t, n)])
        bad = spec.bad_state_every > 0 and i % spec.bad_state_every == spec.bad_state_every - 1
        msg = {
            "ee_pose": _pose_dict(v),
            "gripper_width": float(v[7]),
            "joint_positions": [float(x) for x in v[8 : 8 + n - 1 if bad else 8 + n]],
            "joint_velocities": [0.0] * n,
        }
        events.append((ns(t), 2, ROBOT_STATE, msg))
        if not bad:
            st_t.append(ns(t))
            st_v.append(v)

    cmd_t, cmd_v = [], []
    for seq, t in enumerate(_times(spec.command_hz, d, spec.jitter_s, rng)):
        lead = t + 0.05  # the goal leads the measured hand
        goal = np.concatenate([ee_position(lead), ee_orientation(lead), [gripper_width(lead, d)]])
        goal_msg = {
            "session_id": 1,
            "seq": seq,
            "headset_time_ns": ns(t) - 3_000_000,
            "goal_pose": _pose_dict(goal),
            "gripper_width": float(goal[7]),
            "controller_pose": _pose_dict(goal),
            "buttons": {"pause": False, "start_stop": False, "success": False, "failure": False, "discard": False},
            "finger_bends": None,
            "known_keys": list(recipe.object_keys),
            "unknown_keys": [],
        }
        events.append((ns(t), 0, HEADSET_GOAL, goal_msg))
        if not kept(ROBOT_COMMAND, t):
            continue
        cmd = {"goal_seq": seq, "pose": _pose_dict(goal), "gripper_width": float(goal[7]), "outcome": "accepted"}
        events.append((ns(t) + 200_000, 1, ROBOT_COMMAND, cmd))
        cmd_t.append(ns(t) + 200_000)
        cmd_v.append(goal)

    obj_t, obj_rows = [], []
    targets = target_poses(recipe, spec.seed) if spec.targets else {}
    truth.targets = targets
    for t in _times(spec.objects_hz, d, spec.jitter_s, rng):
        if not kept(OBJECT_STATES, t):
            continue
        row, items = {}, []
        for key in recipe.object_keys:
            if spec.absent is not None and key == spec.absent[0] and spec.absent[1] <= t < spec.absent[2]:
                continue
            visible = not (spec.hidden is not None and key == spec.hidden[0] and spec.hidden[1] <= t < spec.hidden[2])
            pose = object_pose(key, t, d)
            row[key] = (pose, visible)
            items.append(
                {"key": key, "pose": _pose_dict(pose), "velocity": [0.0] * 3, "angular_velocity": [0.0] * 3,
                 "visible": visible}
            )
        items += [
            {"key": key, "pose": _pose_dict(pose), "velocity": [0.0] * 3, "angular_velocity": [0.0] * 3,
             "visible": True}
            for key, pose in targets.items()
        ]
        events.append((ns(t), 3, OBJECT_STATES, {"objects": items}))
        obj_t.append(ns(t))
        obj_rows.append(row)

    cam_t, cam_level = [], []
    topic = camera_image_topic(spec.camera)
    for i, t in enumerate(_times(spec.camera_hz, d, spec.jitter_s, rng)):
        if not kept(topic, t):
            continue
        img = camera_image(i, t, spec.width, spec.height, spec.textured, rng)
        ok, jpeg = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, 90])
        assert ok
        events.append((ns(t), 4, topic, compressed_image(ns(t), f"camera/{spec.camera}", jpeg.tobytes())))
        cam_t.append(ns(t))
        cam_level.append(camera_level(i))

    events.append((start_ns, -1, EPISODE_EVENT, {"event": "start", "index": index, "label": None, "reason": "operator"}))
    if spec.pause is not None:
        events.append((ns(spec.pause[0]), -1, EPISODE_EVENT, {"event": "pause", "index": index, "label": None, "reason": "operator"}))
        events.append((ns(spec.pause[1]), -1, EPISODE_EVENT, {"event": "resume", "index": index, "label": None, "reason": "operator"}))
    events.append((stop_ns, 9, EPISODE_EVENT, {"event": "stop", "index": index, "label": spec.label, "reason": "operator"}))
    for s in range(int(d) + 1):
        stats = dict.fromkeys(RECORDED_COUNTERS, 0) | {k: 90 * s for k in ("received", "accepted", "sent")} | {
            "bytes_in": 200 * 90 * s, "bytes_out": 300 * 30 * s}
        events.append((ns(float(s)), 5, LINK_STATS, stats))
    events.sort(key=lambda e: (e[0], e[1]))

    metadata = {
        "recipe": recipe.to_yaml(),
        "task": recipe.name,
        "task_sentence": recipe.task,
        "operator": "synthetic",
        "seed": str(spec.seed),
        "democollect_version": __version__,
        "backend": "synthetic",
        "headset": "synthetic",
        "start_time_ns": str(start_ns),
    }
    rec = Recorder(path, metadata, queue_size=len(events) + 16)
    for t_ns, _order, topic_name, msg in events:
        rec.log(topic_name, msg, t_ns)
    final = {"stop_time_ns": str(stop_ns)} | ({"label": spec.label} if spec.label else {})
    summary = rec.close(final)
    if summary.failed or summary.dropped or summary.invalid:
        raise RuntimeError(f"synthetic recording {path} failed: {summary.error or summary.first_invalid}")

    truth.state_t = np.asarray(st_t, dtype=np.int64)
    truth.state = np.asarray(st_v, dtype=float).reshape(-1, 8 + n)
    truth.command_t = np.asarray(cmd_t, dtype=np.int64)
    truth.command = np.asarray(cmd_v, dtype=float).reshape(-1, 8)
    truth.objects_t = np.asarray(obj_t, dtype=np.int64)
    truth.objects = obj_rows
    truth.camera_t = np.asarray(cam_t, dtype=np.int64)
    truth.camera_level = np.asarray(cam_level, dtype=np.int64)
    return truth
