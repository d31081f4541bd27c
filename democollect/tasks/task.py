"""A recipe's task as one object: its layout, its success conditions and its plan hints.

As panda-gym composes a Robot and a Task, the workcell, the gym envs, replay and the
scripted operator compose a robot with a `Task`: what a recipe's `randomize`,
`relative_to` and `success` mean for them is decided here.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from democollect.geometry import Pose
from democollect.recipes import Recipe, SuccessCondition
from democollect.tasks import layout as layouts
from democollect.tasks.conditions import Condition, build_condition
from democollect.tasks.plan import PlaceStep, plan_steps


@dataclass(frozen=True)
class ConditionResult:
    """One condition's verdict, with a short reason a person can read."""

    condition: SuccessCondition  # the recipe's success[] entry
    ok: bool
    detail: str

    @property
    def line(self) -> str:
        """The verdict as reports print it: "ok: ..." or "no: ..."."""
        return f"{'ok' if self.ok else 'no'}: {self.detail}"


class Task:
    """The task of `recipe`: sample its layouts, judge its success, plan it for the scripted operator."""

    def __init__(self, recipe: Recipe) -> None:
        self.recipe = recipe
        self.conditions: tuple[Condition, ...] = tuple(build_condition(c, recipe) for c in recipe.success)

    # --- layout ----------------------------------------------------------------------
    def sample_objects(self, rng: np.random.Generator) -> dict[str, Pose]:
        """Object start poses only (what a layout search by start poses needs); draws as `sample_layout`'s first part."""
        return layouts.sample_objects(self.recipe, rng)

    def sample_layout(self, rng: np.random.Generator) -> layouts.Layout:
        """Objects then targets, randomised, from `rng` (which advances: the next layout follows)."""
        return layouts.sample_layout(self.recipe, rng)

    def layout(self, seed: int) -> layouts.Layout:
        """The layout of `seed` (the workcell's `reset(seed)` places exactly this)."""
        return self.sample_layout(np.random.default_rng(seed))

    def nominal_targets(self) -> dict[str, Pose]:
        """Target poses without randomisation (relative_to resolved), in recipe order."""
        return layouts.nominal_targets(self.recipe)

    # --- success ---------------------------------------------------------------------
    def evaluate(self, poses: Mapping[str, Pose]) -> list[ConditionResult]:
        """Each success condition on poses by key (objects and targets), in recipe order.

        A key without a pose (an object not seen) makes its conditions false.
        """
        out = []
        for c in self.conditions:
            ok, detail = c.evaluate(poses)
            out.append(ConditionResult(c.spec, bool(ok), detail))
        return out

    def is_success(self, poses: Mapping[str, Pose]) -> bool:
        """True when every success condition holds."""
        return all(c.evaluate(poses)[0] for c in self.conditions)

    def success_details(self, poses: Mapping[str, Pose]) -> list[str]:
        """One readable line per success condition ("ok: ..." / "no: ...")."""
        return [r.line for r in self.evaluate(poses)]

    # --- plan hints ------------------------------------------------------------------
    def plan(self) -> list[PlaceStep]:
        """The scripted operator's steps: each object once, bases before what goes on them."""
        return plan_steps(self.conditions)
