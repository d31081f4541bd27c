"""Tasks as objects: the layout (same draws as ever), the conditions by type, the plan hints,
and no condition type handled outside democollect/tasks/."""

from __future__ import annotations

import ast
import typing
from pathlib import Path

import numpy as np
import pytest

from democollect.geometry import Pose, quat_from_axis_angle, quat_from_euler, quat_multiply
from democollect.recipes import SuccessCondition, load_recipe, parse_recipe
from democollect.resources import recipes_dir
from democollect.tasks import CONDITIONS, PlaceSpot, Task, build_condition
from democollect.tasks.conditions import Near, OnTop

PACKAGE = Path(__file__).resolve().parent.parent / "democollect"
SHIPPED = sorted(p.stem for p in recipes_dir().glob("*.yaml"))


# --- the layout: the same random draws as the sampler before democollect/tasks ---------
def _reference_layout(recipe, rng):
    """The pre-tasks sampler (sim/layout.py at 4d8de84), verbatim in effect: recorded seeds depend on it."""

    def jitter(pose, r):
        dp = rng.uniform(-1.0, 1.0, 3) * np.asarray(r.position)
        yaw = np.radians(r.yaw_deg) * rng.uniform(-1.0, 1.0)
        return Pose(pose.position + dp, quat_multiply(quat_from_axis_angle([0.0, 0.0, 1.0], yaw), pose.orientation))

    def radius(spec):
        return 0.5 * float(np.hypot(spec.size[0], spec.size[1]))

    placed = {}
    for spec in recipe.objects:
        for _ in range(200):
            pose = jitter(spec.pose.to_pose(), spec.randomize)
            if not recipe.workspace.contains(pose.position):
                continue
            if all(np.linalg.norm(pose.position[:2] - o.position[:2]) >= radius(spec) + radius(recipe.object(k)) + 0.01
                   for k, o in placed.items()):
                break
        else:
            raise ValueError("no start pose")
        placed[spec.key] = pose
    local = {t.key: jitter(t.pose.to_pose(), t.randomize) for t in recipe.targets}
    specs = {t.key: t for t in recipe.targets}
    resolved = {}

    def resolve(key):
        if key not in resolved:
            parent = specs[key].relative_to
            resolved[key] = local[key] if parent is None else resolve(parent).compose(local[key])
        return resolved[key]

    return placed, {t.key: resolve(t.key) for t in recipe.targets}


def _same(a: dict[str, Pose], b: dict[str, Pose]) -> None:
    assert list(a) == list(b)
    for key in a:
        assert a[key].position.tobytes() == b[key].position.tobytes(), key
        assert a[key].orientation.tobytes() == b[key].orientation.tobytes(), key


def test_every_recipe_is_shipped_and_seen():
    assert {"stack_blocks", "pick_place", "franka_template"} <= set(SHIPPED)


@pytest.mark.parametrize("name", SHIPPED)
def test_layouts_are_bit_identical_to_the_old_sampler(name):
    recipe = load_recipe(name)
    task = Task(recipe)
    for seed in range(21):
        objects, targets = _reference_layout(recipe, np.random.default_rng(seed))
        layout = task.layout(seed)
        _same(objects, layout.objects)
        _same(targets, layout.targets)
        _same(objects, task.sample_objects(np.random.default_rng(seed)))  # the replay's seed search


@pytest.mark.parametrize("name", SHIPPED)
def test_a_continued_generator_gives_the_old_sequence_of_layouts(name):
    recipe = load_recipe(name)
    old, new = np.random.default_rng(7), np.random.default_rng(7)
    for _ in range(5):  # a workcell reset without a seed draws on from its generator
        objects, targets = _reference_layout(recipe, old)
        layout = Task(recipe).sample_layout(new)
        _same(objects, layout.objects)
        _same(targets, layout.targets)


def test_relative_targets_resolve_and_a_cycle_is_an_error():
    recipe = load_recipe("stack_blocks")
    nominal = Task(recipe).nominal_targets()
    np.testing.assert_allclose(nominal["target_2"].position, nominal["target_1"].position + [0, 0, 0.04])
    data = recipe.model_dump(exclude={"source"})
    data["targets"][0]["relative_to"] = "target_2"
    looped = Task(parse_recipe(data))
    with pytest.raises(ValueError, match="cycle"):
        looped.layout(0)
    with pytest.raises(ValueError, match="cycle"):
        looped.nominal_targets()


# --- the conditions ---------------------------------------------------------------------
def test_every_recipe_condition_type_has_one_registered_class():
    models = typing.get_args(typing.get_args(SuccessCondition)[0])
    types = {typing.get_args(m.model_fields["type"].annotation)[0] for m in models}
    assert types == set(CONDITIONS)
    assert CONDITIONS["near"] is Near and CONDITIONS["on_top"] is OnTop


def test_an_unknown_condition_type_is_refused():
    class Odd:
        type = "levitating"

    with pytest.raises(TypeError, match="levitating"):
        build_condition(Odd(), load_recipe("pick_place"))


