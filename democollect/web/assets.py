"""The built page the station serves: democollect/web/static (built from the repository's
web/ folder by `npm run build`, and checked in, so a Python install needs no Node)."""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path

CONTENT_TYPES = {
    ".html": "text/html; charset=utf-8",
    ".js": "text/javascript; charset=utf-8",
    ".css": "text/css; charset=utf-8",
    ".json": "application/json",
    ".png": "image/png",
    ".svg": "image/svg+xml",
    ".ico": "image/x-icon",
}


def static_dir() -> Path:
    """The folder of the page's built files (inside the package: wheel and checkout alike)."""
    return Path(str(resources.files("democollect"))) / "web" / "static"


@dataclass(frozen=True)
class Asset:
    """One file of the page, read into memory."""

    body: bytes
    content_type: str


def load_assets(folder: Path | None = None) -> dict[str, Asset]:
    """Every file of the page by its URL path ("/" is index.html); raises FileNotFoundError
    when the page was never built."""
    folder = static_dir() if folder is None else folder
    index = folder / "index.html"
    if not index.is_file():
        raise FileNotFoundError(f"the web headset page is not built: {index} is missing (cd web && npm ci && npm run build)")
    out: dict[str, Asset] = {}
    for path in sorted(folder.rglob("*")):
        if path.is_file() and path.suffix in CONTENT_TYPES:
            url = "/" + path.relative_to(folder).as_posix()
            out[url] = Asset(path.read_bytes(), CONTENT_TYPES[path.suffix])
    out["/"] = out["/index.html"]
    return out
