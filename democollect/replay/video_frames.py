"""The replay video's frames: a camera that frames the whole arm, the targets drawn
translucent as the headset and the sim show them, and a small overlay on request.

`ReplayFrames.frame(cell, t)` is what the replay runner writes for each video frame.
pybullet's CPU renderer draws every body opaque, so a target is blended in: the scene is
rendered with the targets and without, and the two images mixed where they differ, with
the target's own alpha (the recipe's colour). Moving the visual-only targets aside for one
render changes nothing in the physics (`Workcell.render`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import cv2
import numpy as np

from democollect.recipes import CameraSpec, Recipe
from democollect.vision.camera_model import camera_pose, intrinsics

# Three-quarter view from the front right, far and wide enough for the arm at full height
# over the table and the whole workspace (checked by tests/test_replay_video_frames.py).
REPLAY_CAMERA = CameraSpec(name="replay", width=480, height=360, fov_deg=55.0, position=[1.8, 0.9, 1.1],
                           look_at=[0.4, 0.0, 0.45])
DEFAULT_TARGET_ALPHA = 0.35  # for a target whose colour is opaque


def project(spec: CameraSpec, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pixel coordinates (n, 2) of world points (n, 3) seen by `spec`, and their depth (n,)."""
    cam = camera_pose(spec).inverse().transform_points(np.asarray(points, dtype=float))
    uvw = cam @ intrinsics(spec).T
    return uvw[:, :2] / uvw[:, 2:3], cam[:, 2]


def target_alpha(recipe: Recipe) -> float:
    """How opaque the targets are drawn: their colours' alpha (mean), as the sim's visuals say."""
    alphas = [float(t.color[3]) for t in recipe.targets]
    a = float(np.mean(alphas)) if alphas else DEFAULT_TARGET_ALPHA
    return a if a < 1.0 else DEFAULT_TARGET_ALPHA


def with_translucent_targets(cell: Any, spec: CameraSpec, alpha: float) -> np.ndarray:
    """The scene with its targets blended in at `alpha` (0 hidden, 1 opaque)."""
    plain = cell.render(spec)
    if not getattr(cell.recipe, "targets", None):
        return plain
    shown = cell.render(spec, show_targets=True)
    mixed = plain.astype(np.float32) * (1.0 - alpha) + shown.astype(np.float32) * alpha
    return np.where((plain != shown).any(axis=2, keepdims=True), mixed.round().astype(np.uint8), plain)


def draw_overlay(image: np.ndarray, lines: list[str]) -> np.ndarray:
    """`lines` in white on a dark band at the top left (a copy; the image is RGB)."""
    out = image.copy()
    scale = max(0.35, image.shape[0] / 720)
    thick = 1
    sizes = [cv2.getTextSize(s, cv2.FONT_HERSHEY_SIMPLEX, scale, thick)[0] for s in lines]
    line_h = max((h for _w, h in sizes), default=0) + int(8 * scale) + 2
    width = max((w for w, _h in sizes), default=0) + 12
    band = out[: line_h * len(lines) + 6, :width]
    band[:] = (band.astype(np.float32) * 0.4).astype(np.uint8)
    for i, text in enumerate(lines):
        y = 4 + line_h * (i + 1) - int(4 * scale)
        cv2.putText(out, text, (6, y), cv2.FONT_HERSHEY_SIMPLEX, scale, (255, 255, 255), thick, cv2.LINE_AA)
    return out


class ReplayFrames:
    """Renders the replay video's frames of one episode."""

    def __init__(self, recipe: Recipe, spec: CameraSpec, *, episode: str = "", label: str | None = None,
                 overlay: bool = False, n_frames: int | None = None,
                 progress: Callable[[int, int | None], None] | None = None) -> None:
        self.spec = spec
        self.alpha = target_alpha(recipe)
        self.episode = episode
        self.label = label
        self.overlay = overlay
        self.n_frames = n_frames
        self.progress = progress
        self.written = 0

    def frame(self, cell: Any, t: float) -> np.ndarray:
        """The frame showing the scene now, `t` s into the replay."""
        image = with_translucent_targets(cell, self.spec, self.alpha)
        if self.overlay:
            image = draw_overlay(image, [f"t {t:6.2f} s", self.episode, f"label {self.label or 'none'}"])
        self.written += 1
        if self.progress is not None:
            self.progress(self.written, self.n_frames)
        return image
