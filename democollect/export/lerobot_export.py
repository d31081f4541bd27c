"""Recorded episodes (MCAP) -> a LeRobot dataset, written with LeRobot's own writer.

`export_lerobot` selects episodes by label, resamples each onto the fixed-fps grid
(export/episode_frames.py) and writes it with `LeRobotDataset.create` / `add_frame` /
`save_episode` / `finalize`, fully offline. The dataset is built in a temporary sibling
of the output directory and renamed into place at the end, so a failed export leaves
nothing half-written at the output path. Beside LeRobot's meta files it writes
meta/democollect.json (export/sidecar.py): per episode, what its replay needs. lerobot
is an optional extra, imported here only.
"""

from __future__ import annotations

import contextlib
import functools
import logging
import os
import shutil
import struct
import tempfile
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from democollect.errors import DemocollectError
from democollect.episodes.channels import (
    EPISODE_EVENT,
    HAND_COMMAND,
    OBJECT_STATES,
    ROBOT_COMMAND,
    ROBOT_STATE,
    camera_image_topic,
)
from democollect.episodes.reader import Episode, NotRecordingError, UnfinishedRecordingError, read_metadata
from democollect.export import idle
from democollect.export.episode_frames import (
    EpisodeFrames,
    EpisodeSkip,
    Tolerances,
    camera_shapes,
    episode_frames,
    recorded_cameras,
)
from democollect.export.features import ACTION, ENVIRONMENT, STATE, ExportLayout, image_key
from democollect.export.read import read_topics, recorded_topics
from democollect.export.render import (
    EpisodeRenderer,
    RenderOptions,
    rendered_layout,
    without_cameras,
    write_render_meta,
)
from democollect.export.sidecar import EpisodeRecord, episode_record, write_sidecar
from democollect.export.stats_floor import floor_stats
from democollect.recipes import Recipe, RecipeError, recipe_from_yaml

logger = logging.getLogger(__name__)

ONLY_CHOICES = ("success", "all")
# libx264 rather than LeRobot's default libsvtav1: as fast to encode here (2 cores), files
# less than half the size at the default crf 30, cheaper to decode while training, and
# silent (SVT-AV1 prints its banner to stderr itself). LeRobot's GOP of 2 keeps seeks cheap.
DEFAULT_VIDEO_CODEC = "h264"
STREAM_QUEUE_FRAMES = 60
LEROBOT_MISSING = "the LeRobot exporter needs lerobot: pip install 'democollect[lerobot]'"


class ExportError(DemocollectError, RuntimeError):
    """The export cannot go ahead or failed; nothing was left at the output path.

    `summary` is set when episodes were examined (e.g. none of them could be exported).
    """

    def __init__(self, message: str, summary: "ExportSummary | None" = None) -> None:
        super().__init__(message)
        self.summary = summary


@dataclass(frozen=True)
class SkippedEpisode:
    """An input recording that was left out, and why."""

    path: str
    reason: str


@dataclass(frozen=True)
class ExportedEpisode:
    """An episode written to the dataset."""

    index: int  # episode_index in the dataset
    path: str
    frames: int
    label: str | None
    stale_frames: int  # frames with a stale stream (non-zero only with keep_gappy)
    dropped: dict[str, int] = field(default_factory=dict)  # malformed messages dropped per topic
    idle_frames_dropped: int = 0  # still grid frames cut out by trim_idle


@dataclass(frozen=True)
class ExportProgress:
    """Where an export is: `done` of `total` input recordings handled, `frames` written so far."""

    done: int
    total: int
    frames: int
    path: str | None  # the recording just handled (None before the first)
    exported: bool  # whether that recording went into the dataset


