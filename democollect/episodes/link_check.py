"""What a recording says about the link faults of its episode: gaps, holds, stale goals, jumps.

Read from the file alone, so it checks the station from the outside: a recording made
through a bad network (link/fault_relay.py) must show

- no stale goal applied: within a headset session, every recorded goal (`/headset/goal`)
  and every command made from a goal (`/robot/command` with `goal_seq` >= 0) has a higher
  sequence number than the one before it;
- no jump: between two commands the hand moves no more than the recipe's speed limits
  allow for the time between them (`max_linear_speed`, `max_angular_speed_deg`,
  `max_gripper_speed`, the time capped at `max_step_dt`, as the safety filter caps it);
- a held robot: no command between a `lost` link event and the next `resumed`;
- the gaps marked: `lost` / `resumed` link events (the resumed one says how long the
  headset was silent);
- a complete file, readable to its end.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from democollect.episodes import channels as ch
from democollect.episodes.reader import NotRecordingError, UnfinishedRecordingError, read_episode
from democollect.recipes import SafetySpec

#: s added to the time between two commands' log times: the log time is read a little
#: after the safety filter's clock, and the two readings may be apart by a scheduler slice.
CLOCK_SLACK_S = 0.002
_TOPICS = (ch.HEADSET_GOAL, ch.ROBOT_COMMAND, ch.LINK_EVENT, ch.EPISODE_EVENT)


@dataclass
class LinkCheck:
    """The findings for one episode file."""

    path: str
    complete: bool  # footer present and every message decodes, up to the stop event
    error: str | None = None
    goals: int = 0
    commands: int = 0
    stale_goals_recorded: int = 0  # goals not newer than the one before (same session)
    stale_goals_applied: int = 0  # commands from a goal not newer than the last applied one
    max_step_ratio: float = 0.0  # the largest command step over what the limits allow (<= 1: no jump)
    steps_over_limit: int = 0
    max_step_m: float = 0.0
    holds: int = 0  # `lost` link events
    resumes: int = 0  # `resumed` link events
    moved_while_held: int = 0  # commands between a `lost` and the next `resumed`
    longest_gap_s: float = 0.0  # longest time between two recorded goals
    link_events: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        """Every field, JSON-ready."""
        return asdict(self)


def _angle(q1: np.ndarray, q2: np.ndarray) -> float:
    d = min(1.0, abs(float(np.dot(q1, q2))))
    return 2.0 * math.acos(d)


def check_link_faults(path: str | Path, safety: SafetySpec) -> LinkCheck:
    """Check one recorded episode against `safety` (the recipe's limits); never raises for a bad file."""
    path = Path(path)
    try:
        ep = read_episode(path, _TOPICS)
    except (UnfinishedRecordingError, NotRecordingError, OSError) as e:
        return LinkCheck(str(path), complete=False, error=str(e))
    stopped = any(isinstance(m, dict) and m.get("event") == "stop" for _, m in ep.topic(ch.EPISODE_EVENT))
    out = LinkCheck(str(path), complete=stopped, error=None if stopped else "no stop event: the file ends early")
    _check_goals(ep.topic(ch.HEADSET_GOAL), out)
    events = [(t, m) for t, m in ep.topic(ch.LINK_EVENT) if isinstance(m, dict)]
    out.link_events = [f"{m.get('event')}: {m.get('detail')}" for _, m in events]
    out.holds = sum(1 for _, m in events if m.get("event") == "lost")
    out.resumes = sum(1 for _, m in events if m.get("event") == "resumed")
    _check_commands(ep.topic(ch.ROBOT_COMMAND), events, safety, out)
    return out


def _check_goals(goals: list[tuple[int, Any]], out: LinkCheck) -> None:
    out.goals = len(goals)
    highest: dict[Any, int] = {}
    last_t = None
    for t, g in goals:
        sid, seq = g.get("session_id"), int(g.get("seq", 0))
        if seq <= highest.get(sid, 0):
            out.stale_goals_recorded += 1
        highest[sid] = max(highest.get(sid, 0), seq)
        if last_t is not None:
            out.longest_gap_s = max(out.longest_gap_s, (t - last_t) / 1e9)
        last_t = t


def _check_commands(commands: list[tuple[int, Any]], events: list[tuple[int, Any]], safety: SafetySpec,
                    out: LinkCheck) -> None:
    out.commands = len(commands)
    v, w, g = safety.max_linear_speed, math.radians(safety.max_angular_speed_deg), safety.max_gripper_speed
    # times at which a new session starts (its numbering starts again) and the held spans
    new_session = sorted(t for t, m in events if m.get("event") in ("session_changed", "connected"))
    held: list[tuple[int, float]] = []
    start = None
    for t, m in events:
        e = m.get("event")
        if e == "lost" and start is None:
            start = t
        elif e in ("resumed", "live", "connected", "session_changed") and start is not None:
            held.append((start, t))
            start = None
    if start is not None:
        held.append((start, math.inf))
    last_seq, prev, session_i = -1, None, 0
    for t, c in commands:
        while session_i < len(new_session) and new_session[session_i] <= t:
            session_i += 1
            last_seq = -1
        seq = int(c.get("goal_seq", -1))
        if seq >= 0:
            if seq <= last_seq:
                out.stale_goals_applied += 1
            last_seq = max(last_seq, seq)
        if any(a < t < b for a, b in held):
            out.moved_while_held += 1
        pose = c.get("pose") or {}
        p, q, width = np.asarray(pose.get("position"), float), np.asarray(pose.get("orientation"), float), float(c["gripper_width"])
        if prev is not None:
            tp, pp, pq, pw = prev
            dt = min((t - tp) / 1e9 + CLOCK_SLACK_S, safety.max_step_dt)
            lin = float(np.linalg.norm(p - pp))
            ratio = max(lin / (v * dt), _angle(q, pq) / (w * dt), abs(width - pw) / (g * dt))
            out.max_step_m = max(out.max_step_m, lin)
            out.max_step_ratio = max(out.max_step_ratio, ratio)
            if ratio > 1.0 + 1e-6:
                out.steps_over_limit += 1
        prev = (t, p, q, width)
