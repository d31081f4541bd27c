"""Issue 18: what an operator sees and does while recording, tried as a new user would.

The waiting screen's figures, no success label without goals, numbering across sessions,
discard and re-record, and (on a real pty) keys with the simulated headset, `q`, Ctrl-C.
"""

from __future__ import annotations

import threading
import time
from pathlib import Path

import pytest

from democollect.episodes.reader import read_episode
from democollect.link.endpoint import HeadsetEndpoint
from democollect.link.messages import Buttons, HeadsetFrame
from democollect.recipes import load_recipe
from democollect.session import open_station, run_record
from democollect.session.manager import EpisodeManager, SessionConfig
from democollect.session.numbering import ControlRate, episode_number, next_episode_number
from tests.pty_session import PtySession
from tests.terminal_script import Terminal, ended, live, recording_for


class Headset(threading.Thread):
    """A headset on UDP loopback: holds the goal at the hand, or (`goals=False`) only says hello; until stopped."""

    def __init__(self, port: int, goals: bool = True, pairing=None) -> None:  # noqa: ANN001
        super().__init__(daemon=True)
        self.client = HeadsetEndpoint(("127.0.0.1", port), host="127.0.0.1", port=0, pairing=pairing)
        self.goals = goals
        self.stop = threading.Event()

    def run(self) -> None:
        last = None
        end = time.monotonic() + 300  # a hang guard only: the session stops it
        while not self.stop.is_set() and time.monotonic() < end:
            for u in self.client.poll():
                last = u
            valid = self.goals and last is not None
            self.client.send(HeadsetFrame(goal_pose=last.hand_pose if valid else HeadsetFrame().goal_pose,
                                          gripper_width=0.04, buttons=Buttons(), goal_valid=valid))
            time.sleep(1 / 90)
        self.client.close()


def _session(out: Path, terminal: Terminal, headset: bool | None = True, events=None, statuses=None):
    """A `record` session on UDP, run by `terminal`; `headset`: None none, False hello only, True goals."""
    recipe = load_recipe("pick_place")
    config = SessionConfig(out_dir=out, operator="test", headset="udp", reset_time_s=0.3)
    with open_station(recipe, host="127.0.0.1", port=0) as station:
        manager = EpisodeManager(station, config, should_stop=terminal.should_stop,
                                 on_event=None if events is None else events.append,
                                 on_status=None if statuses is None else statuses.append)
        terminal.manager = manager
        client = None
        if headset is not None:
            client = Headset(station.transport.address[1], goals=headset, pairing=station.transport.pairing)
            client.start()
        try:
            summary = manager.run()
        finally:
            if client is not None:
                client.stop.set()
                client.join(timeout=10)
    assert terminal.timed_out_at is None, f"the session never got to step {terminal.timed_out_at}: {summary}"
    return recipe, summary


def test_the_waiting_screen_shows_the_loop_rate_and_refuses_to_start_without_a_headset(tmp_path: Path) -> None:
    events: list[str] = []
    statuses: list[dict] = []
    refused = "no episode started: no headset is sending goals"
    refusal_at: list[int] = []  # how many statuses had been shown when the refusal was said

    def redrawn_after_the_refusal(m: EpisodeManager) -> bool:
        if not refusal_at and any(refused in e for e in events):
            refusal_at.append(len(statuses))
        return bool(refusal_at) and len(statuses) >= refusal_at[0] + 2

    # s once the loop has run a while; the session ends once the refusal is said and the panel redrawn since
    terminal = Terminal([(lambda m: m.control_rate.rate_hz() > 0 and m.station.stats.robot_time_s >= 0.8, "start_stop"),
                         (redrawn_after_the_refusal, None)])
    recipe, summary = _session(tmp_path, terminal, headset=None, events=events, statuses=statuses)
    assert summary.episodes == []  # s without a headset starts nothing
    assert any(refused in e for e in events)
    waiting = [s for s in statuses if s["state"] == "idle"][-1]
    # the control loop runs without a headset, and the panel says so: ticks counted, never more than
    # the control rate (how many a second a shared machine manages is no behaviour of the panel's)
    assert 0 < waiting["loop_hz"] <= 1.1 * recipe.rates.control_hz
    assert waiting["link"] == "waiting for a headset"
    assert "waiting for a headset" in waiting["next"]
    assert not list((tmp_path / "pick_place").glob("*.mcap"))


