"""What a recording says about the link faults of its episode: gaps, holds, stale goals, jumps.

Read from the file alone, so it checks the station from the outside: a recording made
through a bad network (link/fault_relay.py) must show

- no stale goal applied: within a headset session, every recorded goal (`/headset/goal`)
  and every command made from a goal (`/robot/command` with `goal_seq` >= 0) has a higher
  sequence number than the one before it;
- no jump: no command step is larger than the safety filter's largest step (the recipe's
  `max_linear_speed`, `max_angular_speed_deg` and `max_gripper_speed` over `max_step_dt`),
  and between two safety decisions the command moves no faster than those speeds, timed
  by the filter's own clock (each `/safety/decision` carries its `t_s` and the command
  after it). Log times are not used for speeds: a loop preempted between reading its clock
  and stamping a message would make a legal step look fast;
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

#: m, rad: rounding allowed on top of a limit
TOLERANCE = 1e-6
_TOPICS = (ch.HEADSET_GOAL, ch.ROBOT_COMMAND, ch.SAFETY_DECISION, ch.LINK_EVENT, ch.EPISODE_EVENT)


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
    max_step_ratio: float = 0.0  # the largest command step over the filter's largest step (<= 1: no jump)
    max_speed_ratio: float = 0.0  # the fastest the command moved between two decisions, over the limits
    steps_over_limit: int = 0  # command steps above the largest step, and decision pairs above the speeds
    max_step_m: float = 0.0
    holds: int = 0  # `lost` link events
    resumes: int = 0  # `resumed` link events
    moved_while_held: int = 0  # commands between a `lost` and the next `resumed`
    longest_gap_s: float = 0.0  # longest time between two recorded goals
    link_events: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        """Every field, JSON-ready."""
        return asdict(self)


Pose3 = tuple[np.ndarray, np.ndarray, float]  # position, quaternion, gripper width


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
    _check_speeds(ep.topic(ch.SAFETY_DECISION), safety, out)
    return out


def _limits(safety: SafetySpec) -> tuple[float, float, float]:
    return safety.max_linear_speed, math.radians(safety.max_angular_speed_deg), safety.max_gripper_speed


def _ratio(now: Pose3, prev: Pose3, seconds: float, limits: tuple[float, float, float]) -> tuple[float, float]:
    """(how far the step prev -> now is past what `limits` allow in `seconds`, as a ratio; the step in m)."""
    (p, q, width), (pp, pq, pw) = now, prev
    lin = float(np.linalg.norm(p - pp))
    moves = (lin - TOLERANCE, _angle(q, pq) - TOLERANCE, abs(width - pw) - TOLERANCE)
    if seconds <= 0:
        return (math.inf if max(moves) > 0 else 0.0), lin
    return max(0.0, *(m / (limit * seconds) for m, limit in zip(moves, limits))), lin


def _pose_of(pose: dict | None, width: Any) -> Pose3 | None:
    if not pose or width is None:
        return None
    return np.asarray(pose["position"], float), np.asarray(pose["orientation"], float), float(width)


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


def _held_spans(events: list[tuple[int, Any]]) -> list[tuple[int, float]]:
    """(from, to) log times between each `lost` and the next time goals came back."""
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
    return held


def _check_commands(commands: list[tuple[int, Any]], events: list[tuple[int, Any]], safety: SafetySpec,
                    out: LinkCheck) -> None:
    out.commands = len(commands)
    limits = _limits(safety)
    new_session = sorted(t for t, m in events if m.get("event") in ("session_changed", "connected"))  # seq restarts
    held = _held_spans(events)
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
        cmd = _pose_of(c.get("pose"), c.get("gripper_width"))
        if cmd is None:
            continue
        if prev is not None:
            ratio, lin = _ratio(cmd, prev, safety.max_step_dt, limits)  # against the filter's largest step
            out.max_step_m = max(out.max_step_m, lin)
            out.max_step_ratio = max(out.max_step_ratio, ratio)
            if ratio > 1.0:
                out.steps_over_limit += 1
        prev = cmd


def _check_speeds(decisions: list[tuple[int, Any]], safety: SafetySpec, out: LinkCheck) -> None:
    limits = _limits(safety)
    prev: Pose3 | None = None
    prev_t = 0.0
    for _, d in decisions:
        cmd = _pose_of(d.get("command_pose"), d.get("command_width"))
        if cmd is None or d.get("t_s") is None:
            continue
        if prev is not None and d.get("outcome") != "reset":  # a reset puts the command where the robot is
            ratio, _ = _ratio(cmd, prev, d["t_s"] - prev_t, limits)
            out.max_speed_ratio = max(out.max_speed_ratio, ratio)
            if ratio > 1.0:
                out.steps_over_limit += 1
        prev, prev_t = cmd, d["t_s"]
