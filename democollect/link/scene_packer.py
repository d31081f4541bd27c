"""Fitting a station update into one text datagram of the reference app (at most 65,507 bytes).

The app reads one datagram per message and cannot reassemble, and the reference station
died when a scene outgrew it (`OSError: [Errno 90] Message too long`, at about 246
objects). When the whole update does not fit, `ScenePacker` sends what fits: the message
index, the `_hand` line and the deletes always; then objects ranked by how long they have
waited for an update, the wait counting four times for an object near the hand or moving,
so those go first and every other object still comes round in a later message. An object
the headset still has to create takes its `_newItem` line with it (creates before
updates, so it appears in place).

The app keeps only the latest datagram it received when it renders a frame, so the parts
of a big scene go in successive messages (one per station update), never back to back.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from democollect.link.messages import ObjectCreate, ObjectDescriptor, StationUpdate
from democollect.link.object_rows import keys_of
from democollect.link.text_codec import MAX_DATAGRAM, create_line, hand_line, key_ok, object_line_maker

NEAR_HAND_M = 0.3  # an object this close to the hand is updated first
MOVING_M_S = 0.01  # ... and one moving faster than this (m/s) ...
TURNING_RAD_S = 0.1  # ... or turning faster than this (rad/s)
PRIORITY_WEIGHT = 4.0
_NEVER = 1e9  # the wait of an object never sent yet


@dataclass
class Packed:
    """One datagram and what it left out."""

    data: bytes
    objects_sent: int
    objects_left_out: int  # object updates that wait for a later message
    deletes_left_out: int = 0


class ScenePacker:
    """Chooses the lines of each update that fit `budget` bytes; remembers who waited."""

    def __init__(self, budget: int = MAX_DATAGRAM) -> None:
        if budget < 256:
            raise ValueError("a datagram budget below 256 bytes cannot hold the hand line")
        self.budget = int(budget)
        self._last_sent: dict[str, int] = {}
        self._messages = 0
        self._line_bytes = 0.0  # bytes an object took in the last message (an estimate of the next)
        self._creates: dict[str, tuple[ObjectDescriptor, str]] = {}
        self.split_messages = 0  # messages that left something out
        # at least the most bytes an object line took besides its key (newline included), in the last
        # message that formatted lines: what the scene sync should price a line at, so that what it
        # chooses fits without a split (None: none measured yet)
        self.line_bytes_besides_key: int | None = None

    def pack(self, index: int, m: StationUpdate, rows: np.ndarray) -> Packed:
        """The datagram of message `index` for update `m`, whose wire rows (hand first) are `rows`."""
        self._messages += 1
        rows = rows + 0.0  # no -0.0 on the wire
        head = str(int(index))
        hand = hand_line(rows[0], m.gripper_width)
        creates = {c.key: c for c in m.creates if key_ok(c.key)}
        objects = [(i, k) for i, k in enumerate(keys_of(m.objects), 1) if key_ok(k)]
        keys = [k for _, k in objects]
        obj_rows = rows[[i for i, _ in objects]] if objects else np.zeros((0, 13))
        deletes = [f"_deleteItem\t{k}" for k in m.deletes if key_ok(k)]
        line = object_line_maker(keys, obj_rows)
        lines: list[str] = []

        # Try the whole update unless the last lines say it is far from fitting (formatting costs; the
        # scene sync already chose about what fits, so the lines made here are the ones a split sends).
        if len(keys) * self._line_bytes <= 2 * self.budget:
            lines = [line(j) for j in range(len(keys))]
            if lines:  # the part besides the key is ASCII: characters are bytes
                # longest line less shortest key: a bound, a byte or two over a line's own (keys vary)
                self.line_bytes_besides_key = max(map(len, lines)) - min(map(len, keys)) + 1
            made = [self._create_line(creates[k]) for k in keys if k in creates]
            whole = "\n".join([head, *deletes, *made, *lines, hand]).encode("utf-8")
            if lines:
                self._line_bytes = len(whole) / len(lines)
            if len(whole) <= self.budget:
                for k in keys:
                    self._last_sent[k] = self._messages
                return Packed(whole, len(keys), 0)

        self.split_messages += 1
        left = self.budget - len(head.encode()) - len(hand.encode()) - 1
        kept_deletes = []
        for d in deletes:
            size = len(d.encode()) + 1
            if size <= left:
                kept_deletes.append(d)
                left -= size
        chosen_creates, chosen = [], []
        for j in self._rank(keys, obj_rows, rows[0]):
            text = lines[j] if lines else line(j)  # formatted above, when the whole update was tried
            c = creates.get(keys[j])
            create = self._create_line(c) if c is not None else None
            size = len(text.encode()) + 1 + (len(create.encode()) + 1 if create else 0)
            if size > left:
                if left < 64:
                    break
                continue
            left -= size
            chosen.append(text)
            if create:
                chosen_creates.append(create)
            self._last_sent[keys[j]] = self._messages
        if chosen:
            self._line_bytes = (self.budget - left) / len(chosen)
        data = "\n".join([head, *kept_deletes, *chosen_creates, *chosen, hand]).encode("utf-8")
        return Packed(data, len(chosen), len(keys) - len(chosen), len(deletes) - len(kept_deletes))

    def _create_line(self, c: ObjectCreate) -> str:
        """A create's line, formatted once per key and descriptor (creates repeat until applied)."""
        got = self._creates.get(c.key)
        if got is None or got[0] != c.descriptor:
            got = self._creates[c.key] = (c.descriptor, create_line(c))
        return got[1]

    def _rank(self, keys: list[str], rows: np.ndarray, hand: np.ndarray) -> list[int]:
        """Object indices, the longest (weighted) wait first; ties: nearest the hand first."""
        now = self._messages
        wait = np.array([now - self._last_sent.get(k, now - _NEVER) for k in keys], dtype=float)
        dist = np.linalg.norm(rows[:, 0:3] - hand[0:3], axis=1)
        moving = (np.linalg.norm(rows[:, 7:10], axis=1) > MOVING_M_S) | (np.linalg.norm(rows[:, 10:13], axis=1) > TURNING_RAD_S)
        weight = np.where((dist < NEAR_HAND_M) | moving, PRIORITY_WEIGHT, 1.0)
        return np.lexsort((dist, -(wait * weight))).tolist()

    def forget(self, keys: set[str] | None = None) -> None:
        """Drop the waiting times (all, or of `keys`): a new headset starts from nothing."""
        if keys is None:
            self._last_sent.clear()
            self._creates.clear()
        else:
            for k in keys:
                self._last_sent.pop(k, None)
