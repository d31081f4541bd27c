"""`meta/democollect.json`: what a dataset episode's replay needs that LeRobot's files do not hold.

The exporter writes it next to LeRobot's meta files; replay (replay/dataset.py) reads it.
Layout (docs/export.md has the table):

    {"format": "democollect.dataset/1", "democollect_version": "0.1.0",
     "episodes": {"<episode_index>": {
         "source": <the MCAP file, absolute path>, "label": <str | null>, "seed": <int | null>,
         "recipe": <the recipe YAML of the recording's metadata>,
         "targets": {<target key>: [x, y, z, qx, qy, qz, qw]},   # first recorded pose of each
         "objects": {<object key>: [x, y, z, qx, qy, qz, qw]},   # first visible recorded pose of each
         "joints": [q1 .. qn] | null, "joints_time_ns": <int | null>,  # first recorded joint positions
         "frame_0_time_ns": <int>,                               # log time of the episode's frame 0
         "idle_cuts": [[after, count], ...]}}}                   # export --trim-idle: `count` still grid
                                                                 # frames left out after dataset frame `after`

Poses are as recorded (world frame, metres, quaternion x, y, z, w); `joints` has one value
per joint of the recipe's backend (7 for the Panda); times are MCAP log times (int64 ns, the station's clock). `validate_sidecar` is the one check, used by the
writer before it writes and by the reader after it reads; readers accept keys they do
not know, so later versions can add some.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from democollect import __version__
from democollect.episodes.channels import OBJECT_STATES, ROBOT_STATE, object_state_entries
from democollect.episodes.reader import Episode
from democollect.errors import DemocollectError
from democollect.recipes import Recipe

FORMAT = "democollect.dataset/1"
SIDECAR_PATH = "meta/democollect.json"


class SidecarError(DemocollectError, ValueError):
    """A meta/democollect.json that does not follow the format; the message names the field."""


@dataclass
class EpisodeRecord:
    """One exported episode's entry: where it came from and how its scene started."""

    source: str
    label: str | None
    seed: int | None
    recipe: str
    frame_0_time_ns: int
    targets: dict[str, list[float]] = field(default_factory=dict)
    objects: dict[str, list[float]] = field(default_factory=dict)
    joints: list[float] | None = None
    joints_time_ns: int | None = None
    idle_cuts: list[list[int]] = field(default_factory=list)  # [after, count]: frames cut by --trim-idle


def _seed(metadata: dict[str, str]) -> int | None:
    try:
        return int(str(metadata.get("seed", "")).strip())
    except ValueError:
        return None


def _finite(value: Any, n: int) -> list[float] | None:
    """`value` as n finite floats, or None (not a list of n numbers, or not finite)."""
    if not isinstance(value, (list, tuple)) or len(value) != n:
        return None
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        return None
    out = [float(v) for v in value]
    return out if all(map(math.isfinite, out)) else None


def _pose_row(pose: Any) -> list[float] | None:
    """[x, y, z, qx, qy, qz, qw] of a recorded pose dict, or None if malformed."""
    if not isinstance(pose, dict):
        return None
    p, q = _finite(pose.get("position"), 3), _finite(pose.get("orientation"), 4)
    if p is None or q is None or math.hypot(*q) < 1e-9:
        return None
    return p + q


def first_poses(episode: Episode, recipe: Recipe) -> tuple[dict[str, list[float]], dict[str, list[float]]]:
    """(targets, objects): each key's first visible pose in /objects/state, in log-time order.

    Targets are the recipe's target keys (the station records them as static objects,
    from its first update on); every other key is an object. Malformed entries are skipped.
    """
    target_keys = {t.key for t in recipe.targets}
    targets: dict[str, list[float]] = {}
    objects: dict[str, list[float]] = {}
    for _t, msg in sorted(episode.topic(OBJECT_STATES), key=lambda r: r[0]):
        try:
            entries = object_state_entries(msg)
        except (KeyError, TypeError, ValueError):
            entries = []
        for e in entries:
            if not isinstance(e, dict) or not isinstance(e.get("key"), str) or e.get("visible", True) is not True:
                continue
            row = _pose_row(e.get("pose"))
            if row is not None:
                (targets if e["key"] in target_keys else objects).setdefault(e["key"], row)
    return targets, objects


def first_joints(episode: Episode, n_joints: int) -> tuple[list[float] | None, int | None]:
    """The first /robot/state (log-time order) with `n_joints` finite joint positions, and its log time."""
    for t, msg in sorted(episode.topic(ROBOT_STATE), key=lambda r: r[0]):
        q = _finite(msg.get("joint_positions") if isinstance(msg, dict) else None, n_joints)
        if q is not None:
            return q, int(t)
    return None, None


