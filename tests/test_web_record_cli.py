"""`democollect record --task stack_blocks --headset web` as a user runs it: the command
prints the page's URL (with the pairing code) and the certificate's fingerprint; headless
Chromium opens the URL, starts an episode and drives the arm with the desktop gizmo's keys;
the episode exports to LeRobot and replays like the others. Real processes, real sockets.

The recipe is the shipped stack_blocks with a 2 s deadman (tests/web_browser.py says why:
headless Chromium draws on the CPU, a few frames a second on a loaded machine)."""

from __future__ import annotations

import json
import re
import socket
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import yaml

from democollect.episodes import channels as ch
from democollect.episodes.reader import read_episode
from democollect.recipes import RECIPES_DIR
from tests.web_browser import BROWSER_LINK_TIMEOUT_S, browser_page

CLI = [sys.executable, "-m", "democollect.cli"]


def _free_tcp_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_record_with_the_web_headset_then_export_and_replay(tmp_path: Path, monkeypatch) -> None:  # noqa: ANN001
    monkeypatch.setenv("DEMOCOLLECT_CERT_DIR", str(tmp_path / "cert"))
    out = tmp_path / "recordings"
    recipe = yaml.safe_load((RECIPES_DIR / "stack_blocks.yaml").read_text())
    recipe["safety"]["link_timeout"] = BROWSER_LINK_TIMEOUT_S
    task = tmp_path / "stack_blocks.yaml"
    task.write_text(yaml.safe_dump(recipe))
    port = _free_tcp_port()
    station = subprocess.Popen(
        [*CLI, "record", "--task", str(task), "--headset", "web", "--host", "127.0.0.1", "--web-port", str(port),
         "--episodes", "1", "--out", str(out), "--json"],
        stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    said: list[str] = []
    found = threading.Event()

    def read_stderr() -> None:
        for line in station.stderr:  # type: ignore[union-attr]
            said.append(line)
            if "pairing code" in line:
                found.set()

    reader = threading.Thread(target=read_stderr, daemon=True)
    reader.start()
    try:
        assert found.wait(120), "".join(said)
        text = "".join(said)
        url = re.search(r"open (https://127\.0\.0\.1:\d+/\?token=[0-9A-Z]{4}-[0-9A-Z]{4}) on the headset", text).group(1)
        assert re.search(r"certificate SHA-256 ([0-9A-F]{2}:){31}[0-9A-F]{2} \(made now", text)
        with browser_page() as page:
            page.goto(url)
            page.wait_for_function("window.democollect && window.democollect.ready && window.democollect.state.update",
                                   timeout=60_000)
            for _ in range(10):  # s until the station has heard goals and starts the episode
                page.keyboard.press("s")
                try:
                    page.wait_for_function("window.democollect.state.update.episode.state === 'recording'", timeout=5000)
                    break
                except Exception:  # noqa: BLE001 - a Playwright timeout: not started yet, press again
                    continue
            # forward (world +x = three -z): held for its time and on until the goal is 5 cm on (each of a
            # loaded machine's few frames moves it at most 0.1 s worth), then the arm catches up with it
            z = page.evaluate("window.democollect.world.goal.position.z")
            page.keyboard.down("ArrowUp")
            page.wait_for_timeout(1200)
            page.wait_for_function(f"window.democollect.world.goal.position.z < {z - 0.05}", timeout=60_000)
            page.keyboard.up("ArrowUp")
            page.wait_for_function("window.democollect.world.hand.position.distanceTo(window.democollect.world.goal.position)"
                                   " < 0.01", timeout=60_000)
            page.keyboard.press("n")  # failure: labels and ends it (the blocks are not stacked)
            stdout, _ = station.communicate(timeout=90)
    finally:
        if station.poll() is None:
            station.kill()
            station.communicate()
    assert station.returncode == 0, "".join(said)
    result = json.loads(stdout[stdout.index("{"):])
    assert result["kept"] == 1, result
    (episode,) = [e for e in result["episodes"] if e["label"] != "empty"]
    assert episode["label"] == "failure"
    path = Path(episode["path"])
    ep = read_episode(path)
    goals = np.array([g["goal_pose"]["position"] for _t, g in ep.topic(ch.HEADSET_GOAL)])
    states = np.array([r["ee_pose"]["position"] for _t, r in ep.topic(ch.ROBOT_STATE)])
    assert goals[-1][0] - goals[0][0] > 0.03 and states[-1][0] - states[0][0] > 0.03  # forward, and the arm followed

    # (--keep-gappy: a loaded machine's stalls leave gaps in the camera stream, which the
    # exporter otherwise refuses; they are the machine's, not the web headset's)
    exported = subprocess.run([*CLI, "export", "--format", "lerobot", "--in", str(out / "stack_blocks"), "--out",
                               str(tmp_path / "dataset"), "--only", "all", "--keep-gappy", "--json"], capture_output=True, text=True,
                              timeout=600)
    assert exported.returncode == 0, exported.stderr
    assert (tmp_path / "dataset" / "meta" / "info.json").is_file()
    replayed = subprocess.run([*CLI, "replay", str(path), "--speed", "0", "--json"], capture_output=True, text=True,
                              timeout=600)
    assert replayed.returncode == 0, replayed.stderr
    r = json.loads(replayed.stdout[replayed.stdout.index("{"):])
    assert r["label"] == "failure" and r["commands"] > 10
    assert r["ee_max_mm"] < 1.0  # a sim recording replays exactly, the web headset's too
