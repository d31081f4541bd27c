"""One recorded episode -> arrays on the fixed-fps frame grid (the rules of docs/export.md).

`episode_frames(episode, layout, fps)` returns `EpisodeFrames`: per-frame state, action,
environment state, camera frame indices and, per stream, which frames are stale. Bad
messages (missing fields, wrong lengths, non-finite numbers, JPEG data that is not a
whole JPEG) are counted per topic and dropped. An episode that cannot be put on a grid
at all raises `EpisodeSkip` with the reason.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np

from democollect.episodes.channels import (
    EPISODE_EVENT,
    HAND_COMMAND,
    OBJECT_STATES,
    ROBOT_COMMAND,
    ROBOT_STATE,
    camera_image_topic,
    object_state_entries,
)
from democollect.episodes.foxglove import image_data
from democollect.episodes.reader import Episode
from democollect.export.features import ACTION_NAMES, PER_OBJECT, QUAT_REFERENCE, CameraShape, ExportLayout
from democollect.export.instant import (
    canonical_environment,
    canonical_pose_rows,
    command_row,
    nominal_pose,
    objects_row,
    state_row,
)
from democollect.export.resample import (
    brackets,
    frame_times,
    hold,
    interpolate_quats,
    interpolate_vectors,
    seconds_to_ns,
)
from democollect.recipes import Recipe


class EpisodeSkip(Exception):
    """This episode cannot be exported; the message says why."""


@dataclass(frozen=True)
class Tolerances:
    """How far (s) from a frame time a stream's sample may lie before the frame is stale.

    camera_s is raised to four frame periods of the recipe's camera fps when that is longer
    (a sim camera renders in its own process and may skip a frame or two on a busy machine).
    command_s is None by default: the station logs a command only when it changes (and
    holds it while the operator pauses or the link is lost), so the age of the command in
    force says nothing about a gap — a stalled control loop shows in the robot state.
    """

    state_s: float = 0.1
    command_s: float | None = None
    objects_s: float = 0.25
    camera_s: float = 0.4


@dataclass
class EpisodeFrames:
    """An episode on the frame grid. Row k of every array is frame k, at times_ns[k]."""

    times_ns: np.ndarray
    state: np.ndarray  # (n, 8 + joints) float32
    action: np.ndarray  # (n, 8) float32; (n, 13) with a hand
    environment: np.ndarray  # (n, 8 * objects) float32
    image_index: dict[str, np.ndarray]  # camera -> (n,) index into that camera's messages
    stale: dict[str, np.ndarray]  # stream -> (n,) bool
    dropped: dict[str, int] = field(default_factory=dict)  # topic -> bad messages dropped
    _images: dict[str, list[tuple[int, Any]]] = field(default_factory=dict, repr=False)
    _decoded: dict[str, tuple[int, np.ndarray]] = field(default_factory=dict, repr=False)

    @property
    def n_frames(self) -> int:
        """Number of frames."""
        return int(self.times_ns.shape[0])

    @property
    def stale_any(self) -> np.ndarray:
        """(n,) True where any stream is stale."""
        out = np.zeros(self.n_frames, dtype=bool)
        for s in self.stale.values():
            out |= s
        return out

    @property
    def gappy_frames(self) -> int:
        """How many frames have at least one stale stream."""
        return int(self.stale_any.sum())

    def stale_counts(self) -> dict[str, int]:
        """Stale frames per stream (streams with none left out)."""
        return {k: int(v.sum()) for k, v in self.stale.items() if v.any()}

    def take(self, rows: np.ndarray) -> "EpisodeFrames":
        """The episode with only frames `rows` (indices in order); images are shared, not copied."""
        return EpisodeFrames(
            times_ns=self.times_ns[rows],
            state=self.state[rows],
            action=self.action[rows],
            environment=self.environment[rows],
            image_index={k: v[rows] for k, v in self.image_index.items()},
            stale={k: v[rows] for k, v in self.stale.items()},
            dropped=dict(self.dropped),
            _images=self._images,
        )

    def image(self, camera: str, k: int) -> np.ndarray:
        """Frame k's image of `camera`: RGB uint8 (height, width, 3). Raises EpisodeSkip if it does not decode."""
        idx = int(self.image_index[camera][k])
        cached = self._decoded.get(camera)
        if cached is not None and cached[0] == idx:
            return cached[1]
        t, msg = self._images[camera][idx]
        rgb = decode_jpeg(_jpeg_bytes(msg))
        if rgb is None:
            raise EpisodeSkip(f"camera {camera}: the frame logged at {t} ns does not decode as an image")
        self._decoded[camera] = (idx, rgb)
        return rgb


