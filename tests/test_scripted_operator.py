"""The scripted operator: plans from what it sees, moves like a person, copes with refusals,
missing objects and failed grasps; and `run_sim` (the station core on the sim clock) on top of it."""

import math

import numpy as np
import pytest

from democollect.geometry import Pose
from democollect.operators import OperatorObservation, ScriptedOperator, make_operator
from democollect.operators.motion import min_jerk, wrap_quarter, yaw_of
from democollect.recipes import load_recipe
from democollect.safety import EEPolytope, SafetyFilter
from democollect.session import run_sim
from democollect.sim.workcell import Workcell
from democollect.sim.tracker import SimObjectTracker

RATE = 90.0


@pytest.fixture(scope="module")
def stack():
    return load_recipe("stack_blocks")


@pytest.fixture(scope="module")
def pick():
    return load_recipe("pick_place")


@pytest.fixture(scope="module")
def stack_cell(stack):
    wc = Workcell(stack, seed=0)
    yield wc
    wc.close()


@pytest.fixture(scope="module")
def pick_cell(pick):
    wc = Workcell(pick, seed=0)
    yield wc
    wc.close()


def drive(cell, seed, see=None, command=None, on_tick=None):
    """One episode of the scripted operator on the sim, with optional hooks.

    see(t, objects) -> objects the operator is shown; command(t, action, ee) -> (goal, width)
    sent to the robot; on_tick(t, operator, cell). Returns the operator and a trace of
    (t, goal, width, ee pose, phase) per tick.
    """
    cell.reset(seed)
    op = ScriptedOperator(cell.recipe, seed)
    tracker = SimObjectTracker(cell, include_targets=True)
    robot = cell.robot
    trace = []
    done_at = None
    while cell.time < cell.recipe.episode.time_limit_s:
        t = cell.time
        objects = {s.key: s.pose for s in tracker.update(t)}
        if see is not None:
            objects = see(t, objects)
        ee = robot.arm.get_pose()
        action = op.act(OperatorObservation(t, ee, robot.gripper.get_gripper_width(), objects))
        goal, width = (action.goal, action.gripper_width) if command is None else command(t, action, ee)
        robot.arm.go_to_pose(goal)
        robot.gripper.goto_gripper(width)
        if on_tick is not None:
            on_tick(t, op, cell)
        trace.append((t, action.goal, action.gripper_width, ee, op.phase))
        robot.advance(1.0 / RATE)
        if action.done and done_at is None:
            done_at = t
        if done_at is not None and t - done_at > 1.0:
            break
    return op, trace


def test_plan_follows_the_success_conditions(stack, pick):
    plan = ScriptedOperator(stack, 0).tasks
    assert [(t.obj, t.hint.type, t.hint.reference) for t in plan] == [
        ("block_1", "near", "target_1"),
        ("block_2", "on_top", "block_1"),
    ]
    assert [(t.obj, t.hint.reference) for t in ScriptedOperator(pick, 0).tasks] == [("block", "target")]


def test_make_operator_by_name(stack):
    assert isinstance(make_operator("scripted", stack, 3), ScriptedOperator)
    with pytest.raises(ValueError, match="unknown operator"):
        make_operator("telepathy", stack, 0)


def test_min_jerk_and_quarter_turns():
    assert min_jerk(0.0) == 0.0 and min_jerk(1.0) == 1.0 and min_jerk(0.5) == pytest.approx(0.5)
    assert wrap_quarter(math.radians(100)) == pytest.approx(math.radians(10))
    assert wrap_quarter(math.radians(-50)) == pytest.approx(math.radians(40))


@pytest.fixture(scope="module")
def stack_episode(stack_cell):
    """One stack_blocks episode (seed 0), with the hand/block yaw noted when the fingers close."""
    squares = {}

    def note(t, op, cell):
        if op.phase == "close" and op.task.obj not in squares:
            block = cell.object_poses()[op.task.obj]
            squares[op.task.obj] = wrap_quarter(yaw_of(cell.robot.arm.get_pose().orientation) - yaw_of(block.orientation))

    op, trace = drive(stack_cell, seed=0, on_tick=note)
    return {"op": op, "trace": trace, "success": stack_cell.is_success(), "squares": squares}


def test_stack_blocks_episode_succeeds_like_a_person(stack_episode):
    op, trace = stack_episode["op"], stack_episode["trace"]
    assert stack_episode["success"]
    assert op.done and op.retries == 0
    duration = trace[-1][0]
    assert 8.0 <= duration <= 22.0  # a person takes seconds, not minutes
    # goals move smoothly: no goal jumps by more than a person's hand can in one frame
    goals = np.array([g.position for _, g, *_ in trace])
    speeds = np.linalg.norm(np.diff(goals, axis=0), axis=1) * RATE
    assert speeds[5:].max() < 0.8  # m/s (peak of a move is 0.2-0.4, plus tremor)
    assert speeds.max() > 0.15  # and it does move like one
    # when done it holds still
    done = [g.position for _, g, _, _, phase in trace if phase == "done"]
    assert len(done) > 10 and np.linalg.norm(done[-1] - done[-10]) < 1e-3


