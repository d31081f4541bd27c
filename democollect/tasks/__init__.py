"""Tasks as objects (as panda-gym composes a Robot and a Task): a recipe's layout, success
conditions and plan hints in one place. Pure numpy; imports only recipes and geometry.

    Task(recipe)             sample_layout / layout(seed), evaluate / is_success, plan
    layout.py                the random draws of a layout (objects, targets, relative_to)
    conditions/              one module per success condition type, registered by type
    plan.py, hints.py        the scripted operator's steps and place spots
"""

from democollect.tasks.conditions import CONDITIONS, Condition, build_condition, register
from democollect.tasks.hints import PlaceSpot
from democollect.tasks.layout import Layout
from democollect.tasks.plan import PlaceStep
from democollect.tasks.shapes import half_height, size_of
from democollect.tasks.task import ConditionResult, Task

__all__ = [
    "CONDITIONS", "Condition", "ConditionResult", "Layout", "PlaceSpot", "PlaceStep", "Task",
    "build_condition", "half_height", "register", "size_of",
]
