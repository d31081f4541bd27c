"""The `democollect` command on bad input: a one-line error and a non-zero exit, never a traceback.

Every case runs the installed command in a subprocess, as a user would. The verbs that
read files get a missing path, an empty file, a text file, a recording cut in half, an
MCAP file of another program and a folder without recordings; none may change its input.
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import os
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from mcap.reader import make_reader
from mcap.writer import Writer

from democollect.episodes import channels as ch
from democollect.episodes.recorder import Recorder
from democollect.link.stats import RECORDED_COUNTERS
from democollect.recipes import RECIPES_DIR

_SCRIPT = Path(sys.executable).with_name("democollect")
CLI = [str(_SCRIPT)] if _SCRIPT.exists() else [sys.executable, "-m", "democollect.cli"]
T0 = 1_700_000_000_000_000_000
MS = 1_000_000
INPUTS = ("missing", "empty", "text", "truncated", "foreign", "empty_dir")
FILE_VERBS = ("inspect", "recover", "export", "replay", "plot")


def _run(*args: str, cwd: Path | None = None, env: dict[str, str] | None = None,
         timeout: float = 60) -> subprocess.CompletedProcess:
    return subprocess.run([*CLI, *args], capture_output=True, text=True, timeout=timeout, cwd=cwd,
                          env={**os.environ, "HF_HUB_OFFLINE": "1", **(env or {})}, stdin=subprocess.DEVNULL)


def _error_lines(result: subprocess.CompletedProcess) -> list[str]:
    """stderr without pybullet's banner (printed by pybullet itself at import)."""
    return [line for line in result.stderr.splitlines() if line.strip() and not line.startswith("pybullet build time")]


def _assert_clean_error(result: subprocess.CompletedProcess, max_lines: int = 1) -> str:
    """A non-zero exit, no traceback, and one error line (click usage errors add their usage lines)."""
    output = result.stdout + result.stderr
    assert result.returncode != 0, output
    assert "Traceback" not in output, output
    lines = _error_lines(result)
    errors = [line for line in lines if line.lower().startswith("error:")]
    assert len(errors) == 1, output
    if result.returncode == 2:  # click: "Usage: ...", "Try '... --help' ...", then the error
        assert len(lines) <= 3, output
    else:
        assert result.returncode == 1 and len(lines) <= max_lines, output
    return errors[0]


def _tree_digest(root: Path) -> dict[str, str]:
    """Relative path -> sha256 of every file under root (folders as 'dir')."""
    return {
        str(p.relative_to(root)): "dir" if p.is_dir() else hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(root.rglob("*"))
    }


def _stats(i: int) -> dict:
    return dict.fromkeys(RECORDED_COUNTERS, i)