def test_pick_place_episode_succeeds(pick_cell):
    op, _ = drive(pick_cell, seed=0)
    assert pick_cell.is_success() and op.done


def test_goals_stay_inside_the_workspace_walls(stack_episode, stack):
    poly = EEPolytope.from_spec(stack.workspace)
    lo, hi = np.asarray(stack.workspace.box.min), np.asarray(stack.workspace.box.max)
    for t, goal, width, _, _ in stack_episode["trace"]:
        pts = poly.vertices_world(goal, width)
        assert np.all(pts >= lo - 1e-9) and np.all(pts <= hi + 1e-9), f"hand outside the walls at t={t:.2f}"


def test_hand_is_square_to_the_block_when_it_closes(stack_episode):
    squares = stack_episode["squares"]
    assert set(squares) == {"block_1", "block_2"}
    assert all(abs(math.degrees(d)) < 3.0 for d in squares.values())


def test_same_seed_same_trajectory_other_seed_other_person(stack_cell, stack_episode):
    _, again = drive(stack_cell, seed=0)
    first = stack_episode["trace"]
    assert len(again) == len(first)
    assert all(x[1].to_list() == y[1].to_list() and x[3].to_list() == y[3].to_list() for x, y in zip(first, again))
    assert ScriptedOperator(stack_cell.recipe, 5).style != ScriptedOperator(stack_cell.recipe, 6).style


def test_it_copes_with_objects_vanishing_for_a_moment(stack_cell):
    def flicker(t, objects):
        # every second, the blocks are not seen for 0.3 s (tags occluded by the hand)
        if t % 1.0 < 0.3:
            return {k: v for k, v in objects.items() if not k.startswith("block")}
        return objects

    op, _ = drive(stack_cell, seed=1, see=flicker)
    assert stack_cell.is_success() and op.done


def test_it_copes_with_refused_goals(stack_cell):
    held = {}

    def refuse(t, action, ee):
        # a safety layer that refuses everything for 1.5 s in the middle of the first carry
        if 5.0 <= t < 6.5:
            held.setdefault("goal", (ee, action.gripper_width))
            return held["goal"]
        return action.goal, action.gripper_width

    op, _ = drive(stack_cell, seed=2, command=refuse)
    assert "goal" in held
    assert stack_cell.is_success() and op.done


def _through_filter(cell, recipe, seed, silent=lambda t: False):
    """drive() with the real safety filter between operator and robot; no goal arrives while silent(t)."""
    safety = SafetyFilter(recipe.workspace, recipe.safety, recipe.robot.gripper_max_width)
    outcomes = []
    state = {"seq": 0}

    def filtered(t, action, ee):
        if state["seq"] == 0:
            safety.reset(ee, cell.robot.gripper.get_gripper_width(), t)
        if silent(t):  # only the filter's tick runs
            decision = safety.tick(t)
        else:
            decision = safety.on_goal(action.goal, action.gripper_width, t, state["seq"])
        state["seq"] += 1
        if decision is not None:
            outcomes.append(decision.outcome)
        return safety.command

    op, _ = drive(cell, seed=seed, command=filtered)
    return op, outcomes


def test_it_works_through_the_real_safety_filter(pick_cell, pick):
    op, outcomes = _through_filter(pick_cell, pick, seed=3)
    assert pick_cell.is_success() and op.done
    assert "rejected_wall" not in outcomes and "rejected_jump" not in outcomes


def test_it_retries_a_grasp_that_failed(stack_cell):
    state = {"stolen": False}

    def steal(t, op, cell):
        # the first time the hand lifts, the block slips out and lands 5 cm aside
        if op.phase == "lift" and not state["stolen"] and t > 0:
            block = cell.object_poses()["block_1"]
            cell.set_object_pose("block_1", Pose(block.position * [1, 1, 0] + [0.0, -0.05, 0.02], block.orientation))
            state["stolen"] = True

    op, _ = drive(stack_cell, seed=0, on_tick=steal)
    assert state["stolen"]
    assert op.retries >= 1
    assert stack_cell.is_success() and op.done


def test_run_sim_reports_per_episode_and_the_rate():
    result = run_sim(load_recipe("pick_place"), "scripted", episodes=2, seed=10)
    assert result["episodes"] == 2
    assert result["successes"] == sum(r["success"] for r in result["results"])
    assert result["success_rate"] == result["successes"] / 2
    assert [r["seed"] for r in result["results"]] == [10, 11]
    assert all(r["operator_done"] for r in result["results"])
    with pytest.raises(ValueError):
        run_sim(load_recipe("pick_place"), "scripted", episodes=0)



def test_it_gets_the_robot_back_after_link_holds_through_the_real_safety_filter(stack_cell, stack):
    """Half a second of lost link every 3 s, once while the hand turns to its first grasp: the deadman
    holds the robot, and the operator brings its goal back to the hand (turned as it really is)."""
    op, outcomes = _through_filter(stack_cell, stack, seed=5, silent=lambda t: 0.4 <= t % 3.0 < 0.9)
    assert outcomes.count("held_link_lost") >= 3
    assert stack_cell.is_success() and op.done
