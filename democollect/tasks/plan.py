"""The task's plan hints for the scripted operator: which object to place, in which order, where."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from democollect.geometry import Pose
from democollect.tasks.conditions.base import Condition
from democollect.tasks.hints import PlaceSpot


@dataclass(frozen=True)
class PlaceStep:
    """Pick `obj` and put it where the condition `hint` says (the object's most specific condition)."""

    obj: str
    hint: Condition

    def spot(self, seen: Mapping[str, Pose]) -> PlaceSpot | None:
        """Where the object's centre should end up given the poses seen; None while unseen."""
        return self.hint.place_spot(seen)


def plan_steps(conditions: Sequence[Condition]) -> list[PlaceStep]:
    """One step per object named by a condition, in condition order, what must be under it first."""
    order: list[str] = []
    hint: dict[str, Condition] = {}
    for c in conditions:
        if c.object not in order:
            order.append(c.object)
        if c.object not in hint or c.priority > hint[c.object].priority:
            hint[c.object] = c
    steps: list[PlaceStep] = []
    done: set[str] = set()

    def add(key: str, chain: tuple[str, ...]) -> None:
        if key in done or key in chain:
            return  # a cycle (a on b on a) cannot be planned; do each object once
        for first in hint[key].after():
            if first in hint:
                add(first, chain + (key,))
        steps.append(PlaceStep(key, hint[key]))
        done.add(key)

    for key in order:
        add(key, ())
    return steps
