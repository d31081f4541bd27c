"""`on_top`: the object rests on `base` — above it by the two half-heights, over its footprint."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from democollect.geometry import Pose
from democollect.tasks.conditions.base import Condition
from democollect.tasks.conditions.registry import register
from democollect.tasks.hints import PlaceSpot
from democollect.tasks.shapes import half_height, size_of


@register
class OnTop(Condition):
    """{type: on_top, object: K, base: B, tolerance: m}."""

    type = "on_top"
    priority = 1  # resting on a base pins the place down more than being near a point does

    @property
    def reference(self) -> str:
        """The base the object rests on."""
        return self.spec.base

    def _judge(self, poses: Mapping[str, Pose]) -> tuple[bool, str]:
        c = self.spec
        obj, base = poses[c.object], poses[c.base]
        obj_size, base_size = size_of(self.recipe, c.object), size_of(self.recipe, c.base)
        expected = half_height(obj_size, obj) + half_height(base_size, base)
        dz = float(obj.position[2] - base.position[2])
        # horizontally over the base: the object's centre inside the base's footprint (base frame)
        local = base.inverse().transform_points(obj.position[None, :])[0]
        over = abs(local[0]) <= base_size[0] / 2 and abs(local[1]) <= base_size[1] / 2
        ok = over and abs(dz - expected) <= c.tolerance
        return ok, (
            f"{c.object} is {dz * 100:.1f} cm above {c.base} (expect {expected * 100:.1f} +- {c.tolerance * 100:.1f}), "
            f"{'over' if over else 'not over'} it"
        )

    def after(self) -> tuple[str, ...]:
        """The base goes down first."""
        return (self.spec.base,)

    def place_spot(self, seen: Mapping[str, Pose]) -> PlaceSpot | None:
        """Centred on the base's top, square to it."""
        base = seen.get(self.spec.base)
        if base is None:
            return None
        h = half_height(size_of(self.recipe, self.object), Pose())
        base_h = half_height(size_of(self.recipe, self.spec.base), base)
        return PlaceSpot(np.array([base.position[0], base.position[1], base.position[2] + base_h + h]), base.orientation)
