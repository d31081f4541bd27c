"""Exact replay of sim recordings: the sim's snapshot, the physics step of every command and
state, and a replay that runs the recorded physics again bit for bit.

(a) A workcell snapshotted mid-episode (a block in the hand) and a fresh workcell restored
    from that snapshot follow the same commands along the same trajectory, to the bit.
(b) An episode recorded through the real station (loopback UDP, the simulated headset)
    replays with no end-effector or object error at all; so does its recovered copy.
"""

from __future__ import annotations

import base64
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pybullet")

from democollect import streams  # noqa: E402
from democollect.episodes import channels as ch  # noqa: E402
from democollect.episodes.inspect import inspect_file  # noqa: E402
from democollect.episodes.reader import read_episode  # noqa: E402
from democollect.episodes.recover import recover  # noqa: E402
from democollect.geometry import Pose  # noqa: E402
from democollect.operators.base import OperatorObservation  # noqa: E402
from democollect.operators.scripted import ScriptedOperator  # noqa: E402
from democollect.recipes import load_recipe  # noqa: E402
from democollect.replay import replay_mcap  # noqa: E402
from democollect.robots.sim_panda import SNAPSHOT_FORMAT  # noqa: E402
from democollect.sim.workcell import Workcell  # noqa: E402

SEED = 0
COMMAND_EVERY = 3  # physics steps between commands (80 Hz at 240 Hz physics)
EXACT_MM = 0.01


@pytest.fixture(scope="module")
def recipe():
    return load_recipe("stack_blocks")


@pytest.fixture(scope="module")
def commands(recipe) -> dict[int, tuple]:
    """The scripted operator's commands of one stack_blocks run: physics step -> (pose, width)."""
    cell = Workcell(recipe, seed=SEED)
    operator = ScriptedOperator(recipe, SEED)
    arm, grip = cell.robot.arm, cell.robot.gripper
    out = {}
    try:
        for step in range(3600):  # 15 s: both blocks picked and placed
            if step % COMMAND_EVERY == 0:
                scene = {**cell.object_poses(), **cell.target_poses()}
                obs = OperatorObservation(step * cell.physics_dt, arm.get_pose(), grip.get_gripper_width(), scene)
                action = operator.act(obs)
                out[step] = (action.goal, action.gripper_width)
                arm.go_to_pose(action.goal)
                grip.goto_gripper(action.gripper_width)
            cell.robot.step()
    finally:
        cell.close()
    return out


def _run(cell: Workcell, commands: dict[int, tuple], until: int) -> dict[str, np.ndarray]:
    """Step to `until`, issuing the commands due; every step's ee, joints and object poses."""
    robot = cell.robot
    rows: dict[str, list] = {"ee": [], "joints": [], "velocities": [], "objects": []}
    while robot.sim_step < until:
        if robot.sim_step in commands:
            pose, width = commands[robot.sim_step]
            robot.arm.go_to_pose(pose)
            robot.gripper.goto_gripper(width)
        robot.step()
        rows["ee"].append(robot.arm.get_pose().to_list())
        rows["joints"].append(robot.arm.get_joint_positions())
        rows["velocities"].append(robot.arm.get_joint_velocities())
        rows["objects"].append([v for p in cell.object_poses().values() for v in p.to_list()])
    return {k: np.array(v) for k, v in rows.items()}


@pytest.mark.parametrize("at", [1200, 2900])  # block 1 carried; block 2 carried, then put on block 1
def test_a_restored_snapshot_runs_on_bit_for_bit(recipe, commands, at):
    a = Workcell(recipe, seed=SEED)
    b = Workcell(recipe, seed=SEED + 7)  # another layout: the snapshot replaces all of it
    try:
        _run(a, commands, at)
        held = max(p.position[2] for p in a.object_poses().values())
        data = a.robot.sim_snapshot()
        assert a.robot.sim_step == at
        expected = _run(a, commands, at + 700)

        b.robot.restore_snapshot(data)
        assert b.robot.sim_step == at
        assert b.target_poses().keys() == a.target_poses().keys()
        for key, pose in b.target_poses().items():
            assert pose.to_list() == a.target_poses()[key].to_list()
        got = _run(b, commands, at + 700)
    finally:
        a.close()
        b.close()
    assert held > recipe.table_height + 0.05  # the snapshot holds a grasp, contacts and all
    for key in expected:
        assert np.array_equal(got[key], expected[key]), key


