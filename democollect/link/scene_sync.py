"""Object sync between the station's tracker and the headset's scene, as the reference system.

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
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from democollect.geometry import Pose
from democollect.link.messages import ObjectCreate, ObjectDescriptor, ObjectUpdate, StationUpdate


class TrackedObject(Protocol):
    """What the sync needs of a tracked object (vision.base.ObjectState has it)."""

    key: str
    pose: Pose
    velocity: np.ndarray
    angular_velocity: np.ndarray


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
    """Works out updates / creates / deletes; holds only the object descriptors.

    `descriptors` maps key -> ObjectDescriptor (from the recipe); `default` describes a
    detected key with no entry (None: such objects are skipped, and listed in
    `undescribed`, since the headset could not draw them).
    """

    def __init__(
        self, descriptors: Mapping[str, ObjectDescriptor] | None = None, default: ObjectDescriptor | None = None
    ) -> None:
        self.descriptors: dict[str, ObjectDescriptor] = dict(descriptors or {})
        self.default = default
        self.undescribed: set[str] = set()

    def describe(self, key: str, descriptor: ObjectDescriptor) -> None:
        """Set (or replace) the descriptor of `key`; takes effect at its next create."""
        self.descriptors[key] = descriptor

    def step(
        self,
        objects: Iterable[TrackedObject] | Mapping[str, TrackedObject],
        known_keys: Iterable[str],
        unknown_keys: Iterable[str] = (),
    ) -> SceneDelta:
        """The delta for the current objects and the headset's latest known / unknown keys.

        Objects with `visible` False count as gone. Pass no keys before the headset's
        first frame: everything detected is then created.
        """
        items = objects.values() if isinstance(objects, Mapping) else objects
        present: dict[str, TrackedObject] = {}
        for o in items:
            if getattr(o, "visible", True):
                present[o.key] = o
        known_list = list(known_keys)
        unknown_list = list(unknown_keys)
        known = set(known_list)
        unknown = set(unknown_list)
        delta = SceneDelta()
        # Deletes, in the headset's order, each key once. An unknown key whose object is gone
        # gets one too: it is a no-op on the headset but clears the key from its unknown list.
        for k in dict.fromkeys(known_list + unknown_list):
            if k not in present:
                delta.deletes.append(k)
        for k, o in present.items():
            has = k in known and k not in unknown
            if not has:
                d = self.descriptors.get(k, self.default)
                if d is None:
                    self.undescribed.add(k)
                    continue
                delta.creates.append(ObjectCreate(k, d))
            vel, avel = np.asarray(o.velocity, dtype=float), np.asarray(o.angular_velocity, dtype=float)
            delta.updates.append(ObjectUpdate(k, o.pose, vel, avel))
        return delta


@dataclass(slots=True)
class HeadsetObject:
    """One object in a headset's scene."""

    descriptor: ObjectDescriptor
    pose: Pose | None = None
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    angular_velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    created_seq: int = 0  # station seq of the create that made it


class HeadsetScene:
    """The headset's side of the sync (the reference app's object dictionary).

    `apply` takes a StationUpdate: deletes remove objects; creates add or replace; updates
    move known objects, and an update for a key not in the scene is skipped and the key
    reported in `unknown_keys` until a create (or delete) for it arrives.
    """

    def __init__(self) -> None:
        self.objects: dict[str, HeadsetObject] = {}
        self._unknown: dict[str, None] = {}  # insertion-ordered set

    @property
    def known_keys(self) -> list[str]:
        """Keys in the scene, for the next HeadsetFrame."""
        return list(self.objects)

    @property
    def unknown_keys(self) -> list[str]:
        """Keys updated but not in the scene, for the next HeadsetFrame."""
        return list(self._unknown)

    def apply(self, msg: StationUpdate) -> None:
        """Apply one station update: deletes, then creates, then updates."""
        for k in msg.deletes:
            self.objects.pop(k, None)
            self._unknown.pop(k, None)
        for c in msg.creates:
            self.objects[c.key] = HeadsetObject(c.descriptor, created_seq=msg.seq)
            self._unknown.pop(c.key, None)
        for u in msg.objects:
            obj = self.objects.get(u.key)
            if obj is None:
                self._unknown[u.key] = None
                continue
            obj.pose, obj.velocity, obj.angular_velocity = u.pose, u.velocity, u.angular_velocity
