"""Operators: who drives the goal pose — a scripted stand-in for a person, or a person.

`make_operator(name, recipe, seed)` builds one by name; "scripted" is the simulated human.
"""

from __future__ import annotations

from collections.abc import Callable

from democollect.errors import DemocollectError
from democollect.operators.base import Operator, OperatorAction, OperatorObservation
from democollect.operators.scripted import ScriptedOperator
from democollect.operators.wander import WanderOperator
from democollect.recipes import Recipe

OPERATORS: dict[str, Callable[[Recipe, int], Operator]] = {
    "scripted": ScriptedOperator,
    "wander": WanderOperator,  # steady plausible goals, no task: benchmarks and link tests
}


class UnknownOperatorError(DemocollectError, ValueError):
    """No operator is registered under the name asked for."""


def make_operator(name: str, recipe: Recipe, seed: int = 0) -> Operator:
    """The operator registered under `name`, for this recipe and seed."""
    try:
        factory = OPERATORS[name]
    except KeyError:
        raise UnknownOperatorError(f"unknown operator {name!r} (known: {', '.join(sorted(OPERATORS))})") from None
    return factory(recipe, seed)


__all__ = ["OPERATORS", "Operator", "OperatorAction", "OperatorObservation", "ScriptedOperator", "make_operator"]