def decode_jpeg(data: bytes) -> np.ndarray | None:
    """RGB uint8 image of JPEG (or PNG) bytes; None if they do not decode."""
    img = cv2.imdecode(np.frombuffer(data, dtype=np.uint8), cv2.IMREAD_COLOR)
    if img is None:
        return None
    return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)


def _jpeg_bytes(msg: Any) -> bytes:
    return image_data(msg)


def _is_whole_jpeg(data: bytes) -> bool:
    # A truncated JPEG lacks its end-of-image marker (some writers pad after it).
    return len(data) > 4 and data[:2] == b"\xff\xd8" and b"\xff\xd9" in data[-64:]


def _parse(
    records: list[tuple[int, Any]], parse: Callable[[Any], Any], dropped: Counter, topic: str
) -> tuple[np.ndarray, list]:
    """Parse each message; bad ones are counted in dropped[topic]. Returns sorted times and rows."""
    times, rows = [], []
    for t, msg in records:
        try:
            rows.append(parse(msg))
            times.append(int(t))
        except (KeyError, TypeError, ValueError, IndexError):
            dropped[topic] += 1
    order = np.argsort(np.asarray(times, dtype=np.int64), kind="stable")
    return np.asarray(times, dtype=np.int64)[order], [rows[i] for i in order]


def _joint_mismatch(records: list[tuple[int, Any]], n_joints: int, backend: str) -> str | None:
    """Why no state fits when the recording's joint vectors are of another length than the backend's; else None."""
    lengths = Counter(
        len(m["joint_positions"]) for _t, m in records if isinstance(m, dict) and isinstance(m.get("joint_positions"), list)
    )
    if not lengths or n_joints in lengths:
        return None
    seen = ", ".join(str(n) for n, _ in lengths.most_common())
    return f"its {ROBOT_STATE} joint_positions have {seen} values; the recipe's {backend} backend has {n_joints} joints"


def _vector_rows(
    records: list[tuple[int, Any]], row: Callable[[Any], list[Any]], width: int, dropped: Counter, topic: str
) -> tuple[np.ndarray, np.ndarray]:
    """Sorted times and (n, width) rows of a pose stream; malformed messages counted in dropped[topic].

    The structure (keys, lengths) is checked per message; numbers, finiteness and the
    quaternion (columns 3..6) for all rows at once.
    """
    times, rows = [], []
    for t, msg in records:
        try:
            r = row(msg)
        except (KeyError, TypeError, ValueError, IndexError):
            dropped[topic] += 1
            continue
        times.append(int(t))
        rows.append(r)
    try:
        values = np.asarray(rows, dtype=float).reshape(-1, width)
    except (TypeError, ValueError):  # a non-number somewhere: find it row by row
        good = [i for i, r in enumerate(rows) if _all_numbers(r)]
        dropped[topic] += len(rows) - len(good)
        times = [times[i] for i in good]
        values = np.asarray([rows[i] for i in good], dtype=float).reshape(-1, width)
    ok = np.isfinite(values).all(axis=1) & (np.linalg.norm(values[:, 3:7], axis=1) > 1e-9)
    dropped[topic] += int((~ok).sum())
    t = np.asarray(times, dtype=np.int64)[ok]
    values = values[ok]
    order = np.argsort(t, kind="stable")
    return t[order], values[order]


def _all_numbers(row: list[Any]) -> bool:
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in row)


def _pause_mask(episode: Episode, grid: np.ndarray) -> np.ndarray:
    """Frames between a `pause` event and the next `resume` (the arm holds the command in force)."""
    mask = np.zeros(grid.shape, dtype=bool)
    paused_at: int | None = None
    for t, msg in sorted(episode.topic(EPISODE_EVENT), key=lambda r: r[0]):
        event = msg.get("event") if isinstance(msg, dict) else None
        if event == "pause" and paused_at is None:
            paused_at = int(t)
        elif event in ("resume", "stop") and paused_at is not None:
            mask |= (grid >= paused_at) & (grid < int(t))
            paused_at = None
    if paused_at is not None:
        mask |= grid >= paused_at
    return mask


def recorded_cameras(episode: Episode, recipe: Recipe) -> list[str]:
    """Cameras with at least one image in the episode: recipe order first, then by name."""
    names = []
    for topic, records in episode.messages.items():
        if topic.startswith("/camera/") and topic.endswith("/image") and records:
            names.append(topic[len("/camera/") : -len("/image")])
    order = {c.name: i for i, c in enumerate(recipe.cameras)}
    return sorted(names, key=lambda n: (order.get(n, len(order)), n))