def _make_inputs(root: Path) -> dict[str, Path]:
    root.mkdir()
    paths = {name: root / f"{name}.mcap" for name in INPUTS}
    paths["text"] = root / "notes.txt"
    paths["empty_dir"] = root / "nothing_here"
    paths["empty"].write_bytes(b"")
    paths["text"].write_text("these are not the recordings you are looking for\n")
    paths["empty_dir"].mkdir()
    (paths["empty_dir"] / "readme.txt").write_text("no recordings\n")
    # A real recording (the recorder writes in chunks, so it is cut mid-file), then cut in half.
    whole = root / "whole.mcap"
    rec = Recorder(whole, {"task": "stack_blocks", "start_time_ns": str(T0)}, flush_interval_s=0.05)
    for i in range(300):
        rec.log(ch.LINK_STATS, _stats(i), T0 + i * 10 * MS)
    rec.close({"stop_time_ns": str(T0 + 3000 * MS), "label": "success"})
    data = whole.read_bytes()
    with open(whole, "rb") as f:  # cut between the end of the chunks and the footer: messages, no summary
        chunks_end = max(c.chunk_start_offset + c.chunk_length for c in make_reader(f).get_summary().chunk_indexes)
    paths["truncated"].write_bytes(data[: chunks_end + (len(data) - chunks_end) // 2])
    whole.unlink()
    with open(paths["foreign"], "wb") as f:  # another program's MCAP: its own schema, topic, library
        writer = Writer(f)
        writer.start(profile="", library="someone-elses-logger 2.1")
        schema = writer.register_schema("acme.Temperature", "jsonschema", b'{"type": "object"}')
        channel = writer.register_channel("/thermometer", "json", schema)
        for i in range(20):
            writer.add_message(channel, T0 + i * MS, b'{"celsius": 21.5}', T0 + i * MS)
        writer.finish()
    return paths


@pytest.fixture(scope="module")
def bad_inputs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    return _make_inputs(tmp_path_factory.mktemp("bad") / "inputs")


def _args(verb: str, path: Path, out_dir: Path) -> list[str]:
    if verb == "export":
        return ["export", "--in", str(path), "--out", str(out_dir / "dataset")]
    return [verb, str(path)]


@pytest.fixture(scope="module")
def lerobot_spy(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder with a `lerobot` package that, imported, leaves a mark (at $LEROBOT_SPY_MARK) and fails."""
    root = tmp_path_factory.mktemp("spy")
    (root / "lerobot").mkdir()
    (root / "lerobot" / "__init__.py").write_text(
        "import os\nopen(os.environ['LEROBOT_SPY_MARK'], 'a').write('imported')\n"
        "raise ImportError('the test spy of lerobot')\n")
    return root


@pytest.mark.parametrize("verb", FILE_VERBS)
@pytest.mark.parametrize("kind", INPUTS)
def test_a_bad_input_is_a_short_error_and_is_left_alone(verb: str, kind: str, bad_inputs: dict[str, Path],
                                                        lerobot_spy: Path, tmp_path: Path) -> None:
    path = bad_inputs[kind]
    root = path.parent
    before = _tree_digest(root)
    env = None
    if verb == "export":  # a lerobot that says when it is imported: rejecting bad input must not wait for it
        env = {"PYTHONPATH": os.pathsep.join(filter(None, [str(lerobot_spy), os.environ.get("PYTHONPATH")])),
               "LEROBOT_SPY_MARK": str(tmp_path / "lerobot_imported")}
    result = _run(*_args(verb, path, tmp_path), env=env)
    output = result.stdout + result.stderr
    assert "Traceback" not in output, output
    after = _tree_digest(root)
    if verb == "inspect" and kind in ("empty", "truncated"):
        # inspect reports what an unfinished recording holds, and says to recover it
        assert result.returncode in (0, 1), output
        assert "democollect recover" in output
        assert after == before
    elif verb == "recover" and kind == "truncated":
        # recovering a cut recording is what recover is for: the source stays as it was
        assert result.returncode == 0, output
        copy = root / "truncated.recovered.mcap"
        assert copy.is_file()
        copy.unlink()
        assert _tree_digest(root) == before
    else:
        line = _assert_clean_error(result)
        assert len(line) < 400, line
        assert after == before, "the command changed or added files next to its input"
    assert not (tmp_path / "dataset").exists()
    if verb == "export":  # (checked by what was imported, not by how long a loaded machine took)
        assert not (tmp_path / "lerobot_imported").exists(), "export imported lerobot before rejecting its input"


def test_inspect_of_a_text_file_is_one_line(bad_inputs: dict[str, Path]) -> None:
    result = _run("inspect", str(bad_inputs["text"]))
    assert result.returncode == 1 and result.stdout == ""
    assert _error_lines(result) == [f"error: {bad_inputs['text']} is not an MCAP file (it does not start with the MCAP magic)"]


def test_inspect_of_another_programs_mcap_says_so(bad_inputs: dict[str, Path]) -> None:
    line = _assert_clean_error(_run("inspect", str(bad_inputs["foreign"]), "--json"))
    assert "someone-elses-logger" in line and "not a democollect recording" in line


def test_record_out_naming_a_file(tmp_path: Path) -> None:
    existing = tmp_path / "notes.txt"
    existing.write_text("keep me\n")
    line = _assert_clean_error(_run("record", "--out", str(existing), "--headset", "sim", "--episodes", "1"))
    assert str(existing) in line
    # a file further up the path is found when the task folder is made
    line = _assert_clean_error(_run("record", "--out", str(existing / "sub"), "--task", "pick_place",
                                    "--headset", "sim", "--episodes", "1"))
    assert "Not a directory" in line
    assert existing.read_text() == "keep me\n" and sorted(tmp_path.iterdir()) == [existing]


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.skipif(importlib.util.find_spec("frankapy") is not None, reason="FrankaPy is installed here")
def test_a_missing_hardware_library_says_what_to_install(tmp_path: Path) -> None:
    started = time.monotonic()
    result = _run("teleop", "--task", "franka_template", "--host", "127.0.0.1", "--port", str(_free_port()),
                  cwd=tmp_path, timeout=120)
    took = time.monotonic() - started
    line = _assert_clean_error(result)
    assert "FrankaPy" in line and "docs/hardware.md" in line
    assert "listening" not in result.stdout + result.stderr
    assert list(tmp_path.iterdir()) == []
    # at once: no longer than the same command refused earlier on, for a port in use, in this run
    # (not a fixed number of seconds: a loaded machine starts Python slowly)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as taken:
        taken.bind(("127.0.0.1", 0))
        started = time.monotonic()
        refused = _run("teleop", "--task", "franka_template", "--host", "127.0.0.1",
                       "--port", str(taken.getsockname()[1]), cwd=tmp_path, timeout=120)
        baseline = time.monotonic() - started
    assert "already in use" in _assert_clean_error(refused)
    assert took < 2 * baseline + 5, f"{took:.1f} s to say what to install; {baseline:.1f} s to refuse a port in use"


@pytest.mark.parametrize("verb", ["teleop", "record"])
def test_a_port_in_use_names_the_port_and_the_option(verb: str, tmp_path: Path) -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as taken:
        taken.bind(("127.0.0.1", 0))
        port = taken.getsockname()[1]
        extra = ["--out", str(tmp_path / "recordings")] if verb == "record" else []
        result = _run(verb, "--host", "127.0.0.1", "--port", str(port), *extra, timeout=30)
    line = _assert_clean_error(result)
    assert f"127.0.0.1:{port}" in line and "already in use" in line and "--port" in line
    assert "listening" not in result.stdout + result.stderr
    assert not (tmp_path / "recordings").exists()


# --- recipes: names, paths and folders ------------------------------------------------------


def _custom_recipe(folder: Path, name: str, base: str = "pick_place") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    data = yaml.safe_load((RECIPES_DIR / f"{base}.yaml").read_text())
    data["name"] = name
    path = folder / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def test_recipes_lists_the_shipped_ones() -> None:
    result = _run("recipes", "--json")
    assert result.returncode == 0, result.stderr
    found = {r["name"]: r for r in json.loads(result.stdout)["recipes"]}
    for name in ("stack_blocks", "pick_place", "franka_template"):
        assert found[name]["origin"] == "built-in"
        assert Path(found[name]["path"]).is_file()
    text = _run("recipes").stdout
    assert all(name in text for name in ("stack_blocks", "pick_place", "franka_template"))


def test_recipes_folders_add_tasks_and_say_where_from(tmp_path: Path) -> None:
    _custom_recipe(tmp_path / "mine", "my_task")
    _custom_recipe(tmp_path / "team", "team_task")
    result = _run("recipes", "--recipes", str(tmp_path / "mine"), "--json",
                  env={"DEMOCOLLECT_RECIPES": str(tmp_path / "team")})
    assert result.returncode == 0, result.stderr
    found = {r["name"]: r for r in json.loads(result.stdout)["recipes"]}
    assert found["my_task"]["origin"] == "--recipes"
    assert found["team_task"]["origin"] == "$DEMOCOLLECT_RECIPES"
    assert found["stack_blocks"]["origin"] == "built-in"


def test_task_as_a_path_from_another_folder(tmp_path: Path) -> None:
    _custom_recipe(tmp_path / "elsewhere", "copied_task")
    (tmp_path / "here").mkdir()
    result = _run("sim", "--task", "../elsewhere/copied_task.yaml", "--episodes", "1", "--json", cwd=tmp_path / "here")
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["task"] == "copied_task"


def test_task_name_from_a_recipes_folder(tmp_path: Path) -> None:
    folder = tmp_path / "recipes"
    _custom_recipe(folder, "custom_name")
    result = _run("sim", "--recipes", str(folder), "--recipe", "custom_name", "--episodes", "1", "--json")
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["task"] == "custom_name"


def test_an_unknown_task_lists_the_known_ones(tmp_path: Path) -> None:
    line = _assert_clean_error(_run("sim", "--task", "no_such_task", "--episodes", "1"))
    assert "no_such_task" in line and "stack_blocks" in line
    line = _assert_clean_error(_run("sim", "--task", str(tmp_path / "missing.yaml"), "--episodes", "1"))
    assert "missing.yaml" in line


def test_a_recipes_folder_must_exist(tmp_path: Path) -> None:
    _assert_clean_error(_run("recipes", "--recipes", str(tmp_path / "nope")))


def test_the_error_handler_keeps_bugs_loud() -> None:
    """Not every exception is a user error: a bug must keep its traceback."""
    from democollect.errors import DemocollectError, user_message

    assert user_message(DemocollectError("x is wrong; do y")) == "x is wrong; do y"
    assert user_message(FileNotFoundError(2, "No such file or directory", "a.mcap")) == "a.mcap: No such file or directory"
    assert user_message(KeyError("oops")) is None and user_message(TypeError("bug")) is None
    assert user_message(OSError(5, "Input/output error")) is None


def test_the_truncated_input_is_a_cut_recording(bad_inputs: dict[str, Path], tmp_path: Path) -> None:
    """The cut file above is what its name says: an unfinished recording with messages."""
    cut = tmp_path / "cut.mcap"
    shutil.copy(bad_inputs["truncated"], cut)
    result = _run("inspect", str(cut), "--json")
    assert result.returncode == 0, result.stderr
    info = json.loads(result.stdout)
    assert info["complete"] is False and info["task"] == "stack_blocks" and info["messages"] > 0
