"""Re-rendering sim episodes' camera frames at every export frame (`export --render`).

Live, a sim camera renders at its recipe fps (about 6 fps: pybullet's CPU renderer takes
~50 ms a frame) and the export holds each frame for several of its frames. A sim
recording holds the robot's joints and the objects' poses at every control tick, so the
export can render every camera anew at every frame of its grid, as robomimic re-renders
observations from recorded sim states: `SceneTrack` (scene_track.py) gives the scene at
each frame time and `RenderPool` (render_pool.py) renders it with the live renderer's own
code, in parallel processes. Which cameras (docs/export.md):

- in a sim episode (its recipe's backend is simulated), each recipe camera of a simulated
  kind that is recorded (`record: true`), at its recipe size or `image_size`;
- plus extra viewpoints (`--camera`): a recipe camera by name (one not recorded, e.g.
  `tags`), or a new one, `NAME={position: [...], look_at: [...], ...}` with the fields of
  a recipe camera;
- episodes of hardware keep their recorded frames (and cannot take extra viewpoints).
"""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import yaml
from pydantic import ValidationError

from democollect.episodes.reader import Episode
from democollect.export.episode_frames import EpisodeFrames, EpisodeSkip
from democollect.export.features import CameraShape, ExportLayout
from democollect.export.render_pool import RenderPool
from democollect.export.scene_track import NoSceneError, SceneTrack
from democollect.recipes import CameraSpec, Recipe, SimCameraSpec, camera_kind
from democollect.robots.registry import backend_entry

RENDER_META_PATH = "meta/democollect_cameras.json"
RENDER_META_FORMAT = "democollect.cameras/1"
_SIZE = re.compile(r"^\s*(\d+)\s*[xX]\s*(\d+)\s*$")
_NAME = re.compile(r"^[A-Za-z0-9_]+$")
MAX_SIDE = 4096  # as a recipe camera


def parse_image_size(text: str) -> tuple[int, int]:
    """"WIDTHxHEIGHT" (e.g. "224x224") -> (width, height); ValueError if it is not one."""
    m = _SIZE.match(text)
    if not m or not (0 < int(m.group(1)) <= MAX_SIDE and 0 < int(m.group(2)) <= MAX_SIDE):
        raise ValueError(f"image size must be WIDTHxHEIGHT in pixels (1..{MAX_SIDE}), e.g. 224x224; got {text!r}")
    return int(m.group(1)), int(m.group(2))


@dataclass(frozen=True)
class ExtraCamera:
    """An extra viewpoint: a recipe camera by name (`fields` None), or a new sim camera."""

    name: str
    fields: tuple[tuple[str, Any], ...] | None = None  # a recipe camera's fields, as given

    def spec(self, recipe: Recipe, image_size: tuple[int, int] | None) -> CameraSpec:
        """The camera to render for `recipe` (EpisodeSkip when it names a camera the recipe lacks)."""
        if self.fields is None:
            found = next((c for c in recipe.cameras if c.name == self.name), None)
            if found is None:
                known = ", ".join(c.name for c in recipe.cameras) or "none"
                raise EpisodeSkip(f"--camera {self.name}: recipe {recipe.name} has no such camera (its cameras: {known})")
            if not camera_kind(found.kind).simulated:
                raise EpisodeSkip(f"--camera {self.name}: a {found.kind} camera, which the sim cannot render")
            return _sized(found, image_size)
        given = dict(self.fields)
        if image_size is not None and "width" not in given and "height" not in given:
            given["width"], given["height"] = image_size
        return SimCameraSpec(name=self.name, **given)


def parse_camera(text: str) -> ExtraCamera:
    """An extra viewpoint from its `--camera` text; ValueError saying what is wrong.

    `NAME`: the recipe camera of that name. `NAME={position: [x, y, z], look_at: [x, y, z]}`:
    a new sim camera; the mapping (YAML) takes the fields of a recipe camera (`position`,
    `look_at` required; `up`, `fov_deg`, `width`, `height` optional).
    """
    name, sep, rest = text.partition("=")
    name = name.strip()
    if not _NAME.match(name):
        raise ValueError(f"--camera {text!r}: the name (before '=') must be letters, digits and _")
    if not sep:
        return ExtraCamera(name)
    try:
        fields = yaml.safe_load(rest)
    except yaml.YAMLError as e:
        raise ValueError(f"--camera {name}: not a YAML mapping: {e}".splitlines()[0]) from None
    if not isinstance(fields, dict):
        raise ValueError(f"--camera {name}: after '=' comes a mapping, e.g. "
                         f"'{name}={{position: [1.0, -0.6, 0.6], look_at: [0.6, 0.0, 0.05]}}'")
    for bad in ("name", "kind", "fps", "record"):
        if bad in fields:
            raise ValueError(f"--camera {name}: {bad!r} cannot be set here (a re-rendered camera renders at the export's fps)")
    try:
        SimCameraSpec(name=name, **fields)
    except ValidationError as e:
        problems = "; ".join(f"{'.'.join(str(p) for p in err['loc'])}: {err['msg']}" for err in e.errors())
        raise ValueError(f"--camera {name}: {problems}") from None
    return ExtraCamera(name, tuple(fields.items()))


def _sized(spec: CameraSpec, image_size: tuple[int, int] | None) -> CameraSpec:
    if image_size is None:
        return spec
    return spec.model_copy(update={"width": image_size[0], "height": image_size[1]})


