"""Where the files that ship with democollect are: the recipes and the JSON Schemas.

A wheel carries them inside the package (`democollect/bundled/recipes`,
`democollect/bundled/schemas`, mapped from the repository's top-level `recipes/` and
`schemas/` at build time, see setup.py); a source checkout or an editable install reads the
top-level folders themselves. Both are found through `importlib.resources`, so an installed
democollect runs from any directory.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def _bundled(name: str) -> Path:
    packaged = Path(str(resources.files("democollect"))) / "bundled" / name
    if packaged.is_dir():
        return packaged
    # Source checkout / editable install: the repository's own top-level folder.
    return Path(str(resources.files("democollect"))).parent / name


def recipes_dir() -> Path:
    """The folder of the recipes that ship with democollect."""
    return _bundled("recipes")


def schemas_dir() -> Path:
    """The folder of the JSON Schemas that ship with democollect (`link/`, `mcap/`)."""
    return _bundled("schemas")
