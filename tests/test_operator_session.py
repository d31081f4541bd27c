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


class Headset(threading.Thread):
    """A headset on UDP loopback: holds the goal at the hand, or (`goals=False`) only says hello."""

    def __init__(self, port: int, duration_s: float, goals: bool = True, pairing=None) -> None:  # noqa: ANN001
        super().__init__(daemon=True)
        self.client = HeadsetEndpoint(("127.0.0.1", port), host="127.0.0.1", port=0, pairing=pairing)
        self.duration_s, self.goals = duration_s, goals

    def run(self) -> None:
        last = None
        end = time.monotonic() + self.duration_s
        while time.monotonic() < end:
            for u in self.client.poll():
                last = u
            valid = self.goals and last is not None
            self.client.send(HeadsetFrame(goal_pose=last.hand_pose if valid else HeadsetFrame().goal_pose,
                                          gripper_width=0.04, buttons=Buttons(), goal_valid=valid))
            time.sleep(1 / 90)
        self.client.close()


def _session(out: Path, duration_s: float, terminal=(), headset: bool | None = True, events=None, statuses=None):
    """A `record` session on UDP for `duration_s`; `headset`: None none, False hello only, True goals."""
    recipe = load_recipe("pick_place")
    config = SessionConfig(out_dir=out, operator="test", headset="udp", reset_time_s=0.3)
    with open_station(recipe, host="127.0.0.1", port=0) as station:
        end = time.monotonic() + duration_s
        manager = EpisodeManager(station, config, should_stop=lambda: time.monotonic() > end,
                                 on_event=None if events is None else events.append,
                                 on_status=None if statuses is None else statuses.append)
        client = None
        if headset is not None:
            client = Headset(station.transport.address[1], duration_s, goals=headset, pairing=station.transport.pairing)
            client.start()
        for at, command in terminal:
            threading.Timer(at, manager.submit, args=(command,)).start()
        summary = manager.run()
        if client is not None:
            client.join(timeout=5)
    return recipe, summary


def test_the_waiting_screen_shows_the_loop_rate_and_refuses_to_start_without_a_headset(tmp_path: Path) -> None:
    events: list[str] = []
    statuses: list[dict] = []
    recipe, summary = _session(tmp_path, 2.0, terminal=[(0.8, "start_stop")], headset=None, events=events,
                               statuses=statuses)
    assert summary.episodes == []  # s without a headset starts nothing
    assert any("no episode started: no headset is sending goals" in e for e in events)
    waiting = [s for s in statuses if s["state"] == "idle"][-1]
    # the control loop runs without a headset, and the panel says so
    assert waiting["loop_hz"] > 0.5 * recipe.rates.control_hz
    assert waiting["link"] == "waiting for a headset"
    assert "waiting for a headset" in waiting["next"]
    assert not list((tmp_path / "pick_place").glob("*.mcap"))


def test_an_episode_without_goals_is_labelled_empty_and_does_not_count(tmp_path: Path) -> None:
    events: list[str] = []
    # the headset says hello (the link is live) but never sends a goal; the operator presses s then y
    _recipe, summary = _session(tmp_path, 2.5, terminal=[(0.6, "start_stop"), (1.4, "success")], headset=False,
                                events=events)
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

    _recipe, summary = _session(tmp_path / "rec", 2.5, terminal=[(0.6, "start_stop"), (1.4, "success")],
                                headset=False)
    with pytest.raises(ExportError) as err:
        export_lerobot([tmp_path / "rec"], tmp_path / "ds", only="all")
    assert "no headset goal reached the robot" in str(err.value)
    assert "headset was not connected" in str(err.value)


def test_discard_re_records_the_same_episode_number_and_layout(tmp_path: Path) -> None:
    events: list[str] = []
    # s, d: the re-recording starts by itself after the reset; then y
    _recipe, summary = _session(tmp_path, 3.5, terminal=[(0.5, "start_stop"), (1.3, "discard"), (2.8, "success")],
                                events=events)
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