def camera_shapes(episode: Episode, cameras: list[str]) -> list[CameraShape]:
    """Each camera's frame size, from its first image that decodes."""
    shapes = []
    for cam in cameras:
        for t, msg in episode.topic(camera_image_topic(cam)):
            try:
                rgb = decode_jpeg(_jpeg_bytes(msg))
            except (KeyError, TypeError, ValueError):
                rgb = None
            if rgb is not None:
                shapes.append(CameraShape(cam, int(rgb.shape[0]), int(rgb.shape[1])))
                break
        else:
            raise EpisodeSkip(f"camera {cam}: no image in the recording decodes")
    return shapes


def episode_frames(
    episode: Episode,
    recipe: Recipe,
    layout: ExportLayout,
    fps: float,
    tolerances: Tolerances = Tolerances(),
) -> EpisodeFrames:
    """Resample one episode onto the fixed-fps grid; see docs/export.md for the rules.

    The grid starts at the latest of: the episode start (metadata), the first robot
    state, the first command, the first object update (if the layout has objects) and
    each camera's first image; it ends at the earlier of the episode stop and the last
    robot state. Raises EpisodeSkip if a stream the layout needs is missing.
    """
    dropped: Counter[str] = Counter()
    states = episode.topic(ROBOT_STATE)
    # A state whose joint vector is not of the layout's length (the backend's joints) is malformed.
    n_joints = layout.n_joints
    st_t, st = _vector_rows(states, state_row(n_joints), len(layout.state_names), dropped, ROBOT_STATE)
    cmd_t, cmd = _vector_rows(episode.topic(ROBOT_COMMAND), command_row, len(ACTION_NAMES), dropped, ROBOT_COMMAND)
    if st_t.size == 0:
        raise EpisodeSkip(_joint_mismatch(states, n_joints, recipe.robot.backend) or _missing(ROBOT_STATE, episode, dropped))
    if cmd_t.size == 0:
        raise EpisodeSkip(_missing(ROBOT_COMMAND, episode, dropped))
    obj_t, obj_rows = _parse(episode.topic(OBJECT_STATES), objects_row, dropped, OBJECT_STATES)
    if layout.object_keys and obj_t.size == 0:
        raise EpisodeSkip(_missing(OBJECT_STATES, episode, dropped))

    images: dict[str, list[tuple[int, Any]]] = {}
    for cam in layout.cameras:
        topic = camera_image_topic(cam.name)
        good = []
        for t, msg in episode.topic(topic):
            try:
                ok = _is_whole_jpeg(_jpeg_bytes(msg))
            except (KeyError, TypeError, ValueError):
                ok = False
            if ok:
                good.append((int(t), msg))
            else:
                dropped[topic] += 1
        good.sort(key=lambda r: r[0])
        if not good:
            raise EpisodeSkip(_missing(topic, episode, dropped))
        images[cam.name] = good

    firsts = [int(st_t[0]), int(cmd_t[0])]
    if layout.object_keys:
        firsts.append(int(obj_t[0]))
    firsts += [imgs[0][0] for imgs in images.values()]
    start = max(firsts)
    if episode.start_time_ns is not None:
        start = max(start, episode.start_time_ns)
    stop = int(st_t[-1])
    if episode.stop_time_ns is not None:
        stop = min(stop, episode.stop_time_ns)
    grid = frame_times(start, stop, fps)
    if grid.size == 0:
        raise EpisodeSkip("too short: no time span where robot state, commands, objects and cameras all have data")

    stale: dict[str, np.ndarray] = {}

    # Robot state: interpolated (positions, width, joints linearly; orientation by slerp).
    tol = seconds_to_ns(tolerances.state_s)
    pos = interpolate_vectors(st_t, st[:, 0:3], grid, tol)
    quat = interpolate_quats(st_t, st[:, 3:7], grid, tol)
    rest = interpolate_vectors(st_t, st[:, 7:], grid, tol)
    state = canonical_pose_rows(np.hstack([pos.values, quat.values, rest.values]), 3, np.asarray(QUAT_REFERENCE))
    stale["state"] = pos.stale

    # Action: the command in force (sample and hold); a pause holds it legitimately.
    no_limit = np.iinfo(np.int64).max
    held = hold(cmd_t, grid, no_limit if tolerances.command_s is None else seconds_to_ns(tolerances.command_s))
    action = cmd[np.maximum(held.index, 0)].copy()
    canonical_pose_rows(action, 3, np.asarray(QUAT_REFERENCE))
    stale["action"] = held.stale & ~(_pause_mask(episode, grid) & (held.index >= 0))
    if layout.hand:
        action = np.hstack([action, _hand_columns(episode, grid, dropped)])

    # Objects, then targets (recorded as static objects): pose and visible flag each.
    environment = np.zeros((grid.size, PER_OBJECT * len(layout.entry_keys)))
    if layout.entry_keys:
        tol = seconds_to_ns(tolerances.objects_s)
        if layout.object_keys:
            stale["objects"] = brackets(obj_t, grid, tol).stale
        last_msg = hold(obj_t, grid, tol).index  # the update in force: visibility
        for j, key in enumerate(layout.entry_keys):
            environment[:, PER_OBJECT * j : PER_OBJECT * (j + 1)] = _object_columns(
                key, recipe, obj_t, obj_rows, grid, last_msg, tol
            )
        canonical_environment(environment, layout, recipe)

    image_index = {}
    for cam in layout.cameras:
        times = np.asarray([t for t, _ in images[cam.name]], dtype=np.int64)
        tol_s = tolerances.camera_s
        spec = next((c for c in recipe.cameras if c.name == cam.name), None)
        if spec is not None:
            tol_s = max(tol_s, 4.0 / spec.fps)
        h = hold(times, grid, seconds_to_ns(tol_s))
        image_index[cam.name] = np.maximum(h.index, 0)
        stale[f"camera/{cam.name}"] = h.stale

    return EpisodeFrames(
        times_ns=grid,
        state=state.astype(np.float32),
        action=action.astype(np.float32),
        environment=environment.astype(np.float32),
        image_index=image_index,
        stale=stale,
        dropped={k: v for k, v in dropped.items() if v},
        _images=images,
    )