def _empty_episode(out: Path, events=None):  # noqa: ANN001, ANN202
    """The headset says hello (the link is live) but never sends a goal; the operator presses s, then y."""
    return _session(out, Terminal([(live, "start_stop"), (recording_for(0.8), "success"), (ended(1), None)]),
                    headset=False, events=events)


def test_an_episode_without_goals_is_labelled_empty_and_does_not_count(tmp_path: Path) -> None:
    events: list[str] = []
    _recipe, summary = _empty_episode(tmp_path, events)
    assert [e.label for e in summary.episodes] == ["empty"]
    assert summary.kept == []
    path = summary.episodes[0].path
    assert path is not None and read_episode(path).metadata["label"] == "empty"  # kept on disk, labelled empty
    assert any("labelled empty and does not count" in e for e in events)
    from democollect.episodes.inspect import inspect_dir

    assert inspect_dir(tmp_path)["totals"]["labels"]["empty"] == 1


def test_export_says_why_an_empty_episode_is_skipped(tmp_path: Path) -> None:
    pytest.importorskip("lerobot")
    from democollect.export.lerobot_export import ExportError, export_lerobot

    _empty_episode(tmp_path / "rec")
    with pytest.raises(ExportError) as err:
        export_lerobot([tmp_path / "rec"], tmp_path / "ds", only="all")
    assert "no headset goal reached the robot" in str(err.value)
    assert "headset was not connected" in str(err.value)


def test_discard_re_records_the_same_episode_number_and_layout(tmp_path: Path) -> None:
    events: list[str] = []
    # s, d: the re-recording starts by itself after the reset; then y, once the headset's goals move the robot
    terminal = Terminal([(live, "start_stop"), (recording_for(0.8), "discard"),
                         (recording_for(0.8, goals=True), "success"), (ended(2), None)])
    _recipe, summary = _session(tmp_path, terminal, events=events)
    assert [(e.index, e.label) for e in summary.episodes] == [(1, "discarded"), (1, "success")]
    assert summary.episodes[0].seed == summary.episodes[1].seed
    files = sorted((tmp_path / "pick_place").glob("*.mcap"))
    assert len(files) == 1 and episode_number(files[0]) == 1
    assert sum("episode 1: recording to" in e for e in events) == 2


def test_two_sessions_into_one_folder_continue_the_numbering(tmp_path: Path) -> None:
    recipe = load_recipe("stack_blocks")
    names = []
    for _session_no in range(2):
        summary = run_record(recipe, headset="sim", operator="scripted", episodes=1, out_dir=tmp_path,
                             time_limit_s=2.0, reset_time_s=0.0)
        assert len(summary.kept) == 1
        names.append(summary.kept[0].path.name)
    task_dir = tmp_path / "stack_blocks"
    assert [episode_number(Path(n)) for n in names] == [1, 2]
    assert len(list(task_dir.glob("episode_0001_*.mcap"))) == 1  # `plot DIR/episode_0001_*.mcap` names one file
    assert next_episode_number(task_dir) == 3
    # the second session's episode has the layout of its number, as the headset's operator does
    assert read_episode(task_dir / names[1]).metadata["seed"] == "1"


