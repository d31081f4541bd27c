"""The station core assembled for a session: on the wall clock and UDP, or on a sim clock.

`open_station` is what `record` and `teleop` run on (and the benchmarks that need a real
link); `open_sim_station` puts a simulated headset on the other end of an in-process link,
its frames timers of the sim clock; `sim_headset_thread` runs a simulated headset in real
time against a UDP station.
"""

from __future__ import annotations

import sys
import threading
from contextlib import ExitStack, contextmanager
from typing import Iterator

from democollect.core.clock import SimClock, WallClock
from democollect.core.station import StationCore
from democollect.link.endpoint import STATION_PORT, StationEndpoint, in_process_link
from democollect.recipes import Recipe
from democollect.rig import make_rig

HEADSET_PHASE = 0.4  # on the sim clock, headset frames arrive this fraction of a control period after a tick


@contextmanager
def open_station(recipe: Recipe, seed: int = 0, host: str = "0.0.0.0", port: int = STATION_PORT) -> Iterator[StationCore]:
    """A ready station core on the wall clock and a bound UDP endpoint; closes everything on exit.

    The port is bound first: a port in use fails at once, before hardware is set up.
    """
    with ExitStack() as stack:
        endpoint = StationEndpoint(host=host, port=port)
        stack.callback(endpoint.close)
        rig = make_rig(recipe, seed=seed)
        stack.callback(rig.close)
        yield StationCore(rig, endpoint, WallClock())


@contextmanager
def open_sim_station(recipe: Recipe, seed: int = 0, operator: str = "scripted",
                     rate_hz: float | None = None, cameras: bool = False) -> Iterator[tuple[StationCore, object]]:
    """A station core on a sim clock, with a simulated headset on the other end of an in-process link.

    Yields (core, headset); the headset's frames are timers of the core's clock, so
    stepping the core runs both. `cameras`: render the recipe's cameras (for recording).
    """
    from democollect.operators.sim_headset import SimulatedHeadset

    clock = SimClock()
    station_end, headset_end = in_process_link(clock=clock.now, time_ns=clock.time_ns)
    with ExitStack() as stack:
        stack.callback(station_end.close)
        stack.callback(headset_end.close)
        rig = make_rig(recipe, seed=seed, cameras=cameras, lockstep_cameras=True)
        stack.callback(rig.close)
        core = StationCore(rig, station_end, clock)
        headset = SimulatedHeadset(recipe, station_end.address, operator=operator, rate_hz=rate_hz, seed=seed,
                                   jitter=0.0, endpoint=headset_end, clock=clock.now)
        headset.drive_on(clock, start=HEADSET_PHASE / recipe.rates.control_hz)
        yield core, headset


@contextmanager
def sim_headset_thread(recipe: Recipe, station: StationCore, operator: str, seed: int,
                       rate_hz: float | None = None) -> Iterator[object]:
    """Run a simulated headset against `station` in a background thread."""
    from democollect.operators.sim_headset import SimulatedHeadset

    # The headset thread shares the GIL with the loop: switch often so its frames go out on time.
    previous = sys.getswitchinterval()
    sys.setswitchinterval(0.0005)
    port = station.transport.address[1]
    headset = SimulatedHeadset(recipe, ("127.0.0.1", port), operator=operator, rate_hz=rate_hz, seed=seed)
    thread = threading.Thread(target=headset.run, name="sim-headset", daemon=True)
    thread.start()
    try:
        yield headset
    finally:
        headset.stop()
        thread.join(timeout=5.0)
        sys.setswitchinterval(previous)
