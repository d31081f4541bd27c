"""Recipes load, and bad recipes fail at load naming the file, the field and the problem."""

from pathlib import Path

import pytest
import yaml

from democollect.recipes import RECIPES_DIR, RecipeError, load_recipe, recipe_from_yaml

SHIPPED = sorted(p.stem for p in RECIPES_DIR.glob("*.yaml"))


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_recipes_load(name: str) -> None:
    recipe = load_recipe(name)
    assert recipe.name == name
    assert recipe.task
    assert recipe.objects


def test_stack_blocks_is_the_reference_scene() -> None:
    r = load_recipe("stack_blocks")
    assert [o.size for o in r.objects] == [[0.04, 0.04, 0.04]] * 2
    assert len(r.targets) == 2 and all(t.color[3] < 1.0 for t in r.targets)
    assert all(c.tolerance == 0.05 for c in r.success if c.type == "near")
    assert any(c.type == "on_top" and c.object == "block_2" and c.base == "block_1" for c in r.success)


def _broken(tmp_path: Path, mutate) -> Path:
    data = yaml.safe_load((RECIPES_DIR / "stack_blocks.yaml").read_text())
    mutate(data)
    path = tmp_path / "broken.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _load_error(path: Path) -> str:
    with pytest.raises(RecipeError) as err:
        load_recipe(path)
    return str(err.value)


def test_missing_field_named(tmp_path: Path) -> None:
    path = _broken(tmp_path, lambda d: d.pop("task"))
    msg = _load_error(path)
    assert str(path) in msg and "task" in msg and "missing" in msg


def test_wrong_type_named(tmp_path: Path) -> None:
    path = _broken(tmp_path, lambda d: d["objects"][0].__setitem__("mass", "heavy"))
    msg = _load_error(path)
    assert "objects.0.mass" in msg and "number" in msg


def test_colour_out_of_range_named(tmp_path: Path) -> None:
    path = _broken(tmp_path, lambda d: d["objects"][1].__setitem__("color", [0.1, 0.2, 1.5, 1.0]))
    msg = _load_error(path)
    assert "objects.1.color" in msg and "0..1" in msg


def test_object_outside_walls_named(tmp_path: Path) -> None:
    path = _broken(tmp_path, lambda d: d["objects"][0]["pose"].__setitem__("position", [1.5, 0.0, 0.02]))
    msg = _load_error(path)
    assert "objects.0.pose.position" in msg and "outside the workspace" in msg


def test_unknown_backend_named(tmp_path: Path) -> None:
    path = _broken(tmp_path, lambda d: d["robot"].__setitem__("backend", "ur5_magic"))
    msg = _load_error(path)
    assert "robot.backend" in msg and "ur5_magic" in msg and "sim_panda" in msg and "frankapy" in msg


def test_unknown_field_named(tmp_path: Path) -> None:
    path = _broken(tmp_path, lambda d: d["rates"].__setitem__("headset_hzz", 72))
    msg = _load_error(path)
    assert "rates.headset_hzz" in msg and "unknown field" in msg


def test_success_condition_unknown_key() -> None:
    text = (RECIPES_DIR / "pick_place.yaml").read_text().replace("object: block, target: target", "object: block, target: nowhere")
    with pytest.raises(RecipeError, match="nowhere"):
        recipe_from_yaml(text, "pick_place_edit.yaml")


def test_not_yaml_and_not_mapping() -> None:
    with pytest.raises(RecipeError, match="not valid YAML"):
        recipe_from_yaml("a: [1, 2", "x.yaml")
    with pytest.raises(RecipeError, match="mapping"):
        recipe_from_yaml("- 1\n- 2\n", "x.yaml")


def test_unknown_task_lists_known() -> None:
    with pytest.raises(RecipeError, match="stack_blocks"):
        load_recipe("no_such_task")


def test_yaml_round_trip() -> None:
    r = load_recipe("stack_blocks")
    again = recipe_from_yaml(r.to_yaml(), "stored")
    assert again.model_dump(exclude={"source"}) == r.model_dump(exclude={"source"})
