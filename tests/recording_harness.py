"""Record a station core straight to an MCAP file (the episode manager's tap and recorder, without its lifecycle).

For tests that drive the core with a `loop_harness.Driver` and then read what the
recording says about it.
"""

from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

from democollect import streams
from democollect.core.station import StationCore
from democollect.episodes import channels as ch
from democollect.episodes.mcap_tap import McapTap
from democollect.episodes.recorder import Recorder


@contextmanager
def recording(station: StationCore, path: Path) -> Iterator[Recorder]:
    """Record everything the core emits to `path` until the block ends (then a stop event and the footer)."""
    clock = station.clock
    meta = {"recipe": station.recipe.to_yaml(), "task": station.recipe.name, "start_time_ns": str(clock.time_ns())}
    rec = Recorder(path, meta)
    rec.log(ch.EPISODE_EVENT, streams.episode_event("start", 1), clock.time_ns())
    station.begin_recording(McapTap(rec, station.recipe))
    try:
        yield rec
    finally:
        station.end_recording()
        t_ns = clock.time_ns()
        rec.log(ch.EPISODE_EVENT, streams.episode_event("stop", 1, None, "test over"), t_ns)
        rec.close({"stop_time_ns": str(t_ns), "label": "failure"})
