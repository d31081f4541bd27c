"""SafetyFilter: the one object between the operator's goals and the robot backend.

The teleop loop calls `on_goal` for each goal from the headset, `tick` every iteration,
`set_paused` on the operator's pause button and `reset` at the start of an episode, and
drives the backend to `command`. Guarantees (tested in tests/test_safety_properties.py):

* every command has every polytope point inside the workspace walls (with one documented
  exception: after `reset` at a pose already outside, commands may only move back in - no
  wall is ever crossed further than before - until the robot is inside, then the rule holds);
* between two commands the EE origin moves at most max_linear_speed * elapsed, the hand
  turns at most max_angular_speed * elapsed and the width changes at most
  max_gripper_speed * elapsed;
* a goal that jumps (from the previous goal, or far from the command), a lost link, a pause,
  or a reset holds the robot where it is; it moves again only on a goal that starts near the
  held command (re-engagement).

States: 'engaged' (following goals), 'waiting_reengage' (holding until a goal arrives within
reengage_distance / reengage angle of the command), 'link_lost' (holding; no goal for
link_timeout), 'paused' (holding; goals are ignored). See docs/safety.md.
"""

from __future__ import annotations

from enum import StrEnum

import math
from dataclasses import dataclass, field

from democollect.geometry import Pose
from democollect.recipes import SafetySpec, WorkspaceSpec
from democollect.safety.deadman import Deadman
from democollect.safety.ee_polytope import EEPolytope
from democollect.safety.motion_limits import JumpRule, MotionLimits
from democollect.safety.path import Config
from democollect.safety.walls import PathResult, WallCheck, WallGuard
from democollect.safety.workspace import Workspace

class Outcome(StrEnum):
    """Every outcome a SafetyDecision can have (recorded as its value)."""

    ACCEPTED = "accepted"  # goal inside the walls; the command heads for it
    LIMITED = "limited"  # accepted, but the command is more than LAG_S behind it at the speed limits
    CLAMPED = "clamped"  # goal (or the path to it) crosses a wall; the command stops at the last safe pose
    REJECTED_WALL = "rejected_wall"  # goal crosses a wall (mode reject); the last safe goal stays
    REJECTED_JUMP = "rejected_jump"  # goal jumped (or is far from the held pose); holding until re-engaged
    REJECTED_INVALID = "rejected_invalid"  # goal not finite, or its gripper width out of range; ignored
    HELD_LINK_LOST = "held_link_lost"  # no goal for link_timeout: holding
    HELD_PAUSED = "held_paused"  # paused, or a goal arrived while paused: holding
    UNPAUSED = "unpaused"  # pause released: holding until re-engaged
    REENGAGED = "reengaged"  # a goal near the held pose: following again
    RESET = "reset"  # reset to the robot's pose: holding until re-engaged


class FilterState(StrEnum):
    """The safety filter's state (recorded as its value)."""

    ENGAGED = "engaged"
    WAITING_REENGAGE = "waiting_reengage"
    LINK_LOST = "link_lost"
    PAUSED = "paused"


OUTCOMES = tuple(o.value for o in Outcome)
STATES = tuple(s.value for s in FilterState)

#: A goal counts as 'limited' when the command is this far behind it (in seconds at the limits).
LAG_S = 0.05
#: m a goal's gripper width may lie outside 0..max and still be taken (clipped): rounding, not intent.
WIDTH_TOLERANCE = 0.001


def _json_float(x: float | None) -> float | None:
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def _pose_dict(p: Pose | None) -> dict[str, list[float]] | None:
    """The recordings' pose object {"position": [3], "orientation": [4]}; None if absent or not finite."""
    if p is None:
        return None
    values = [float(v) for v in p.to_list()]
    if not all(map(math.isfinite, values)):
        return None  # a rejected_invalid goal: no partial pose with nulls in it
    return {"position": values[:3], "orientation": values[3:]}


