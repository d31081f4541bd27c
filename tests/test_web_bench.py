"""`democollect bench web` runs both halves and reports the page's round trips beside the
UDP simulated headset's (behaviour only: the figures themselves are docs/benchmarks.md's)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.web_browser import require_browser


def test_bench_web_times_the_page_and_the_udp_headset(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    require_browser()
    monkeypatch.setenv("DEMOCOLLECT_CERT_DIR", str(tmp_path / "cert"))
    run = subprocess.run([sys.executable, "-m", "democollect.cli", "bench", "web", "--duration", "4", "--json"],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    r = json.loads(run.stdout[run.stdout.index("{"):])
    web, udp = r["web"], r["udp"]
    # round trips made and goals taken (how many in the 4 s is the machine's: a loaded one draws few frames)
    assert web["round_trips"] > 0 and web["goals_received"] > 0 and web["malformed"] == 0 and web["refused"] == 0
    assert web["rtt_ms_p50"] > 0 and web["rtt_ms_p99"] >= web["rtt_ms_p50"]
    assert udp["rtt_ms_p50"] > 0 and udp["goals_applied_ratio"] > 0.5
    assert r["rtt_p50_ratio_web_to_udp"] == pytest.approx(web["rtt_ms_p50"] / udp["rtt_ms_p50"])
