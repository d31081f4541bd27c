"""The `democollect` command as a user runs it: help, sim, errors, a headset in another process."""

import json
import socket
import subprocess
import sys
from pathlib import Path

import yaml

from democollect.recipes import RECIPES_DIR

CLI = [sys.executable, "-m", "democollect.cli"]


def _run(*args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([*CLI, *args], capture_output=True, text=True, timeout=timeout)


def test_help_lists_the_commands() -> None:
    out = _run("--help").stdout
    for command in ("record", "teleop", "headset", "sim", "inspect", "recover", "export", "replay", "plot", "bench"):
        assert command in out
    bench = _run("bench", "--help").stdout
    for name in ("sim", "latency", "record", "export"):
        assert name in bench


def test_sim_json() -> None:
    result = _run("sim", "--task", "pick_place", "--episodes", "1", "--seed", "3", "--json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["episodes"] == 1 and data["successes"] in (0, 1) and 0.0 <= data["success_rate"] <= 1.0


def test_a_bad_recipe_is_a_clear_error(tmp_path: Path) -> None:
    data = yaml.safe_load((RECIPES_DIR / "pick_place.yaml").read_text())
    data["objects"][0]["color"] = [2.0, 0.0, 0.0, 1.0]
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(data))
    result = _run("sim", "--task", str(bad), "--episodes", "1")
    assert result.returncode != 0
    assert str(bad) in result.stderr and "objects.0.color" in result.stderr


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_a_headset_in_another_process_drives_the_station() -> None:
    port = _free_port()
    station = subprocess.Popen(
        [*CLI, "teleop", "--task", "pick_place", "--headset", "udp", "--host", "127.0.0.1", "--port", str(port),
         "--duration", "15", "--json"],  # the headset starts once the station shows its pairing code
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    try:
        said = []
        while not any(line.startswith("pairing code: ") for line in said):  # the station shows it at start
            line = station.stderr.readline()
            assert line, "".join(said)
            said.append(line)
        code = next(line for line in said if line.startswith("pairing code: ")).split()[2]
        headset = _run("headset", "--station", f"127.0.0.1:{port}", "--task", "pick_place", "--duration", "4",
                       "--pairing-code", code, "--json", timeout=60)
        out, err = station.communicate(timeout=60)
    finally:
        if station.poll() is None:
            station.kill()
    assert headset.returncode == 0, headset.stderr
    h = json.loads(headset.stdout)
    # it drove the station and heard back (how many frames a loaded machine sends in the 4 s is its own)
    assert h["goals_sent"] > 0 and h["updates_received"] > 0
    assert station.returncode == 0, err
    s = json.loads(out[out.index("{"):])
    assert s["goals_received"] >= 0.9 * h["goals_sent"]
    assert s["link"]["malformed"] == 0
