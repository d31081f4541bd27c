"""`democollect bench web`: the round trip through the web headset page on loopback, beside
the UDP simulated headset's in the same run.

First the UDP figure: `bench latency`'s run (a simulated headset in its own process, v1
over UDP, the station tracking the same N objects). Then the page: the station serves it
(`--headset web`, TLS, the pairing code) and headless Chromium runs it, sending a goal
every rendered frame from its desktop gizmo; the page times each round trip from the
station's echo of its sender time (docs/protocol.md, section 9) - browser WebSocket,
TLS, the station's loop and back, the page's JavaScript included.
"""

from __future__ import annotations

import threading
import time
from typing import Any

import numpy as np

from democollect.bench.latency_bench import _bench_latency, recipe_with_objects
from democollect.link.messages import EpisodeState, EpisodeStatus

WARMUP_S = 2.0  # the page's first frames (shader compiles) are not timed
VIEWPORT = {"width": 320, "height": 240}  # drawn on the CPU (SwiftShader): small keeps the frame rate up


def bench_web(objects: int = 4, duration_s: float = 20.0, rate_hz: float = 90.0) -> dict[str, Any]:
    """The page's round trip and the UDP simulated headset's, measured one after the other."""
    from democollect.web.browser import BrowserMissing, missing

    what = missing()
    if what is not None:
        raise BrowserMissing(f"bench web needs {what}")
    udp = _bench_latency(objects, rate_hz, duration_s, flood=False, objects_source="truth")
    web = _page_round_trips(objects, duration_s)
    return {
        "objects": objects,
        "duration_s": duration_s,
        "web": web,
        "udp": {k: udp[k] for k in ("rtt_ms_p50", "rtt_ms_p99", "headset_rate_hz_mean", "goals_applied_ratio")},
        "rtt_p50_ratio_web_to_udp": _ratio(web["rtt_ms_p50"], udp["rtt_ms_p50"]),
        "rtt_p99_ratio_web_to_udp": _ratio(web["rtt_ms_p99"], udp["rtt_ms_p99"]),
    }


def _ratio(a: float | None, b: float | None) -> float | None:
    return a / b if a is not None and b else None


def _page_round_trips(objects: int, duration_s: float) -> dict[str, Any]:
    from playwright.sync_api import sync_playwright

    from democollect.session import open_station
    from democollect.web.browser import launch

    recipe = recipe_with_objects(objects)
    with open_station(recipe, seed=0, host="127.0.0.1", headset="web", web_port=0) as station:
        station.publish_episode(EpisodeStatus(state=EpisodeState.RECORDING, index=1))  # goals are applied
        stop = threading.Event()

        def loop() -> None:
            while not stop.is_set():
                station.step(time.monotonic() + 0.05)

        runner = threading.Thread(target=loop, name="bench-web-station", daemon=True)
        runner.start()
        try:
            with sync_playwright() as pw:
                browser = launch(pw)
                try:
                    page = browser.new_context(ignore_https_errors=True, viewport=VIEWPORT).new_page()
                    page.goto(station.transport.access.urls[0])
                    page.wait_for_function("window.democollect && window.democollect.ready && "
                                           "window.democollect.state.update", timeout=120_000)
                    page.wait_for_timeout(WARMUP_S * 1000)
                    probe = ("[window.democollect.link.rtts.length, window.democollect.link.framesSent, "
                             "window.democollect.frameStats.renderMs, window.democollect.link.rtts]")
                    start = page.evaluate(probe)
                    page.wait_for_timeout(duration_s * 1000)
                    end = page.evaluate(probe)
                finally:
                    browser.close()
        finally:
            stop.set()
            runner.join(5.0)
        rtts = np.asarray(end[3][start[0]:], dtype=float)
        frames = end[1] - start[1]
        link = station.transport.stats
        st = station.stats
        return {
            "rtt_ms_p50": float(np.percentile(rtts, 50)) if rtts.size else None,
            "rtt_ms_p99": float(np.percentile(rtts, 99)) if rtts.size else None,
            "round_trips": int(rtts.size),
            "page_frames_per_s": frames / duration_s,
            "page_draw_ms_mean": (end[2] - start[2]) / frames if frames else None,  # renderer.render() per frame
            "goals_received": st.goals_received,
            "malformed": link.malformed,
            "refused": station.transport.web.refused,
            "viewport": f"{VIEWPORT['width']}x{VIEWPORT['height']}",
        }
