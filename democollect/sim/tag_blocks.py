"""Blocks that carry their AprilTags: a generated OBJ box with per-face UVs and a texture.

pybullet stretches a texture badly over a primitive box, so each tagged block is a mesh:
a box whose tagged faces (the top one, and those of the recipe's `tags:`) map each onto
its own tile of the texture (black square plus white margin, at the face's aspect ratio,
printed upright as the tag map says) and whose other faces map onto a patch of the
block's colour. The files are written once per process into a temporary folder.
"""

from __future__ import annotations

import atexit
import shutil
import tempfile
from pathlib import Path

import cv2
import numpy as np

from democollect.recipes import TAG_FACES, face_extent
from democollect.vision.tag_map import FaceTag, face_rotation
from democollect.vision.tags import tag_image

PIXELS_PER_CELL = 24  # texture resolution: far finer than any camera sees the tag
TILE_GAP_PX = 4  # between tiles, so texture filtering never mixes two faces
_DIR: Path | None = None


def _folder() -> Path:
    global _DIR
    if _DIR is None:
        _DIR = Path(tempfile.mkdtemp(prefix="democollect-tags-"))
        atexit.register(shutil.rmtree, _DIR, True)
    return _DIR


def face_image(tag_id: int, tag_size: float, face_size: tuple[float, float],
               pixels_per_cell: int = PIXELS_PER_CELL) -> np.ndarray:
    """A face as printed: tag `tag_id` (black square `tag_size` m) centred on a white face of
    `face_size` (width, height in m, along the tag's printed right and up)."""
    tag = tag_image(tag_id, pixels_per_cell)
    px_per_m = tag.shape[0] / tag_size
    w, h = (max(tag.shape[0], int(round(e * px_per_m))) for e in face_size)
    face = np.full((h, w), 255, dtype=np.uint8)
    oy, ox = (h - tag.shape[0]) // 2, (w - tag.shape[0]) // 2
    face[oy : oy + tag.shape[0], ox : ox + tag.shape[0]] = tag
    return face


def _tiles(size: list[float], tags: list[FaceTag], color) -> tuple[np.ndarray, dict[str, tuple]]:  # noqa: ANN001
    """The texture atlas (RGB): one tile per tagged face side by side, then a patch of the colour; and each
    tile's UV rectangle (u0, v0, u1, v1), the colour patch's under the key "colour"."""
    images = [cv2.cvtColor(face_image(t.tag_id, t.size, face_extent(size, t.face)), cv2.COLOR_GRAY2RGB) for t in tags]
    height = max(im.shape[0] for im in images)
    patch = np.empty((height, height // 2 + 8, 3), dtype=np.uint8)
    patch[:] = np.round(np.asarray(color[:3]) * 255).astype(np.uint8)
    gap = np.full((height, TILE_GAP_PX, 3), 255, dtype=np.uint8)
    columns, x, rects = [], 0, {}
    width = sum(im.shape[1] + TILE_GAP_PX for im in images) + patch.shape[1]
    for t, im in zip(tags, images):
        padded = np.full((height, im.shape[1], 3), 255, dtype=np.uint8)
        padded[: im.shape[0]] = im  # the tile at the top of the atlas: OBJ v = 1 is the image's first row
        rects[t.face] = (x / width, 1.0 - im.shape[0] / height, (x + im.shape[1]) / width, 1.0)
        columns += [padded, gap]
        x += im.shape[1] + TILE_GAP_PX
    rects["colour"] = ((x + 0.3 * patch.shape[1]) / width, 0.3, (x + 0.7 * patch.shape[1]) / width, 0.7)
    return np.concatenate([*columns, patch], axis=1), rects


def box_obj(half: list[float], rects: dict[str, tuple]) -> str:
    """OBJ text of a box with these half extents; a face in `rects` maps onto its tile, printed upright as
    vision.tag_map.face_rotation says, the others onto the colour patch (`rects["colour"]`)."""
    size = [2.0 * h for h in half]
    lines = ["# democollect tagged block"]
    v = 0
    for n, face in enumerate(TAG_FACES):
        rot = face_rotation(face)
        right, up, normal = rot[:, 0], rot[:, 1], rot[:, 2]
        width, height = face_extent(size, face)
        centre = normal * (np.asarray(half) @ np.abs(normal))
        u0, v0, u1, v1 = rects.get(face, rects["colour"])
        # counter-clockwise seen from outside: printed bottom-left, bottom-right, top-right, top-left
        for a, b in ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)):
            p = centre + (a - 0.5) * width * right + (b - 0.5) * height * up
            lines.append(f"v {p[0]:.6f} {p[1]:.6f} {p[2]:.6f}")
            lines.append(f"vt {u0 + a * (u1 - u0):.6f} {v0 + b * (v1 - v0):.6f}")
        lines.append("vn {:.0f} {:.0f} {:.0f}".format(*normal))
        idx = [f"{v + k + 1}/{v + k + 1}/{n + 1}" for k in range(4)]
        lines.append(f"f {idx[0]} {idx[1]} {idx[2]}")
        lines.append(f"f {idx[0]} {idx[2]} {idx[3]}")
        v += 4
    return "\n".join(lines) + "\n"


def tagged_block_files(tags: list[FaceTag], size: list[float], color) -> tuple[str, str]:  # noqa: ANN001
    """Paths of the OBJ and PNG of a block printed with `tags` (written on first use)."""
    key = ("tags" + "_".join(f"{t.face}{t.tag_id}-{t.size:.5f}" for t in tags) + "_"
           + "_".join(f"{s:.5f}" for s in size) + "_" + "_".join(f"{c:.3f}" for c in color[:3]))
    obj, png = _folder() / f"{key}.obj", _folder() / f"{key}.png"
    if not obj.exists():
        atlas, rects = _tiles(list(size), tags, color)
        cv2.imwrite(str(png), cv2.cvtColor(atlas, cv2.COLOR_RGB2BGR))
        obj.write_text(box_obj([s / 2 for s in size], rects))
    return str(obj), str(png)


def add_tag_texture(client, body: int, tags: list[FaceTag], size: list[float], color) -> None:  # noqa: ANN001
    """Give `body`'s visual shape the tagged texture (the body was made with `tagged_visual`)."""
    _, png = tagged_block_files(tags, size, color)
    tex = client.loadTexture(png)
    client.changeVisualShape(body, -1, textureUniqueId=tex, rgbaColor=[1.0, 1.0, 1.0, 1.0])


def tagged_visual(client, tags: list[FaceTag], size: list[float], color) -> int:  # noqa: ANN001
    """A visual shape of the tagged block's mesh."""
    obj, _ = tagged_block_files(tags, size, color)
    return client.createVisualShape(client.GEOM_MESH, fileName=obj, meshScale=[1.0, 1.0, 1.0], rgbaColor=[1, 1, 1, 1])
