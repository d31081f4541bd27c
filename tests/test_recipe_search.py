"""Where recipes come from: the built-in ones, $DEMOCOLLECT_RECIPES, extra folders, paths."""

from __future__ import annotations

from pathlib import Path

import pytest

from democollect.episodes import channels as ch
from democollect.recipes import (
    RECIPES_DIR,
    RECIPES_ENV,
    RecipeError,
    available_recipes,
    find_recipe,
    load_recipe,
)
from democollect.resources import recipes_dir, schemas_dir


def test_bundled_folders_hold_the_shipped_files() -> None:
    assert (recipes_dir() / "stack_blocks.yaml").is_file()
    assert (schemas_dir() / "mcap" / "democollect.SafetyDecision.json").is_file()
    assert (schemas_dir() / "link" / "headset_frame.schema.json").is_file()
    assert ch.SCHEMA_DIR == schemas_dir() / "mcap"


def test_builtin_recipes_are_listed_with_their_origin(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(RECIPES_ENV, raising=False)
    found = {r.name: r for r in available_recipes()}
    assert {"stack_blocks", "pick_place", "franka_template"} <= set(found)
    assert all(r.origin == "built-in" and r.path.parent == RECIPES_DIR for r in found.values())


def _custom(folder: Path, name: str, task: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    text = (RECIPES_DIR / "pick_place.yaml").read_text()
    original = load_recipe("pick_place").task
    path = folder / f"{name}.yaml"
    path.write_text(text.replace(original, task))
    return path


def test_extra_folder_and_environment_are_searched_in_order(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    env_dir, extra_dir = tmp_path / "env", tmp_path / "extra"
    _custom(env_dir, "my_task", "from the environment")
    _custom(env_dir, "pick_place", "shadows the built-in one")
    _custom(extra_dir, "my_task", "from --recipes")
    monkeypatch.setenv(RECIPES_ENV, str(env_dir))

    assert load_recipe("my_task").task == "from the environment"
    assert load_recipe("my_task", [extra_dir]).task == "from --recipes"
    assert load_recipe("pick_place").task == "shadows the built-in one"
    listed = {r.name: r.origin for r in available_recipes([extra_dir])}
    assert listed["my_task"] == "--recipes"
    assert listed["pick_place"] == f"${RECIPES_ENV}"
    assert listed["stack_blocks"] == "built-in"


def test_a_path_works_from_any_directory(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = _custom(tmp_path / "r", "elsewhere", "a task of my own")
    monkeypatch.chdir(tmp_path)
    assert load_recipe(str(path)).task == "a task of my own"
    assert load_recipe("r/elsewhere.yaml").task == "a task of my own"
    assert find_recipe(path) == path


def test_unknown_names_and_paths_say_what_is_known(tmp_path: Path) -> None:
    with pytest.raises(RecipeError, match="no recipe named 'nope'.*stack_blocks"):
        load_recipe("nope")
    with pytest.raises(RecipeError, match="no such recipe file"):
        load_recipe(str(tmp_path / "missing.yaml"))
    binary = tmp_path / "binary.yaml"
    binary.write_bytes(b"\xff\xfe\x00\x81")
    with pytest.raises(RecipeError, match="binary.yaml"):
        load_recipe(str(binary))
