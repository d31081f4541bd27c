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


class ButtonHeadset(threading.Thread):
    """A headset that holds the goal at the hand and presses buttons on a timeline."""

    def __init__(self, port: int, timeline: list[tuple[float, str]], duration_s: float, pairing=None) -> None:  # noqa: ANN001
        super().__init__(daemon=True)
        self.client = HeadsetEndpoint(("127.0.0.1", port), host="127.0.0.1", port=0, pairing=pairing)
        self.timeline = sorted(timeline)
        self.duration_s = duration_s
        self.states: list[EpisodeState] = []

    def run(self) -> None:
        scene, last, buttons = HeadsetScene(), None, Buttons()
        start = time.monotonic()
        pending = list(self.timeline)
        while time.monotonic() - start < self.duration_s:
            for u in self.client.poll():
                scene.apply(u)
                last = u
                if not self.states or self.states[-1] != u.episode.state:
                    self.states.append(u.episode.state)
            while pending and time.monotonic() - start >= pending[0][0]:
                buttons = buttons.press(pending.pop(0)[1])
            goal = last.hand_pose if last is not None else None
            self.client.send(HeadsetFrame(
                goal_pose=goal if goal is not None else HeadsetFrame().goal_pose, gripper_width=0.04,
                buttons=buttons, known_keys=scene.known_keys, unknown_keys=scene.unknown_keys,
                goal_valid=goal is not None,
            ))
            time.sleep(1 / 90)
        self.client.close()


def _session(tmp_path: Path, timeline, duration_s: float, terminal=(), episodes=None):
    recipe = load_recipe("pick_place")
    config = SessionConfig(out_dir=tmp_path, episodes=episodes, operator="test", headset="udp", reset_time_s=0.3)
    with open_station(recipe, host="127.0.0.1", port=0) as station:
        end = time.monotonic() + duration_s + 0.5
        manager = EpisodeManager(station, config, should_stop=lambda: time.monotonic() > end)
        headset = ButtonHeadset(station.transport.address[1], timeline, duration_s, pairing=station.transport.pairing)
        headset.start()
        for at, command in terminal:
            threading.Timer(at, manager.submit, args=(command,)).start()
        summary = manager.run()
        headset.join(timeout=5)
    return summary, headset


def test_headset_buttons_start_label_discard_and_rerecord(tmp_path: Path) -> None:
    timeline = [
        (0.5, "start_stop"), (1.5, "success"),      # episode 1: marked success by the operator
        (2.3, "start_stop"), (3.2, "discard"),      # episode 2: discarded, to be re-recorded
        (4.0, "start_stop"), (5.0, "failure"),      # episode 3: marked failure
        (5.8, "start_stop"), (6.8, "start_stop"),   # episode 4: stopped; the sim's recipe labels it
    ]
    summary, headset = _session(tmp_path, timeline, 7.6)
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
    terminal = [(0.6, "start_stop"), (1.2, "pause"), (1.8, "pause"), (2.6, "success"), (3.2, "quit")]
    summary, _headset = _session(tmp_path, [], 4.0, terminal=terminal)
    assert summary.quit
    assert [e.label for e in summary.episodes] == ["success"]
    ep = read_episode(summary.episodes[0].path)
    events = [m["event"] for _t, m in ep.topic(ch.EPISODE_EVENT)]
    assert events[:3] == ["start", "pause", "resume"] and events[-1] == "stop"
    outcomes = {m["outcome"] for _t, m in ep.topic(ch.SAFETY_DECISION)}
    assert "held_paused" in outcomes
