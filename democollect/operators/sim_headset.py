"""A simulated headset: an operator behind the headset's side of the UDP link.

It knows only what a real headset app knows: the station's scene updates (hand pose,
gripper width, objects by key, episode status). Each frame it asks its operator for a goal
and sends it, with the keys it knows and the ones it was sent updates for but lacks.
It presses start/stop when the operator says the task is done.

It speaks v1 or, with `protocol="openvr"`, the reference app's text protocol. That one
carries no buttons and no episode status: as with the reference app, the person then
works the episode from the terminal, so the headset needs a `terminal` (see `Terminal`)
to read the episode state from and to press start/stop on.

It runs in real time in its own thread (`run`, over UDP or any headset endpoint), or on a
sim clock (`drive_on`): each frame is then a timer of the clock, so a sim run interleaves
headset and station deterministically.

In v1 it pairs as a headset app does, with the station's code (`pairing`), and releases
control when `run` ends. A refusal (another headset drives) is counted and not applied to
its scene; its frames are heard once the station takes it. Its report keeps the drop counts
the station last sent.
"""

from __future__ import annotations

import random
import threading
import time
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from democollect.geometry import Pose
from democollect.link.endpoint import Address, HeadsetEndpoint
from democollect.link.messages import BlockReason, Buttons, EpisodeState, EpisodeStatus, HeadsetFrame, StationUpdate
from democollect.link.openvr_endpoint import OpenVRHeadsetEndpoint
from democollect.link.pairing import Pairing
from democollect.link.scene_sync import HeadsetScene, SceneAges
from democollect.operators import OperatorObservation, make_operator
from democollect.recipes import Recipe


@dataclass
class HeadsetReport:
    """What the headset saw of the link (its own side of every figure)."""

    goals_sent: int = 0
    send_times_ns: list[int] = field(default_factory=list)  # monotonic, one per goal sent
    sent_seqs: list[int] = field(default_factory=list)
    rtts_ns: list[int] = field(default_factory=list)  # send -> the update acknowledging that goal
    updates_received: int = 0
    episodes_seen: int = 0
    presses: int = 0
    last_state: str = "none"
    stats: dict[str, Any] = field(default_factory=dict)
    station_drops: dict[str, int] = field(default_factory=dict)  # what the station says it dropped (v1)
    refused: int = 0  # updates saying another headset drives
    # how stale the scene is, sampled every `ages_every_s`: (monotonic ns, SceneAges)
    ages: list[tuple[int, SceneAges]] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        """Summary figures (not the raw lists)."""
        rtt = np.asarray(self.rtts_ns, dtype=float) / 1e6
        return {
            "goals_sent": self.goals_sent,
            "updates_received": self.updates_received,
            "episodes_seen": self.episodes_seen,
            "rtt_ms_p50": float(np.percentile(rtt, 50)) if rtt.size else None,
            "rtt_ms_p99": float(np.percentile(rtt, 99)) if rtt.size else None,
            "last_state": self.last_state,
            "link": self.stats,
            "station_drops": self.station_drops,
            "refused": self.refused,
            "scene_age": _ages_dict(self.ages[-1][1]) if self.ages else None,
        }


def _ages_dict(a: SceneAges) -> dict[str, Any]:
    near = a.near_hand_ms
    return {"objects": a.objects, "pose_age_ms_p50": a.p50_ms, "pose_age_ms_p99": a.p99_ms,
            "pose_age_ms_max_near_hand": max(near) if near else None}


class _ScenePoses(Mapping[str, Pose]):
    """The headset scene's poses by key, read when asked (an operator looks at a few of thousands)."""

    def __init__(self, scene: HeadsetScene) -> None:
        self._objects = scene.objects

    def __getitem__(self, key: str) -> Pose:
        pose = self._objects[key].pose
        if pose is None:
            raise KeyError(key)
        return pose

    def __iter__(self) -> Iterator[str]:
        return (k for k, o in self._objects.items() if o.row is not None)

    def __len__(self) -> int:
        return sum(1 for o in self._objects.values() if o.row is not None)


class Terminal(Protocol):
    """The station's terminal as the operator uses it (for a protocol without buttons or episode status)."""

    def episode(self) -> EpisodeStatus:
        """The episode state the terminal shows."""

    def press(self, command: str) -> None:
        """Press a control key (e.g. "start_stop")."""


