"""`near`: the object's centre within `tolerance` m of the target's (or another object's)."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from democollect.geometry import Pose
from democollect.tasks.conditions.base import Condition
from democollect.tasks.conditions.registry import register
from democollect.tasks.hints import PlaceSpot
from democollect.tasks.shapes import half_height, size_of


@register
class Near(Condition):
    """{type: near, object: K, target: T, tolerance: m}."""

    type = "near"

    @property
    def reference(self) -> str:
        """The target (or object) to be near."""
        return self.spec.target

    def _judge(self, poses: Mapping[str, Pose]) -> tuple[bool, str]:
        c = self.spec
        d = poses[c.object].distance(poses[c.target])
        return d <= c.tolerance, f"{c.object} is {d * 100:.1f} cm from {c.target} (<= {c.tolerance * 100:.1f})"

    def place_spot(self, seen: Mapping[str, Pose]) -> PlaceSpot | None:
        """At the target's centre, but never lower than resting on the table (a flat target)."""
        target = seen.get(self.spec.target)
        if target is None:
            return None
        h = half_height(size_of(self.recipe, self.object), Pose())
        z = max(float(target.position[2]), self.recipe.table_height + h)
        return PlaceSpot(np.array([target.position[0], target.position[1], z]), target.orientation)
