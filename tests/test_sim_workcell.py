"""The sim workcell: scene, seeded layouts, targets, success, cameras, the ground-truth tracker."""

import math

import numpy as np
import pytest

from democollect.geometry import Pose
from democollect.recipes import CameraSpec, load_recipe
from democollect.sim.camera import camera_pose, intrinsics
from democollect.sim.workcell import Workcell
from democollect.sim.tracker import SimObjectTracker
from democollect.tasks import Task


@pytest.fixture(scope="module")
def recipe():
    return load_recipe("stack_blocks")


@pytest.fixture(scope="module")
def workcell(recipe):
    wc = Workcell(recipe, seed=0)
    yield wc
    wc.close()


def run(cell, seconds):
    for _ in range(int(round(seconds * 90))):
        cell.robot.advance(1.0 / 90.0)


def yaw(q):
    return 2.0 * math.atan2(q[2], q[3])


def test_objects_start_on_the_table_inside_their_randomisation(workcell, recipe):
    workcell.reset(3)
    poses = workcell.object_poses()
    assert list(poses) == recipe.object_keys
    for spec in recipe.objects:
        p = poses[spec.key]
        nominal = np.asarray(spec.pose.position)
        assert np.all(np.abs(p.position[:2] - nominal[:2]) <= np.asarray(spec.randomize.position[:2]) + 1e-3)
        assert p.position[2] == pytest.approx(spec.size[2] / 2, abs=2e-3)  # resting on the table top (z = 0)
        assert abs(math.degrees(yaw(p.orientation))) <= spec.randomize.yaw_deg + 0.5


def test_relative_target_sits_on_its_parent(workcell):
    workcell.reset(4)
    t = workcell.target_poses()
    np.testing.assert_allclose(t["target_2"].position, t["target_1"].position + [0.0, 0.0, 0.04], atol=1e-9)


def test_same_seed_same_layout_other_seed_other_layout(workcell):
    workcell.reset(11)
    a = {**workcell.object_poses(), **workcell.target_poses()}
    workcell.reset(12)
    b = workcell.object_poses()
    workcell.reset(11)
    c = {**workcell.object_poses(), **workcell.target_poses()}
    for key in a:
        assert a[key].to_list() == c[key].to_list()
    assert a["block_1"].distance(b["block_1"]) > 1e-4


def test_layouts_never_overlap(recipe):
    task = Task(recipe)
    for seed in range(200):
        layout = task.layout(seed)
        objects, targets = layout.objects, layout.targets
        d = np.linalg.norm(objects["block_1"].position[:2] - objects["block_2"].position[:2])
        assert d >= 0.04 * math.sqrt(2)
        assert recipe.workspace.contains(targets["target_1"].position)


def test_reset_places_the_tasks_layout_of_the_seed(workcell):
    workcell.reset(6)
    layout = workcell.task.layout(6)
    assert {k: p.to_list() for k, p in workcell.target_poses().items()} == {k: p.to_list() for k, p in layout.targets.items()}
    for key, pose in workcell.object_poses().items():  # after settling: on the table where they were put
        assert np.linalg.norm(pose.position[:2] - layout.objects[key].position[:2]) < 1e-3


def test_a_cycle_of_relative_targets_is_a_clear_error(recipe):
    data = recipe.model_dump(exclude={"source"})
    data["targets"][0]["relative_to"] = "target_2"
    from democollect.recipes import parse_recipe

    looped = parse_recipe(data)
    with pytest.raises(ValueError, match="cycle"):
        Task(looped).layout(0)


def test_blocks_on_their_targets_is_success_and_stays_so(workcell):
    workcell.reset(5)
    assert not workcell.is_success()
    t = workcell.target_poses()
    workcell.set_object_pose("block_1", t["target_1"])
    workcell.set_object_pose("block_2", Pose(t["target_2"].position + [0, 0, 0.001]))
    run(workcell, 1.0)  # physics: the stack stands
    assert workcell.is_success()
    assert all(line.startswith("ok:") for line in workcell.success_details())
    with pytest.raises(KeyError):
        workcell.set_object_pose("no_such_block", Pose())


def test_a_dropped_block_falls_and_the_tracker_reports_its_velocity(workcell):
    workcell.reset(6)
    tracker = SimObjectTracker(workcell)
    states = tracker.update(0.0)
    assert [s.key for s in states] == ["block_1", "block_2"]
    assert all(np.linalg.norm(s.velocity) < 1e-3 for s in states)
    workcell.set_object_pose("block_2", Pose([0.6, -0.1, 0.5]))
    run(workcell, 0.2)
    falling = {s.key: s for s in tracker.update(0.2)}["block_2"]
    assert falling.velocity[2] < -1.0  # about g * 0.2 s
    assert falling.pose.position[2] < 0.5
    with_targets = SimObjectTracker(workcell, include_targets=True).update(0.2)
    assert [s.key for s in with_targets] == ["block_1", "block_2", "target_1", "target_2"]


def test_render_gives_an_rgb_image_of_the_scene(workcell, recipe):
    workcell.reset(0)
    cam = recipe.cameras[0]
    img = workcell.render(cam)
    assert img.shape == (cam.height, cam.width, 3)
    assert img.dtype == np.uint8
    assert img.std() > 10  # not a blank frame
    # the red block is in view: some strongly red pixels (its shaded sides: the top carries its tag)
    red = (img[:, :, 0] > 110) & (img[:, :, 1] < 60) & (img[:, :, 2] < 60)
    assert red.sum() > 20
    # targets are for the headset: a camera sees them only when asked
    shown = workcell.render(cam, show_targets=True)
    assert np.abs(shown.astype(int) - img.astype(int)).sum() > 0
    assert workcell.render(cam).tolist() == img.tolist()  # and hiding them changed nothing


def test_camera_model_projects_the_look_at_point_to_the_centre():
    cam = CameraSpec(name="c", width=320, height=240, fov_deg=60, position=[1.2, 0.3, 0.6], look_at=[0.5, 0.0, 0.0])
    k = intrinsics(cam)
    assert k[1, 1] == pytest.approx(120 / math.tan(math.radians(30)))
    local = camera_pose(cam).inverse().transform_points(np.array([[0.5, 0.0, 0.0]]))[0]
    assert local[0] == pytest.approx(0.0, abs=1e-9) and local[1] == pytest.approx(0.0, abs=1e-9) and local[2] > 0
    uvw = k @ local
    assert uvw[:2] / uvw[2] == pytest.approx([160.0, 120.0])
    # a point above the look-at point appears above the centre (smaller v)
    up = camera_pose(cam).inverse().transform_points(np.array([[0.5, 0.0, 0.1]]))[0]
    assert (k @ up)[1] / up[2] < 120.0


def test_the_sim_prints_nothing_to_stdout(recipe, capfd):
    capfd.readouterr()
    wc = Workcell(recipe, seed=1)
    wc.close()
    wc.close()  # twice is fine
    assert capfd.readouterr().out == ""


def test_bench_sim_reports_its_figures():
    from democollect.bench.sim_bench import bench_sim

    result = bench_sim("pick_place", seconds=0.5)
    assert result["steps"] >= 3  # at least one tick at the headset rate
    assert result["steps_per_s"] > 0
    assert result["realtime_factor"] == pytest.approx(result["steps_per_s"] / 240.0, rel=1e-2)
    assert {"loop_realtime_factor", "wall_realtime_factor", "ik_hz"} <= set(result)
    with pytest.raises(ValueError):
        bench_sim("pick_place", seconds=0)