class SimulatedHeadset:
    """Runs an operator at a frame rate (with jitter) against a station over UDP."""

    def __init__(
        self,
        recipe: Recipe,
        station: Address,
        operator: str = "scripted",
        rate_hz: float | None = None,
        seed: int = 0,
        jitter: float = 0.1,
        flood: bool = False,
        host: str = "127.0.0.1",
        port: int = 0,
        endpoint: HeadsetEndpoint | OpenVRHeadsetEndpoint | None = None,
        clock: Callable[[], float] = time.monotonic,
        protocol: str = "v1",
        terminal: Terminal | None = None,
        pairing: Pairing | str | None = None,
        time_ns: Callable[[], int] = time.time_ns,
        ages_every_s: float | None = None,
    ) -> None:
        """`endpoint` replaces the UDP endpoint to `station` (e.g. an in-process link's headset
        side); `clock` is the time the headset lives in (monotonic seconds); `protocol` is
        "v1" or "openvr" (then `terminal`, which may be set later, gives the episode state);
        `pairing`: the station's pairing (or its code) for v1, None to send untagged (a
        station run with --insecure); `time_ns` the clock of the station's send times (to date the scene's states);
        `ages_every_s`: how often to note how stale the scene is (in the report's `ages`)."""
        if protocol not in ("v1", "openvr"):
            raise ValueError(f"a simulated headset speaks v1 or openvr, not {protocol!r}")
        self.recipe = recipe
        self.rate_hz = rate_hz or recipe.rates.headset_hz
        self.jitter = jitter
        self.flood = flood
        self.seed = seed
        self.protocol = protocol
        self.terminal = terminal
        if endpoint is None:
            if protocol == "openvr":
                endpoint = OpenVRHeadsetEndpoint(station, host=host, port=port, origin=tuple(recipe.openvr.origin),
                                                 fingers=recipe.openvr.fingers())
            else:
                if isinstance(pairing, str):
                    pairing = Pairing(pairing)
                endpoint = HeadsetEndpoint(station, host=host, port=port, pairing=pairing)
        self.endpoint = endpoint
        self._now = clock
        self._time_ns = time_ns
        self.ages_every_s = ages_every_s
        self._next_ages = 0.0
        self.operator = make_operator(operator, recipe, seed)
        self.scene = HeadsetScene()
        self._rng = random.Random(seed)
        self._stop = threading.Event()
        self._report = HeadsetReport()
        self._last: StationUpdate | None = None
        self._buttons = Buttons()
        self._episode_index = 0
        self._was_recording = False
        self._episode_t0 = 0.0
        self._done_pressed = False
        self._send_ns: dict[int, int] = {}

    def stop(self) -> None:
        """Ask `run` to return (thread-safe)."""
        self._stop.set()

    def report(self) -> HeadsetReport:
        """The figures so far."""
        self._report.stats = self.endpoint.stats.counters()
        return self._report

    def drive_on(self, clock: Any, start: float = 0.0) -> None:
        """Send each frame as a timer of `clock` (a core.clock.SimClock), from `start` on,
        until stopped or the station says it is done. Frames go out at the rate, no jitter."""
        period = 1.0 / self.rate_hz

        def frame() -> None:
            now = clock.now()
            if not self._stop.is_set() and self._frame(now):
                clock.schedule(now + period, frame)

        clock.schedule(start, frame)

    def run(self, duration_s: float | None = None) -> HeadsetReport:
        """Send frames until stopped, the duration passes, or the station says it is done."""
        period = 1.0 / self.rate_hz
        start = self._now()
        tick = start
        try:
            while not self._stop.is_set():
                now = self._now()
                if duration_s is not None and now - start >= duration_s:
                    break
                if not self._frame(now):
                    break
                if self.flood:
                    self._wait_for_answer(timeout_s=0.05)
                    continue
                tick += period
                # Jitter moves each send around its slot without drifting the mean rate.
                target = tick + self._rng.uniform(-self.jitter, self.jitter) * period
                if target - self._now() < -0.5:  # a long stall: resynchronise rather than burst
                    tick = self._now()
                self._receive_until(target)
        finally:
            self.report()
            release = getattr(self.endpoint, "release", None)  # v1: give up control (another headset may drive)
            if release is not None:
                release()
            self.endpoint.close()
        return self._report

    # --- internals -----------------------------------------------------------------------

    def _episode(self) -> EpisodeStatus | None:
        """The episode as the operator sees it: on the headset (v1) or on the terminal (openvr)."""
        if self.protocol == "openvr":
            # Without a terminal (a headset process of its own) the operator cannot see the
            # episode: it works from the first update on, and stops when its task is done.
            return self.terminal.episode() if self.terminal is not None else EpisodeStatus(EpisodeState.RECORDING, 1)
        return None if self._last is None else self._last.episode

    def _frame(self, now: float) -> bool:
        """Take the station's updates and send one frame; False once the station is done."""
        self._receive()
        if self.ages_every_s and now >= self._next_ages and self._last is not None:
            self._next_ages = now + self.ages_every_s
            ages = self.scene.ages(self._time_ns(), hand=self._last.hand_pose.position)
            self._report.ages.append((int(now * 1e9), ages))
        self._follow_episode()
        ep = self._episode()
        if ep is not None and ep.state == EpisodeState.DONE:
            return False
        self._send_frame(now)
        return True

    def _receive_until(self, deadline: float) -> None:
        """Take station updates as they arrive (so round trips are timed on arrival) until deadline."""
        while not self._stop.is_set():
            remaining = deadline - self._now()
            if remaining <= 0:
                return
            if self.endpoint.wait_readable(remaining):
                self._receive()

    def _wait_for_answer(self, timeout_s: float) -> None:
        seq = self._report.sent_seqs[-1] if self._report.sent_seqs else 0
        end = self._now() + timeout_s
        while self._last is None or self._last.goal.seq < seq:
            remaining = end - self._now()
            if remaining <= 0 or self._stop.is_set():
                return
            self.endpoint.wait_readable(remaining)
            self._receive()

    def _receive(self) -> None:
        updates = self.endpoint.poll()
        if not updates:
            return
        now_ns = int(self._now() * 1e9)
        rep = self._report
        received_ns = self._time_ns()
        for u in updates:
            rep.updates_received += 1
            rep.station_drops = u.drops.to_dict()
            if u.goal.reason == BlockReason.OTHER_DRIVER:
                rep.refused += 1  # another headset drives: this one's goals are not heard
                continue
            self.scene.apply(u, received_ns)
            sent = self._send_ns.pop(u.goal.seq, None)
            if sent is not None:
                rep.rtts_ns.append(now_ns - sent)
            self._last = u
        if len(self._send_ns) > 4096:  # goals never answered (lost): forget the oldest
            for k in sorted(self._send_ns)[:2048]:
                del self._send_ns[k]

    def _follow_episode(self) -> None:
        ep = self._episode()
        if ep is None:
            return
        rep = self._report
        rep.last_state = ep.state.name.lower()
        # a new episode, or the same number again after a discard (`d` re-records it)
        starting = ep.state == EpisodeState.RECORDING and (ep.index != self._episode_index or not self._was_recording)
        self._was_recording = ep.state == EpisodeState.RECORDING
        if starting:
            self._episode_index = ep.index
            self._episode_t0 = self._now()
            self._done_pressed = False
            self.operator.reset(self.seed + ep.index - 1)
            rep.episodes_seen += 1

    def _send_frame(self, now: float) -> None:
        last = self._last
        goal_valid = last is not None
        if last is None:
            goal, width = Pose(), 0.0  # a hello: the hand is not known yet, so no goal
        elif (ep := self._episode()) is not None and ep.state == EpisodeState.RECORDING and not self._done_pressed:
            obs = OperatorObservation(
                t=now - self._episode_t0,
                ee_pose=last.hand_pose,
                gripper_width=last.gripper_width,
                objects=_ScenePoses(self.scene),
            )
            action = self.operator.act(obs)
            goal, width = action.goal, action.gripper_width
            if action.done:
                if self.protocol == "openvr":
                    if self.terminal is not None:
                        self.terminal.press("start_stop")  # no buttons in this protocol: the terminal's key
                else:
                    self._buttons = self._buttons.press("start_stop")
                self._done_pressed = True
                self._report.presses += 1
        else:
            goal, width = last.hand_pose, last.gripper_width  # between episodes: hold the hand still
        frame = HeadsetFrame(
            goal_pose=goal,
            gripper_width=width,
            controller_pose=goal,
            buttons=self._buttons,
            known_keys=self.scene.known_keys,
            unknown_keys=self.scene.unknown_keys,
            station_seq_ack=last.seq if last is not None else 0,
            goal_valid=goal_valid,
        )
        sent_ns = int(self._now() * 1e9)
        if self.endpoint.send(frame) and goal_valid:
            rep = self._report
            rep.goals_sent += 1
            rep.send_times_ns.append(sent_ns)
            rep.sent_seqs.append(frame.seq)
            self._send_ns[frame.seq] = sent_ns
