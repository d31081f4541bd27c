"""Episode lifecycle driven by headset buttons (over the link) and by terminal commands."""

import threading
import time
from pathlib import Path

from democollect.episodes import channels as ch
from democollect.session.manager import EpisodeManager, SessionConfig
from democollect.episodes.reader import read_episode
from democollect.link.endpoint import HeadsetEndpoint
from democollect.link.messages import Buttons, EpisodeState, HeadsetFrame
from democollect.link.scene_sync import HeadsetScene
from democollect.recipes import load_recipe
from democollect.session import open_station
from tests.terminal_script import Terminal, ended, live, recording_for


Press = tuple[EpisodeState, int, bool, str]  # (state, episode index, fresh, button)
FRAMES = 30  # goal frames sent in that state before pressing (a third of a second at 90 Hz, however slow)


class ButtonHeadset(threading.Thread):
    """A headset that holds the goal at the hand and presses buttons as the episode goes.

    Each press waits until the headset sees the episode in `state` with `index` (entered
    after the previous press, when `fresh`) and has sent FRAMES goal frames since: the
    operator acts on what the headset shows, not at fixed times (on a loaded machine
    getting there takes longer). Runs until `stop` is set."""

    def __init__(self, port: int, presses: list[Press], pairing=None) -> None:  # noqa: ANN001
        super().__init__(daemon=True)
        self.client = HeadsetEndpoint(("127.0.0.1", port), host="127.0.0.1", port=0, pairing=pairing)
        self.pending = list(presses)
        self.states: list[EpisodeState] = []
        self.stop = threading.Event()

    def run(self) -> None:
        scene, last, buttons = HeadsetScene(), None, Buttons()
        left = False  # the episode seen is no longer the one of the previous press
        pressed_at = 0.0  # the episode's elapsed time seen at the previous press (a new recording starts below it)
        frames = 0  # goal frames sent while the next press's state held
        end = time.monotonic() + 300  # a hang guard only: the session stops it
        while not self.stop.is_set() and time.monotonic() < end:
            for u in self.client.poll():
                scene.apply(u)
                last = u
                if not self.states or self.states[-1] != u.episode.state:
                    self.states.append(u.episode.state)
            if self.pending and last is not None:
                state, index, fresh, button = self.pending[0]
                here = last.episode.state == state and last.episode.index == index
                left = left or not here or last.episode.elapsed_s < pressed_at
                if here and (left or not fresh):
                    frames += 1
                    if frames > FRAMES:
                        buttons = buttons.press(button)
                        self.pending.pop(0)
                        left, frames, pressed_at = False, 0, last.episode.elapsed_s
                else:
                    frames = 0
            goal = last.hand_pose if last is not None else None
            self.client.send(HeadsetFrame(
                goal_pose=goal if goal is not None else HeadsetFrame().goal_pose, gripper_width=0.04,
                buttons=buttons, known_keys=scene.known_keys, unknown_keys=scene.unknown_keys,
                goal_valid=goal is not None,
            ))
            time.sleep(1 / 90)
        self.client.close()


def _session(tmp_path: Path, presses: list[Press], episodes: int, terminal: Terminal | None = None):
    """A session until `episodes` episodes have ended (or the terminal's script ends it)."""
    recipe = load_recipe("pick_place")
    config = SessionConfig(out_dir=tmp_path, operator="test", headset="udp", reset_time_s=0.3)
    script = terminal or Terminal([(ended(episodes), None)])
    with open_station(recipe, host="127.0.0.1", port=0) as station:
        manager = EpisodeManager(station, config, should_stop=script.should_stop)
        script.manager = manager
        headset = ButtonHeadset(station.transport.address[1], presses, pairing=station.transport.pairing)
        headset.start()
        try:
            summary = manager.run()
        finally:
            headset.stop.set()
            headset.join(timeout=10)
    assert script.timed_out_at is None, f"the session never got to step {script.timed_out_at}: {summary}"
    assert not headset.pending, f"presses never made: {headset.pending}"
    return summary, headset


def test_headset_buttons_start_label_discard_and_rerecord(tmp_path: Path) -> None:
    idle, recording = EpisodeState.IDLE, EpisodeState.RECORDING
    presses = [
        (idle, 1, False, "start_stop"), (recording, 1, True, "success"),  # episode 1: marked success by the operator
        (idle, 2, True, "start_stop"), (recording, 2, True, "discard"),  # episode 2: discarded, to be re-recorded
        (recording, 2, True, "failure"),  # its re-recording (started by itself after the reset): marked failure
        (idle, 3, True, "start_stop"), (recording, 3, True, "start_stop"),  # episode 3: stopped; the sim's recipe labels it
    ]
    summary, headset = _session(tmp_path, presses, episodes=4)
    labels = [e.label for e in summary.episodes]
    assert labels[:3] == ["success", "discarded", "failure"]
    assert labels[3] == "failure"  # the block was never moved: the recipe says failure
    assert "labelled failure by the recipe" in summary.episodes[3].reason
    files = sorted((tmp_path / "pick_place").glob("*.mcap"))
    assert len(files) == 3  # the discarded episode left no file
    assert summary.episodes[1].path is None
    assert [read_episode(f).label for f in files] == ["success", "failure", "failure"]
    assert EpisodeState.RECORDING in headset.states and EpisodeState.RESETTING in headset.states
    events = [m["event"] for _t, m in read_episode(files[0]).topic(ch.EPISODE_EVENT)]
    assert events == ["start", "label", "stop"]


def test_terminal_commands_and_pause(tmp_path: Path) -> None:
    paused_at: list[int] = []  # the goals received when the pause was first seen

    def held_while_paused(m: EpisodeManager) -> bool:  # paused, and goals kept coming (held, not applied)
        if not m.station.paused:
            return False
        if not paused_at:
            paused_at.append(m.station.stats.goals_received)
        return m.station.stats.goals_received >= paused_at[0] + 10

    driven = recording_for(0.4, goals=True)
    terminal = Terminal([(live, "start_stop"), (recording_for(0.4), "pause"), (held_while_paused, "pause"),
                         (lambda m: not m.station.paused and driven(m), "success"),
                         (ended(1), "quit"), (lambda m: False, None)])  # quit ends it
    summary, _headset = _session(tmp_path, [], episodes=1, terminal=terminal)
    assert summary.quit
    assert [e.label for e in summary.episodes] == ["success"]
    ep = read_episode(summary.episodes[0].path)
    events = [m["event"] for _t, m in ep.topic(ch.EPISODE_EVENT)]
    assert events[:3] == ["start", "pause", "resume"] and events[-1] == "stop"
    outcomes = {m["outcome"] for _t, m in ep.topic(ch.SAFETY_DECISION)}
    assert "held_paused" in outcomes
