"""What the headset and the recording are told about each object of a recipe."""

from __future__ import annotations

from democollect.link.messages import ObjectDescriptor
from democollect.recipes import Recipe


def object_descriptors(recipe: Recipe) -> dict[str, ObjectDescriptor]:
    """Type, size, colour and name of every object and target, by key."""
    out = {o.key: ObjectDescriptor(o.type, tuple(o.size), tuple(o.color), o.display_name) for o in recipe.objects}
    out.update({t.key: ObjectDescriptor(t.type, tuple(t.size), tuple(t.color), t.name or t.key) for t in recipe.targets})
    return out
