"""Which of a recipe's cameras can read its objects' tags, and so the default object source.

A 36h11 tag needs about 12 pixels across its black square to decode (below that the
detector misses most tags: docs/vision.md, `bench tracker` at 320x240). A static camera
counts as a detection camera when it sees, for every tagged object at its nominal pose
(the recipe's `pose`, before randomisation), at least one of the object's tags fully
inside its image, facing it, at least `MIN_TAG_PX` wide along both of its edges.
Recording-only cameras (a wide view too far for the tags) are thereby left out of
detection without a setting of their own. A camera's `detect` overrides the test; a wrist
camera (`mount: ee`) sees what the arm points it at, so it detects only with `detect: true`.
"""

from __future__ import annotations

import numpy as np

from democollect.geometry import quat_to_matrix
from democollect.recipes import CameraSpec, Recipe, camera_kind
from democollect.vision.camera_model import camera_pose, intrinsics
from democollect.vision.tag_map import tag_map

MIN_TAG_PX = 12.0


def tag_pixels(spec: CameraSpec, recipe: Recipe) -> dict[str, float]:
    """Object key -> the shorter edge (px) of its best tag's image in `spec` (a static camera) at the nominal
    pose (0: none in view)."""
    if spec.mount != "world":
        raise ValueError(f"camera {spec.name!r} rides on the end effector: what it sees depends on the arm")
    k, world_from_cam = intrinsics(spec), camera_pose(spec)
    cam_from_world = world_from_cam.inverse()
    out: dict[str, float] = {}
    for entry in tag_map(recipe).values():
        obj = recipe.object(entry.key)
        tag = obj.pose.to_pose().compose(entry.tag_in_object)
        h = entry.size / 2.0
        corners = tag.transform_points(np.array([[-h, h, 0.0], [h, h, 0.0], [h, -h, 0.0], [-h, -h, 0.0]]))
        cam = cam_from_world.transform_points(corners)
        normal = quat_to_matrix(cam_from_world.orientation) @ quat_to_matrix(tag.orientation)[:, 2]
        centre = cam.mean(axis=0)
        out.setdefault(entry.key, 0.0)
        if np.any(cam[:, 2] <= 1e-6) or float(normal @ centre) >= 0.0:  # behind the camera, or seen from behind
            continue
        px = (k @ cam.T).T
        px = px[:, :2] / px[:, 2:3]
        inside = np.all((px >= 0.0) & (px <= [spec.width - 1, spec.height - 1]))
        edges = np.linalg.norm(px - np.roll(px, -1, axis=0), axis=1)
        if inside:
            out[entry.key] = max(out[entry.key], float(edges.min()))
    return out


def can_read_tags(spec: CameraSpec, recipe: Recipe) -> bool:
    """True when `spec` detects: its `detect` when set, else (a static camera) when it sees a tag of every
    object at least MIN_TAG_PX wide (False without tagged objects, and for a wrist camera)."""
    if spec.detect is not None:
        return bool(spec.detect) and bool(recipe.objects)
    if spec.mount != "world":
        return False
    sizes = tag_pixels(spec, recipe)
    return bool(sizes) and min(sizes.values()) >= MIN_TAG_PX


def detection_cameras(recipe: Recipe, simulated: bool | None = None) -> list[CameraSpec]:
    """The recipe's cameras that can read its tags, in recipe order; `simulated`: only sim kinds
    (True) or only real ones (False)."""
    return [c for c in recipe.cameras
            if (simulated is None or camera_kind(c.kind).simulated == simulated) and can_read_tags(c, recipe)]


def default_object_source(recipe: Recipe, simulated: bool | None = None) -> str:
    """"vision" when some camera of the recipe (of the sim's kinds, or the hardware's) can read its tags,
    else "truth"."""
    return "vision" if detection_cameras(recipe, simulated) else "truth"
