"""The station core assembled for a session: on the wall clock and UDP, or on a sim clock.

`open_station` is what `record` and `teleop` run on (and the benchmarks that need a real
link): UDP, or with `headset="web"` the browser headset's secure WebSocket (democollect/web); `open_sim_station` puts a simulated headset on the other end of an in-process link,
its frames timers of the sim clock; `sim_headset_thread` runs a simulated headset in real
time against a UDP station.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from contextlib import ExitStack, contextmanager
from typing import Iterator

from democollect.core.clock import SimClock, WallClock
from democollect.core.station import StationCore
from democollect.link.endpoint import STATION_PORT, in_process_link
from democollect.link.pairing import Pairing
from democollect.link.station_link import StationLink
from democollect.switch_interval import hold_switch_interval
from democollect.recipes import Recipe
from democollect.rig import make_rig
from democollect.robots.five_finger import gripper_from_bends

HEADSET_PHASE = 0.4  # on the sim clock, headset frames arrive this fraction of a control period after a tick


def openvr_options(recipe: Recipe) -> dict:
    """The openvr endpoint's options from the recipe: the app's origin, its finger calibration,
    and the gripper width a hand-tracking frame's finger bends make (the thumb-index pinch)."""
    max_width = recipe.robot.gripper_max_width
    return {
        "origin": tuple(recipe.openvr.origin),
        "fingers": recipe.openvr.fingers(),
        "width_from_bends": lambda bends: gripper_from_bends(bends, max_width),
    }


def station_pairing(insecure: bool) -> Pairing | None:
    """The pairing of a station run: a fresh code, or None with `--insecure`."""
    return None if insecure else Pairing.new()


@contextmanager
def open_station(recipe: Recipe, seed: int = 0, host: str = "0.0.0.0", port: int = STATION_PORT,
                 protocol: str = "auto", on_notice: Callable[[str], None] | None = None,
                 objects: str = "truth", insecure: bool = False, bandwidth_bits: float | None = None,
                 headset: str = "udp", web_port: int | None = None) -> Iterator[StationCore]:
    """A ready station core on the wall clock and a bound link; closes everything on exit.

    `headset`: "udp" (or "sim": a headset on UDP) binds the UDP link on `port`; "web" serves
    the browser headset's page and secure WebSocket on `web_port` (default 8443) instead.
    `protocol`: what the headset speaks ("auto": told by its first datagram, "v1",
    "openvr"); `on_notice` hears which one once a headset is heard (link/station_link.py).
    `objects`: where a sim rig's objects come from ("truth" or "vision", rig.make_rig).
    v1 headsets must pair with the link's fresh code (`core.transport.pairing`), and openvr
    binds to the first address heard, unless `insecure` (docs/security.md).
    `bandwidth_bits`: a cap on what the station sends (default: the recipe's
    `rates.scene_bandwidth_bits`, else none).
    The port is bound first: a port in use fails at once, before hardware is set up.
    """
    with ExitStack() as stack:
        if headset == "web":
            from democollect.web.station import WEB_PORT, open_web_link

            endpoint = open_web_link(recipe, host, WEB_PORT if web_port is None else web_port, on_notice=on_notice)
        else:
            cap = bandwidth_bits if bandwidth_bits is not None else recipe.rates.scene_bandwidth_bits
            endpoint = StationLink(host=host, port=port, protocol=protocol, openvr=openvr_options(recipe),
                                   on_notice=on_notice, pairing=station_pairing(insecure), lock_openvr=not insecure,
                                   bandwidth_bits=cap)
        stack.callback(endpoint.close)
        rig = make_rig(recipe, seed=seed, objects=objects)
        stack.callback(rig.close)
        yield StationCore(rig, endpoint, WallClock())


@contextmanager
def open_sim_station(recipe: Recipe, seed: int = 0, operator: str = "scripted",
                     rate_hz: float | None = None, cameras: bool = False,
                     protocol: str = "v1", objects: str = "truth",
                     insecure: bool = False) -> Iterator[tuple[StationCore, object]]:
    """A station core on a sim clock, with a simulated headset on the other end of an in-process link.

    Yields (core, headset); the headset's frames are timers of the core's clock, so
    stepping the core runs both. `cameras`: render the recipe's cameras (for recording).
    `protocol`: what the headset speaks ("v1" or "openvr"; the station detects it). An
    openvr headset reads the episode from its `terminal`, which the caller sets. The v1
    headset pairs with the station as a real one does, unless `insecure`.
    """
    from democollect.operators.sim_headset import SimulatedHeadset

    clock = SimClock()
    if protocol == "openvr":
        from democollect.link.datagrams import memory_pipe
        from democollect.link.openvr_endpoint import OpenVRHeadsetEndpoint

        station_wire, headset_wire = memory_pipe()
        station_end = StationLink(wire=station_wire, openvr=openvr_options(recipe), clock=clock.now, time_ns=clock.time_ns,
                                  lock_openvr=not insecure)
        headset_end = OpenVRHeadsetEndpoint(station_wire.address, wire=headset_wire, origin=tuple(recipe.openvr.origin),
                                            fingers=recipe.openvr.fingers(), clock=clock.now)
    else:
        station_end, headset_end = in_process_link(clock=clock.now, time_ns=clock.time_ns,
                                                   pairing=station_pairing(insecure))
    with ExitStack() as stack:
        stack.callback(station_end.close)
        stack.callback(headset_end.close)
        rig = make_rig(recipe, seed=seed, cameras=cameras, lockstep_cameras=True, objects=objects)
        stack.callback(rig.close)
        core = StationCore(rig, station_end, clock)
        headset = SimulatedHeadset(recipe, station_end.address, operator=operator, rate_hz=rate_hz, seed=seed,
                                   jitter=0.0, endpoint=headset_end, clock=clock.now, protocol=protocol)
        headset.drive_on(clock, start=HEADSET_PHASE / recipe.rates.control_hz)
        yield core, headset


@contextmanager
def sim_headset_thread(recipe: Recipe, station: StationCore, operator: str, seed: int,
                       rate_hz: float | None = None, protocol: str = "v1", terminal: object = None) -> Iterator[object]:
    """Run a simulated headset against `station` in a background thread, speaking `protocol`
    ("v1" or "openvr"; an openvr headset works the episode through `terminal`)."""
    from democollect.operators.sim_headset import SimulatedHeadset

    # The headset thread shares the GIL with the loop: switch often so its frames go out on time.
    port = station.transport.address[1]
    headset = SimulatedHeadset(recipe, ("127.0.0.1", port), operator=operator, rate_hz=rate_hz, seed=seed,
                               protocol=protocol, terminal=terminal,  # type: ignore[arg-type]
                               pairing=getattr(station.transport, "pairing", None))
    thread = threading.Thread(target=headset.run, name="sim-headset", daemon=True)
    release_switch_interval = hold_switch_interval(0.0005)
    thread.start()
    try:
        yield headset
    finally:
        headset.stop()
        thread.join(timeout=5.0)
        release_switch_interval()
