"""The operator at the terminal, scripted by what the session shows rather than by the clock.

A key is pressed once the session has got where the operator waits for it (the headset
heard, an episode recording for a while, the last one ended), never at a fixed time after
the start: on a loaded machine getting anywhere takes longer, and a key pressed too early
is refused or lands in the wrong state.
"""

from __future__ import annotations

import time
from typing import Callable

from democollect.link.messages import EpisodeState, LinkState
from democollect.session.manager import EpisodeManager

Until = Callable[[EpisodeManager], bool]


class Terminal:
    """The operator at the terminal: each key pressed once the session is where the operator
    waits for it, not at a fixed time (on a loaded machine getting there takes longer); the
    session ends when the last condition holds. `steps`: (until, key); key None ends it."""

    def __init__(self, steps: list[tuple[Until, str | None]], timeout_s: float = 120.0) -> None:
        self.steps = list(steps)
        self.manager: EpisodeManager | None = None
        self.deadline = time.monotonic() + timeout_s
        self.timed_out_at: int | None = None  # the step that never came (None: all did)
        self._total = len(self.steps)

    def should_stop(self) -> bool:
        """The manager's should_stop: called by its loop, in its thread, every iteration."""
        m = self.manager
        if m is not None and self.steps and self.steps[0][0](m):
            _until, key = self.steps.pop(0)
            if key is None:
                return True
            m.submit(key)  # one key a call: the next condition is first tried after the loop has taken this one
        if time.monotonic() > self.deadline:
            self.timed_out_at = self._total - len(self.steps)
            return True
        return False


def live(m: EpisodeManager) -> bool:
    """Idle, the headset heard: an episode can start."""
    return m.state == EpisodeState.IDLE and m.station.link_state == LinkState.LIVE


def recording_for(seconds: float, goals: bool = False) -> Until:
    """A recording for at least `seconds`, with (`goals`) a headset goal applied in it."""
    at_start: list[int] = []

    def until(m: EpisodeManager) -> bool:
        if m.state != EpisodeState.RECORDING:
            return False
        if not at_start:  # first seen before the loop's first step in it: the goals applied before it began
            at_start.append(m.station.stats.goals_applied)
        return m.elapsed_s >= seconds and (not goals or m.station.stats.goals_applied > at_start[0])
    return until


def ended(episodes: int) -> Until:
    """`episodes` episodes have ended, and the session is idle again."""
    return lambda m: len(m.summary.episodes) >= episodes and m.state == EpisodeState.IDLE
