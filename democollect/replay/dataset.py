"""A replay plan from one episode of an exported LeRobot dataset (docs/export.md's layout).

The dataset is read as files (meta/info.json and the parquet tables), without importing
LeRobot. Its `action` rows are re-issued at the dataset's fps (action k from frame k's
time), its `observation.state` is the reference and gives the start joints and gripper,
and `observation.environment_state` gives the objects' start and final poses.

What the LeRobot files do not hold comes from `meta/democollect.json`, which the exporter
writes (export/sidecar.py): per episode the recipe, the layout seed, the recorded target
poses, each object's first visible recorded pose (used for an object never visible in
the episode's frames), the label and the source recording. A dataset without it (or an
episode it does not list) falls back, in this order:

- the recipe: `recipe=` if given, else the recipe in recipes/ whose task sentence is the
  episode's task;
- the target poses: the sim layout whose objects start where the episode's do (the
  station lays a sim scene out from the episode seed, and the same seed gives the same
  targets: seeds 0..max_seed are tried), else the recipe's nominal targets (reported in
  `targets_source`; success is then only indicative).

With the file but without recorded targets (a recording that lacked them), the targets
are the workcell layout of the recorded seed, as in an MCAP replay.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from democollect.export.sidecar import SIDECAR_PATH, SidecarError, read_sidecar
from democollect.geometry import Pose
from democollect.recipes import Recipe, RecipeError, available_recipes, load_recipe, recipe_from_yaml
from democollect.replay.plan import Command, ReplayError, ReplayPlan, pose_from_row
from democollect.tasks import Task

STATE = "observation.state"
ACTION = "action"
ENVIRONMENT = "observation.environment_state"
DEFAULT_MAX_SEED = 10_000
LAYOUT_MATCH_M = 0.003  # an object's recorded start may lie this far (xy) from the layout's


def _info(root: Path) -> dict[str, Any]:
    path = root / "meta" / "info.json"
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise ReplayError(f"{root}: not a LeRobot dataset (no meta/info.json)") from None
    except (OSError, ValueError) as e:
        raise ReplayError(f"{path}: cannot read: {e}") from None


def _read_table(files: list[Path], filters: list | None = None, columns: list[str] | None = None) -> Any:
    import pyarrow.parquet as pq

    try:
        tables = [pq.read_table(f, filters=filters, columns=columns) for f in files]
    except Exception as e:  # noqa: BLE001 - pyarrow's ArrowInvalid / OSError on a damaged file
        raise ReplayError(f"cannot read {', '.join(map(str, files))}: {e}") from None
    import pyarrow as pa

    return pa.concat_tables(tables).to_pandas() if tables else None


def dataset_episodes(dataset_dir: str | Path) -> list[int]:
    """The episode indices of a dataset, sorted."""
    root = Path(dataset_dir)
    _info(root)
    files = sorted((root / "meta" / "episodes").rglob("*.parquet"))
    if not files:
        raise ReplayError(f"{root}: the dataset lists no episodes (meta/episodes/ is empty)")
    df = _read_table(files, columns=["episode_index"])
    return sorted(int(i) for i in df["episode_index"])


def _episode_task(root: Path, index: int) -> str | None:
    files = sorted((root / "meta" / "episodes").rglob("*.parquet"))
    if not files:
        return None
    df = _read_table(files, columns=["episode_index", "tasks"])
    rows = df[df["episode_index"] == index]
    if rows.empty:
        return None
    tasks = rows.iloc[0].get("tasks")
    return str(tasks[0]) if tasks is not None and len(tasks) else None


def _sidecar(root: Path, index: int) -> dict[str, Any]:
    """Episode `index`'s entry of meta/democollect.json ({} if there is no file or no entry)."""
    try:
        data = read_sidecar(root)
    except SidecarError as e:
        raise ReplayError(str(e)) from None
    return {} if data is None else data["episodes"].get(str(index), {})


