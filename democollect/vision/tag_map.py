"""The recipe's tag map: which AprilTag stands for which object, and where it sits on it.

Each recipe object carries one 36h11 tag (`apriltag_id`) centred on its top face, printed
upright along the object's +y, its black square `tag_size` wide (3/4 of the face's
shorter edge by default, leaving a white margin the detector needs).
"""

from __future__ import annotations

from dataclasses import dataclass

from democollect.geometry import Pose
from democollect.recipes import ObjectSpec, Recipe

DEFAULT_TAG_FRACTION = 0.75


@dataclass(frozen=True)
class TagEntry:
    """One tag of the map: the object it marks and its pose in that object's frame."""

    tag_id: int
    key: str
    size: float  # m, the black square's edge
    tag_in_object: Pose
    type: str
    name: str | None
    color: tuple[float, float, float, float]

    def object_pose(self, tag_in_world: Pose) -> Pose:
        """The object's world pose from its tag's world pose."""
        return tag_in_world.compose(self.tag_in_object.inverse())


def tag_size(obj: ObjectSpec) -> float:
    """The edge of `obj`'s tag (m)."""
    return obj.tag_size if obj.tag_size is not None else DEFAULT_TAG_FRACTION * min(obj.size[0], obj.size[1])


def tag_fraction(obj: ObjectSpec) -> float:
    """The tag's edge over the top face's shorter edge (what the sim texture prints)."""
    return tag_size(obj) / min(obj.size[0], obj.size[1])


def tag_map(recipe: Recipe) -> dict[int, TagEntry]:
    """Tag id -> entry, for every object of the recipe."""
    out = {}
    for o in recipe.objects:  # the recipe checked that each tag fits its top face
        out[o.apriltag_id] = TagEntry(
            o.apriltag_id, o.key, tag_size(o), Pose([0.0, 0.0, o.size[2] / 2.0]), o.type, o.name, tuple(o.color)
        )
    return out
