"""Success conditions, one module per type, registered by the type name a recipe uses.

A new type: a `Condition` subclass in its own module here, decorated with `@register`,
imported below (and its recipe model in recipes.py's `SuccessCondition`).
"""

from democollect.tasks.conditions.base import Condition
from democollect.tasks.conditions.near import Near  # importing a type registers it
from democollect.tasks.conditions.on_top import OnTop
from democollect.tasks.conditions.registry import CONDITIONS, build_condition, register

__all__ = ["CONDITIONS", "Condition", "Near", "OnTop", "build_condition", "register"]