@dataclass
class ExportSummary:
    """The outcome of an export (also what `--json` prints)."""

    out: str
    repo_id: str
    fps: int
    episodes_in: int
    episodes: int
    frames: int
    skipped: int
    skipped_reasons: list[SkippedEpisode]
    exported: list[ExportedEpisode]
    size_bytes: int
    seconds: float
    recorded_seconds: float  # frames / fps: how much demonstration time the dataset holds

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict: episodes, frames, skipped, out, plus the rest."""
        return asdict(self)


ProgressCallback = Callable[[ExportProgress], None]


def find_recordings(inputs: Iterable[str | Path]) -> list[Path]:
    """The .mcap files named by `inputs` (files, or directories searched recursively), sorted, unique."""
    found: list[Path] = []
    seen: set[Path] = set()
    for item in inputs:
        p = Path(item)
        if p.is_dir():
            files = sorted(f for f in p.rglob("*.mcap") if f.is_file())
        elif p.is_file():
            files = [p]
        else:
            raise ExportError(f"{p}: no such file or directory")
        for f in files:
            key = f.resolve()
            if key not in seen:
                seen.add(key)
                found.append(f)
    return found


def _check_fps(fps: float, what: str = "fps") -> int:
    try:
        value = float(fps)
    except (TypeError, ValueError):
        raise ExportError(f"{what} must be a number, got {fps!r}") from None
    if not value > 0 or value != round(value):
        raise ExportError(f"{what} must be a positive whole number (LeRobot datasets have an integer fps), got {fps}")
    return int(round(value))


def require_lerobot() -> None:
    """Import lerobot (offline); ExportError with the install hint if it is missing."""
    # Hugging Face libraries read this at import: the export never touches the network.
    os.environ["HF_HUB_OFFLINE"] = "1"
    os.environ.setdefault("HF_DATASETS_OFFLINE", "1")
    try:
        import lerobot.datasets.lerobot_dataset  # noqa: F401
    except ImportError as e:
        raise ExportError(f"{LEROBOT_MISSING} ({e})") from None
    from democollect.export.lerobot_compat import unsupported_lerobot

    problem = unsupported_lerobot()
    if problem is not None:
        raise ExportError(problem)


def _label_of(path: Path, metadata: dict[str, str]) -> str | None:
    """The metadata label, or (a recovered file has no stop fields) the last label event."""
    label = metadata.get("label") or None
    if label is not None:
        return label
    events = sorted(read_topics(path, [EPISODE_EVENT]).topic(EPISODE_EVENT), key=lambda r: r[0])
    for _t, msg in reversed(events):
        if isinstance(msg, dict) and msg.get("label"):
            return str(msg["label"])
    return None


def _dir_size(path: Path) -> int:
    return sum(f.stat().st_size for f in path.rglob("*") if f.is_file())


class _Dataset:
    """The LeRobot dataset being written: created with the layout of the first episode exported."""

    def __init__(self, root: Path, repo_id: str, fps: int | None, video_codec: str) -> None:
        self.root = root
        self.repo_id = repo_id
        self.fps = fps
        self.video_codec = video_codec
        self.layout: ExportLayout | None = None
        self.ds: Any = None
        self.episodes = 0
        self.frames = 0
        self.records: dict[int, EpisodeRecord] = {}  # meta/democollect.json, by episode index

    def open(self, layout: ExportLayout) -> None:
        from lerobot.configs import RGBEncoderConfig

        from lerobot.datasets.lerobot_dataset import LeRobotDataset

        encoder = RGBEncoderConfig(vcodec=self.video_codec) if layout.cameras else None
        self.ds = LeRobotDataset.create(
            repo_id=self.repo_id,
            fps=self.fps,
            features=layout.features(),
            root=self.root,
            robot_type=layout.robot_type,
            use_videos=True,
            video_backend="pyav",
            rgb_encoder=encoder,
            # Frames go straight to the encoder thread (no PNG round trip); the queue
            # only smooths the hand-over, the feeder waits when it is full: an offline
            # export must not drop a frame.
            streaming_encoding=bool(layout.cameras),
            encoder_queue_maxsize=STREAM_QUEUE_FRAMES,
            encoder_drop_on_full=False,
        )
        self.layout = layout

    def resume(self) -> None:
        """Open the dataset at `root` to append to it, with LeRobot's own resume."""
        from lerobot.configs import RGBEncoderConfig

        from lerobot.datasets.lerobot_dataset import LeRobotDataset

        self.ds = LeRobotDataset.resume(
            self.repo_id, root=self.root, video_backend="pyav", rgb_encoder=RGBEncoderConfig(vcodec=self.video_codec),
            streaming_encoding=True, encoder_queue_maxsize=STREAM_QUEUE_FRAMES, encoder_drop_on_full=False,
        )
        self.fps = int(self.ds.meta.fps)
        self.episodes = int(self.ds.meta.total_episodes)

    def ensure(self, layout: ExportLayout) -> None:
        """Create the dataset for `layout`, or check that a resumed one has its features."""
        if self.ds is None:
            self.open(layout)
            return
        if self.layout is None:  # resumed: the dataset's own features say what fits
            have = {k: (v["dtype"], tuple(v["shape"])) for k, v in self.ds.meta.features.items()}
            for key, f in layout.features().items():
                if have.get(key) != (f["dtype"], tuple(f["shape"])):
                    raise EpisodeSkip(f"its streams differ from the dataset's ({layout.describe()}; "
                                      f"the dataset's {key} is {have.get(key)}); append it to a separate dataset")
            self.layout = layout

    def write(self, frames: EpisodeFrames, task: str) -> None:
        """Add every frame of one episode and save it; on any error the episode buffer is dropped."""
        assert self.ds is not None and self.layout is not None
        cams = [(c, image_key(c.name)) for c in self.layout.cameras]
        try:
            for k in range(frames.n_frames):
                frame: dict[str, Any] = {STATE: frames.state[k], ACTION: frames.action[k], "task": task}
                if self.layout.entry_keys:
                    frame[ENVIRONMENT] = frames.environment[k]
                for cam, key in cams:
                    image = frames.image(cam.name, k)
                    if image.shape != (cam.height, cam.width, 3):
                        raise EpisodeSkip(
                            f"camera {cam.name}: frame {k} is {image.shape[1]}x{image.shape[0]}, "
                            f"the episode's first frame {cam.width}x{cam.height}"
                        )
                    frame[key] = image
                self.ds.add_frame(frame)
            self.ds.save_episode()
        except BaseException:
            if self.ds.has_pending_frames():
                self.ds.clear_episode_buffer()
            raise
        self.episodes += 1
        self.frames += frames.n_frames
        self._check_videos(frames.n_frames)

    def _check_videos(self, n_frames: int) -> None:
        """Every camera's video of the episode just saved must hold all its frames."""
        latest = self.ds.meta.latest_episode or {}
        for cam in self.layout.cameras if self.layout else ():
            key = image_key(cam.name)
            start = latest.get(f"videos/{key}/from_timestamp", [None])[0]
            end = latest.get(f"videos/{key}/to_timestamp", [None])[0]
            if start is None or end is None:
                continue
            if abs((end - start) * self.fps - n_frames) > 0.5:
                raise ExportError(
                    f"the {cam.name} video of episode {self.episodes - 1} holds {(end - start) * self.fps:.1f} "
                    f"frames, its data {n_frames}: the video encoder lost frames"
                )

    def finalize(self) -> None:
        """LeRobot's finalize (footers, stats), then the floors under the stats (export/stats_floor.py)."""
        if self.ds is not None:
            self.ds.finalize()
            floor_stats(self.root)


