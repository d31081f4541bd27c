"""Blocks that carry their AprilTag: a generated OBJ box with per-face UVs and a texture.

pybullet stretches a texture badly over a primitive box, so each tagged block is a mesh:
a box whose top face maps onto the tag (black square plus white margin, printed upright
along the block's +y) and whose other faces map onto a patch of the block's colour. The
files are written once per process into a temporary folder.
"""

from __future__ import annotations

import atexit
import shutil
import tempfile
from pathlib import Path

import cv2
import numpy as np

from democollect.vision.tags import tag_image

PIXELS_PER_CELL = 24  # texture resolution: far finer than any camera sees the tag
_DIR: Path | None = None


def _folder() -> Path:
    global _DIR
    if _DIR is None:
        _DIR = Path(tempfile.mkdtemp(prefix="democollect-tags-"))
        atexit.register(shutil.rmtree, _DIR, True)
    return _DIR


def face_image(tag_id: int, tag_fraction: float, pixels_per_cell: int = PIXELS_PER_CELL) -> np.ndarray:
    """The top face as printed: the tag centred, `tag_fraction` of the face's edge, on white."""
    tag = tag_image(tag_id, pixels_per_cell)
    side = int(round(tag.shape[0] / tag_fraction))
    face = np.full((side, side), 255, dtype=np.uint8)
    o = (side - tag.shape[0]) // 2
    face[o : o + tag.shape[0], o : o + tag.shape[0]] = tag
    return face


def texture_image(tag_id: int, tag_fraction: float, color) -> np.ndarray:  # noqa: ANN001 - rgba in 0..1
    """The block's texture: the top face on the left half, its colour on the right (RGB)."""
    face = cv2.cvtColor(face_image(tag_id, tag_fraction), cv2.COLOR_GRAY2RGB)
    patch = np.empty_like(face)
    patch[:] = np.round(np.asarray(color[:3]) * 255).astype(np.uint8)
    return np.concatenate([face, patch], axis=1)


def box_obj(half: list[float]) -> str:
    """OBJ text of a box with these half extents; the top face's UVs span the tag half of the texture."""
    hx, hy, hz = half
    lines = ["# democollect tagged block"]
    # top face (+z), counter-clockwise from outside; printed top-left is (-x, +y)
    corners = {
        "top": [(-hx, -hy, hz), (hx, -hy, hz), (hx, hy, hz), (-hx, hy, hz)],
        "bottom": [(-hx, hy, -hz), (hx, hy, -hz), (hx, -hy, -hz), (-hx, -hy, -hz)],
        "px": [(hx, -hy, -hz), (hx, hy, -hz), (hx, hy, hz), (hx, -hy, hz)],
        "nx": [(-hx, hy, -hz), (-hx, -hy, -hz), (-hx, -hy, hz), (-hx, hy, hz)],
        "py": [(hx, hy, -hz), (-hx, hy, -hz), (-hx, hy, hz), (hx, hy, hz)],
        "ny": [(-hx, -hy, -hz), (hx, -hy, -hz), (hx, -hy, hz), (-hx, -hy, hz)],
    }
    normals = {"top": (0, 0, 1), "bottom": (0, 0, -1), "px": (1, 0, 0), "nx": (-1, 0, 0), "py": (0, 1, 0), "ny": (0, -1, 0)}
    # OBJ texture v grows upwards: the printed top of the tag (+y) is v = 1
    top_uv = [(0.0, 0.0), (0.5, 0.0), (0.5, 1.0), (0.0, 1.0)]
    side_uv = [(0.7, 0.3), (0.8, 0.3), (0.8, 0.7), (0.7, 0.7)]  # well inside the colour patch
    for uv in top_uv + side_uv:
        lines.append(f"vt {uv[0]:.6f} {uv[1]:.6f}")
    v = 0
    for n, (face, pts) in enumerate(corners.items()):
        for p in pts:
            lines.append(f"v {p[0]:.6f} {p[1]:.6f} {p[2]:.6f}")
        lines.append("vn {} {} {}".format(*normals[face]))
        t0 = 1 if face == "top" else 5
        idx = [f"{v + k + 1}/{t0 + k}/{n + 1}" for k in range(4)]
        lines.append(f"f {idx[0]} {idx[1]} {idx[2]}")
        lines.append(f"f {idx[0]} {idx[2]} {idx[3]}")
        v += 4
    return "\n".join(lines) + "\n"


def tagged_block_files(tag_id: int, size: list[float], tag_fraction: float, color) -> tuple[str, str]:  # noqa: ANN001
    """Paths of the OBJ and PNG of a tagged block (written on first use)."""
    key = f"tag{tag_id}_" + "_".join(f"{s:.5f}" for s in size) + f"_{tag_fraction:.4f}_" + "_".join(f"{c:.3f}" for c in color[:3])
    obj, png = _folder() / f"{key}.obj", _folder() / f"{key}.png"
    if not obj.exists():
        obj.write_text(box_obj([s / 2 for s in size]))
        cv2.imwrite(str(png), cv2.cvtColor(texture_image(tag_id, tag_fraction, color), cv2.COLOR_RGB2BGR))
    return str(obj), str(png)


def add_tag_texture(client, body: int, tag_id: int, size: list[float], tag_fraction: float, color) -> None:  # noqa: ANN001
    """Give `body`'s visual shape the tagged texture (the body was made with `tagged_visual`)."""
    _, png = tagged_block_files(tag_id, size, tag_fraction, color)
    tex = client.loadTexture(png)
    client.changeVisualShape(body, -1, textureUniqueId=tex, rgbaColor=[1.0, 1.0, 1.0, 1.0])


def tagged_visual(client, tag_id: int, size: list[float], tag_fraction: float, color) -> int:  # noqa: ANN001
    """A visual shape of the tagged block's mesh."""
    obj, _ = tagged_block_files(tag_id, size, tag_fraction, color)
    return client.createVisualShape(client.GEOM_MESH, fileName=obj, meshScale=[1.0, 1.0, 1.0], rgbaColor=[1, 1, 1, 1])