def _hand_columns(episode: Episode, grid: np.ndarray, dropped: Counter) -> np.ndarray:
    """(n, 5) finger bends in force at each frame (sample and hold); 0 (open) before the first."""
    times, rows = [], []
    for t, m in episode.topic(HAND_COMMAND):
        try:
            b = [float(v) for v in m["bends"]]
        except (KeyError, TypeError, ValueError):
            b = []
        if len(b) != 5 or not all(map(math.isfinite, b)):
            dropped[HAND_COMMAND] += 1
            continue
        times.append(int(t))
        rows.append(b)
    out = np.zeros((grid.size, 5))
    if not times:
        return out
    order = np.argsort(np.asarray(times, dtype=np.int64), kind="stable")
    t_sorted = np.asarray(times, dtype=np.int64)[order]
    values = np.asarray(rows, dtype=float)[order]
    idx = np.searchsorted(t_sorted, grid, side="right") - 1
    out[idx >= 0] = values[idx[idx >= 0]]
    return out


def _object_columns(
    key: str,
    recipe: Recipe,
    obj_t: np.ndarray,
    obj_rows: list[dict[str, tuple[list[float], bool]]],
    grid: np.ndarray,
    last_msg: np.ndarray,
    tol: int,
) -> np.ndarray:
    """(n, 8) pose and visible flag of one object over the grid."""
    times = np.asarray([t for t, row in zip(obj_t, obj_rows) if key in row], dtype=np.int64)
    poses = np.asarray([row[key][0] for row in obj_rows if key in row], dtype=float).reshape(-1, 7)
    out = np.zeros((grid.size, PER_OBJECT))
    if times.size == 0:
        out[:, 0:7] = nominal_pose(recipe, key)  # never reported: the recipe's nominal pose, flagged not visible
        return out
    out[:, 0:3] = interpolate_vectors(times, poses[:, 0:3], grid, tol).values
    out[:, 3:7] = interpolate_quats(times, poses[:, 3:7], grid, tol).values
    # Visible: the object was in the latest update at or before the frame, and seen there.
    visible = [bool(i >= 0 and key in obj_rows[i] and obj_rows[i][key][1]) for i in last_msg]
    out[:, 7] = np.asarray(visible, dtype=float)
    return out


def _missing(topic: str, episode: Episode, dropped: Counter) -> str:
    n = len(episode.topic(topic))
    if n == 0 and topic == ROBOT_COMMAND:
        return (f"no {topic} messages in the recording: no headset goal reached the robot "
                "(the headset was not connected, or not tracking)")
    if n == 0:
        return f"no {topic} messages in the recording"
    return f"none of the {n} {topic} messages could be used ({dropped[topic]} malformed)"


__all__ = [
    "EpisodeFrames",
    "EpisodeSkip",
    "Tolerances",
    "camera_shapes",
    "decode_jpeg",
    "episode_frames",
    "recorded_cameras",
]
