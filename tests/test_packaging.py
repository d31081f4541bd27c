"""Every folder of the package is a regular package, so a wheel (find_packages) ships it."""

from __future__ import annotations

from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "democollect"


def test_every_package_folder_has_an_init() -> None:
    folders = [d for d in PACKAGE.rglob("*") if d.is_dir() and d.name != "__pycache__" and any(d.glob("*.py"))]
    missing = [str(d.relative_to(PACKAGE.parent)) for d in folders if not (d / "__init__.py").is_file()]
    assert not missing, f"folders without __init__.py (left out of the wheel): {missing}"