def _resolve_recipe(recipe: Any, side: dict[str, Any], task: str | None, root: Path) -> Recipe:
    if isinstance(recipe, Recipe):
        return recipe
    try:
        if recipe is not None:
            return load_recipe(recipe)
        if side.get("recipe"):
            return recipe_from_yaml(side["recipe"], source=f"{root / SIDECAR_PATH}")
    except RecipeError as e:
        raise ReplayError(str(e)) from None
    for location in available_recipes():
        try:
            candidate = load_recipe(location.path)
        except RecipeError:
            continue
        if task is not None and candidate.task.strip() == task.strip():
            return candidate
    raise ReplayError(
        f"{root}: no known recipe has the episode's task {task!r}; pass the recipe (recipe=NAME or PATH)"
    )


def _columns(info: dict[str, Any], feature: str) -> list[str]:
    spec = info.get("features", {}).get(feature)
    if spec is None:
        raise ReplayError(f"the dataset has no {feature!r} feature")
    names = spec.get("names") or []
    if isinstance(names, dict):  # some LeRobot versions nest the names: {"axes": [...]}
        names = next(iter(names.values()), [])
    return list(names)


def _index(names: list[str], wanted: list[str], feature: str) -> list[int]:
    missing = [w for w in wanted if w not in names]
    if missing:
        raise ReplayError(f"{feature} lacks {', '.join(missing)} (it has {', '.join(names)})")
    return [names.index(w) for w in wanted]


POSE = ("x", "y", "z", "qx", "qy", "qz", "qw")


def find_layout_seed(recipe: Recipe, starts: dict[str, np.ndarray], max_seed: int) -> int | None:
    """The first seed in 0..max_seed whose sim layout puts every object (xy) where `starts` has it."""
    if not starts:
        return None
    task = Task(recipe)
    keys = list(starts)
    for seed in range(max_seed + 1):
        try:
            layout = task.sample_objects(np.random.default_rng(seed))  # the targets' draws come after
        except ValueError:
            return None
        if all(np.linalg.norm(layout[k].position[:2] - starts[k][:2]) <= LAYOUT_MATCH_M for k in keys):
            return seed
    return None


def _layout_targets(recipe: Recipe, seed: int) -> dict[str, Pose]:
    return Task(recipe).layout(seed).targets  # what the workcell's reset(seed) places


def _nominal_targets(recipe: Recipe) -> dict[str, Pose]:
    try:
        return Task(recipe).nominal_targets()
    except ValueError as e:  # relative_to forms a cycle
        raise ReplayError(f"recipe {recipe.name}: {e}") from None


def _targets(
    rec: Recipe, side: dict[str, Any], starts: dict[str, Pose], max_seed: int | None, notes: list[str]
) -> tuple[dict[str, Pose], str, int]:
    """(targets, targets_source, seed). Targets left out are placed by the workcell's layout of `seed`."""
    seed = side.get("seed")
    recorded = {k: pose_from_row(np.asarray(v, dtype=float)) for k, v in side.get("targets", {}).items()}
    wanted = [t.key for t in rec.targets]
    if not wanted:
        return {}, "none", seed or 0
    if all(k in recorded for k in wanted):
        return recorded, "dataset", seed or 0
    if seed is not None:  # the recorded seed: the layout the station had (sim), as an MCAP replay does
        missing = [k for k in wanted if k not in recorded]
        if recorded:
            notes.append(f"targets not recorded, placed by the layout of seed {seed}: {', '.join(missing)}")
        return recorded, f"layout of seed {seed}", seed
    found = find_layout_seed(rec, {k: p.position for k, p in starts.items()},
                             DEFAULT_MAX_SEED if max_seed is None else int(max_seed))
    if found is not None:
        return _layout_targets(rec, found), f"layout of seed {found} (matched to the start poses)", found
    notes.append("the dataset holds no target poses and no sim layout matches its start poses: "
                 "targets at the recipe's nominal poses, so success is only indicative")
    return _nominal_targets(rec), "recipe nominal", 0


