"""The recipe's tag map: which AprilTag stands for which object, and where it sits on it.

Each recipe object carries a 36h11 tag (`apriltag_id`) centred on its top face, printed
upright along the object's +y, and optionally further tags (`tags:`), one per other face.
A tag on a side face is printed upright along the object's +z; one on the bottom face
upright along +y. A tag's black square is `size` wide (3/4 of its face's shorter edge by
default, leaving a white margin the detector needs).

A tag's frame is IPPE square's (x to the printed right, y to the printed top, z out of
the face), so a face's tag frame in the object frame is `face_rotation(face)` at the face
centre.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from democollect.geometry import Pose, matrix_to_quat
from democollect.recipes import ObjectSpec, Recipe, face_extent

DEFAULT_TAG_FRACTION = 0.75
TOP_FACE = "+z"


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
    face: str = TOP_FACE

    def object_pose(self, tag_in_world: Pose) -> Pose:
        """The object's world pose from its tag's world pose."""
        return tag_in_world.compose(self.tag_in_object.inverse())


@dataclass(frozen=True)
class FaceTag:
    """A tag printed on one face of a box: what the sim's texture draws."""

    face: str
    tag_id: int
    size: float


def face_rotation(face: str) -> np.ndarray:
    """3x3 rotation, columns the tag's x (printed right), y (printed up) and z (the face's outward normal)
    in the object frame."""
    axis = "xyz".index(face[1])
    normal = np.zeros(3)
    normal[axis] = 1.0 if face[0] == "+" else -1.0
    up = np.array([0.0, 1.0, 0.0]) if axis == 2 else np.array([0.0, 0.0, 1.0])
    return np.column_stack([np.cross(up, normal), up, normal])


def face_pose(size: list[float] | tuple[float, ...], face: str) -> Pose:
    """The tag frame of `face` of a box of `size` (full extents), in the box's frame."""
    rot = face_rotation(face)
    return Pose(rot[:, 2] * (np.asarray(size, dtype=float) @ np.abs(rot[:, 2])) / 2.0, matrix_to_quat(rot))


def face_tags(obj: ObjectSpec) -> list[FaceTag]:
    """Every tag of `obj`, the top one first."""
    top = obj.tag_size if obj.tag_size is not None else DEFAULT_TAG_FRACTION * min(face_extent(obj.size, TOP_FACE))
    out = [FaceTag(TOP_FACE, obj.apriltag_id, top)]
    for t in obj.tags:
        size = t.size if t.size is not None else DEFAULT_TAG_FRACTION * min(face_extent(obj.size, t.face))
        out.append(FaceTag(t.face, t.id, size))
    return out


def tag_size(obj: ObjectSpec) -> float:
    """The edge of `obj`'s top-face tag (m)."""
    return face_tags(obj)[0].size


def tag_fraction(obj: ObjectSpec) -> float:
    """The top tag's edge over the top face's shorter edge."""
    return tag_size(obj) / min(obj.size[0], obj.size[1])


def tag_map(recipe: Recipe) -> dict[int, TagEntry]:
    """Tag id -> entry, for every tag of every object of the recipe."""
    out = {}
    for o in recipe.objects:  # the recipe checked that each tag fits its face and that ids are unique
        for ft in face_tags(o):
            out[ft.tag_id] = TagEntry(ft.tag_id, o.key, ft.size, face_pose(o.size, ft.face), o.type, o.name,
                                      tuple(o.color), ft.face)
    return out
