"""Headless Chromium for the web headset's benchmark and tests: Debian's `chromium`
package driven by Playwright for Python (Playwright's own browser download is not used).
WebGL runs on SwiftShader (the CPU): no GPU is needed."""

from __future__ import annotations

import shutil

from democollect.errors import DemocollectError

CHROMIUM_CANDIDATES = ("/usr/bin/chromium", "chromium", "chromium-browser")
CHROMIUM_ARGS = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"]
MISSING_CHROMIUM = "Debian's 'chromium' package (apt-get install -y chromium)"
MISSING_PLAYWRIGHT = "the 'playwright' Python package (pip install playwright; its own browser download is not needed)"


class BrowserMissing(DemocollectError):
    """Chromium or Playwright is not installed."""


def chromium_executable() -> str | None:
    """The path of an installed Chromium, or None."""
    for candidate in CHROMIUM_CANDIDATES:
        found = shutil.which(candidate)
        if found:
            return found
    return None


def missing() -> str | None:
    """What of the two is missing (a sentence naming the package), or None."""
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return MISSING_PLAYWRIGHT
    if chromium_executable() is None:
        return MISSING_CHROMIUM
    return None


def launch(playwright):  # noqa: ANN001, ANN201 - a Playwright instance; a Browser
    """Headless Chromium from `playwright` (sync API); BrowserMissing when it is not installed."""
    exe = chromium_executable()
    if exe is None:
        raise BrowserMissing(f"needs {MISSING_CHROMIUM}")
    return playwright.chromium.launch(executable_path=exe, headless=True, args=CHROMIUM_ARGS)
