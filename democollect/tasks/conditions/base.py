"""The shape of a success condition: a verdict on poses, and a hint for the scripted operator."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

from democollect.geometry import Pose
from democollect.recipes import Recipe
from democollect.tasks.hints import PlaceSpot


class Condition:
    """One of a recipe's success conditions (`spec`, its recipe model), ready to judge poses.

    A subclass, registered by its `type`, names the keys it reads (`object` first, then
    `reference`), judges poses that hold them (`_judge`) and says where its object
    should be put (`place_spot`). `priority` decides whose place spot an object gets when
    several conditions name it (the highest; the first of equals); `after` names the keys
    that must be in place before the object is put there.
    """

    type: ClassVar[str]
    priority: ClassVar[int] = 0

    def __init__(self, spec: Any, recipe: Recipe) -> None:
        self.spec = spec
        self.recipe = recipe

    @property
    def object(self) -> str:
        """The key of the object the condition is about."""
        return self.spec.object

    @property
    def reference(self) -> str:
        """The key (a target or another object) the object is judged against."""
        raise NotImplementedError

    @property
    def keys(self) -> tuple[str, str]:
        """Every key the condition reads: object, reference."""
        return self.object, self.reference

    def evaluate(self, poses: Mapping[str, Pose]) -> tuple[bool, str]:
        """(holds, one readable line); false with "not seen: ..." when a key has no pose."""
        missing = [k for k in self.keys if k not in poses]
        if missing:
            return False, f"not seen: {', '.join(missing)}"
        return self._judge(poses)

    def _judge(self, poses: Mapping[str, Pose]) -> tuple[bool, str]:
        raise NotImplementedError

    def after(self) -> tuple[str, ...]:
        """Keys that must be placed before this condition's object (none by default)."""
        return ()

    def place_spot(self, seen: Mapping[str, Pose]) -> PlaceSpot | None:
        """Where to put the object so the condition holds; None while the reference is unseen."""
        raise NotImplementedError