@dataclass(frozen=True)
class RenderOptions:
    """What `export_lerobot(render=...)` re-renders; None there keeps every recorded frame."""

    image_size: tuple[int, int] | None = None  # (width, height) of every re-rendered camera without its own
    cameras: tuple[ExtraCamera, ...] = ()  # extra viewpoints
    workers: int | None = None  # render processes (None: one per core; 0: in the exporting process)


def renders(recipe: Recipe) -> bool:
    """Whether episodes of `recipe` are sim episodes, whose camera frames are re-rendered."""
    return backend_entry(recipe.robot.backend).simulated


def cameras_to_render(recipe: Recipe, options: RenderOptions) -> list[CameraSpec] | None:
    """The cameras to render for an episode of `recipe`; None: it keeps its recorded frames.

    EpisodeSkip when extra viewpoints are asked of a hardware episode, or names clash.
    """
    if not renders(recipe):
        if options.cameras:
            raise EpisodeSkip(f"--camera renders sim episodes only; this one is of the {recipe.robot.backend} "
                              "backend (its recorded camera frames are kept)")
        return None
    specs = [_sized(c, options.image_size) for c in recipe.cameras if c.record and camera_kind(c.kind).simulated]
    for extra in options.cameras:
        if any(s.name == extra.name for s in specs):
            raise EpisodeSkip(f"--camera {extra.name}: the recipe's camera {extra.name} is rendered already; "
                              "give the extra viewpoint another name")
        specs.append(extra.spec(recipe, options.image_size))
    return specs or None


def rendered_layout(recipe: Recipe, cameras: Sequence[CameraSpec]) -> ExportLayout:
    """The dataset layout of a re-rendered episode: its cameras at their render sizes."""
    return ExportLayout.from_recipe(recipe, [CameraShape(c.name, c.height, c.width) for c in cameras])


def without_cameras(layout: ExportLayout) -> ExportLayout:
    """The layout to resample with: rendered cameras need no recorded stream (nor limit the grid)."""
    return dataclasses.replace(layout, cameras=())


class RenderedFrames:
    """An episode's frames with re-rendered images: `EpisodeFrames`, its `image` answered by the renderer.

    Images are produced in frame order; `image(camera, k)` must be asked for k = 0, 1, ...
    (each camera of frame k before frame k + 1), as the dataset writer does.
    """

    def __init__(self, frames: EpisodeFrames, cameras: Sequence[str], images: Iterator[list[np.ndarray]]) -> None:
        self._frames = frames
        self._columns = {name: i for i, name in enumerate(cameras)}
        self._images = images
        self._k = -1
        self._current: list[np.ndarray] = []

    def __getattr__(self, name: str) -> Any:  # noqa: ANN401 - EpisodeFrames' fields and properties
        return getattr(self._frames, name)

    def image(self, camera: str, k: int) -> np.ndarray:
        """Frame k's rendered image of `camera` (RGB uint8, height x width x 3)."""
        if camera not in self._columns:
            return self._frames.image(camera, k)
        if k == self._k + 1:
            try:
                self._current = next(self._images)
            except StopIteration:
                raise RuntimeError(f"the renderer gave {self._k + 1} frames, the episode has {self._frames.n_frames}") from None
            self._k = k
        elif k != self._k:
            raise ValueError(f"rendered frames are read in order: frame {k} asked after frame {self._k}")
        return self._current[self._columns[camera]]


class EpisodeRenderer:
    """The export's re-rendering: options, and the render processes (started for the first rendered episode)."""

    def __init__(self, options: RenderOptions) -> None:
        self.options = options
        self._pool: RenderPool | None = None
        self.rendered: dict[str, CameraSpec] = {}  # each rendered camera, as first rendered

    def cameras(self, recipe: Recipe) -> list[CameraSpec] | None:
        """The cameras to render for an episode of `recipe` (None: keep its recorded frames)."""
        return cameras_to_render(recipe, self.options)

    def frames(self, frames: EpisodeFrames, episode: Episode, recipe: Recipe, cameras: Sequence[CameraSpec]) -> RenderedFrames:
        """`frames` with every camera of `cameras` rendered at every frame time, from the recorded scene."""
        try:
            track = SceneTrack(episode, recipe.robot.n_joints, recipe.object_keys)
        except NoSceneError as e:
            raise EpisodeSkip(f"cannot re-render its cameras: {e}") from None
        if self._pool is None:
            self._pool = RenderPool(self.options.workers)
        scenes = track.at(frames.times_ns)
        for spec in cameras:
            self.rendered.setdefault(spec.name, spec)
        return RenderedFrames(frames, [c.name for c in cameras], self._pool.frames(recipe, cameras, scenes))

    def close(self) -> None:
        """Stop the render processes."""
        if self._pool is not None:
            self._pool.close()
            self._pool = None


def write_render_meta(root: Path, cameras: dict[str, CameraSpec]) -> Path:
    """Write `root`/meta/democollect_cameras.json: each re-rendered camera's full spec.

    An evaluation in the sim renders the same views from it (the recipe lacks `--camera`
    viewpoints and `--image-size`)."""
    data = {"format": RENDER_META_FORMAT,
            "cameras": {name: {**spec.model_dump(mode="json"), "rendered": True} for name, spec in cameras.items()}}
    path = Path(root) / RENDER_META_PATH
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=1) + "\n")
    return path
