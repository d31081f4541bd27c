"""Append recorded episodes to a LeRobot dataset, one at a time, as `record --dataset` does.

Each call opens the dataset with LeRobot's own resume (`LeRobotDataset.resume`), or
creates it when there is none, writes one episode, and finalizes: after every call the
dataset on disk is complete and loads, so a session that stops (Ctrl-C, a crash between
episodes) leaves a good dataset and the next session appends to it. democollect's
sidecar (meta/democollect.json) gets the episode's entry. The same checks as `export`
apply: empty episodes, and episodes with gaps beyond the tolerance, are left out, with why.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from democollect.export.episode_frames import Tolerances
from democollect.export.lerobot_export import (
    DEFAULT_VIDEO_CODEC,
    ExportError,
    _Dataset,
    _export_one,
    _Skip,
    require_lerobot,
)
from democollect.export.sidecar import EpisodeRecord, read_sidecar, write_sidecar

INFO = Path("meta") / "info.json"


@dataclass(frozen=True)
class AppendResult:
    """One recording offered to the dataset: its index there, or why it was left out."""

    path: str
    index: int | None  # the dataset episode index (None: skipped)
    frames: int = 0
    reason: str | None = None  # why it was skipped

    def line(self) -> str:
        """One line for people."""
        name = Path(self.path).name
        if self.index is None:
            return f"dataset: {name} not appended: {self.reason}"
        return f"dataset: {name} appended as episode {self.index} ({self.frames} frames)"


def default_repo_id(root: Path) -> str:
    """The repo id `export` would give a dataset at `root`."""
    return f"democollect/{Path(root).name}"


def append_episode(path: Path, root: Path, repo_id: str | None = None, *, fps: int | None = None,
                   only: str = "all", keep_gappy: bool = False, tolerances: Tolerances = Tolerances(),
                   video_codec: str = DEFAULT_VIDEO_CODEC) -> AppendResult:
    """Append the recording at `path` to the dataset at `root` (created if missing).

    only: "all" appends success and failure episodes (the label is in the sidecar);
    "success" only successes. Raises ExportError when `root` is something else than a
    LeRobot dataset, or lerobot is missing.
    """
    from democollect.export.lerobot_compat import quiet_writer

    require_lerobot()
    root = Path(root)
    repo_id = repo_id or default_repo_id(root)
    resumed = (root / INFO).is_file()
    if root.exists() and not resumed and any(root.iterdir()):
        raise ExportError(f"{root} is not empty and holds no LeRobot dataset ({INFO} is missing)")
    dataset = _Dataset(root, repo_id, fps, video_codec)
    records: dict[int, EpisodeRecord] = {}
    if resumed:
        dataset.resume()
        sidecar = read_sidecar(root) or {"episodes": {}}
        records = {int(i): EpisodeRecord(**e) for i, e in sidecar["episodes"].items()}
    try:
        with quiet_writer():
            try:
                exported = _export_one(Path(path), dataset, only, keep_gappy, tolerances)
            except _Skip as e:
                return AppendResult(str(path), None, reason=str(e))
    finally:
        dataset.finalize()
    records.update(dataset.records)
    write_sidecar(root, records)
    return AppendResult(str(path), exported.index, exported.frames)