def test_a_condition_evaluates_to_a_verdict_and_a_line():
    recipe = load_recipe("stack_blocks")
    near, _, on_top = Task(recipe).conditions
    poses = {"block_1": Pose([0.6, 0.0, 0.02]), "block_2": Pose([0.6, 0.0, 0.06]), "target_1": Pose([0.62, 0.0, 0.02])}
    assert near.evaluate(poses) == (True, "block_1 is 2.0 cm from target_1 (<= 5.0)")
    ok, line = on_top.evaluate(poses)
    assert ok and line.startswith("block_2 is 4.0 cm above block_1") and line.endswith("over it")
    assert near.keys == ("block_1", "target_1") and on_top.keys == ("block_2", "block_1")
    assert Task(recipe).evaluate({})[1].detail == "not seen: block_2, target_2"


def test_place_spots_put_the_object_where_its_condition_holds():
    recipe = load_recipe("stack_blocks")
    task = Task(recipe)
    near, _, on_top = task.conditions
    turned = quat_from_euler(0.0, 0.0, 0.3)
    seen = {"target_1": Pose([0.7, 0.05, 0.02], turned), "block_1": Pose([0.7, 0.05, 0.02], turned)}
    spot = near.place_spot(seen)
    assert isinstance(spot, PlaceSpot)
    np.testing.assert_allclose(spot.position, [0.7, 0.05, 0.02])
    np.testing.assert_allclose(spot.orientation, turned)
    np.testing.assert_allclose(on_top.place_spot(seen).position, [0.7, 0.05, 0.06])
    assert on_top.place_spot({}) is None
    # a flat target: the block is put down resting on the table, not sunk to the target's centre
    pick = Task(load_recipe("pick_place"))
    flat = pick.conditions[0].place_spot({"target": Pose([0.65, -0.1, 0.001])})
    np.testing.assert_allclose(flat.position, [0.65, -0.1, 0.02])
    for seed in range(5):  # and there the condition holds
        layout = task.layout(seed)
        seen = dict(layout.targets)
        seen["block_1"] = Pose(near.place_spot(seen).position)
        seen["block_2"] = Pose(on_top.place_spot(seen).position)
        assert task.is_success(seen)


def test_the_plan_puts_bases_first_and_each_object_once():
    stack = Task(load_recipe("stack_blocks"))
    assert [(s.obj, s.hint.type, s.hint.reference) for s in stack.plan()] == [
        ("block_1", "near", "target_1"), ("block_2", "on_top", "block_1"),
    ]
    data = load_recipe("stack_blocks").model_dump(exclude={"source"})
    data["success"] = [  # written top first, and a cycle: still bases first, each object once
        {"type": "on_top", "object": "block_2", "base": "block_1"},
        {"type": "on_top", "object": "block_1", "base": "block_2"},
        {"type": "near", "object": "block_1", "target": "target_1"},
    ]
    steps = Task(parse_recipe(data)).plan()
    assert [(s.obj, s.hint.type) for s in steps] == [("block_1", "on_top"), ("block_2", "on_top")]
    data["success"] = data["success"][:1] + data["success"][2:]
    assert [(s.obj, s.hint.reference) for s in Task(parse_recipe(data)).plan()] == [
        ("block_1", "target_1"), ("block_2", "block_1"),
    ]


# --- one place: no condition type handled outside democollect/tasks/ ----------------------
def _condition_names() -> tuple[set[str], set[str]]:
    """(the condition type strings, the recipe model classes of the conditions)."""
    models = typing.get_args(typing.get_args(SuccessCondition)[0])
    return set(CONDITIONS), {m.__name__ for m in models}


def _branching(path: Path, types: set[str], models: set[str], shown: Path | None = None) -> list[str]:
    """Where `path` names a condition type string or a condition model class."""
    where = (shown or path).relative_to(PACKAGE.parent)
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Constant) and node.value in types:
            found.append(f"{where}:{node.lineno}: the string {node.value!r}")
        elif isinstance(node, (ast.Name, ast.Attribute)):
            name = node.id if isinstance(node, ast.Name) else node.attr
            if name in models:
                found.append(f"{where}:{node.lineno}: {name}")
        elif isinstance(node, ast.alias) and node.name in models:
            found.append(f"{where}: imports {node.name}")
    return found


def test_the_scanner_finds_condition_branching(tmp_path):
    types, models = _condition_names()
    planted = PACKAGE / "_planted.py"  # named as if in the package; read from tmp_path
    source = tmp_path / "planted.py"
    source.write_text('from democollect.recipes import NearCondition\nif c.type == "on_top":\n    pass\n')
    assert len(_branching(source, types, models, planted)) == 2


def test_no_condition_type_is_handled_outside_tasks():
    types, models = _condition_names()
    allowed = {PACKAGE / "recipes.py"}  # the recipe models themselves
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if path in allowed or (PACKAGE / "tasks") in path.parents:
            continue
        found += _branching(path, types, models)
    assert not found, "condition types handled outside democollect/tasks/:\n" + "\n".join(found)
