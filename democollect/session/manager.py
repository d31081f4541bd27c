"""The episode manager: lifecycle, controls and labels around the teleop loop.

    waiting -> recording -> labelled (success | failure | empty) or discarded -> resetting -> next

An episode starts only while a headset is live, and one in which no goal reached the
robot is labelled `empty` whatever was pressed (its file is kept, it does not count).
Episode numbers continue from the files already in the task folder; a discarded episode's
number, seed and layout are taken again by the re-recording, which starts by itself.

Controls come from the terminal (`submit`, any thread) and from the headset's buttons
(press counters in the link). In sim the recipe's success condition labels an episode
unless the operator labelled it; on hardware the operator's label is asked for after stop.
With an unattended (simulated) headset each episode starts by itself once the headset is
live, and a stop press from the headset ends it.
"""

from __future__ import annotations

from enum import StrEnum

import queue
import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Callable

from democollect import __version__, streams
from democollect.episodes import channels as ch
from democollect.episodes.recorder import Recorder, RecordingSummary
from democollect.errors import DemocollectError
from democollect.link.messages import EpisodeLabel, EpisodeState, EpisodeStatus, LinkState
from democollect.core.station import StationCore
from democollect.episodes.live_view import TeeSink
from democollect.episodes.mcap_tap import McapTap
from democollect.streams import RecordSink
from democollect.session.numbering import ControlRate, episode_path, next_episode_number

COMMANDS = ("start_stop", "success", "failure", "discard", "pause", "quit")


class Label(StrEnum):
    """How an episode ended (recorded as its value in the metadata and /episode/event)."""

    SUCCESS = "success"
    FAILURE = "failure"
    DISCARDED = "discarded"  # deleted; it does not count
    EMPTY = "empty"  # no headset goal was applied: kept on disk, it does not count
    ERROR = "error"  # the recording failed

    @property
    def kept(self) -> bool:
        """A demonstration that is kept (and counts towards the planned episodes)."""
        return self in (Label.SUCCESS, Label.FAILURE)


STATUS_INTERVAL_S = 0.2  # how often the status view gets a snapshot (and on every state change)
_LABELS = {Label.SUCCESS: EpisodeLabel.SUCCESS, Label.FAILURE: EpisodeLabel.FAILURE, Label.DISCARDED: EpisodeLabel.DISCARDED}


@dataclass
class SessionConfig:
    """What a recording session is asked to do."""

    out_dir: Path
    episodes: int | None = None  # None: until quit
    operator: str = "human"
    seed: int = 0
    headset: str = "udp"
    auto_start: bool = False  # start each episode without a press (simulated headset)
    time_limit_s: float | None = None  # None: the recipe's
    reset_time_s: float | None = None
    record: bool = True  # False: run the lifecycle and labels without writing files (teleop)
    live: RecordSink | None = None  # also serve each recorded message live (episodes.live_view.LiveView)
    realtime: bool = False  # the loop thread at real-time priority (core/realtime.py)


@dataclass
class EpisodeResult:
    """One finished episode."""

    index: int
    path: Path | None
    label: Label
    duration_s: float
    reason: str
    recording: RecordingSummary | None = None
    success_details: list[str] = field(default_factory=list)  # the recipe's conditions at the end (sim)
    seed: int = 0  # the layout seed of the episode (config.seed + index - 1)


@dataclass
class SessionSummary:
    """The whole session."""

    episodes: list[EpisodeResult] = field(default_factory=list)
    error: str | None = None
    quit: bool = False
    interrupted: bool = False  # ended by Ctrl-C (the command exits 130)

    @property
    def kept(self) -> list[EpisodeResult]:
        """Episodes kept (labelled success or failure; with a file when recording)."""
        return [e for e in self.episodes if e.label.kept]


class RecordingFailed(DemocollectError, RuntimeError):
    """The recorder could not write (disk full, I/O error)."""


