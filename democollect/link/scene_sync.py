"""Object sync between the station's tracker and the headset's scene, as the reference system,
for scenes of any size.

Each object has a unique key. From the tracker's current objects and the keys of the
headset's latest frame, the station sends, every update:

- an update (pose, velocity, angular velocity) for each key both sides know;
- a create (type, key, size, colour, name) for each detected object the headset lacks,
  and for each key the headset reported unknown (it got an update for a key it does
  not have) - followed by an update in the same message, so it appears in place;
- a delete for each key the headset knows whose object left the scene (and for each
  unknown key whose object is gone, which clears it from the headset's unknown list).

Creates and deletes repeat until the headset's known keys show them applied (a lost
datagram costs one update, nothing more). The headset applies deletes, then creates
(a create for a key it has replaces that object), then updates. `HeadsetScene` is that
headset side, for simulated headsets and tests. No sockets here.

Every update has a byte budget (`SceneBudget`: the protocol's message size, or less under
a bandwidth cap). While the whole scene fits, every object goes in every update. Once it
does not, an update carries, after the deletes and the creates (nearest the hand first):
objects whose state changed since they were last sent (quantised: 1 mm, 0.001 of a
quaternion, 1 mm/s, 0.01 rad/s) or whose last send is `refresh_s` old - a quarter of the
budget to those nearest the hand (where they are, or where the headset was last told they
are), the rest to the longest waiting, a wait counting four
times for a moving object - so near objects stay fresh and every other one comes round.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from democollect.geometry import Pose
from democollect.link.messages import ObjectCreate, ObjectDescriptor, ObjectUpdate, StationUpdate
from democollect.link.object_rows import ROW_FLOATS, ObjectRows, rows_of
from democollect.link.scene_budget import V1_BUDGET, SceneBudget

NEAR_SHARE = 0.25  # of an update's object budget, for the objects nearest the hand
MOVING_M_S = 0.01  # an object moving faster than this (m/s) ...
TURNING_RAD_S = 0.1  # ... or turning faster than this (rad/s) is moving
MOVING_WEIGHT = 4.0  # a moving object's wait counts this many times
REFRESH_S = 1.0  # an unchanged object is sent again this often (repairs a lost update)
# One quantum of each of the 13 state numbers: position (m), quaternion, velocity (m/s), angular velocity (rad/s).
QUANTUM = np.array([1e-3] * 3 + [1e-3] * 4 + [1e-3] * 3 + [1e-2] * 3)
_PER_QUANTUM = 1.0 / QUANTUM
# The quantised state is kept as float32 (whole numbers, exact up to 2**24 steps: 16 km) in rows of
# 16 (3 left 0): 64 bytes, compared as 8 uint64 words - ten times faster than a 13-wide any().
_Q_COLS = 16


class TrackedObject(Protocol):
    """What the sync needs of a tracked object (vision.base.ObjectState has it)."""

    key: str
    pose: Pose
    velocity: np.ndarray
    angular_velocity: np.ndarray


class TrackedTable(Protocol):
    """Many tracked objects at once (vision.object_table.ObjectTable): keys and (n, 13) world rows."""

    keys: list[str]
    rows: np.ndarray


@dataclass(frozen=True, slots=True)
class Staleness:
    """How old the objects' last sent states are (s): median, 99th percentile, oldest (inf: never sent)."""

    objects: int
    p50_s: float
    p99_s: float
    max_s: float


@dataclass(frozen=True, slots=True)
class SyncReport:
    """What the last update carried."""

    objects: int = 0  # present
    sent: int = 0  # object records (updates)
    creates: int = 0
    deletes: int = 0
    deferred: int = 0  # objects the headset has that waited for a later update
    creates_waiting: int = 0  # creates that did not fit (they go in the next updates)
    deletes_waiting: int = 0


@dataclass(slots=True)
class SyncTotals:
    """Running sums over every update (a benchmark takes differences)."""

    updates: int = 0
    objects: int = 0  # present objects, summed over updates
    records: int = 0
    creates: int = 0
    deletes: int = 0


@dataclass(slots=True)
class SceneDelta:
    """The object part of the next StationUpdate."""

    updates: list[ObjectUpdate] = field(default_factory=list)
    creates: list[ObjectCreate] = field(default_factory=list)
    deletes: list[str] = field(default_factory=list)

    def apply_to(self, msg: StationUpdate) -> StationUpdate:
        """Put these lists into `msg` (returned for chaining)."""
        msg.objects, msg.creates, msg.deletes = self.updates, self.creates, self.deletes
        return msg