@dataclass
class SafetyDecision:
    """One safety decision: what came in, what was decided, and what the robot is driven to.

    For decisions not caused by a goal (held_link_lost, held_paused from set_paused,
    unpaused, reset, and an approach blocked during tick) goal_pose/goal_width are the held
    goal and seq is the last goal's (-1 before any).
    """

    t_s: float
    seq: int
    outcome: Outcome
    reason: str
    goal_pose: Pose
    goal_width: float
    command_pose: Pose
    command_width: float
    violating_vertices: list[list[float]] = field(default_factory=list)  # world points outside, (k, 3)
    violated_walls: list[int] = field(default_factory=list)  # wall indices (Workspace order)
    vertex_indices: list[int] = field(default_factory=list)  # polytope indices of violating_vertices
    state: FilterState = FilterState.ENGAGED  # filter state after the decision
    target_pose: Pose | None = None  # the goal the command now heads for (after clamping)
    target_width: float | None = None
    wall_outcome: Outcome | None = None  # a re-engage: what the walls did with its goal (ACCEPTED, CLAMPED, REJECTED_WALL)

    def to_dict(self) -> dict:
        """The /safety/decision message (schemas/mcap/democollect.SafetyDecision.json).

        Poses as {"position": [x, y, z], "orientation": [x, y, z, w]} (None if not finite),
        other non-finite numbers as None.
        """
        return {
            "t_s": _json_float(self.t_s),
            "seq": int(self.seq),
            "outcome": str(self.outcome),
            "reason": self.reason,
            "state": str(self.state),
            "goal_pose": _pose_dict(self.goal_pose),
            "goal_width": _json_float(self.goal_width),
            "command_pose": _pose_dict(self.command_pose),
            "command_width": _json_float(self.command_width),
            "target_pose": _pose_dict(self.target_pose),
            "target_width": _json_float(self.target_width),
            "violating_vertices": [[_json_float(v) for v in p] for p in self.violating_vertices],
            "violated_walls": [int(j) for j in self.violated_walls],
            "vertex_indices": [int(i) for i in self.vertex_indices],
        }


