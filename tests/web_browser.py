"""Headless Chromium for the web headset tests: Debian's `chromium` driven by Playwright
for Python (Playwright's own browser download is not used). A test that needs it is
skipped with a message naming what is missing, never silently."""

from __future__ import annotations

import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest


def require_browser() -> None:
    """Skip, naming the package, when Chromium or Playwright is missing."""
    from democollect.web.browser import missing

    what = missing()
    if what is not None:
        pytest.skip(f"web headset browser tests need {what}")


@contextmanager
def browser_page(width: int = 480, height: int = 360) -> Iterator[Any]:
    """A Playwright page in headless Chromium that accepts the station's self-signed certificate."""
    require_browser()
    from playwright.sync_api import sync_playwright

    from democollect.web.browser import launch

    with sync_playwright() as pw:
        browser = launch(pw)
        try:
            context = browser.new_context(ignore_https_errors=True, viewport={"width": width, "height": height})
            page = context.new_page()
            errors: list[str] = []
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.errors = errors  # type: ignore[attr-defined]
            yield page
        finally:
            browser.close()


@dataclass
class WebSession:
    """A `record` session with the web headset, running in a thread of the test."""

    access: Any = None
    manager: Any = None
    summary: Any = None
    error: BaseException | None = None
    events: list[str] = field(default_factory=list)
    ready: threading.Event = field(default_factory=threading.Event)
    thread: threading.Thread | None = None

    @property
    def url(self) -> str:
        return self.access.urls[0]


# Headless Chromium draws with SwiftShader on the CPU: on a loaded machine a few frames a
# second, with gaps past the recipe's 0.25 s deadman. The tests of the page are not tests of
# the deadman, so their station allows this much between goals.
BROWSER_LINK_TIMEOUT_S = 2.0


@contextmanager
def web_record_session(out_dir: Path, episodes: int = 1, task: str = "stack_blocks",
                       link_timeout_s: float = BROWSER_LINK_TIMEOUT_S, **options: Any) -> Iterator[WebSession]:
    """`democollect record --headset web` on 127.0.0.1, any free port, in a thread; quits on exit."""
    from democollect.recipes import load_recipe, parse_recipe
    from democollect.session import run_record

    base = load_recipe(task)
    data = base.model_dump(mode="json", exclude={"source"})
    data["safety"]["link_timeout"] = link_timeout_s
    recipe = parse_recipe(data, source=f"<{task}, link_timeout {link_timeout_s} s>")
    s = WebSession()

    def on_web(access: Any) -> None:
        s.access = access
        if s.manager is not None:
            s.ready.set()

    def on_manager(manager: Any) -> None:
        s.manager = manager
        if s.access is not None:
            s.ready.set()

    def run() -> None:
        try:
            s.summary = run_record(recipe, headset="web", host="127.0.0.1", web_port=0, episodes=episodes,
                                   out_dir=out_dir, on_web=on_web, on_manager=on_manager, on_event=s.events.append,
                                   reset_time_s=0.2, **options)
        except BaseException as e:  # noqa: BLE001 - re-raised in the test
            s.error = e
        finally:
            s.ready.set()

    s.thread = threading.Thread(target=run, name="web-record", daemon=True)
    s.thread.start()
    assert s.ready.wait(120), "the station did not start"
    if s.error is not None:
        raise s.error
    try:
        yield s
    finally:
        if s.thread.is_alive() and s.manager is not None:
            s.manager.submit("quit")
        s.thread.join(60)