def episode_record(
    path: Path, metadata: dict[str, str], label: str | None, recipe: Recipe, episode: Episode, frame_0_time_ns: int
) -> EpisodeRecord:
    """The sidecar entry of one recording exported as a dataset episode whose frame 0 is at `frame_0_time_ns`."""
    targets, objects = first_poses(episode, recipe)
    joints, joints_t = first_joints(episode, recipe.robot.n_joints)
    return EpisodeRecord(
        source=str(Path(path).resolve()),
        label=label,
        seed=_seed(metadata),
        recipe=metadata["recipe"],
        frame_0_time_ns=int(frame_0_time_ns),
        targets=targets,
        objects=objects,
        joints=joints,
        joints_time_ns=joints_t,
    )


def sidecar_dict(records: dict[int, EpisodeRecord]) -> dict[str, Any]:
    """The file's content for `records` (episode index -> entry)."""
    return {
        "format": FORMAT,
        "democollect_version": __version__,
        "episodes": {str(i): asdict(r) for i, r in sorted(records.items())},
    }


def write_sidecar(root: Path, records: dict[int, EpisodeRecord]) -> Path:
    """Write `root`/meta/democollect.json (checked first); returns its path."""
    data = sidecar_dict(records)
    validate_sidecar(data)
    path = Path(root) / SIDECAR_PATH
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=1, allow_nan=False) + "\n")
    return path


def read_sidecar(root: Path) -> dict[str, Any] | None:
    """The checked content of `root`/meta/democollect.json; None if there is no such file.

    Raises SidecarError if it cannot be read or does not follow the format.
    """
    path = Path(root) / SIDECAR_PATH
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise SidecarError(f"{path}: cannot read: {e}") from None
    try:
        validate_sidecar(data)
    except SidecarError as e:
        raise SidecarError(f"{path}: {e}") from None
    return data


def _check(ok: bool, where: str, what: str) -> None:
    if not ok:
        raise SidecarError(f"{where}: {what}")


def _is_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _check_poses(value: Any, where: str) -> None:
    _check(isinstance(value, dict), where, "must be an object of key -> [x, y, z, qx, qy, qz, qw]")
    for key, row in value.items():
        v = _finite(row, 7)
        _check(v is not None, f"{where}.{key}", "must be 7 finite numbers [x, y, z, qx, qy, qz, qw]")
        _check(math.hypot(*v[3:]) > 1e-9, f"{where}.{key}", "has a zero quaternion")


def _check_episode(e: Any, where: str) -> None:
    _check(isinstance(e, dict), where, "must be an object")
    for key in ("source", "recipe", "frame_0_time_ns", "targets", "objects"):
        _check(key in e, where, f"lacks {key!r}")
    _check(isinstance(e["source"], str), f"{where}.source", "must be a string")
    recipe = e["recipe"]
    _check(isinstance(recipe, str) and recipe.strip() != "", f"{where}.recipe", "must be the recipe YAML text")
    _check(e.get("label") is None or isinstance(e["label"], str), f"{where}.label", "must be a string or null")
    _check(e.get("seed") is None or _is_int(e["seed"]), f"{where}.seed", "must be an integer or null")
    _check(_is_int(e["frame_0_time_ns"]), f"{where}.frame_0_time_ns", "must be an integer (ns)")
    _check_poses(e["targets"], f"{where}.targets")
    _check_poses(e["objects"], f"{where}.objects")
    joints = e.get("joints")
    ok = joints is None or (isinstance(joints, list) and len(joints) > 0 and _finite(joints, len(joints)) is not None)
    _check(ok, f"{where}.joints", "must be a list of finite numbers (one per joint) or null")
    t = e.get("joints_time_ns")
    _check(t is None or _is_int(t), f"{where}.joints_time_ns", "must be an integer (ns) or null")
    _check((joints is None) == (t is None), f"{where}.joints_time_ns", "is set exactly when joints is")
    cuts = e.get("idle_cuts", [])
    ok = isinstance(cuts, list) and all(
        isinstance(c, list) and len(c) == 2 and all(_is_int(v) and v >= 0 for v in c) for c in cuts)
    _check(ok, f"{where}.idle_cuts", "must be a list of [after, count] pairs of non-negative integers")


def validate_sidecar(data: Any) -> None:
    """Check the content of a meta/democollect.json; SidecarError naming the first bad field."""
    _check(isinstance(data, dict), "(file)", "must be a JSON object")
    _check(data.get("format") == FORMAT, "format", f"must be {FORMAT!r}, got {data.get('format')!r}")
    _check(isinstance(data.get("democollect_version"), str), "democollect_version", "must be a string")
    episodes = data.get("episodes")
    _check(isinstance(episodes, dict), "episodes", "must be an object of episode index -> entry")
    for index, entry in episodes.items():
        is_index = isinstance(index, str) and index.isascii() and index.isdigit()
        _check(is_index, f"episodes.{index}", "the key must be an episode index")
        _check_episode(entry, f"episodes.{index}")


__all__ = [
    "FORMAT",
    "SIDECAR_PATH",
    "EpisodeRecord",
    "SidecarError",
    "episode_record",
    "first_joints",
    "first_poses",
    "read_sidecar",
    "sidecar_dict",
    "validate_sidecar",
    "write_sidecar",
]
