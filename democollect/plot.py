"""One figure of a recorded episode, for a person who would rather look than read.

Three panels over the episode's time: the end-effector position (x, y, z) against the
goal the operator asked for (and the command the safety layer let through), the
gripper width against its goal, and the height of each object (targets dotted). Wall
hits (goals the walls refused or clamped) are red ticks on every panel; link gaps (the
link reported lost, or no headset goal for longer than the recipe's `link_timeout`) are
shaded orange, pauses grey. `episode_series` gives the data the figure shows.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from democollect.episodes.channels import (
    EPISODE_EVENT,
    HEADSET_GOAL,
    LINK_EVENT,
    OBJECT_STATES,
    ROBOT_COMMAND,
    ROBOT_STATE,
    SAFETY_DECISION,
    object_state_entries,
)
from democollect.episodes.reader import Episode, NotRecordingError, UnfinishedRecordingError, read_episode
from democollect.errors import DemocollectError
from democollect.recipes import RecipeError, recipe_from_yaml

WALL_OUTCOMES = frozenset({"rejected_wall", "clamped"})
LOST_EVENTS = frozenset({"lost"})
BACK_EVENTS = frozenset({"resumed", "live", "connected", "session_changed"})
DEFAULT_LINK_TIMEOUT_S = 0.25
AXES = ("x", "y", "z")
AXIS_COLORS = ("tab:red", "tab:green", "tab:blue")
LEGEND = {"loc": "upper left", "bbox_to_anchor": (1.005, 1.0), "fontsize": 8, "frameon": False}  # outside, right


class PlotError(DemocollectError, ValueError):
    """The episode cannot be plotted (unreadable file, nothing recorded to show)."""


@dataclass
class Series:
    """Times (s from the episode start) and values (n, d) of one stream."""

    t: np.ndarray
    v: np.ndarray

    @classmethod
    def empty(cls, d: int) -> "Series":
        return cls(np.zeros(0), np.zeros((0, d)))

    def __len__(self) -> int:
        return int(self.t.size)


@dataclass
class EpisodeSeries:
    """What the figure shows, as arrays."""

    title: str
    duration_s: float
    ee: Series  # (n, 3) measured end-effector position
    gripper: Series  # (n, 1) measured gripper width
    goal: Series  # (n, 3) headset goal position
    goal_gripper: Series  # (n, 1)
    command: Series  # (n, 3) command sent to the arm
    command_gripper: Series  # (n, 1)
    objects: dict[str, Series] = field(default_factory=dict)  # key -> (n, 1) height, NaN where not seen
    targets: dict[str, float] = field(default_factory=dict)  # key -> height
    wall_hits: list[float] = field(default_factory=list)  # times
    link_gaps: list[tuple[float, float]] = field(default_factory=list)  # (from, to)
    pauses: list[tuple[float, float]] = field(default_factory=list)
    colors: dict[str, tuple[float, float, float]] = field(default_factory=dict)  # key -> the recipe's RGB


def _series(rows: list[tuple[float, list[float]]], d: int) -> Series:
    good = [(t, v) for t, v in rows if len(v) == d and all(np.isfinite(v))]
    if not good:
        return Series.empty(d)
    return Series(np.array([t for t, _ in good]), np.array([v for _, v in good], dtype=float))


def _pos(pose: object) -> list[float]:
    try:
        return [float(x) for x in pose["position"]]  # type: ignore[index]
    except (KeyError, TypeError, ValueError):
        return []


def _num(x: object) -> list[float]:
    try:
        return [float(x)]  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return []


def _merge(spans: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[tuple[float, float]] = []
    for a, b in sorted(spans):
        if out and a <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


def _spans(events: list[tuple[float, str]], start: frozenset, stop: frozenset, end: float) -> list[tuple[float, float]]:
    spans, opened = [], None
    for t, name in events:
        if name in start and opened is None:
            opened = t
        elif name in stop and opened is not None:
            spans.append((opened, t))
            opened = None
    if opened is not None:
        spans.append((opened, end))
    return spans


def episode_series(episode: Episode) -> EpisodeSeries:
    """The figure's data from a read episode (malformed messages are left out)."""
    t0 = episode.start_time_ns or episode.first_log_time_ns or 0

    def rel(t_ns: int) -> float:
        return (t_ns - t0) / 1e9

    recipe = None
    if episode.metadata.get("recipe"):
        try:
            recipe = recipe_from_yaml(episode.metadata["recipe"])
        except RecipeError:
            recipe = None
    timeout = recipe.safety.link_timeout if recipe is not None else DEFAULT_LINK_TIMEOUT_S
    target_keys = {t.key for t in recipe.targets} if recipe is not None else set()

    states = episode.topic(ROBOT_STATE)
    ee = _series([(rel(t), _pos(m.get("ee_pose")) if isinstance(m, dict) else []) for t, m in states], 3)
    gripper = _series([(rel(t), _num(m.get("gripper_width")) if isinstance(m, dict) else []) for t, m in states], 1)
    goals = episode.topic(HEADSET_GOAL)
    goal = _series([(rel(t), _pos(m.get("goal_pose")) if isinstance(m, dict) else []) for t, m in goals], 3)
    goal_gripper = _series([(rel(t), _num(m.get("gripper_width")) if isinstance(m, dict) else []) for t, m in goals], 1)
    cmds = episode.topic(ROBOT_COMMAND)
    command = _series([(rel(t), _pos(m.get("pose")) if isinstance(m, dict) else []) for t, m in cmds], 3)
    command_gripper = _series([(rel(t), _num(m.get("gripper_width")) if isinstance(m, dict) else []) for t, m in cmds], 1)

    heights: dict[str, list[tuple[float, list[float]]]] = {}
    targets: dict[str, float] = {}
    for t, m in episode.topic(OBJECT_STATES):
        try:
            entries = object_state_entries(m)
        except (KeyError, TypeError, ValueError):
            continue
        seen = {}
        for e in entries:
            if not isinstance(e, dict) or not isinstance(e.get("key"), str):
                continue
            p = _pos(e.get("pose"))
            if len(p) == 3 and e.get("visible", True):
                seen[e["key"]] = p[2]
        for key, z in seen.items():
            if key in target_keys:
                targets.setdefault(key, z)
            else:
                heights.setdefault(key, [])
        for key in heights:
            heights[key].append((rel(t), [seen.get(key, np.nan)]))
    objects = {
        k: Series(np.array([t for t, _ in rows]), np.array([v for _, v in rows], dtype=float)) for k, rows in heights.items()
    }

    end = episode.duration_s
    for s in (ee, goal, command):
        if len(s):
            end = max(end, float(s.t[-1]))

    wall_hits = []
    for t, m in episode.topic(SAFETY_DECISION):
        if isinstance(m, dict) and (m.get("outcome") in WALL_OUTCOMES or m.get("violated_walls")):
            if m.get("outcome") != "reset":
                wall_hits.append(rel(t))
    link_events = [(rel(t), str(m.get("event"))) for t, m in episode.topic(LINK_EVENT) if isinstance(m, dict)]
    gaps = _spans(link_events, LOST_EVENTS, BACK_EVENTS, end)
    if len(goal) > 1:
        dt = np.diff(goal.t)
        gaps += [(float(goal.t[i]), float(goal.t[i + 1])) for i in np.flatnonzero(dt > timeout)]
    ep_events = [(rel(t), str(m.get("event"))) for t, m in episode.topic(EPISODE_EVENT) if isinstance(m, dict)]
    pauses = _spans(ep_events, frozenset({"pause"}), frozenset({"resume", "stop"}), end)

    label = episode.label or "unlabelled"
    task = episode.task or (recipe.name if recipe is not None else "?")
    title = f"{episode.path.name} — {task}, {label}, {end:.1f} s"
    return EpisodeSeries(
        title=title, duration_s=end, ee=ee, gripper=gripper, goal=goal, goal_gripper=goal_gripper,
        command=command, command_gripper=command_gripper, objects=objects, targets=targets,
        wall_hits=wall_hits, link_gaps=_merge(gaps), pauses=_merge(pauses), colors=_recipe_colors(recipe),
    )