class SafetyFilter:
    """Walls, speed limits, jump detection and the deadman, applied to every goal."""

    def __init__(
        self,
        workspace: WorkspaceSpec,
        safety: SafetySpec,
        gripper_max_width: float,
        polytope: EEPolytope | None = None,
    ) -> None:
        """From the recipe's workspace and safety sections; `polytope` overrides the recipe's."""
        if not (math.isfinite(gripper_max_width) and gripper_max_width > 0):
            raise ValueError(f"gripper_max_width must be > 0, got {gripper_max_width}")
        self.workspace = Workspace.from_spec(workspace)
        self.polytope = polytope if polytope is not None else EEPolytope.from_spec(workspace)
        self.guard = WallGuard(self.workspace, self.polytope)
        self.mode = safety.mode
        self.limits = MotionLimits.from_spec(safety)
        self.jumps = JumpRule.from_spec(safety)
        self.deadman = Deadman(safety.link_timeout)
        self.gripper_max_width = float(gripper_max_width)
        self._state = FilterState.WAITING_REENGAGE
        self._cmd: Config | None = None
        self._target: Config | None = None
        self._at_target = True
        self._cmd_safe = True
        self._target_safe = True
        self._t = 0.0
        self._prev_goal: Config | None = None
        self._seq = -1
        self._cmd_pose: Pose | None = None

    # -- public -------------------------------------------------------------------------

    @property
    def command(self) -> tuple[Pose, float]:
        """(pose, gripper width) the backend should be driven to now."""
        cmd = self._require()
        if self._cmd_pose is None:
            self._cmd_pose = cmd.pose()
        return self._cmd_pose, cmd.w

    @property
    def target(self) -> tuple[Pose, float]:
        """(pose, width) the command is heading for (the last accepted, possibly clamped, goal)."""
        self._require()
        assert self._target is not None
        return self._target.pose(), self._target.w

    @property
    def state(self) -> FilterState:
        """'engaged' | 'waiting_reengage' | 'link_lost' | 'paused'."""
        return self._state

    @property
    def command_inside(self) -> bool:
        """The command is inside the walls (False only while entering after a reset outside)."""
        return self._cmd_safe

    @property
    def wall_names(self) -> list[str]:
        """Human names of the walls, by index (box.x_min ... then half_spaces.i)."""
        return list(self.workspace.names)

    def reset(self, pose: Pose, gripper_width: float, now_s: float) -> SafetyDecision:
        """Command := the robot's current pose; hold until a goal arrives near it (re-engage).

        A pose outside the walls is accepted (the robot is where it is), and commands may
        then only move back inside; the returned decision lists the violations.
        """
        now_s = self._now(now_s)
        if not (all(map(math.isfinite, pose.position.tolist())) and math.isfinite(gripper_width)):
            raise ValueError("reset: the robot pose and width must be finite")
        cfg = Config.from_pose(pose, self._clip_width(gripper_width))
        chk = self.guard.check_config(cfg)
        self._set_cmd(cfg)
        self._cmd_safe = chk.safe
        self._hold()
        self._t = now_s
        self._prev_goal = None
        self._state = FilterState.WAITING_REENGAGE
        self.deadman.arm(now_s)
        reason = f"reset at the robot's pose; {self._reengage_hint()}"
        if not chk.safe:
            reason += (
                f"; the pose is outside walls {self._names(chk.wall_indices)} by up to {chk.worst * 1000:.1f} mm:"
                " commands may only move back inside until it is"
            )
        return self._decision(now_s, Outcome.RESET, reason, cfg, chk)

    def on_goal(self, goal: Pose, gripper_width: float, now_s: float, seq: int) -> SafetyDecision:
        """A fresh goal from the headset: decide, update the command, and report the decision."""
        self._require()
        now_s = self._now(now_s)
        self._seq = int(seq)
        invalid = self._invalid_goal(goal, gripper_width)
        if invalid is not None:  # never reinterpreted: a width of -1 must not close the gripper
            self._advance(now_s)
            held = self._target
            assert held is not None
            return self._decision(now_s, Outcome.REJECTED_INVALID, invalid, held, None, goal, float(gripper_width))
        raw_width = float(gripper_width)
        g = Config.from_pose(goal, self._clip_width(raw_width))
        prefix = ""
        if self._state in (FilterState.ENGAGED, FilterState.WAITING_REENGAGE) and self.deadman.expired(now_s):
            prefix = f"link was silent for {self.deadman.silent_for(now_s):.3f} s (> {self.deadman.timeout} s); "
            self._advance(now_s)
            self._hold()
            self._state = FilterState.LINK_LOST
        self.deadman.feed(now_s)

        chk: WallCheck | None = None
        wall_outcome: str | None = None
        if self._state == FilterState.PAUSED:
            outcome, reason = Outcome.HELD_PAUSED, "paused: goal ignored"
        elif self._state in (FilterState.WAITING_REENGAGE, FilterState.LINK_LOST):
            near, d, a = self.jumps.near(g, self._require())
            if near:
                self._state = FilterState.ENGAGED
                wall_outcome, wall_reason, chk = self._apply_walls(g)
                outcome = Outcome.REENGAGED
                reason = f"goal within {d * 1000:.0f} mm / {math.degrees(a):.0f} deg of the held pose: re-engaged"
                if wall_outcome != Outcome.ACCEPTED:
                    reason += f"; {wall_reason}"
            else:
                self._state = FilterState.WAITING_REENGAGE
                outcome = Outcome.REJECTED_JUMP
                reason = f"goal {d * 1000:.0f} mm / {math.degrees(a):.0f} deg from the held pose; "
                reason += self._reengage_hint()
        else:
            jump, d, a = self.jumps.jump(g, self._prev_goal)
            far, d_cmd = self.jumps.too_far(g, self._require())
            if jump or far:
                self._advance(now_s)
                self._hold()
                self._state = FilterState.WAITING_REENGAGE
                outcome = Outcome.REJECTED_JUMP
                limit = f"{self.jumps.jump_threshold * 1000:.0f} mm"
                why = (
                    f"goal jumped {d * 1000:.0f} mm / {math.degrees(a):.0f} deg from the previous goal"
                    f" (limits {limit} / {math.degrees(self.jumps.jump_angle):.0f} deg)"
                    if jump
                    else f"goal is {d_cmd * 1000:.0f} mm from the command (limit {limit})"
                )
                reason = f"{why}; holding; {self._reengage_hint()}"
            else:
                outcome, reason, chk = self._apply_walls(g)
        self._prev_goal = g

        blocked = self._advance(now_s)
        if blocked is not None:
            outcome = Outcome.CLAMPED if outcome in (Outcome.ACCEPTED, Outcome.LIMITED, Outcome.CLAMPED) else outcome
            reason = (reason + "; " if reason else "") + self._blocked_reason(blocked)
        elif outcome == Outcome.ACCEPTED and self._lagging():
            outcome = Outcome.LIMITED
            reason = "speed limits: the command is behind the goal"
        if chk is None:
            chk = self.guard.check_config(g)
        decision = self._decision(now_s, outcome, prefix + reason, g, chk, goal, raw_width)
        if outcome == Outcome.REENGAGED:
            decision.wall_outcome = Outcome.CLAMPED if blocked is not None and wall_outcome == Outcome.ACCEPTED else wall_outcome
        return decision

    def tick(self, now_s: float) -> SafetyDecision | None:
        """Continue the rate-limited approach; fire the deadman. A decision when something was decided."""
        self._require()
        now_s = self._now(now_s)
        if self._state != FilterState.LINK_LOST and self.deadman.fire(now_s):
            self._advance(now_s)
            self._hold()
            if self._state != FilterState.PAUSED:
                self._state = FilterState.LINK_LOST
            silent = self.deadman.silent_for(now_s)
            reason = f"no goal for {silent:.3f} s (link_timeout {self.deadman.timeout} s): holding"
            return self._decision(now_s, Outcome.HELD_LINK_LOST, reason, self._target, None)
        blocked = self._advance(now_s)
        if blocked is not None:
            return self._decision(now_s, Outcome.CLAMPED, self._blocked_reason(blocked), self._target, None)
        return None

    def set_paused(self, paused: bool, now_s: float) -> SafetyDecision | None:
        """Pause holds the command where it is; un-pause waits for a goal near it. None if nothing was decided."""
        self._require()
        now_s = self._now(now_s)
        blocked = self._advance(now_s)  # time passes for the approach either way
        if paused == (self._state == FilterState.PAUSED):
            if blocked is not None:
                return self._decision(now_s, Outcome.CLAMPED, self._blocked_reason(blocked), self._target, None)
            return None
        self._hold()
        if paused:
            self._state = FilterState.PAUSED
            return self._decision(now_s, Outcome.HELD_PAUSED, "paused by the operator: holding", self._target, None)
        self._state = FilterState.LINK_LOST if self.deadman.tripped else FilterState.WAITING_REENGAGE
        return self._decision(now_s, Outcome.UNPAUSED, f"un-paused: {self._reengage_hint()}", self._target, None)

    # -- internals ----------------------------------------------------------------------

    def _require(self) -> Config:
        if self._cmd is None:
            raise RuntimeError("SafetyFilter: call reset(pose, width, now) with the robot's pose first")
        return self._cmd

    @staticmethod
    def _now(now_s: float) -> float:
        now_s = float(now_s)
        if not math.isfinite(now_s):
            raise ValueError(f"now_s must be finite, got {now_s}")
        return now_s

    def _invalid_goal(self, goal: Pose, gripper_width: float) -> str | None:
        """Why a goal is not one to act on (None: it is)."""
        if not (all(map(math.isfinite, goal.position.tolist())) and math.isfinite(gripper_width)):
            return "goal position or width is not finite"
        if not -WIDTH_TOLERANCE <= gripper_width <= self.gripper_max_width + WIDTH_TOLERANCE:
            return (f"gripper width {gripper_width:.4g} m is outside 0..{self.gripper_max_width:.4g} m: "
                    "goal rejected, not reinterpreted")
        return None

    def _clip_width(self, w: float) -> float:
        return min(max(float(w), 0.0), self.gripper_max_width)

    def _set_cmd(self, c: Config) -> None:
        self._cmd = c
        self._cmd_pose = None

    def _hold(self) -> None:
        """The goal becomes the command: stop where it is."""
        self._target = self._cmd
        self._at_target = True
        self._target_safe = self._cmd_safe

    def _set_target(self, c: Config, safe: bool) -> None:
        self._target = c
        self._target_safe = safe
        self._at_target = self._cmd is not None and c.same_as(self._cmd)

    def _apply_walls(self, g: Config) -> tuple[str, str, WallCheck]:
        """Walls for a goal while engaged: accept, reject, or clamp (and slide)."""
        chk = self.guard.check_config(g)
        if chk.safe:
            self._set_target(g, True)
            return Outcome.ACCEPTED, "", chk
        where = f"goal puts {len(chk.vertex_indices)} point(s) outside {self._names(chk.wall_indices)}"
        if self.mode == "reject":
            kept = "the last safe goal" if self._target_safe else "the held pose"
            return Outcome.REJECTED_WALL, f"{where}: kept {kept}", chk
        start = self._target
        assert start is not None
        if not self._target_safe:
            return Outcome.REJECTED_WALL, f"{where}: kept the held pose (clamp needs a start inside the walls)", chk
        res = self.guard.slide(start, g)
        self._set_target(res.config, True)
        how = f"stopped at the last safe pose on the way (fraction {res.fraction:.3f}), slid along the wall"
        return Outcome.CLAMPED, f"{where}: {how}", chk

    def _advance(self, now_s: float) -> PathResult | None:
        """Move the command towards the target for the time since the last step.

        Returns the path result when a wall blocked the step (the target is then dropped and
        the command holds at the last allowed point).
        """
        dt = now_s - self._t
        if dt <= 0.0:
            return None
        self._t = now_s
        if self._at_target:
            return None
        cmd, target = self._cmd, self._target
        assert cmd is not None and target is not None
        end, _ = self.limits.step(cmd, target, dt)
        if self._cmd_safe:
            if (end is target and self._target_safe) or self.guard.is_safe(end):
                self._set_cmd(end)
                self._at_target = end is target
                return None
            res = self.guard.furthest(cmd, end, self.guard.safe_predicate)
        else:
            allowed = self.guard.no_worse_predicate(cmd)
            if bool(allowed(self.guard.distances_one(end)[None])[0]):
                self._set_cmd(end)
                self._cmd_safe = self.guard.is_safe(end)
                self._at_target = end is target
                return None
            res = self.guard.furthest(cmd, end, allowed)
        self._set_cmd(res.config)
        if not self._cmd_safe:
            self._cmd_safe = self.guard.is_safe(res.config)
        self._hold()
        return res

    def _lagging(self) -> bool:
        if self._at_target:
            return False
        cmd, target = self._cmd, self._target
        assert cmd is not None and target is not None
        return (
            self.limits.pose_fraction(cmd, target, LAG_S) < 1.0
            or abs(target.w - cmd.w) > self.limits.max_gripper_speed * LAG_S
        )

    def _blocked_reason(self, res: PathResult) -> str:
        return (
            f"the way to the goal crosses {self._names(res.walls)} (the hand turns through it):"
            " holding at the last safe pose on the way"
        )

    def _reengage_hint(self) -> str:
        return (
            f"waiting for a goal within {self.jumps.reengage_distance * 1000:.0f} mm and"
            f" {math.degrees(self.jumps.reengage_angle):.0f} deg of the held pose"
        )

    def _names(self, walls: list[int]) -> str:
        return ", ".join(self.workspace.names[j] for j in walls) or "no wall"

    def _decision(
        self,
        now_s: float,
        outcome: Outcome,
        reason: str,
        goal: Config,
        chk: WallCheck | None,
        goal_pose: Pose | None = None,
        goal_width: float | None = None,
    ) -> SafetyDecision:
        pose, width = self.command
        target = self._target
        assert target is not None
        return SafetyDecision(
            t_s=now_s,
            seq=self._seq,
            outcome=outcome,
            reason=reason,
            goal_pose=goal.pose() if goal_pose is None else goal_pose,
            goal_width=goal.w if goal_width is None else goal_width,
            command_pose=pose,
            command_width=width,
            violating_vertices=[] if chk is None else chk.violating_points.tolist(),
            violated_walls=[] if chk is None else list(chk.wall_indices),
            vertex_indices=[] if chk is None else list(chk.vertex_indices),
            state=self._state,
            target_pose=pose if target is self._cmd else target.pose(),
            target_width=target.w,
        )