def test_control_rate_counts_ticks_of_robot_time() -> None:
    rate = ControlRate(window_s=1.0)
    for k in range(200):  # 100 Hz of ticks, each loop step seen twice
        rate.note(k // 2 * 0.01, k * 0.005)
    assert rate.rate_hz() == pytest.approx(100.0, rel=0.02)


# --- a real terminal -------------------------------------------------------------------------------


def _record_on_pty(tmp_path: Path, episodes: int = 3) -> PtySession:
    return PtySession(["record", "--task", "stack_blocks", "--headset", "sim", "--episodes", str(episodes),
                       "--out", str(tmp_path / "rec")], cwd=tmp_path)


def test_keys_work_with_the_sim_headset_and_q_quits(tmp_path: Path) -> None:
    s = _record_on_pty(tmp_path)
    try:
        s.expect(r"episode 1: recording to")
        assert "[q] quit" in s.text  # the keys row, with the simulated headset too
        s.send("d")
        s.expect(r"episode 1: discarded")
        s.expect(r"(?s)episode 1: discarded.*episode 1: recording to")  # re-recorded by itself
        s.send("q")
        assert s.wait() == 0
    finally:
        s.close()
    assert "Traceback" not in s.text
    files = list((tmp_path / "rec" / "stack_blocks").glob("*.mcap"))
    assert [episode_number(f) for f in files] == [1]  # the discarded take is gone; the quit one is kept


def test_ctrl_c_exits_130_quietly_and_keeps_the_episode(tmp_path: Path) -> None:
    s = _record_on_pty(tmp_path)
    try:
        s.expect(r"episode 1: recording to")
        time.sleep(1.0)
        s.ctrl_c()
        code = s.wait()
    finally:
        s.close()
    assert code == 130
    text = s.text
    assert "Traceback" not in text and "KeyboardInterrupt" not in text
    assert "interrupted (Ctrl-C)" in text
    # the panel that stays is drawn once: after the last redraw, one panel, in its final state
    final = s.raw.decode(errors="replace").rsplit("\x1b[2K", 1)[-1]
    assert final.count("democollect record stack_blocks") == 1 and "[done]" in final
    files = list((tmp_path / "rec" / "stack_blocks").glob("*.mcap"))
    assert len(files) == 1 and read_episode(files[0]).label in ("failure", "empty")


def test_ctrl_c_ends_teleop_with_130_and_its_summary(tmp_path: Path) -> None:
    s = PtySession(["teleop", "--task", "stack_blocks", "--headset", "sim"], cwd=tmp_path)
    try:
        s.expect(r"episode 1: started")
        s.ctrl_c()
        code = s.wait()
    finally:
        s.close()
    assert code == 130  # as the CLI promises for Ctrl-C, not 0 as if the run had finished
    assert "Traceback" not in s.text and "KeyboardInterrupt" not in s.text
    assert "interrupted (Ctrl-C)" in s.text and "goals_received" in s.text  # the summary is still printed


# Ctrl-C landing where CPython runs signal handlers: right after a C call returns, here just after a
# threading.Condition took its lock (queue.Queue.put in Recorder.log, many times a tick). A
# KeyboardInterrupt raised there leaves the lock held, and finishing the episode then waits for it
# forever: the command never exits. Run in a child process (a real SIGINT to itself; a hang is a timeout).
_CTRL_C_IN_A_LOCK = """
import os, signal, sys, threading
from pathlib import Path
from democollect.recipes import load_recipe
from democollect.session import open_station, sim_headset_thread
from democollect.session.manager import EpisodeManager, SessionConfig


def main(out):
    armed = []
    enter = threading.Condition.__enter__

    def enter_then_ctrl_c(self):
        taken = enter(self)
        if armed and threading.current_thread() is threading.main_thread():
            armed.clear()
            os.kill(os.getpid(), signal.SIGINT)  # its handler runs before this returns: the lock is held
        return taken

    threading.Condition.__enter__ = enter_then_ctrl_c
    recipe = load_recipe("pick_place")
    with open_station(recipe, host="127.0.0.1", port=0) as station:
        config = SessionConfig(out_dir=Path(out), episodes=3, operator="scripted", headset="sim", auto_start=True)
        manager = EpisodeManager(station, config, on_event=lambda e: armed.append(1) if "recording to" in e else None)
        with sim_headset_thread(recipe, station, "scripted", 0):
            summary = manager.run()
    print("interrupted", summary.interrupted, [str(e.label) for e in summary.episodes], flush=True)


if __name__ == "__main__":
    main(sys.argv[1])
"""


def test_ctrl_c_in_the_middle_of_a_recorder_call_still_ends_the_session(tmp_path: Path) -> None:
    import os
    import subprocess
    import sys

    script = tmp_path / "ctrl_c_in_a_lock.py"
    script.write_text(_CTRL_C_IN_A_LOCK)
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1]), "HF_HUB_OFFLINE": "1"}
    try:
        done = subprocess.run([sys.executable, str(script), str(tmp_path / "rec")], capture_output=True, text=True,
                              timeout=120, env=env, cwd=tmp_path)
    except subprocess.TimeoutExpired as e:
        raise AssertionError(f"the session never ended after Ctrl-C:\n{e.stderr}") from None
    assert done.returncode == 0, done.stderr[-3000:]
    # the episode cut short is kept, labelled failure (empty if no goal of it had reached the robot yet)
    assert any(f"interrupted True ['{label}']" in done.stdout for label in ("failure", "empty")), \
        done.stdout + done.stderr[-3000:]