def test_the_sim_fields_validate_against_their_schemas():
    pose = Pose([0.5, 0.0, 0.2])
    ch.validate_message(ch.SIM_SNAPSHOT, streams.sim_snapshot(12, b"democollect.sim_panda/1\n{}\n"))
    ch.validate_message(ch.ROBOT_COMMAND, streams.robot_command(3, pose, 0.04, "engaged", sim_step=12))
    ch.validate_message(ch.ROBOT_STATE, streams.robot_state(pose, 0.04, np.zeros(7), np.zeros(7), sim_step=12))
    assert "sim_step" not in streams.robot_state(pose, 0.04, np.zeros(7), np.zeros(7))  # hardware: absent
    with pytest.raises(ValueError, match="sim_step"):
        ch.validate_message(ch.ROBOT_COMMAND, streams.robot_command(3, pose, 0.04, "engaged", sim_step=-1))


def test_restore_refuses_what_is_not_a_snapshot_of_this_scene(recipe):
    stack = Workcell(recipe, seed=SEED)
    other = Workcell(load_recipe("pick_place"), seed=SEED)
    try:
        data = stack.robot.sim_snapshot()
        assert data.startswith(SNAPSHOT_FORMAT.encode())
        assert streams.sim_snapshot(0, data)["format"] == SNAPSHOT_FORMAT
        with pytest.raises(ValueError, match="not a sim_panda snapshot"):
            other.robot.restore_snapshot(b"junk")
        with pytest.raises(ValueError, match="format"):
            other.robot.restore_snapshot(b"democollect.sim_panda/0\n{}\n")
        with pytest.raises(ValueError, match="malformed header"):
            other.robot.restore_snapshot(b"democollect.sim_panda/1\n{}\n")
        with pytest.raises(ValueError, match="bodies"):
            other.robot.restore_snapshot(data)
    finally:
        stack.close()
        other.close()


@pytest.fixture(scope="module")
def recorded(tmp_path_factory, recipe) -> Path:
    """One stack_blocks episode recorded through the real station and link (`democollect record --headset sim`)."""
    from democollect.session import run_record

    out = tmp_path_factory.mktemp("exact")
    summary = run_record(recipe, headset="sim", operator="scripted", seed=SEED, episodes=1, out_dir=out)
    assert summary.error is None and len(summary.kept) == 1
    return summary.kept[0].path


def test_the_recording_holds_the_snapshot_and_every_step(recorded):
    ep = read_episode(recorded, topics=[ch.SIM_SNAPSHOT, ch.ROBOT_COMMAND, ch.ROBOT_STATE])
    (t_snap, snap), = ep.topic(ch.SIM_SNAPSHOT)
    assert snap["format"] == SNAPSHOT_FORMAT
    assert base64.b64decode(snap["data"]).startswith(SNAPSHOT_FORMAT.encode())
    commands, states = ep.topic(ch.ROBOT_COMMAND), ep.topic(ch.ROBOT_STATE)
    assert commands and states and t_snap <= min(commands[0][0], states[0][0])
    steps = [m["sim_step"] for _t, m in states]
    assert steps[0] >= snap["sim_step"] and steps == sorted(steps) and steps[-1] > steps[0] + 2000
    assert all(m["sim_step"] >= snap["sim_step"] for _t, m in commands)
    info = inspect_file(recorded)
    assert info["channels"][ch.SIM_SNAPSHOT]["count"] == 1


def test_a_station_recording_replays_exactly(recorded):
    r = replay_mcap(recorded, speed=0)
    assert r["timing"] == "steps"
    assert r["success"] is True and r["recorded_success"] is True
    # every recorded state compared (how many ticks the episode had is the machine's: fewer when loaded)
    assert r["compared_states"] == inspect_file(recorded)["channels"][ch.ROBOT_STATE]["count"] > 0
    assert r["ee_max_mm"] <= EXACT_MM and r["gripper_rms_mm"] <= EXACT_MM
    assert set(r["object_final_error_mm"]) == {"block_1", "block_2"}
    assert all(v <= EXACT_MM for v in r["object_final_error_mm"].values()), r["object_final_error_mm"]
    # the same file by the old timing: close, not exact
    ticks = replay_mcap(recorded, speed=0, timing="ticks")
    assert ticks["timing"] == "ticks" and ticks["ee_rms_mm"] <= 5.0


def test_a_recovered_recording_replays_exactly_too(recorded, tmp_path):
    out = tmp_path / "recovered.mcap"
    summary = recover(recorded, out)
    assert summary.messages == inspect_file(recorded)["messages"]  # a complete file: every message of it
    r = replay_mcap(out, speed=0)
    assert r["timing"] == "steps" and r["ee_max_mm"] <= EXACT_MM
    assert all(v <= EXACT_MM for v in r["object_final_error_mm"].values())
