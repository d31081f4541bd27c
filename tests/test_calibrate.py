"""Extrinsic calibration from a tag board rendered in the sim: the camera's pose comes back."""

from __future__ import annotations

import numpy as np
import pytest

from democollect.geometry import Pose
from democollect.recipes import CameraSpec
from democollect.sim import tag_blocks
from democollect.sim.bullet import BulletClient
from democollect.sim.camera import intrinsics, render
from democollect.vision.calibrate import CalibrationError, TagBoard, board_pose
from democollect.vision.camera_model import camera_pose
from democollect.vision.tag_map import FaceTag
from democollect.vision.tags import TagDetector

BOARD = TagBoard(cols=3, rows=2, tag_size=0.045, pitch=0.07, first_id=10)
BOARD_IN_WORLD = Pose([0.4, 0.1, 0.0])  # flat on the table, x and y along the world's


def _render_board(eye, look_at):
    c = BulletClient()
    face = BOARD.tag_size / 0.75
    for i in range(BOARD.cols * BOARD.rows):
        tag_id = BOARD.first_id + i
        centre = BOARD_IN_WORLD.transform_points(BOARD.tag_centre(tag_id)[None])[0] - [0, 0, 0.0005]
        size = [face, face, 0.001]
        tags = [FaceTag("+z", tag_id, BOARD.tag_size)]
        vis = tag_blocks.tagged_visual(c, tags, size, [1, 1, 1, 1])
        body = c.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=-1, baseVisualShapeIndex=vis,
                                 basePosition=centre.tolist())
        tag_blocks.add_tag_texture(c, body, tags, size, [1, 1, 1, 1])
    spec = CameraSpec(name="cal", width=640, height=480, fov_deg=60, position=eye, look_at=look_at)
    image = render(c, spec)
    c.disconnect()
    return spec, image


@pytest.mark.parametrize("eye", [[0.9, 0.05, 0.5], [0.5, -0.4, 0.45]])
def test_camera_pose_from_a_rendered_board(eye):
    spec, image = _render_board(eye, [0.47, 0.07, 0.0])
    dets = TagDetector().detect(image)
    assert len(dets) == 6
    result = board_pose(dets, BOARD, intrinsics(spec))
    camera_in_world = BOARD_IN_WORLD.compose(result.camera_in_board)
    truth = camera_pose(spec)
    assert camera_in_world.distance(truth) < 0.005
    assert np.degrees(camera_in_world.angle_to(truth)) < 0.5
    assert result.tags_used == 6 and result.rms_px < 1.0


def test_too_few_board_tags_is_an_error():
    spec, image = _render_board([0.9, 0.05, 0.5], [0.47, 0.07, 0.0])
    dets = TagDetector().detect(image)[:1]
    with pytest.raises(CalibrationError, match="saw 1 tag"):
        board_pose(dets, BOARD, intrinsics(spec))
    other = TagBoard(cols=2, rows=2, tag_size=0.045, pitch=0.07, first_id=100)
    with pytest.raises(CalibrationError, match="saw 0 tag"):
        board_pose(TagDetector().detect(image), other, intrinsics(spec))


def test_calibrate_command(tmp_path):
    import json

    import cv2
    from click.testing import CliRunner

    from democollect.cli import main

    spec, image = _render_board([0.9, 0.05, 0.5], [0.47, 0.07, 0.0])
    path = tmp_path / "board.png"
    cv2.imwrite(str(path), cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
    k = intrinsics(spec)
    result = CliRunner().invoke(main, ["calibrate", str(path), "--fx", str(k[0, 0]), "--cx", str(k[0, 2]),
                                       "--cy", str(k[1, 2]), "--cols", "3", "--rows", "2", "--tag-size", "0.045",
                                       "--pitch", "0.07", "--first-id", "10", "--json"])
    assert result.exit_code == 0, result.output
    pose = Pose.from_list(json.loads(result.output)["camera_in_board"])
    assert BOARD_IN_WORLD.compose(pose).distance(camera_pose(spec)) < 0.005
    bad = CliRunner().invoke(main, ["calibrate", str(path), "--fx", "500", "--cx", "320", "--cy", "240",
                                    "--cols", "2", "--rows", "2", "--tag-size", "0.04", "--pitch", "0.06",
                                    "--first-id", "200"])
    assert bad.exit_code == 1 and "saw 0 tag" in bad.output