def _require_a_readable_recording(files: list[Path]) -> None:
    """ExportError when none of `files` is a complete democollect recording."""
    from democollect.episodes.inspect import recording_problem

    problems = [recording_problem(f) for f in files]
    if not all(problems):
        return
    if len(problems) == 1:
        raise ExportError(f"nothing to export: {problems[0]}")
    raise ExportError(f"nothing to export: none of the {len(files)} recordings can be read"
                      + "".join(f"\n  {p}" for p in problems[:20]))


def export_lerobot(
    inputs: list[Path],
    out: Path,
    repo_id: str | None = None,
    fps: float | None = 30,
    only: str = "success",
    overwrite: bool = False,
    keep_gappy: bool = False,
    progress: ProgressCallback | None = None,
    *,
    tolerances: Tolerances = Tolerances(),
    video_codec: str = DEFAULT_VIDEO_CODEC,
    render: RenderOptions | None = None,
    images: bool = True,
    trim_idle: int | None = None,
) -> ExportSummary:
    """Export recorded episodes to a LeRobot dataset at `out`; returns what was done.

    inputs: .mcap files and/or directories (searched recursively).
    fps: the frame rate of the grid and the dataset (a whole number); None takes the
        recipe's rates.record_fps (of the first episode that passes the label filter).
    only: "success" keeps episodes labelled success; "all" keeps every labelled or unlabelled one.
    keep_gappy: also export episodes with stale frames (otherwise they are skipped and reported).
    progress: called before the first and after each input recording.
    render: re-render sim episodes' cameras at every frame from the recorded scene
        (export/render.py; `democollect export` does by default); None keeps the recorded frames.
    images: False leaves every camera out (a state-only dataset: no `observation.images.*`,
        nothing rendered or decoded), for policies that read state and environment_state only.
    trim_idle: cut each run of still frames (the operator's pauses: nothing moves, the action
        is "stay") to this many frames (export/idle.py); None keeps every frame. The cuts are
        listed per episode in meta/democollect.json (`idle_cuts`).
    Raises ExportError (clear message) when the export cannot go ahead — `out` exists
    without `overwrite`, no inputs, lerobot missing, no episode left to export — or fails;
    in every case nothing is left at `out` (an existing dataset is only replaced at the end).
    """
    started = time.perf_counter()
    out = Path(out)
    fps_int = None if fps is None else _check_fps(fps)
    if trim_idle is not None and trim_idle < 1:
        raise ExportError(f"trim_idle keeps that many frames of each pause: it must be >= 1, got {trim_idle}")
    if only not in ONLY_CHOICES:
        raise ExportError(f"only must be one of {', '.join(ONLY_CHOICES)}, got {only!r}")
    if out.exists() and not overwrite:
        raise ExportError(f"{out} already exists; pass --overwrite to replace it")
    if out.exists() and not out.is_dir():
        raise ExportError(f"{out} exists and is not a directory; refusing to replace it")
    files = find_recordings(inputs)
    if not files:
        raise ExportError(f"no recordings (*.mcap) found in {', '.join(str(p) for p in inputs) or 'the inputs'}")
    _require_a_readable_recording(files)  # in a second, before lerobot (5-10 s) is imported
    require_lerobot()  # fail before any work if it is missing
    repo_id = repo_id or f"democollect/{out.name}"

    out.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{out.name}.partial-", dir=out.parent))
    dataset = _Dataset(staging / out.name, repo_id, fps_int, video_codec)
    skipped: list[SkippedEpisode] = []
    exported: list[ExportedEpisode] = []

    def summary(size: int) -> ExportSummary:
        return ExportSummary(
            out=str(out),
            repo_id=repo_id,
            fps=dataset.fps or 0,
            episodes_in=len(files),
            episodes=dataset.episodes,
            frames=dataset.frames,
            skipped=len(skipped),
            skipped_reasons=skipped,
            exported=exported,
            size_bytes=size,
            seconds=time.perf_counter() - started,
            recorded_seconds=dataset.frames / dataset.fps if dataset.fps else 0.0,
        )

    from democollect.export.lerobot_compat import quiet_writer

    renderer = EpisodeRenderer(render) if render is not None and images else None
    try:
        with quiet_writer():
            if progress is not None:
                progress(ExportProgress(0, len(files), 0, None, False))
            for i, path in enumerate(files):
                ok = False
                try:
                    exported.append(_export_one(path, dataset, only, keep_gappy, tolerances, renderer, images,
                                                 trim_idle))
                    ok = True
                except _Skip as e:
                    skipped.append(SkippedEpisode(str(path), str(e)))
                if progress is not None:
                    progress(ExportProgress(i + 1, len(files), dataset.frames, str(path), ok))

            if dataset.episodes == 0:
                raise ExportError(
                    f"no episode to export: all {len(files)} recordings were skipped"
                    + "".join(f"\n  {s.path}: {s.reason}" for s in skipped[:20]),
                    summary(0),
                )
            dataset.finalize()
        write_sidecar(dataset.root, dataset.records)  # inside the staging directory: renamed with it
        if renderer is not None and renderer.rendered:
            write_render_meta(dataset.root, renderer.rendered)
        _move_into_place(dataset.root, out)
    except BaseException as e:
        if dataset.ds is not None:
            try:
                dataset.finalize()  # stop LeRobot's writers before deleting their files
            except Exception:  # noqa: BLE001 - the original error is what matters
                logger.debug("finalize after a failed export failed", exc_info=True)
        shutil.rmtree(staging, ignore_errors=True)
        if isinstance(e, (ExportError, KeyboardInterrupt, SystemExit)):
            raise
        raise ExportError(f"export to {out} failed: {type(e).__name__}: {e}") from e
    finally:
        if renderer is not None:
            renderer.close()
    shutil.rmtree(staging, ignore_errors=True)
    return summary(_dir_size(out))


