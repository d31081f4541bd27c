"""The episode plot: from a real sim recording, and from a hand-written one with known wall hits and link gaps."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from democollect import streams
from democollect.episodes import channels as ch
from democollect.link.messages import pose_to_dict
from democollect.episodes.reader import read_episode
from democollect.episodes.recorder import Recorder
from democollect.geometry import Pose
from democollect.plot import PlotError, episode_series, plot_episode, render_figure
from democollect.recipes import load_recipe

T0 = 1_700_000_000_000_000_000
S = 1_000_000_000


def _png(path: Path) -> np.ndarray:
    from PIL import Image

    with Image.open(path) as im:
        assert im.format == "PNG"
        return np.asarray(im.convert("RGB"))


def _looks_drawn(img: np.ndarray) -> None:
    """Not blank: a white page with a good deal of ink in several colours."""
    assert img.shape[0] >= 600 and img.shape[1] >= 800
    ink = (img < 200).any(axis=2)
    assert 0.02 < ink.mean() < 0.6
    colours = {tuple(int(c) // 32 for c in px) for px in img[ink][::50]}
    assert len(colours) >= 6


@pytest.fixture(scope="module")
def sim_episode(tmp_path_factory) -> Path:
    pytest.importorskip("pybullet")
    from tests.sim_episodes import record_sim_episode

    path = tmp_path_factory.mktemp("plot") / "ep.mcap"
    record_sim_episode(path, load_recipe("stack_blocks"), seed=1, time_limit_s=5.0)
    return path


def test_plot_of_a_sim_episode(sim_episode, tmp_path):
    out = tmp_path / "figs" / "ep.png"
    plot_episode(sim_episode, out)
    assert out.stat().st_size > 30_000
    _looks_drawn(_png(out))
    s = episode_series(read_episode(sim_episode))
    assert len(s.ee) > 300 and len(s.goal) > 300 and len(s.command) > 100  # ~5 s at 90 Hz
    assert set(s.objects) == {"block_1", "block_2"} and set(s.targets) == {"target_1", "target_2"}
    assert 4.5 < s.duration_s < 5.5
    # the operator has reached down toward the first block within 5 s
    assert s.ee.v[-1, 2] < s.ee.v[0, 2] - 0.1


def _handmade(path: Path) -> None:
    """2 s at 50 Hz: a wall hit at 0.5 s, a clamp at 0.6 s, the link lost 1.0-1.3 s (no goals), a pause."""
    recipe = load_recipe("stack_blocks")
    rec = Recorder(path, {"recipe": recipe.to_yaml(), "task": recipe.name, "start_time_ns": str(T0)}, fsync_interval_s=None)
    for i in range(101):
        t = i / 50
        t_ns = T0 + int(t * S)
        pose = Pose([0.5 + 0.05 * t, 0.0, 0.3 - 0.05 * t], [1.0, 0.0, 0.0, 0.0])
        q = np.zeros(7)
        rec.log(ch.ROBOT_STATE, streams.robot_state(pose, 0.08 - 0.02 * t, q, q), t_ns)
        rec.log(ch.ROBOT_COMMAND, streams.robot_command(i, pose, 0.08, "engaged"), t_ns)
        rec.log(ch.OBJECT_STATES, {"objects": [
            {"key": "block_1", "pose": pose_to_dict(Pose([0.5, 0.1, 0.02 + 0.01 * t])), "velocity": [0, 0, 0],
             "angular_velocity": [0, 0, 0], "visible": True},
            {"key": "target_1", "pose": pose_to_dict(Pose([0.68, 0.0, 0.02])), "velocity": [0, 0, 0],
             "angular_velocity": [0, 0, 0], "visible": True},
        ]}, t_ns)
        if not 1.0 < t < 1.3:
            rec.log(ch.HEADSET_GOAL, {"goal_pose": pose_to_dict(pose), "gripper_width": 0.08, "seq": i}, t_ns)
        for t_hit, outcome, walls in ((0.5, "rejected_wall", [0]), (0.6, "clamped", [])):
            if i == round(t_hit * 50):
                rec.log(ch.SAFETY_DECISION, {"outcome": outcome, "violated_walls": walls}, t_ns)
    rec.log(ch.LINK_EVENT, streams.link_event("lost", "127.0.0.1:9", "silent"), T0 + int(1.05 * S))
    rec.log(ch.LINK_EVENT, streams.link_event("resumed", "127.0.0.1:9", ""), T0 + int(1.3 * S))
    rec.log(ch.EPISODE_EVENT, streams.episode_event("pause", 1), T0 + int(1.6 * S))
    rec.log(ch.EPISODE_EVENT, streams.episode_event("resume", 1), T0 + int(1.8 * S))
    assert rec.close({"stop_time_ns": str(T0 + 2 * S), "label": "failure"}).complete


def test_wall_hits_link_gaps_and_pauses_are_found(tmp_path):
    path = tmp_path / "hand.mcap"
    _handmade(path)
    s = episode_series(read_episode(path))
    assert s.wall_hits == pytest.approx([0.5, 0.6])
    assert len(s.link_gaps) == 1
    a, b = s.link_gaps[0]
    assert a == pytest.approx(1.0) and b == pytest.approx(1.3)  # goal gap and lost..resumed, merged
    assert s.pauses == [pytest.approx((1.6, 1.8))]
    assert s.objects["block_1"].v[-1, 0] == pytest.approx(0.04)
    assert s.targets == {"target_1": pytest.approx(0.02)}
    assert "failure" in s.title
    out = tmp_path / "hand.png"
    plot_episode(path, out)
    _looks_drawn(_png(out))


def test_unreadable_files_are_plot_errors(tmp_path):
    path = tmp_path / "hand.mcap"
    _handmade(path)
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(path.read_bytes()[:2000])
    with pytest.raises(PlotError, match="recover"):
        plot_episode(cut, tmp_path / "x.png")
    empty = tmp_path / "empty.mcap"
    Recorder(empty, {"task": "x"}, fsync_interval_s=None).close()
    with pytest.raises(PlotError, match="nothing to plot"):
        plot_episode(empty, tmp_path / "y.png")
    assert not (tmp_path / "x.png").exists() and not (tmp_path / "y.png").exists()


def test_objects_are_drawn_in_their_recipe_colours(sim_episode):
    recipe = load_recipe("stack_blocks")
    s = episode_series(read_episode(sim_episode))
    for spec in [*recipe.objects, *recipe.targets]:
        assert s.colors[spec.key] == pytest.approx(tuple(spec.color[:3]))
    fig = render_figure(s)
    ax_obj = fig.axes[2]
    drawn = {line.get_label(): line.get_color() for line in ax_obj.get_lines()}
    from matplotlib.colors import to_rgb

    assert to_rgb(drawn["block_1"]) == pytest.approx((0.85, 0.1, 0.1))  # the red block in red
    assert to_rgb(drawn["block_2"]) == pytest.approx((0.1, 0.2, 0.85))  # the blue one in blue
