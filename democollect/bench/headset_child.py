"""A simulated headset in a process of its own, until told to stop (benchmarks that run as long as their work).

`HeadsetProcess(recipe, station, operator=...)` starts it talking to `station` (the
station itself, or a relay in front of it); `stop()` ends it and returns its report:
goals sent, their send times (monotonic ns), the round trips, updates received, its v1
session id, and its link counters.
"""

from __future__ import annotations

import multiprocessing as mp
import threading
from typing import Any

from democollect.link.datagrams import Address
from democollect.recipes import Recipe


def _child(recipe_yaml: str, station: Address, operator: str, seed: int, rate_hz: float | None,
           options: dict[str, Any], stop: Any, out: Any) -> None:
    from democollect.operators.sim_headset import SimulatedHeadset
    from democollect.recipes import recipe_from_yaml

    recipe = recipe_from_yaml(recipe_yaml, "<bench>")
    headset = SimulatedHeadset(recipe, tuple(station), operator=operator, seed=seed, rate_hz=rate_hz, **options)
    out.put({"session_id": getattr(headset.endpoint, "session_id", None)})
    threading.Thread(target=lambda: (stop.wait(), headset.stop()), daemon=True).start()
    report = headset.run()
    out.put({
        "goals_sent": report.goals_sent,
        "send_times_ns": report.send_times_ns,
        "rtts_ns": report.rtts_ns,
        "updates_received": report.updates_received,
        "episodes_seen": report.episodes_seen,
        "link": report.stats,
    })


class HeadsetProcess:
    """A SimulatedHeadset (`operator`, `seed`, `rate_hz`, and `options` for SimulatedHeadset) in a child process."""

    def __init__(self, recipe: Recipe, station: Address, operator: str = "wander", seed: int = 0,
                 rate_hz: float | None = None, options: dict[str, Any] | None = None) -> None:
        ctx = mp.get_context("spawn")
        self._stop = ctx.Event()
        self._out = ctx.Queue()
        self._proc = ctx.Process(target=_child, args=(recipe.to_yaml(), tuple(station), operator, seed, rate_hz,
                                                      dict(options or {}), self._stop, self._out),
                                 name="sim-headset", daemon=True)
        self._proc.start()
        self.session_id: int | None = self._out.get(timeout=120.0)["session_id"]
        self._report: dict[str, Any] | None = None

    @property
    def alive(self) -> bool:
        """The child still runs (it ends by itself when the station says it is done)."""
        return self._proc.is_alive()

    def stop(self) -> dict[str, Any]:
        """Stop the headset; its report."""
        if self._report is None:
            self._stop.set()
            try:
                self._report = self._out.get(timeout=30.0)
            except Exception:  # noqa: BLE001 - queue.Empty: the child died without a report
                self._report = {}
            self._proc.join(timeout=5.0)
            if self._proc.is_alive():
                self._proc.kill()
        return self._report