def _move_into_place(built: Path, out: Path) -> None:
    """Rename the finished dataset to `out`; an existing `out` (--overwrite) is replaced only now."""
    old = None
    if out.exists():
        old = built.parent / f"{out.name}.replaced"
        os.rename(out, old)
    try:
        os.rename(built, out)
    except OSError:
        if old is not None:
            os.rename(old, out)  # put the previous dataset back
        raise


class _Skip(Exception):
    """Internal: this recording is left out (the message is the reason)."""


def _export_one(
    path: Path, dataset: _Dataset, only: str, keep_gappy: bool, tolerances: Tolerances,
    renderer: EpisodeRenderer | None = None, images: bool = True, trim_idle: int | None = None,
) -> ExportedEpisode:
    """Read, check, resample and write one recording; raises _Skip with the reason to leave it out."""
    with _unreadable_is_skipped():
        metadata = read_metadata(path)
        label = _label_of(path, metadata)
    if label == "empty":
        raise _Skip("label is empty: no headset goal reached the robot during the episode "
                    "(the headset was not connected, or not tracking); it holds no demonstration")
    if only == "success" and label != "success":
        raise _Skip(f"label is {label or 'missing'} (only success episodes are exported; use --only all)")
    recipe = _recipe_of(path, metadata)
    if dataset.fps is None:  # no --fps: the first exported recipe's record_fps sets it
        dataset.fps = _check_fps(recipe.rates.record_fps, f"{path}: the recipe's rates.record_fps")
    try:
        rendered = renderer.cameras(recipe) if renderer is not None else None  # None: the recorded frames
    except EpisodeSkip as e:
        raise _Skip(str(e)) from None
    with _unreadable_is_skipped():
        cams = [] if rendered is not None or not images else sorted(
            t for t in recorded_topics(path) if t.startswith("/camera/") and t.endswith("/image"))
        episode = read_topics(path, [ROBOT_STATE, ROBOT_COMMAND, HAND_COMMAND, OBJECT_STATES, EPISODE_EVENT, *cams])
    try:
        layout = _layout_of(episode, recipe) if rendered is None else rendered_layout(recipe, rendered)
        if dataset.layout is not None and layout != dataset.layout:
            raise _Skip(
                f"its streams differ from the dataset's ({layout.describe()} vs {dataset.layout.describe()}); "
                "export it to a separate dataset"
            )
        frames = episode_frames(episode, recipe, layout if rendered is None else without_cameras(layout),
                                dataset.fps, tolerances)
        stale = frames.gappy_frames
        if stale and not keep_gappy:
            detail = ", ".join(f"{k} {v}" for k, v in frames.stale_counts().items())
            raise _Skip(f"gaps: {stale} of {frames.n_frames} frames have stale inputs ({detail}), a stream stopped "
                        "for longer than the tolerance (a stalled link or machine); use --keep-gappy to keep it")
        cuts: list[idle.IdleCut] = []
        if trim_idle is not None:
            frames, cuts = idle.trim_idle(frames, dataset.fps, trim_idle)
        dataset.ensure(layout)
        index = dataset.episodes
        record = episode_record(path, metadata, label, recipe, episode, int(frames.times_ns[0]))
        record.idle_cuts = [[c.after, c.count] for c in cuts]
        if rendered is not None:
            frames = renderer.frames(frames, episode, recipe, rendered)
        dataset.write(frames, recipe.task or metadata.get("task_sentence", ""))
        dataset.records[index] = record
    except EpisodeSkip as e:
        raise _Skip(str(e)) from None
    return ExportedEpisode(index, str(path), frames.n_frames, label, stale, frames.dropped,
                           sum(c.count for c in cuts))