def plan_from_dataset(
    dataset_dir: str | Path, episode: int, *, recipe: Any = None, max_seed: int | None = None
) -> ReplayPlan:
    """Build the replay plan of dataset episode `episode`; ReplayError if it cannot be replayed."""
    root = Path(dataset_dir)
    info = _info(root)
    fps = float(info.get("fps") or 0)
    if not fps > 0:
        raise ReplayError(f"{root}: meta/info.json has no fps")
    files = sorted((root / "data").rglob("*.parquet"))
    if not files:
        raise ReplayError(f"{root}: no data files (data/**/*.parquet)")
    df = _read_table(files, filters=[("episode_index", "=", int(episode))])
    if df is None or df.empty:
        known = dataset_episodes(root)
        raise ReplayError(f"{root}: no episode {episode} (the dataset has {len(known)}: {known[:1]}..{known[-1:]})")
    df = df.sort_values("frame_index")
    side = _sidecar(root, int(episode))
    rec = _resolve_recipe(recipe, side, _episode_task(root, int(episode)), root)

    s_names, a_names = _columns(info, STATE), _columns(info, ACTION)
    s_pose = _index(s_names, [f"ee.{n}" for n in POSE], STATE)
    s_grip = _index(s_names, ["gripper.width"], STATE)[0]
    joint_names = [n for n in s_names if n.startswith("joint_") and n.endswith(".pos")]
    s_joints = _index(s_names, joint_names, STATE)
    a_pose = _index(a_names, [f"ee.{n}" for n in POSE], ACTION)
    a_grip = _index(a_names, ["gripper.width"], ACTION)[0]
    try:
        state = np.stack(df[STATE].to_numpy()).astype(float)
        action = np.stack(df[ACTION].to_numpy()).astype(float)
        env = np.stack(df[ENVIRONMENT].to_numpy()).astype(float) if rec.object_keys else np.zeros((len(df), 0))
        t = df["timestamp"].to_numpy(dtype=float) if "timestamp" in df else np.arange(len(df)) / fps
    except (KeyError, ValueError) as e:
        raise ReplayError(f"{root}: episode {episode}: malformed frames: {e}") from None
    t = t - t[0]

    commands = []
    dropped = 0
    for k in range(len(df)):
        try:
            commands.append(Command(float(t[k]), pose_from_row(action[k, a_pose]), float(action[k, a_grip])))
        except ValueError:
            dropped += 1
    if not commands:
        raise ReplayError(f"{root}: episode {episode} has no usable action")

    starts: dict[str, Pose] = {}
    finals: dict[str, Pose] = {}
    if rec.object_keys:
        e_names = _columns(info, ENVIRONMENT)
        for key in rec.object_keys:
            cols = _index(e_names, [f"{key}.{n}" for n in POSE], ENVIRONMENT)
            vis_col = f"{key}.visible"
            visible = env[:, e_names.index(vis_col)] > 0.5 if vis_col in e_names else np.ones(len(df), dtype=bool)
            seen = np.flatnonzero(visible)
            if seen.size:
                starts[key] = pose_from_row(env[seen[0], cols])
                finals[key] = pose_from_row(env[seen[-1], cols])

    notes: list[str] = []
    # Objects never visible in the frames: their first recorded pose, if the recording saw them.
    recorded_starts = side.get("objects", {})
    late = [k for k in rec.object_keys if k not in starts and k in recorded_starts]
    for key in late:
        starts[key] = pose_from_row(np.asarray(recorded_starts[key], dtype=float))
    if late:
        notes.append(f"never visible in the dataset's frames, started at their first recorded pose: {', '.join(late)}")
    targets, targets_source, seed = _targets(rec, side, starts, max_seed, notes)
    unseen = [k for k in rec.object_keys if k not in starts]
    if unseen:
        notes.append(f"never seen in the episode, placed by the layout of seed {seed}: {', '.join(unseen)}")

    joints = state[0, s_joints] if len(s_joints) == rec.robot.n_joints else None  # the recipe's backend's joints
    return ReplayPlan(
        recipe=rec,
        source=f"{root} episode {episode}",
        seed=seed,
        objects=starts,
        targets=targets,
        start_joints=joints,
        start_joint_velocities=None,
        start_gripper_width=float(state[0, s_grip]),
        commands=commands,
        ref_t=t,
        ref_ee=state[:, s_pose[:3]],
        ref_gripper=state[:, s_grip],
        final_objects=finals,
        duration_s=float(t[-1]),
        timing="frames",
        label=side.get("label"),
        targets_source=targets_source,
        dropped={ACTION: dropped} if dropped else {},
        notes=notes,
    )