class SceneSync:
    """Works out updates / creates / deletes within a byte budget; remembers what it sent.

    `descriptors` maps key -> ObjectDescriptor (from the recipe); `default` describes a
    detected key with no entry (None: such objects are skipped, and listed in
    `undescribed`, since the headset could not draw them). `budget` (SceneBudget) bounds
    each update; `refresh_s`: an object whose quantised state has not changed is sent
    again at most this often once the scene outgrows an update.
    """

    def __init__(
        self, descriptors: Mapping[str, ObjectDescriptor] | None = None, default: ObjectDescriptor | None = None,
        budget: SceneBudget = V1_BUDGET, refresh_s: float = REFRESH_S,
    ) -> None:
        self.descriptors: dict[str, ObjectDescriptor] = dict(descriptors or {})
        self.default = default
        self.undescribed: set[str] = set()
        self.budget = budget
        self.refresh_s = refresh_s
        self.totals = SyncTotals()
        self.last = SyncReport()
        self._notices: list[str] = []
        self._said_outgrown = False
        self._slot: dict[str, int] = {}
        self._sent_q = np.zeros((0, _Q_COLS), dtype=np.float32)  # quantised state last sent (_quantise)
        self._sent_at = np.zeros(0)  # when it was sent (-inf: never)
        self._key_bytes = np.zeros(0, dtype=np.int64)
        self._present_slots = np.zeros(0, dtype=np.int64)  # the objects of the last step, for staleness
        self._slots_of: tuple[object, np.ndarray, slice | np.ndarray] | None = None  # (keys list, slots, selector)
        self._q = np.zeros((0, _Q_COLS), dtype=np.float32)  # the step's quantised rows (reused: no allocation a tick)
        self._has_of: tuple[object, object, object, np.ndarray, list[str]] | None = None

    def describe(self, key: str, descriptor: ObjectDescriptor) -> None:
        """Set (or replace) the descriptor of `key`; takes effect at its next create."""
        self.descriptors[key] = descriptor

    def step(
        self,
        objects: Iterable[TrackedObject] | Mapping[str, TrackedObject] | TrackedTable,
        known_keys: Iterable[str],
        unknown_keys: Iterable[str] = (),
        *,
        now: float | None = None,
        hand: np.ndarray | None = None,
        budget: SceneBudget | None = None,
    ) -> SceneDelta:
        """The delta for the current objects and the headset's latest known / unknown keys.

        Objects with `visible` False count as gone. Pass no keys before the headset's
        first frame: everything detected is then created. `now` (clock seconds; default
        time.monotonic()) dates what is sent; `hand` (world position) ranks objects near it
        first; `budget` replaces this sync's own for this update.
        """
        now = time.monotonic() if now is None else now
        budget = budget or self.budget
        keys, rows = _table(objects)
        known_list = known_keys if isinstance(known_keys, list) else list(known_keys)
        unknown_list = unknown_keys if isinstance(unknown_keys, list) else list(unknown_keys)
        slots, sel = self._slots(keys)
        has, deletes = self._has(keys, known_list, unknown_list)
        left = budget.bytes
        delta = SceneDelta()
        # Deletes first (each a few bytes; they repeat until the headset's keys show them applied).
        kept = 0
        for k in deletes:
            cost = budget.delete_bytes + len(k.encode("utf-8"))
            if cost > left:
                break
            left -= cost
            kept += 1
        delta.deletes = deletes[:kept]
        # Creates, nearest the hand first; each takes its object's update along.
        dist = self._hand_distance(rows, sel, hand) if hand is not None and len(keys) else None
        missing = np.flatnonzero(~has)
        if dist is not None and missing.size > 1:
            missing = missing[np.argsort(dist[missing], kind="stable")]
        chosen_creates: list[int] = []
        for i in missing.tolist():
            k = keys[i]
            d = self.descriptors.get(k, self.default)
            if d is None:
                self.undescribed.add(k)
                continue
            cost = (budget.create_bytes + budget.record_bytes + 2 * len(k.encode("utf-8")) + len(d.type.encode("utf-8"))
                    + len(d.name.encode("utf-8")))
            if cost > left:
                break
            left -= cost
            delta.creates.append(ObjectCreate(k, d))
            chosen_creates.append(i)
        # Updates of objects the headset has.
        cost = budget.record_bytes + self._key_bytes[slots]
        held = np.flatnonzero(has)
        q = self._quantise(rows)
        if int(cost[held].sum()) <= left:
            chosen = held  # the whole scene fits: every object, every update (as the reference)
        else:
            chosen = self._choose(held, rows, q, slots, sel, cost, dist, now, left)
        sent = np.sort(np.concatenate((np.asarray(chosen_creates, dtype=np.int64), chosen)))  # in the tracker's order
        self._sent_q[slots[sent]] = q[sent]
        self._sent_at[slots[sent]] = now
        self._present_slots = slots
        delta.updates = ObjectRows([keys[i] for i in sent.tolist()], rows[sent])
        self._count(len(keys), sent.size, len(delta.creates), len(delta.deletes), len(deletes) - kept,
                    missing.size - len(chosen_creates), int(held.size - chosen.size))
        return delta

    def staleness(self, now: float | None = None) -> Staleness:
        """How long ago (s) the objects of the last step were last sent: median, p99, oldest."""
        now = time.monotonic() if now is None else now
        at = self._sent_at[self._present_slots]
        if not at.size:
            return Staleness(0, 0.0, 0.0, 0.0)
        age = now - at  # inf: never sent
        p50, p99 = np.percentile(age, [50, 99], method="higher")
        return Staleness(int(at.size), float(p50), float(p99), float(age.max()))

    # --- internals ----------------------------------------------------------------------

    def _choose(self, held: np.ndarray, rows: np.ndarray, q: np.ndarray, slots: np.ndarray, sel: slice | np.ndarray,
                cost: np.ndarray, dist: np.ndarray | None, now: float, left: int) -> np.ndarray:
        """The objects (indices) of an update the scene outgrew: changed ones (or ones due a
        refresh), a share of the budget nearest the hand first, the rest by weighted wait.
        `slots` are the objects' state slots and `sel` selects them all (_slots)."""
        if held.size == len(slots):  # the headset has every object (the usual case): views of the state, no copies
            held_q, held_slots = q, sel
        else:
            held_q, held_slots = q[held], slots[held]
        wait = now - self._sent_at[held_slots]  # inf: never sent
        due = _differ(held_q, self._sent_q[held_slots]) | (wait >= self.refresh_s)
        eligible, wait = held[due], wait[due]
        if not eligible.size:
            return eligible
        per = max(1, int(cost.min()))
        picked: list[np.ndarray] = []
        if dist is not None:
            near = _fit(eligible[_smallest(dist[eligible], int(left * NEAR_SHARE) // per + 1)], cost,
                        int(left * NEAR_SHARE))
            picked.append(near)
            left -= int(cost[near].sum())
            rest = np.ones(len(rows), dtype=bool)
            rest[near] = False
            rest = rest[eligible]
            eligible, wait = eligible[rest], wait[rest]
        v, w = rows[:, 7:10], rows[:, 10:13]  # every object's (views), then the eligible's: no row copies
        moving = (np.einsum("ij,ij->i", v, v) > MOVING_M_S**2) | (np.einsum("ij,ij->i", w, w) > TURNING_RAD_S**2)
        score = np.minimum(wait, 1e9) * np.where(moving[eligible], MOVING_WEIGHT, 1.0)
        picked.append(_fit(eligible[_smallest(-score, left // per + 1)], cost, left))
        return np.concatenate(picked)

    def _quantise(self, rows: np.ndarray) -> np.ndarray:
        """The state that decides whether an object changed, in whole steps of QUANTUM (_Q_COLS wide,
        into a buffer reused while the scene's size holds: the step's, overwritten by the next)."""
        if len(self._q) != len(rows):
            self._q = np.zeros((len(rows), _Q_COLS), dtype=np.float32)
        q = self._q
        np.multiply(rows, _PER_QUANTUM, out=q[:, :ROW_FLOATS], casting="same_kind")
        np.rint(q, out=q)
        return np.add(q, 0.0, out=q)  # -0.0 -> 0.0: _differ compares bits

    def _hand_distance(self, rows: np.ndarray, sel: slice | np.ndarray, hand: np.ndarray) -> np.ndarray:
        """Each object's distance from the hand: where it is, or where the headset was last told it
        is, whichever is nearer - so an object that left the hand's side is not left showing there.
        `sel` selects the objects' state slots."""
        d = rows[:, 0:3] - hand[0:3]
        here = np.einsum("ij,ij->i", d, d)
        told = self._sent_q[sel, 0:3] * QUANTUM[0:3] - hand[0:3]
        there = np.where(np.isfinite(self._sent_at[sel]), np.einsum("ij,ij->i", told, told), np.inf)
        return np.sqrt(np.minimum(here, there))

    def _slots(self, keys: list[str]) -> tuple[np.ndarray, slice | np.ndarray]:
        """The state slots of `keys` (new keys get one), and what selects them: a slice when they
        are consecutive (a scene that only grew), so the state is read as views, not copied;
        cached while the keys list is the same object."""
        cached = self._slots_of
        if cached is not None and cached[0] is keys:
            return cached[1], cached[2]
        slot = self._slot
        new = [k for k in keys if k not in slot]
        if new:
            start = len(slot)
            for j, k in enumerate(new):
                slot[k] = start + j
            grow = len(slot) - self._sent_at.size
            if grow > 0:
                self._sent_q = np.vstack((self._sent_q, np.zeros((grow, _Q_COLS), dtype=np.float32)))
                self._sent_at = np.concatenate((self._sent_at, np.full(grow, -np.inf)))
                self._key_bytes = np.concatenate((self._key_bytes, np.zeros(grow, dtype=np.int64)))
            for k in new:
                self._key_bytes[slot[k]] = len(k.encode("utf-8"))
        out = np.fromiter((slot[k] for k in keys), dtype=np.int64, count=len(keys))
        consecutive = out.size > 0 and bool((np.diff(out) == 1).all())
        sel = slice(int(out[0]), int(out[-1]) + 1) if consecutive else out
        self._slots_of = (keys, out, sel)
        return out, sel

    def _has(self, keys: list[str], known: list[str], unknown: list[str]) -> tuple[np.ndarray, list[str]]:
        """(which objects the headset has, the deletes), cached while the three lists are the same objects."""
        c = self._has_of
        if c is not None and c[0] is keys and _same(c[1], known) and _same(c[2], unknown):
            return c[3], c[4]
        known_set, unknown_set, present = set(known), set(unknown), set(keys)
        has = np.fromiter((k in known_set and k not in unknown_set for k in keys), dtype=bool, count=len(keys))
        # Deletes, in the headset's order, each key once. An unknown key whose object is gone
        # gets one too: it is a no-op on the headset but clears the key from its unknown list.
        deletes = [k for k in dict.fromkeys(known + unknown) if k not in present]
        self._has_of = (keys, known, unknown, has, deletes)
        return has, deletes

    def _count(self, n: int, sent: int, creates: int, deletes: int, deletes_waiting: int,
               creates_waiting: int, deferred: int) -> None:
        t = self.totals
        t.updates += 1
        t.objects += n
        t.records += sent
        t.creates += creates
        t.deletes += deletes
        self.last = SyncReport(n, sent, creates, deletes, deferred, creates_waiting, deletes_waiting)
        if (deferred or creates_waiting) and not self._said_outgrown:  # said once, as the reference station never did
            self._said_outgrown = True
            self._notices.append(f"the scene ({n} objects) does not fit one update: each carries the objects "
                                "nearest the hand and the moving ones first, the rest in later updates")

    def take_notices(self) -> list[str]:
        """What the sync has to say (once each) since the last call."""
        if not self._notices:  # every update asks: nothing to allocate in the common case
            return []
        out, self._notices = self._notices, []
        return out


def _same(a: list[str], b: list[str]) -> bool:
    """Whether two key lists are equal (the same object at once: a frame's cached keys)."""
    return a is b or (len(a) == len(b) and a == b)


def _differ(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Which rows of two (n, 16) float32 arrays differ anywhere (compared as 64-bit words)."""
    words = np.not_equal(a.view(np.uint64), b.view(np.uint64))  # (n, 8) bools: one 64-bit word a row
    return words.view(np.uint64)[:, 0] != 0


def _smallest(values: np.ndarray, k: int) -> np.ndarray:
    """Indices of the `k` smallest values, smallest first (ties in index order)."""
    if k < values.size:
        part = np.argpartition(values, k - 1)[:k]
        return part[np.argsort(values[part], kind="stable")]
    return np.argsort(values, kind="stable")


def _fit(order: np.ndarray, cost: np.ndarray, budget: int) -> np.ndarray:
    """The longest prefix of `order` whose costs sum within `budget`."""
    if budget <= 0 or not order.size:
        return order[:0]
    return order[: int(np.searchsorted(np.cumsum(cost[order]), budget, side="right"))]


def _table(objects: Iterable[TrackedObject] | Mapping[str, TrackedObject] | TrackedTable) -> tuple[list[str], np.ndarray]:
    """(keys, (n, 13) world rows) of the visible objects."""
    rows = getattr(objects, "rows", None)
    if rows is not None:
        return objects.keys, rows  # type: ignore[union-attr]
    items = objects.values() if isinstance(objects, Mapping) else objects
    present: dict[str, TrackedObject] = {}
    for o in items:  # type: ignore[union-attr]
        if getattr(o, "visible", True):
            present[o.key] = o
    if not present:
        return [], np.zeros((0, ROW_FLOATS))
    parts = []
    for o in present.values():
        parts += (o.pose.position, o.pose.orientation, np.asarray(o.velocity, dtype=float),
                  np.asarray(o.angular_velocity, dtype=float))
    return list(present), np.concatenate(parts).reshape(len(present), ROW_FLOATS)


@dataclass(slots=True)
class HeadsetObject:
    """One object in a headset's scene; its state is one world row (pose, velocity, angular velocity)."""

    descriptor: ObjectDescriptor
    row: np.ndarray | None = None  # (13,) world frame; None until its first update
    created_seq: int = 0  # station seq of the create that made it
    updated_ns: int = 0  # when the station sent the state it holds (its creation until then)

    @property
    def pose(self) -> Pose | None:
        """Where it is (None before its first update)."""
        r = self.row
        return None if r is None else Pose.trusted(r[0:3], r[3:7])

    @property
    def velocity(self) -> np.ndarray:
        return np.zeros(3) if self.row is None else self.row[7:10]

    @property
    def angular_velocity(self) -> np.ndarray:
        return np.zeros(3) if self.row is None else self.row[10:13]


@dataclass(frozen=True, slots=True)
class SceneAges:
    """How old the headset's object states are (ms): median, 99th percentile, and of the objects nearest the hand."""

    objects: int
    p50_ms: float
    p99_ms: float
    near_hand_ms: list[float]  # the ages of the `near` objects nearest the hand, nearest first


class HeadsetScene:
    """The headset's side of the sync (the reference app's object dictionary).

    `apply` takes a StationUpdate: deletes remove objects; creates add or replace; updates
    move known objects, and an update for a key not in the scene is skipped and the key
    reported in `unknown_keys` until a create (or delete) for it arrives. Each object
    remembers when the station sent its state (the update's `sent_ns`, else `received_ns`),
    so `ages` tells how stale the scene is.
    """

    def __init__(self) -> None:
        self.objects: dict[str, HeadsetObject] = {}
        self._unknown: dict[str, None] = {}  # insertion-ordered set
        self._known: list[str] | None = None  # cached key list, None when the scene changed

    @property
    def known_keys(self) -> list[str]:
        """Keys in the scene, for the next HeadsetFrame (the same list while the scene keeps its objects)."""
        if self._known is None or len(self._known) != len(self.objects):  # (objects may be edited directly)
            self._known = list(self.objects)
        return self._known

    @property
    def unknown_keys(self) -> list[str]:
        """Keys updated but not in the scene, for the next HeadsetFrame."""
        return list(self._unknown)

    def apply(self, msg: StationUpdate, received_ns: int = 0) -> None:
        """Apply one station update: deletes, then creates, then updates."""
        t = msg.sent_ns or received_ns
        objects = self.objects
        if msg.deletes or msg.creates:
            self._known = None
        for k in msg.deletes:
            objects.pop(k, None)
            self._unknown.pop(k, None)
        for c in msg.creates:
            objects[c.key] = HeadsetObject(c.descriptor, created_seq=msg.seq, updated_ns=t)
            self._unknown.pop(c.key, None)
        ups = msg.objects
        keys, rows = (ups.keys, ups.rows) if isinstance(ups, ObjectRows) else ([u.key for u in ups], rows_of(ups))
        for i, k in enumerate(keys):
            obj = objects.get(k)
            if obj is None:
                self._unknown[k] = None
                continue
            obj.row = rows[i]
            obj.updated_ns = t

    def ages(self, now_ns: int, hand: np.ndarray | None = None, near: int = 10) -> SceneAges:
        """The ages of the states the scene holds at `now_ns` (the clock of `sent_ns`)."""
        objs = list(self.objects.values())
        if not objs:
            return SceneAges(0, 0.0, 0.0, [])
        age_ms = (now_ns - np.fromiter((o.updated_ns for o in objs), dtype=np.int64, count=len(objs))) / 1e6
        p50, p99 = np.percentile(age_ms, [50, 99])
        nearest: list[float] = []
        if hand is not None:
            placed = [i for i, o in enumerate(objs) if o.row is not None]
            if placed:
                pos = np.array([objs[i].row[0:3] for i in placed])  # type: ignore[index]
                d = np.linalg.norm(pos - np.asarray(hand)[0:3], axis=1)
                order = np.argsort(d, kind="stable")[:near]
                nearest = age_ms[np.asarray(placed)[order]].tolist()
        return SceneAges(len(objs), float(p50), float(p99), nearest)