@contextlib.contextmanager
def _unreadable_is_skipped() -> Iterator[None]:
    """A recording that cannot be read (unfinished, not MCAP, corrupt, I/O error) is skipped, not fatal."""
    from mcap.exceptions import McapError

    try:
        yield
    except (UnfinishedRecordingError, NotRecordingError) as e:
        raise _Skip(str(e)) from None
    except (McapError, OSError, ValueError, struct.error) as e:  # orjson.JSONDecodeError is a ValueError
        raise _Skip(f"cannot read the recording: {type(e).__name__}: {e}") from None


def _recipe_of(path: Path, metadata: dict[str, str]) -> Recipe:
    text = metadata.get("recipe")
    if not text:
        raise _Skip("the recording's metadata has no recipe")
    try:
        return _parse_recipe(text)
    except RecipeError as e:
        raise _Skip(f"{path}: {e}") from None


@functools.lru_cache(maxsize=32)
def _parse_recipe(text: str) -> Recipe:
    # Episodes of one session carry the same recipe text; YAML parsing is the slow part.
    return recipe_from_yaml(text, source="metadata recipe")


def _layout_of(episode: Episode, recipe: Recipe) -> ExportLayout:
    cameras = [c for c in recorded_cameras(episode, recipe) if episode.topic(camera_image_topic(c))]
    return ExportLayout.from_recipe(recipe, camera_shapes(episode, cameras))
