"""Condition types by name: the recipe's `type:` -> the class that judges it."""

from __future__ import annotations

from typing import Any

from democollect.recipes import Recipe
from democollect.tasks.conditions.base import Condition

CONDITIONS: dict[str, type[Condition]] = {}


def register(cls: type[Condition]) -> type[Condition]:
    """Class decorator: make `cls` the condition of `cls.type` (one class per type)."""
    if cls.type in CONDITIONS and CONDITIONS[cls.type] is not cls:
        raise ValueError(f"success condition type {cls.type!r} registered twice")
    CONDITIONS[cls.type] = cls
    return cls


def build_condition(spec: Any, recipe: Recipe) -> Condition:
    """The condition object for a recipe's `success[]` entry; TypeError for an unknown type."""
    cls = CONDITIONS.get(getattr(spec, "type", None))
    if cls is None:
        known = ", ".join(sorted(CONDITIONS))
        raise TypeError(f"unknown success condition type {getattr(spec, 'type', spec)!r} (known: {known})")
    return cls(spec, recipe)
