"""The replay video's frames: the whole arm in view, the targets translucent, the overlay."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from democollect.recipes import load_recipe
from democollect.replay.video_frames import REPLAY_CAMERA, ReplayFrames, draw_overlay, project, target_alpha

pytest.importorskip("pybullet")

# arm configurations: home, reaching far down, stretched nearly straight up, turned to the side
POSES = [None, [0.0, 0.6, 0.0, -1.6, 0.0, 2.2, 0.785], [0.0, 0.0, 0.0, -0.1, 0.0, 1.6, 0.785],
         [1.2, 0.3, 0.0, -1.8, 0.0, 2.1, 0.785]]


@pytest.fixture(scope="module")
def cell():
    from democollect.sim.workcell import Workcell

    c = Workcell(load_recipe("stack_blocks"), seed=0)
    yield c
    c.close()


def _arm_corners(cell) -> np.ndarray:
    c, body = cell.client, cell.robot.body
    pts = []
    for link in range(-1, c.getNumJoints(body)):
        lo, hi = c.getAABB(body, link)
        pts += list(itertools.product(*zip(lo, hi)))
    return np.array(pts)


def test_the_replay_camera_frames_the_whole_arm_and_workspace(cell) -> None:
    box = cell.recipe.workspace.box
    points = [np.array(list(itertools.product(*zip(box.min, box.max))))]
    for q in POSES:
        if q is None:
            cell.reset(0)
        else:
            cell.robot.arm.set_joint_state(q)
        points.append(_arm_corners(cell))
    uv, depth = project(REPLAY_CAMERA, np.vstack(points))
    assert (depth > 0).all()
    assert uv[:, 0].min() >= 0 and uv[:, 0].max() <= REPLAY_CAMERA.width
    assert uv[:, 1].min() >= 0 and uv[:, 1].max() <= REPLAY_CAMERA.height  # the top of the arm too
    cell.reset(0)


def test_targets_are_drawn_translucent(cell) -> None:
    cell.reset(0)
    recipe = cell.recipe
    alpha = target_alpha(recipe)
    assert alpha == pytest.approx(0.3)  # the recipe's target colours
    frames = ReplayFrames(recipe, REPLAY_CAMERA)
    image = frames.frame(cell, 0.0)
    plain = cell.render(REPLAY_CAMERA)
    opaque = cell.render(REPLAY_CAMERA, show_targets=True)
    changed = (plain != opaque).any(axis=2)
    assert changed.sum() > 50  # the targets are in view
    # where a target is, the frame lies between the scene without it and the target drawn opaque
    mix = plain[changed].astype(float) * (1 - alpha) + opaque[changed].astype(float) * alpha
    assert np.abs(image[changed].astype(float) - mix).max() <= 1.0
    assert (image[~changed] == plain[~changed]).all()


def test_overlay_says_time_episode_and_label(cell) -> None:
    image = np.full((360, 480, 3), 200, dtype=np.uint8)
    out = draw_overlay(image, ["t   1.00 s", "episode_0001", "label success"])
    band = out[:50, :100]
    assert (out[:4, :4] < 100).all() and (band > 230).any()  # a dark band with white text
    assert (out[200:, 200:] == 200).all()  # the rest untouched
    seen = []
    frames = ReplayFrames(cell.recipe, REPLAY_CAMERA, episode="episode_0001", label="success", overlay=True,
                          n_frames=2, progress=lambda done, total: seen.append((done, total)))
    frames.frame(cell, 0.0)
    frames.frame(cell, 0.5)
    assert seen == [(1, 2), (2, 2)]