class EpisodeManager:
    """Runs a recording session on the station core, through its public methods only."""

    def __init__(
        self,
        station: StationCore,
        config: SessionConfig,
        on_event: Callable[[str], None] | None = None,
        should_stop: Callable[[], bool] | None = None,
        on_status: Callable[[dict], None] | None = None,
    ) -> None:
        self.station = station
        self.clock = station.clock
        self.recipe = station.recipe
        self.config = config
        self.on_event = on_event or (lambda _msg: None)
        self.should_stop = should_stop or (lambda: False)
        self.on_status = on_status
        self._last_status = 0.0
        self._status_state: EpisodeState | None = None
        self.time_limit_s = config.time_limit_s or self.recipe.episode.time_limit_s
        self.reset_time_s = config.reset_time_s if config.reset_time_s is not None else self.recipe.episode.reset_time_s
        self.commands: queue.SimpleQueue[str] = queue.SimpleQueue()
        self.summary = SessionSummary()
        self.state = EpisodeState.IDLE
        self.index = 0  # number of the current / last episode (its file's number)
        self.task_dir = Path(config.out_dir) / self.recipe.name
        # numbers continue after the files already there: a second session never reuses one
        self.next_index = next_episode_number(self.task_dir) if config.record else 1
        self._rerecord = False  # the last episode was discarded: start its re-recording by itself
        self._goals_at_start = 0
        self.control_rate = ControlRate()
        self.on_episode: Callable[[EpisodeResult], None] | None = None  # each finished episode (record --dataset)
        self._recorder: Recorder | None = None
        self._path: Path | None = None
        self._started = 0.0
        self._label: str | None = None
        self._awaiting_label = False
        self._ctrl_c = False  # Ctrl-C was pressed (see _ctrl_c_noted)

    # --- controls ------------------------------------------------------------------------

    def submit(self, command: str) -> None:
        """A control from the terminal (thread-safe): one of COMMANDS."""
        if command not in COMMANDS:
            raise ValueError(f"unknown command {command!r}; known: {', '.join(COMMANDS)}")
        self.commands.put(command)

    # --- status --------------------------------------------------------------------------

    def status(self) -> dict:
        """A snapshot for the status view."""
        st = self.station
        return {
            "task": self.recipe.name,
            "state": self.state.name.lower() + (" (label?)" if self._awaiting_label else ""),
            # the episode being recorded or labelled, else the next one
            "episode": self.index if self.state == EpisodeState.RECORDING or self._awaiting_label
            or self.state == EpisodeState.DONE else self.next_index,
            "episodes": self.config.episodes,
            "elapsed_s": self.elapsed_s,
            "loop_hz": self.control_rate.rate_hz(),
            "link": "waiting for a headset" if st.link_state == LinkState.UNKNOWN else st.link_state.name.lower(),
            "peer": "{}:{}".format(*st.peer) if st.peer else None,
            "protocol": getattr(st.transport, "protocol", None),
            "security": _security(st.transport),
            "paused": st.paused,
            "wall_hits": st.stats.wall_hits,
            "objects": st.object_count(),
            "scene": st.scene_staleness(),
            "goals": st.stats.goals_received,
            "kept": len(self.summary.kept),
            "empty": sum(1 for e in self.summary.episodes if e.label == Label.EMPTY),
            "next": self._next_step(),
        }

    def _next_step(self) -> str:
        """What the operator can do now (the status view's hint)."""
        live = self.station.link_state == LinkState.LIVE
        if self.state == EpisodeState.RECORDING:
            return "recording: s stop, y success, n failure, d discard and re-record"
        if self._awaiting_label:
            return f"label episode {self.index}: y success, n failure, d discard and re-record"
        if self.state == EpisodeState.RESETTING:
            return "resetting the scene"
        if self.state == EpisodeState.DONE:
            return "done"
        if not live:
            what = "the headset's link is on hold" if self.station.link_state == LinkState.HOLD else "waiting for a headset"
            return f"{what}: an episode can start once it sends goals"
        if self.config.auto_start or self._rerecord:
            return f"episode {self.next_index} starts by itself"
        return f"press s to start episode {self.next_index}"

    @property
    def elapsed_s(self) -> float:
        """Time into the current recording (0 when not recording)."""
        return self.clock.now() - self._started if self.state == EpisodeState.RECORDING else 0.0

    # --- the session ---------------------------------------------------------------------

    def run(self) -> SessionSummary:
        """Record until the planned episodes are done, quit, Ctrl-C, or a recording failure."""
        with _ctrl_c_noted(self._note_ctrl_c):
            self._run()
        if self._ctrl_c:  # (also when pressed while the last episode was being finished)
            self.summary.quit = self.summary.interrupted = True
        return self.summary

    def _note_ctrl_c(self) -> None:
        self._ctrl_c = True

    def _run(self) -> None:
        if self.config.record:
            self.task_dir.mkdir(parents=True, exist_ok=True)
        self._reset_scene(first=True)
        try:
            while not self._done():
                self._step()
                self._publish_status()
                self._handle_controls()
                if self.state == EpisodeState.RECORDING:
                    self._check_recording()
                if (self.state == EpisodeState.IDLE and (self.config.auto_start or self._rerecord)
                        and self.station.link_state == LinkState.LIVE and not self._done()):
                    self._start()
        except RecordingFailed as err:
            self.summary.error = str(err)
        except KeyboardInterrupt:  # a second Ctrl-C (or one outside _ctrl_c_noted): quit, keeping what was recorded
            self.summary.quit = True
            self.summary.interrupted = True
        finally:
            if self.state == EpisodeState.RECORDING:
                # kept, labelled failure: an episode cut short is no demonstration of success
                self._finish(Label.ERROR if self.summary.error else Label.FAILURE, "session ended during the episode", reset=False)
            self.state = EpisodeState.DONE
            self._publish_status()
            self.station.step()  # let the headset see DONE

    def _step(self, deadline: float | None = None) -> None:
        self.station.step(deadline)
        self.control_rate.note(self.station.stats.robot_time_s, self.clock.now())

    def _done(self) -> bool:
        if self._ctrl_c:  # Ctrl-C: quit, keeping what was recorded
            self.summary.quit = self.summary.interrupted = True
        if self.summary.quit or self.should_stop():
            return True
        n = self.config.episodes
        return n is not None and len(self.summary.kept) >= n and self.state != EpisodeState.RECORDING

    def _handle_controls(self) -> None:
        presses = self.station.take_presses()
        commands = []
        while not self.commands.empty():
            commands.append(self.commands.get())
        for name, n in presses.items():
            commands.extend([name] * n)
        for cmd in commands:
            self._command(cmd)

    def _command(self, cmd: str) -> None:
        if cmd == "quit":
            self.summary.quit = True
            if self.state == EpisodeState.RECORDING:
                self._finish(Label.FAILURE, "quit during the episode (kept, labelled failure)", reset=False)
        elif cmd == "pause":
            self.station.set_paused(not self.station.paused)
        elif cmd == "start_stop":
            if self.state == EpisodeState.IDLE:
                if self.station.link_state != LinkState.LIVE:
                    self.on_event("no episode started: no headset is sending goals yet (an episode without "
                                  "goals would record nothing); start the headset app, then press s")
                    return
                self._start()
            elif self.state == EpisodeState.RECORDING:
                self._stop("stopped by the operator")
        elif cmd in ("success", "failure"):
            if self.state == EpisodeState.RECORDING or self._awaiting_label:
                self._label = cmd
                if self.state == EpisodeState.RECORDING:
                    self._stop(f"marked {cmd} by the operator")
                else:
                    self._finish(cmd, f"marked {cmd} by the operator")
        elif cmd == "discard":
            if self.state == EpisodeState.RECORDING or self._awaiting_label:
                self._finish(Label.DISCARDED, f"discarded by the operator; episode {self.index} is recorded again")

    # --- transitions ---------------------------------------------------------------------

    def _start(self) -> None:
        self.index = self.next_index
        stamp = datetime.now(timezone.utc).strftime("%Y%m%dT%H%M%S")
        self._label = None
        self._rerecord = False
        self._started = self.clock.now()
        self._goals_at_start = self.station.stats.goals_applied
        self.state = EpisodeState.RECORDING
        if not self.config.record:
            self._path = None
            self.on_event(f"episode {self.index}: started")
            return
        self._path = episode_path(self.task_dir, self.index, stamp)
        self._recorder = Recorder(self._path, self._start_metadata())
        self._recorder.log(ch.EPISODE_EVENT, streams.episode_event("start", self.index), self.clock.time_ns())
        sink = self._recorder if self.config.live is None else TeeSink(self._recorder, self.config.live)
        self.station.begin_recording(McapTap(sink, self.recipe, self.station.rig.cameras))
        self.on_event(f"episode {self.index}: recording to {self._path}")

    def _stop(self, reason: str) -> None:
        """Recording ends; the label is the operator's, else the recipe's (sim), else asked for."""
        label = self._label
        if label is None and self.station.rig.success is not None:
            label = Label.SUCCESS if self.station.rig.success() else Label.FAILURE
            reason += f"; labelled {label} by the recipe's success condition"
        if label is None:
            self._awaiting_label = True
            self.station.end_recording()
            self.state = EpisodeState.AWAITING_LABEL
            self.on_event(f"episode {self.index}: stopped ({reason}); press y (success), n (failure) or d (discard)")
            return
        self._finish(label, reason)

    def _finish(self, label: Label | str, reason: str, reset: bool = True) -> None:
        label = Label(label)
        if label.kept and self.station.stats.goals_applied == self._goals_at_start:
            # nothing the robot did came from the headset: no demonstration, whatever was pressed
            reason = f"no headset goal reached the robot (was {label}: {reason})"
            label = Label.EMPTY
        rec, path = self._recorder, self._path
        self._awaiting_label = False
        self.state = EpisodeState.IDLE
        duration = self.clock.now() - self._started
        self.station.end_recording()
        summary = None
        if rec is not None:
            t_ns = self.clock.time_ns()
            if label.kept:
                rec.log(ch.EPISODE_EVENT, streams.episode_event("label", self.index, label, reason), t_ns)
            rec.log(ch.EPISODE_EVENT, streams.episode_event("stop", self.index, str(label) if label.kept else None, reason), t_ns)
            summary = rec.close({"stop_time_ns": str(t_ns), "label": str(label)})
        self._recorder = None
        if label == Label.DISCARDED and path is not None:
            path.unlink(missing_ok=True)
            path = None
        details = self.station.rig.success_details
        self.summary.episodes.append(EpisodeResult(self.index, path, label, duration, reason, summary,
                                                   details() if details is not None else [],
                                                   self.config.seed + self.index - 1))
        self.on_event(f"episode {self.index}: {label} after {duration:.1f} s ({reason})")
        if self.on_episode is not None:
            self.on_episode(self.summary.episodes[-1])
        if label == Label.EMPTY:
            self.on_event(f"episode {self.index} is labelled empty and does not count: "
                          "check that the headset is connected and tracking")
        if label == Label.DISCARDED:
            self._rerecord = True  # the same number, seed and layout, started by itself after the reset
        else:
            self.next_index = self.index + 1
        if reset:
            self._reset_scene()

    def _check_recording(self) -> None:
        rec = self._recorder
        if rec is not None and rec.failed:
            self.station.hold()
            error = rec.error or f"recorder dropped {rec.dropped} messages"
            self._finish(Label.ERROR, f"recording failed: {error}", reset=False)
            raise RecordingFailed(f"recording failed: {error}; the robot holds; the file so far is kept at {self._path}")
        if self.elapsed_s >= self.time_limit_s:
            self._stop(f"time limit of {self.time_limit_s:.0f} s")

    def _reset_scene(self, first: bool = False) -> None:
        """Put the scene back and let the reset time pass (the loop keeps serving the headset)."""
        st = self.station
        self.state = EpisodeState.RESETTING
        st.accept_goals(False)
        self._publish_status()
        st.rig.reset(self._seed())
        st.reset_robot_reference()
        end = self.clock.now() + (0.0 if first else self.reset_time_s)
        while self.clock.now() < end and not self.should_stop() and not self._ctrl_c:
            self._step(end)
            self._publish_status()
        st.accept_goals(True)
        st.reset_robot_reference()
        self.state = EpisodeState.IDLE
        self._publish_status()

    def _seed(self) -> int:
        """The layout seed of the episode being (or about to be) recorded: one per episode number."""
        number = self.index if self.state == EpisodeState.RECORDING or self._awaiting_label else self.next_index
        return self.config.seed + number - 1

    def _publish_status(self) -> None:
        """The episode status the headset sees; the status view's snapshot a few times a second."""
        last = self.summary.episodes[-1].label if self.summary.episodes else None
        recording = self.state == EpisodeState.RECORDING
        self.station.publish_episode(EpisodeStatus(
            state=self.state,
            # the current episode while recording, else the next one (the last one when done)
            index=self.index if recording or self.state == EpisodeState.DONE else self.next_index,
            count=self.config.episodes or 0,
            elapsed_s=self.elapsed_s,
            label=EpisodeLabel.NONE if recording else _LABELS.get(last, EpisodeLabel.NONE),
            paused=self.station.paused,
            link=self.station.link_state,
        ))
        now = self.clock.now()
        if self.on_status is not None and (now - self._last_status >= STATUS_INTERVAL_S or self.state != self._status_state):
            self._last_status, self._status_state = now, self.state
            self.on_status(self.status())

    def _start_metadata(self) -> dict[str, str]:
        c = self.config
        return {
            "recipe": self.recipe.to_yaml(),
            "task": self.recipe.name,
            "task_sentence": self.recipe.task,
            "operator": c.operator,
            "seed": str(self._seed()),
            "democollect_version": __version__,
            "backend": self.recipe.robot.backend,
            "headset": c.headset,
            "headset_protocol": str(getattr(self.station.transport, "protocol", None) or "unknown"),
            "link_security": _security(self.station.transport, with_code=False) or "unknown",
            "start_time_ns": str(self.clock.time_ns()),
        }


