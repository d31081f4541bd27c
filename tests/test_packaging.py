"""Every folder of the package is a regular package, so a wheel (find_packages) ships it."""

from __future__ import annotations

from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "democollect"


def test_every_package_folder_has_an_init() -> None:
    folders = [d for d in PACKAGE.rglob("*") if d.is_dir() and d.name != "__pycache__" and any(d.glob("*.py"))]
    missing = [str(d.relative_to(PACKAGE.parent)) for d in folders if not (d / "__init__.py").is_file()]
    assert not missing, f"folders without __init__.py (left out of the wheel): {missing}"


def test_the_web_headset_page_ships_in_the_package_and_is_built_from_web() -> None:
    static = PACKAGE / "web" / "static"
    for name in ("index.html", "app.js", "xr-emulator.js", "style.css"):
        assert (static / name).is_file(), f"{name} is not built: cd web && npm ci && npm run build"
    root = PACKAGE.parent
    # the HTML and CSS shipped are web/'s own (the bundles are esbuild's output of web/src)
    for name in ("index.html", "style.css"):
        assert (static / name).read_bytes() == (root / "web" / name).read_bytes(), f"{name}: rebuild (npm run build)"
    assert (root / "web" / "package-lock.json").is_file()  # the build is reproducible from the lock
    setup = (root / "setup.py").read_text()
    assert '"democollect.web": ["static/*.html", "static/*.js", "static/*.css"]' in setup