def _recipe_colors(recipe) -> dict[str, tuple[float, float, float]]:  # noqa: ANN001 - a Recipe or None
    """Each object's and target's own colour, as the sim and the headset draw it (alpha left out)."""
    if recipe is None:
        return {}
    return {spec.key: tuple(float(c) for c in spec.color[:3]) for spec in [*recipe.objects, *recipe.targets]}


def _marks(ax, s: EpisodeSeries) -> None:
    for a, b in s.link_gaps:
        ax.axvspan(a, max(b, a + 0.02), color="tab:orange", alpha=0.3, lw=0)
    for a, b in s.pauses:
        ax.axvspan(a, b, color="0.6", alpha=0.25, lw=0)
    if s.wall_hits:
        # ticks along the top edge: a run of refused goals reads as a red bar, the curves stay visible
        ax.vlines(s.wall_hits, 0.9, 1.0, transform=ax.get_xaxis_transform(), colors="red", lw=1.0)


def render_figure(s: EpisodeSeries):
    """A matplotlib Figure (Agg, no pyplot state) of the series."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    fig = Figure(figsize=(12, 8.5), dpi=100, layout="constrained")
    FigureCanvasAgg(fig)
    ax_ee, ax_grip, ax_obj = fig.subplots(3, 1, sharex=True, height_ratios=[2.2, 1, 1.4])
    fig.suptitle(s.title)

    for i, (name, color) in enumerate(zip(AXES, AXIS_COLORS)):
        if len(s.ee):
            ax_ee.plot(s.ee.t, s.ee.v[:, i], color=color, lw=1.6)
        if len(s.goal):
            ax_ee.plot(s.goal.t, s.goal.v[:, i], color=color, lw=1.0, ls="--")
        if len(s.command):
            ax_ee.step(s.command.t, s.command.v[:, i], where="post", color=color, lw=0.7, ls=":")
    ax_ee.set_ylabel("end effector (m)")
    handles = [Line2D([], [], color=c, lw=1.6, label=n) for n, c in zip(AXES, AXIS_COLORS)]
    handles += [Line2D([], [], color="k", lw=1.6, label="measured"), Line2D([], [], color="k", lw=1.0, ls="--", label="goal"),
                Line2D([], [], color="k", lw=0.7, ls=":", label="command")]
    handles += [Line2D([], [], color="red", lw=0.8, label=f"wall hit ({len(s.wall_hits)})"),
                Patch(color="tab:orange", alpha=0.3, label=f"link gap ({len(s.link_gaps)})")]
    if s.pauses:
        handles.append(Patch(color="0.6", alpha=0.25, label="paused"))
    ax_ee.legend(handles=handles, **LEGEND)

    if len(s.gripper):
        ax_grip.plot(s.gripper.t, s.gripper.v[:, 0] * 1000, color="k", lw=1.6, label="measured")
    if len(s.goal_gripper):
        ax_grip.plot(s.goal_gripper.t, s.goal_gripper.v[:, 0] * 1000, color="tab:purple", lw=1.0, ls="--", label="goal")
    if len(s.command_gripper):
        ax_grip.step(s.command_gripper.t, s.command_gripper.v[:, 0] * 1000, where="post", color="tab:purple", lw=0.7,
                     ls=":", label="command")
    ax_grip.set_ylabel("gripper width (mm)")
    ax_grip.legend(**LEGEND)

    cycle = [f"C{i}" for i in range(10)]  # for a key the recipe has no colour for

    def color(i: int, key: str):
        return s.colors.get(key, cycle[i % 10])

    for i, (key, series) in enumerate(s.objects.items()):
        ax_obj.plot(series.t, series.v[:, 0] * 1000, color=color(i, key), lw=1.4, label=key)
    for i, (key, z) in enumerate(s.targets.items()):
        ax_obj.axhline(z * 1000, color=color(len(s.objects) + i, key), lw=0.8, ls=":", label=f"{key} (target)")
    ax_obj.set_ylabel("object height (mm)")
    ax_obj.set_xlabel("time since the episode start (s)")
    if s.objects or s.targets:
        ax_obj.legend(**LEGEND)
    for ax in (ax_ee, ax_grip, ax_obj):
        _marks(ax, s)
        ax.grid(True, alpha=0.3)
    ax_obj.set_xlim(0.0, max(s.duration_s, 1e-3))
    return fig


def plot_episode(mcap_path: str | Path, out_png: str | Path) -> None:
    """Write the episode's figure as a PNG; PlotError if the file cannot be read or holds no robot data."""
    path = Path(mcap_path)
    try:
        episode = read_episode(path)
    except (UnfinishedRecordingError, NotRecordingError) as e:
        raise PlotError(str(e)) from None
    except OSError as e:
        raise PlotError(f"{path}: cannot read: {e}") from None
    series = episode_series(episode)
    if not len(series.ee) and not len(series.goal) and not len(series.command):
        raise PlotError(f"{path}: no robot state, goal or command recorded: nothing to plot")
    out = Path(out_png)
    out.parent.mkdir(parents=True, exist_ok=True)
    render_figure(series).savefig(out, format="png")
