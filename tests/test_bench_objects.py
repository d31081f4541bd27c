"""The latency benchmark's many-object scene: laid out inside the walls, or refused clearly."""

import pytest

from democollect.bench.latency_bench import recipe_with_objects
from democollect.sim.workcell import Workcell


def test_the_fullest_grid_lays_out_in_the_sim() -> None:
    with pytest.raises(ValueError, match=r"within 1\.\.(\d+)") as err:
        recipe_with_objects(10_000)
    capacity = int(err.value.args[0].split("..")[1].split(":")[0])
    recipe = recipe_with_objects(capacity)
    cell = Workcell(recipe, seed=0)
    try:
        poses = cell.object_poses()
        assert len(poses) == capacity
        assert all(recipe.workspace.contains(p.position) for p in poses.values())
        assert all(abs(p.position[2] - 0.02) < 0.005 for p in poses.values())  # resting, not scattered
    finally:
        cell.close()
    with pytest.raises(ValueError):
        recipe_with_objects(0)
