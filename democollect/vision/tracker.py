"""The tag-based object tracker: fuses detections of several cameras into tracked objects.

- An object enters after `enter_after` consistent detections (each within
  `consistency_m` of the one before, none more than `leave_after_s` apart), so a single
  misread tag never creates an object in the headset.
- It leaves after `leave_after_s` unseen. Until then it keeps its key and its last pose
  (at rest): the gripper hiding the block it carries is not a delete and a create.
- Detections of one object at about the same instant (several cameras, several tags of
  the object) are fused: a weighted mean (weights grow with the tag's image area and fall
  with distance and reprojection error) after dropping estimates far from the consensus.
  An object with tags on several faces stays tracked while any one of them is seen.
- A small or head-on tag has two poses (IPPE's two solutions, tilted either way) that fit
  its corners about equally; of the two, the one the other detections of the moment and
  the track's last pose agree with is taken.
- Velocity and angular velocity are least-squares slopes of the positions and rotation
  vectors over the last `window_s` seconds of fused poses.

It implements `ObjectTracker`: `update(now_s)` takes what the detection source has
delivered and returns the objects present.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field, replace
from typing import Callable, Iterable, Protocol

import numpy as np

from democollect.geometry import Pose, normalize_quat, quat_conjugate, quat_multiply
from democollect.vision.base import ObjectState
from democollect.vision.detections import ObjectDetection

FUSE_WINDOW_S = 0.02  # detections this close in time are one observation
SEED_HISTORY = 16  # most fused poses kept per track (the window usually holds fewer)


class DetectionSource(Protocol):
    """Where detections come from (a detector process, a test)."""

    def poll(self) -> list[ObjectDetection]:
        """Detections delivered since the last call."""


def quat_log(q: np.ndarray) -> np.ndarray:
    """Rotation vector (axis * angle, rad) of a unit quaternion (x, y, z, w)."""
    q = q if q[3] >= 0 else -q
    s = np.linalg.norm(q[:3])
    if s < 1e-12:
        return 2.0 * q[:3]
    return q[:3] / s * 2.0 * np.arctan2(s, q[3])


def average_quat(quats: list[np.ndarray], weights: list[float]) -> np.ndarray:
    """Weighted mean orientation (sign-aligned linear mean; accurate for nearby rotations)."""
    ref = quats[0]
    acc = np.zeros(4)
    for q, w in zip(quats, weights):
        acc += w * (q if np.dot(q, ref) >= 0 else -q)
    return normalize_quat(acc)


def view_weight(d: ObjectDetection) -> float:
    """How much one estimate counts in a fusion: its inverse depth variance, up to a constant.

    A tag's depth error from a pixel of corner noise grows as distance^2 / (its edge in pixels),
    so the weight is the tag's image area (size, distance and obliqueness: a tag seen at a
    grazing angle is a thin sliver) over distance^2, lowered further by the reprojection error."""
    return max(d.image_area_px, 1.0) / ((d.distance_m + 0.05) ** 2 * (d.reprojection_error_px + 0.2))


def fuse(detections: list[ObjectDetection], outlier_m: float) -> Pose:
    """One pose from several estimates of the same object at the same instant (several cameras, several tags).

    The estimate with the most weight within `outlier_m` of it anchors the fusion; those farther from it
    (an IPPE flip, a misread) are dropped, the rest averaged by `view_weight`."""
    if len(detections) == 1:
        return detections[0].pose
    weights = [view_weight(d) for d in detections]
    pos = np.array([d.pose.position for d in detections])
    near = np.linalg.norm(pos[:, None, :] - pos[None, :, :], axis=2) <= outlier_m
    anchor = int(np.argmax(near.astype(float) @ np.asarray(weights)))
    keep = [i for i in range(len(detections)) if near[anchor, i]]
    total = sum(weights[i] for i in keep)
    position = sum(weights[i] * pos[i] for i in keep) / total
    return Pose(position, average_quat([detections[i].pose.orientation for i in keep], [weights[i] for i in keep]))


AGREE_RAD = np.radians(15.0)  # two orientation estimates this close are taken to agree


def resolve_ambiguity(detections: list[ObjectDetection], prior: Pose | None) -> list[ObjectDetection]:
    """Choose, for each detection with two poses (IPPE's: a small or head-on tag fits both tilts), the one
    nearer in orientation to the consensus: the candidate pose that the most weight agrees with (each
    detection by `view_weight`, the track's last pose `prior` as one more vote); a tie goes to the
    better-fitting poses. Without a second opinion each keeps its better-fitting pose."""
    if all(d.alternative is None for d in detections) or (len(detections) == 1 and prior is None):
        return detections
    weights = [view_weight(d) for d in detections]
    options = [[d.pose] if d.alternative is None else [d.pose, d.alternative] for d in detections]
    voters = list(zip(options, weights))
    if prior is not None:
        voters.append(([prior], float(np.mean(weights))))
    best, best_score = None, -1.0
    # the better-fitting poses first, so that a tie goes to them
    for cand in [o[0] for o in options] + [o[1] for o in options if len(o) > 1]:
        score = sum(w for o, w in voters if min(c.angle_to(cand) for c in o) <= AGREE_RAD)
        if score > best_score:
            best, best_score = cand, score
    out = []
    for d in detections:
        if d.alternative is not None and d.alternative.angle_to(best) < d.pose.angle_to(best):
            d = replace(d, pose=d.alternative, alternative=d.pose)
        out.append(d)
    return out


@dataclass
class Track:
    """What the tracker knows of one object."""

    key: str
    confirmed: bool = False
    hits: int = 0  # consistent detections in a row (before it is confirmed)
    last_seen_s: float = -np.inf
    pose: Pose | None = None
    history: deque = field(default_factory=lambda: deque(maxlen=SEED_HISTORY))  # (t_s, Pose)


@dataclass
class TrackerCounts:
    """What the tracker has done (for status lines and tests)."""

    detections: int = 0
    stale: int = 0  # detections older than the track's latest, dropped
    enters: int = 0
    leaves: int = 0
    rejected_enters: int = 0  # candidate runs broken by an inconsistent detection
    flipped: int = 0  # head-on detections whose other IPPE pose was taken (nearer the reference)


class TagTracker:
    """Tracks the tag map's objects from detections (implements ObjectTracker)."""

    def __init__(
        self,
        keys: Iterable[str],
        source: DetectionSource | None = None,
        enter_after: int = 3,
        leave_after_s: float = 1.0,
        consistency_m: float = 0.03,
        window_s: float = 0.3,
        extra: Callable[[], list[ObjectState]] | None = None,
    ) -> None:
        """`keys`: the objects that may appear; `extra`: states appended to every update
        (the sim's targets, shown in the headset but not seen by any camera)."""
        if enter_after < 1 or leave_after_s <= 0 or window_s <= 0:
            raise ValueError("enter_after must be >= 1, leave_after_s and window_s > 0")
        self.keys = set(keys)
        self.source = source
        self.enter_after = enter_after
        self.leave_after_s = leave_after_s
        self.consistency_m = consistency_m
        self.window_s = window_s
        self.extra = extra
        self.counts = TrackerCounts()
        # Unseen time is counted up to what the cameras have looked at, not up to now: results
        # that arrive late (a loaded machine, a slow detector) must not make objects leave.
        self.lag_s = 0.0
        self.tracks: dict[str, Track] = {}
        self._pending: list[ObjectDetection] = []

    # --- input -------------------------------------------------------------------------
    def observe(self, detections: Iterable[ObjectDetection]) -> None:
        """Add detections (any cameras, any order); they are used at the next update."""
        self._pending.extend(d for d in detections if d.key in self.keys)

    def _take(self) -> list[ObjectDetection]:
        if self.source is not None:
            self.observe(self.source.poll())
        out, self._pending = self._pending, []
        return out

    # --- the filter --------------------------------------------------------------------
    def update(self, now_s: float) -> list[ObjectState]:
        """Fold in the new detections, drop objects unseen too long, return those present."""
        new = sorted(self._take(), key=lambda d: d.t_s)
        self.counts.detections += len(new)
        if new:  # how far behind the cameras' results arrive (render or capture, then detection)
            self.lag_s = max(0.0, now_s - new[-1].t_s)
        seen_until = now_s - self.lag_s  # the latest instant the cameras have looked at
        by_key: dict[str, list[ObjectDetection]] = {}
        for d in new:
            by_key.setdefault(d.key, []).append(d)
        for key, dets in by_key.items():
            track = self.tracks.setdefault(key, Track(key))
            # group detections taken at about the same time (one capture, several cameras)
            group: list[ObjectDetection] = []
            for d in dets:
                if group and d.t_s - group[0].t_s > FUSE_WINDOW_S:
                    self._step(track, group)
                    group = []
                group.append(d)
            if group:
                self._step(track, group)
        states = []
        for key in list(self.tracks):
            track = self.tracks[key]
            if seen_until - track.last_seen_s > self.leave_after_s:
                if track.confirmed:
                    self.counts.leaves += 1
                del self.tracks[key]
                continue
            if track.confirmed:
                states.append(self._state(track, seen_until))
        if self.extra is not None:
            states.extend(self.extra())
        return states

    def _step(self, track: Track, group: list[ObjectDetection]) -> None:
        t = max(d.t_s for d in group)
        if t <= track.last_seen_s:
            self.counts.stale += len(group)
            return
        prior = track.pose if track.pose is not None and t - track.last_seen_s <= self.leave_after_s else None
        resolved = resolve_ambiguity(group, prior)
        self.counts.flipped += sum(a is not b for a, b in zip(group, resolved))
        pose = fuse(resolved, self.consistency_m)
        if not track.confirmed:
            consistent = (
                track.pose is not None
                and t - track.last_seen_s <= self.leave_after_s
                and pose.distance(track.pose) <= self.consistency_m
            )
            if consistent:
                track.hits += 1
            else:
                if track.hits > 0:
                    self.counts.rejected_enters += 1
                track.hits = 1
                track.history.clear()
            if track.hits >= self.enter_after:
                track.confirmed = True
                self.counts.enters += 1
        track.pose = pose
        track.last_seen_s = t
        track.history.append((t, pose))

    def _state(self, track: Track, seen_until_s: float) -> ObjectState:
        recent = [(t, p) for t, p in track.history if t >= track.last_seen_s - self.window_s]
        if seen_until_s - track.last_seen_s > self.window_s or len(recent) < 2:
            # unseen for a while (occluded): hold the last pose, at rest
            return ObjectState(track.key, track.pose)
        return ObjectState(track.key, track.pose, *velocities(recent))


def velocities(samples: list[tuple[float, Pose]]) -> tuple[np.ndarray, np.ndarray]:
    """(linear m/s, angular rad/s, world frame): least-squares slopes over timed poses."""
    t = np.array([s[0] for s in samples])
    t = t - t.mean()
    denom = float(np.dot(t, t))
    if denom <= 0:
        return np.zeros(3), np.zeros(3)
    pos = np.array([s[1].position for s in samples])
    ref = samples[-1][1].orientation
    # rotation vectors of each orientation relative to the latest, in the world frame:
    # q_i = exp(w (t_i - t_ref)) q_ref, so their slope is w
    rot = np.array([quat_log(quat_multiply(s[1].orientation, quat_conjugate(ref))) for s in samples])
    v = (t @ (pos - pos.mean(axis=0))) / denom
    w = (t @ (rot - rot.mean(axis=0))) / denom
    return v, w