def _security(transport: object, with_code: bool = True) -> str | None:
    """Who may drive, as the link says (StationLink.security_status); the pairing code left out of recordings."""
    status = getattr(transport, "security_status", None)
    if status is None:
        return None
    text = status()
    return text if with_code else text.split(" (code ")[0]


@contextmanager
def _ctrl_c_noted(note: Callable[[], None]) -> Iterator[None]:
    """While the session runs, Ctrl-C only notes the press; the loop ends at its next iteration.

    A KeyboardInterrupt raised wherever the signal happens to land can leave the session
    unable to finish: CPython looks for signals right after a C call returns, so one landing
    just after a threading.Condition took its lock (queue.Queue.put in Recorder.log, several
    times a tick) leaves that lock held, and the episode's finish then waits for it forever
    (the command never exits). Others would cut the camera pipe or the recorder mid-message.
    A second Ctrl-C raises at once, as before (the operator insists). Only Python's own
    handler in the main thread is replaced: signals reach no other thread, and a SIGINT
    ignored or handled by the caller stays so."""
    if threading.current_thread() is not threading.main_thread() or \
            signal.getsignal(signal.SIGINT) is not signal.default_int_handler:
        yield
        return
    pressed = []

    def on_sigint(signum: int, frame: object) -> None:
        if pressed:
            raise KeyboardInterrupt
        pressed.append(True)
        note()

    signal.signal(signal.SIGINT, on_sigint)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, signal.default_int_handler)
