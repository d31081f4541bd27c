"""A scripted headset client driving a real station, in one thread.

Tests use it to send exactly the frames they mean (goals, silences, presses) and to see
what a headset sees, while the station's loop is stepped in between: over loopback UDP on
the wall clock (`station_and_driver`), or over the in-process link on a sim clock
(`sim_station_and_driver`), where a run is the same on a loaded machine as on a quiet one.
"""

from __future__ import annotations

import time
from contextlib import contextmanager
from typing import Callable, Iterator

import numpy as np

from democollect.geometry import Pose
from democollect.core.clock import SimClock
from democollect.link.endpoint import HeadsetEndpoint, in_process_link
from democollect.link.messages import Buttons, HeadsetFrame, StationUpdate
from democollect.link.scene_sync import HeadsetScene
from democollect.recipes import Recipe, load_recipe
from democollect.rig import make_rig
from democollect.session import open_station
from democollect.core.station import StationCore

GoalFn = Callable[[float, StationUpdate | None], tuple[Pose, float] | None]


class Driver:
    """Sends frames to a station at a rate and steps the station between them."""

    def __init__(self, station: StationCore, client: HeadsetEndpoint | None = None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.station = station
        self.client = client or HeadsetEndpoint(("127.0.0.1", station.transport.address[1]), host="127.0.0.1", port=0,
                                                pairing=getattr(station.transport, "pairing", None))
        self.clock = clock
        self.scene = HeadsetScene()
        self.last: StationUpdate | None = None
        self.updates = 0
        self.buttons = Buttons()
        self.sent_seqs: list[int] = []

    def send(self, goal: Pose | None, width: float = 0.04) -> None:
        """One frame; goal None sends a no-goal (hello) frame."""
        frame = HeadsetFrame(
            goal_pose=goal if goal is not None else Pose(),
            gripper_width=width,
            controller_pose=goal if goal is not None else Pose(),
            buttons=self.buttons,
            known_keys=self.scene.known_keys,
            unknown_keys=self.scene.unknown_keys,
            goal_valid=goal is not None,
        )
        if self.client.send(frame) and goal is not None:
            self.sent_seqs.append(frame.seq)

    def press(self, name: str) -> None:
        """Press a button (it travels with the next frame)."""
        self.buttons = self.buttons.press(name)

    def receive(self) -> None:
        """Apply every station update that has arrived."""
        for u in self.client.poll():
            self.scene.apply(u)
            self.last = u
            self.updates += 1

    def run(self, seconds: float, goal_fn: GoalFn | None = None, rate_hz: float = 90.0) -> None:
        """For `seconds`: send goal_fn's goal at rate_hz (None: stay silent), step the station."""
        start = self.clock()
        end = start + seconds
        next_send = start
        while True:
            now = self.clock()
            if now >= end:
                break
            if goal_fn is not None and now >= next_send:
                g = goal_fn(now - start, self.last)
                if g is not None:
                    self.send(*g)
                next_send += 1.0 / rate_hz
            self.station.step(min(next_send, end) if goal_fn is not None else end)
            self.receive()

    def run_until(self, done: Callable[[], bool], goal_fn: GoalFn | None = None, min_s: float = 0.0,
                  timeout_s: float = 120.0, rate_hz: float = 90.0) -> None:
        """`run` for `min_s`, then on (goal_fn's t running on) until `done()` holds.

        For what must happen however slowly a loaded machine gets there: on the wall clock a
        stalled loop does less in a fixed time. AssertionError after `timeout_s` more."""
        start = self.clock()
        self.run(min_s, goal_fn, rate_hz)
        while not done():
            shift = self.clock() - start
            if shift > min_s + timeout_s:
                raise AssertionError(f"not done {shift:.0f} s on")
            self.run(0.05, None if goal_fn is None else (lambda t, last, s=shift: goal_fn(t + s, last)), rate_hz)

    def hand(self) -> Pose:
        """The hand pose the station reports (what the headset shows)."""
        assert self.last is not None, "no station update yet"
        return self.last.hand_pose

    def close(self) -> None:
        self.client.close()


@contextmanager
def station_and_driver(task: str | Recipe = "pick_place", seed: int = 0,
                       objects: str = "truth") -> Iterator[tuple[StationCore, Driver]]:
    """A sim station on loopback and a driver talking to it (`objects`: rig.make_rig's)."""
    recipe = load_recipe(task) if isinstance(task, str) else task
    with open_station(recipe, seed=seed, host="127.0.0.1", port=0, objects=objects) as station:
        driver = Driver(station)
        try:
            yield station, driver
        finally:
            driver.close()


@contextmanager
def sim_station_and_driver(task: str | Recipe = "pick_place", seed: int = 0) -> Iterator[tuple[StationCore, Driver]]:
    """A sim station on a sim clock and a driver on the other end of the in-process link."""
    recipe = load_recipe(task) if isinstance(task, str) else task
    clock = SimClock()
    station_end, headset_end = in_process_link(clock=clock.now, time_ns=clock.time_ns)
    rig = make_rig(recipe, seed=seed, cameras=False)
    try:
        station = StationCore(rig, station_end, clock)
        yield station, Driver(station, client=headset_end, clock=clock.now)
    finally:
        headset_end.close()
        station_end.close()
        rig.close()


def engage(driver: Driver, seconds: float = 0.4) -> Pose:
    """Say hello, then hold the goal at the hand (for `seconds`, and on until the station follows); the hand pose."""
    driver.send(None)
    driver.run_until(lambda: driver.last is not None,
                     lambda t, last: None if last is None else (last.hand_pose, last.gripper_width), min_s=0.15)
    driver.run_until(lambda: driver.station.safety.state == "engaged",
                     lambda t, last: (last.hand_pose, last.gripper_width) if last else None, min_s=seconds)
    return driver.hand()


def offset(pose: Pose, dx: float = 0.0, dy: float = 0.0, dz: float = 0.0) -> Pose:
    """The pose moved by (dx, dy, dz) in the world."""
    return Pose(pose.position + np.array([dx, dy, dz]), pose.orientation)
