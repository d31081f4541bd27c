"""The station core: headset goals -> safety -> robot -> tracker -> scene back to the headset.

One loop for every configuration: live teleop and recording (wall clock, UDP), sim runs
and scripted recordings (sim clock, in-process link), replays (sim clock, no headset, the
recorded commands as the command source) and benchmarks. It knows neither the clock nor
the wire: it takes a `Clock` and a `Transport`. Each `step` waits (on the clock) for
input until the next tick is due, then:

1. every new headset frame goes through the safety filter, in order; button presses are
   counted; the resulting command goes to the arm and gripper at once;
2. a scene update goes back right away (so the headset's round trip is one station pass),
   and otherwise on a fixed tick, so a paused or silent headset still sees the scene;
3. on the control tick robot time advances (a sim steps in physics-step slices, answering
   goals between them), robot state and the tracker are sampled, and the deadman is checked.

It records nothing itself: while a `RecordingTap` is attached it emits every event to it.
The episode manager drives it through the public methods below.
"""

from __future__ import annotations

import time
from dataclasses import replace

from democollect.clutch import Clutch
from democollect.core.clock import Clock, WallClock
from democollect.core.command_source import CommandSource
from democollect.core.descriptors import object_descriptors
from democollect.core.loop_stats import LoopStats
from democollect.core.tap import RecordingStart, RecordingTap, RobotSample
from democollect.core.transport import Transport
from democollect.link.messages import (
    BlockReason,
    EpisodeStatus,
    GoalFeedback,
    GoalStatus,
    HeadsetFrame,
    LinkState,
    StationUpdate,
)
from democollect.link.scene_sync import SceneSync
from democollect.rig import Rig
from democollect.safety.filter import Outcome, SafetyDecision, SafetyFilter
from democollect.vision.base import ObjectState

MAX_TICK_S = 0.1  # the most robot time one control tick may advance: a stalled machine must not make the sim leap

_OUTCOME_FEEDBACK: dict[Outcome, tuple[GoalStatus, BlockReason]] = {
    Outcome.ACCEPTED: (GoalStatus.ACCEPTED, BlockReason.NONE),
    Outcome.REENGAGED: (GoalStatus.ACCEPTED, BlockReason.NONE),
    Outcome.LIMITED: (GoalStatus.CLAMPED, BlockReason.STEP_LIMIT),
    Outcome.CLAMPED: (GoalStatus.CLAMPED, BlockReason.WORKSPACE),
    Outcome.REJECTED_WALL: (GoalStatus.BLOCKED, BlockReason.WORKSPACE),
    Outcome.REJECTED_JUMP: (GoalStatus.BLOCKED, BlockReason.JUMP),
    Outcome.HELD_LINK_LOST: (GoalStatus.BLOCKED, BlockReason.LINK),
    Outcome.HELD_PAUSED: (GoalStatus.BLOCKED, BlockReason.PAUSED),
    Outcome.REJECTED_INVALID: (GoalStatus.BLOCKED, BlockReason.INVALID),
}


def goal_feedback_for(d: SafetyDecision) -> tuple[GoalStatus, BlockReason]:
    """The goal status and block reason the headset is told for a safety decision (docs/protocol.md, section 7)."""
    if d.outcome == Outcome.REENGAGED and d.wall_outcome in _OUTCOME_FEEDBACK:
        return _OUTCOME_FEEDBACK[d.wall_outcome]  # re-engaged, but the walls had their say
    return _OUTCOME_FEEDBACK.get(d.outcome, (GoalStatus.BLOCKED, BlockReason.OTHER))


APPLIED_OUTCOMES = frozenset({Outcome.ACCEPTED, Outcome.REENGAGED, Outcome.LIMITED, Outcome.CLAMPED})


class StationCore:
    """The station side of the rig: owns the loop, not the episode lifecycle."""

    def __init__(self, rig: Rig, transport: Transport, clock: Clock | None = None, safety: CommandSource | None = None) -> None:
        self.rig = rig
        self.recipe = rig.recipe
        self.transport = transport
        self.clock = clock or WallClock()
        self.safety: CommandSource = safety or SafetyFilter(rig.recipe.workspace, rig.recipe.safety, rig.recipe.robot.gripper_max_width)
        self.stats = LoopStats()
        self.sync = SceneSync(object_descriptors(rig.recipe))
        self.clutch = Clutch()
        self._tap: RecordingTap | None = None
        self._episode = EpisodeStatus()
        self._accepting_goals = True  # False while resetting: goals are answered, not applied
        self._paused = False
        self._link_state = LinkState.UNKNOWN
        self._presses: dict[str, int] = {}
        self._headset_known: list[str] = []
        self._headset_unknown: list[str] = []
        self._last_buttons = None
        self._session_id: int | None = None
        self._last_frame: tuple[float, int] | None = None  # (clock time, seq) of the latest frame heard
        # a transport whose wire has events of its own (a socket lost and reopened) hands them over here
        self._take_link_events = getattr(transport, "take_link_events", None)
        self._feedback = GoalFeedback()
        self._control_dt = 1.0 / rig.recipe.rates.control_hz
        self._scene_dt = 1.0 / rig.recipe.rates.scene_tick_hz
        now = self.clock.now()
        self._last_advance = now
        self._next_control = now
        self._last_update_sent = 0.0
        self._objects: list[ObjectState] = []
        self._sent_command = None
        self.reset_robot_reference()

    # --- what the episode manager reads -------------------------------------------------

    @property
    def paused(self) -> bool:
        """Control paused (headset A button or the terminal)."""
        return self._paused

    @property
    def link_state(self) -> LinkState:
        """UNKNOWN (no headset yet), LIVE or HOLD (goals stopped)."""
        return self._link_state

    @property
    def peer(self) -> tuple[str, int] | None:
        """The headset's address, once heard."""
        return self.transport.peer

    @property
    def recording(self) -> bool:
        """A recording tap is attached."""
        return self._tap is not None

    def objects(self) -> list[ObjectState]:
        """The objects as last tracked."""
        return list(self._objects)

    def object_count(self) -> int:
        """How many objects are tracked and visible now."""
        objects = self._objects
        if hasattr(objects, "rows"):  # an ObjectTable: every object in it is visible
            return len(objects)
        return sum(1 for o in objects if o.visible)

    def scene_staleness(self) -> dict:
        """How fresh the headset's scene is kept: the share of objects the last update refreshed and
        the age of the objects' last sent states (ms: median, p99, oldest)."""
        age = self.sync.staleness(self.clock.now())
        last = self.sync.last
        return {
            "refreshed": last.sent / last.objects if last.objects else 1.0,
            "age_ms_p50": age.p50_s * 1e3, "age_ms_p99": age.p99_s * 1e3, "age_ms_max": age.max_s * 1e3,
            "creates_waiting": last.creates_waiting,
        }

    def take_presses(self) -> dict[str, int]:
        """Button presses counted since the last call (from headset frames)."""
        presses, self._presses = self._presses, {}
        return presses

    # --- what the episode manager does --------------------------------------------------

    def publish_episode(self, status: EpisodeStatus) -> None:
        """The episode status the headset is shown (pause and link state are the core's own)."""
        self._episode = status

    def accept_goals(self, accepting: bool) -> None:
        """While not accepting (a reset), goals are answered but never applied."""
        self._accepting_goals = accepting

    def begin_recording(self, tap: RecordingTap) -> None:
        """Attach a recording tap and tell it where the station stands now."""
        self._tap = tap
        backend = self.rig.backend
        snapshot = getattr(backend, "sim_snapshot", None)
        start = RecordingStart(
            link_state=self._link_state.name.lower(),
            peer=self._peer_text(),
            link_counters=self.transport.stats.counters(),
            objects=list(self._objects),
            sim_snapshot=snapshot() if snapshot is not None else None,
            sim_step=self._sim_step(),
        )
        tap.started(start, self.clock.time_ns())

    def end_recording(self) -> None:
        """Detach the tap: nothing more is emitted."""
        self._tap = None

    def reset_robot_reference(self) -> None:
        """Make the robot's present pose the safe command (after a reset or at start)."""
        arm, grip = self.rig.backend.arm, self.rig.backend.gripper
        now = self.clock.now()
        self.safety.reset(arm.get_pose(), grip.get_gripper_width(), now)
        self.clutch.release()
        self._sent_command = None
        self._objects = self.rig.tracker.update(now)

    def hold(self) -> None:
        """Stop the robot where it is (recording failure, quit)."""
        self.rig.backend.arm.hold()
        self.reset_robot_reference()

    def set_paused(self, paused: bool) -> None:
        """Pause or resume control (A button, or the terminal)."""
        self._paused = paused
        decision = self.safety.set_paused(paused, self.clock.now())
        if decision is not None:
            self._on_decision(decision, self._feedback.seq, self._feedback.sent_ns, self.clock.time_ns())
        if not paused:
            self.clutch.engage_on_next_goal()
        if self._tap is not None:
            self._tap.episode_event("pause" if paused else "resume", self._episode.index, self.clock.time_ns())

    # --- the loop ------------------------------------------------------------------------

    def step(self, deadline: float | None = None) -> None:
        """One loop iteration: wait for input until the next tick (or `deadline`), then do the work due."""
        wake = min(self._next_control, self._last_update_sent + self._scene_dt)
        if deadline is not None:
            wake = min(wake, deadline)
        self.clock.wait(self.transport, wake)
        self.stats.iterations += 1
        frames = self.transport.poll()
        now = self.clock.now()
        if self._take_link_events is not None:
            self._record_wire_events()
        if frames:
            self._handle_frames(frames, now)
            self._send_update(now)
        if now >= self._next_control:
            self._control_tick(now)
        # the same sum as the wake time above: on a sim clock that wakes exactly then, a
        # difference (now - last >= dt) can round below dt and the loop would never move on
        if now >= self._last_update_sent + self._scene_dt:
            self._send_update(now)

    def _handle_frames(self, frames: list[HeadsetFrame], now: float) -> None:
        t_ns = self.clock.time_ns()
        tap = self._tap
        for frame in frames:
            self._note_session(frame, t_ns, now)
            self._count_presses(frame)
            if not frame.goal_valid:
                continue  # a hello or lost tracking: answered, never applied; the deadman runs on
            self.stats.goals_received += 1
            if tap is not None:
                tap.goal(frame, t_ns)
            if not self._accepting_goals:
                self._feedback = GoalFeedback(GoalStatus.BLOCKED, BlockReason.NOT_READY, "station resetting", frame.seq, frame.sent_ns)
                continue
            goal = self.clutch.map(frame.goal_pose, self.safety.command[0])
            decision = self.safety.on_goal(goal, frame.gripper_width, now, frame.seq)
            self._on_decision(decision, frame.seq, frame.sent_ns, t_ns)
        latest = frames[-1]
        self._last_frame = (now, latest.seq)
        self._headset_known, self._headset_unknown = latest.known_keys, latest.unknown_keys
        hand = self.rig.hand if self.rig.hand is not None else getattr(self.rig.backend, "hand", None)
        bends = hand is not None and latest.finger_bends is not None and self._accepting_goals and not self._paused
        # A gripper that is this very hand (robots.five_finger.HandGripper) must not first close
        # every finger to the width and then take the bends: the bends drive it alone.
        self._apply_command(t_ns, latest.seq, gripper=not (bends and getattr(self.rig.backend.gripper, "hand", None) is hand))
        if bends:
            hand.set_finger_bends(latest.finger_bends)
            if tap is not None:
                tap.hand_command(latest.seq, latest.finger_bends, t_ns)
        received = self.transport.last_receive_time
        if received is not None:
            self.stats.goal_to_command_ns.append(int((self.clock.now() - received) * 1e9))

    def _on_decision(self, d: SafetyDecision, seq: int, sent_ns: int, t_ns: int) -> None:
        if d.outcome in APPLIED_OUTCOMES:
            self.stats.goals_applied += 1
        if d.violated_walls:
            self.stats.wall_hits += 1
        status, reason = goal_feedback_for(d)
        self._feedback = GoalFeedback(status, reason, d.reason[:200], seq, sent_ns)
        if self._tap is not None:
            self._tap.decision(d, t_ns)

    def _apply_command(self, t_ns: int, seq: int, gripper: bool = True) -> None:
        command = self.safety.command
        if command is None:  # a replay before its first recorded command
            return
        pose, width = command
        if self._sent_command is not None and self._sent_command[0] is pose and self._sent_command[1] == width:
            return
        backend = self.rig.backend
        backend.arm.go_to_pose(pose)
        if gripper:
            backend.gripper.goto_gripper(width)
        self._sent_command = (pose, width)
        if self._tap is not None:
            self._tap.command(seq, pose, width, self.safety.state, self._sim_step(), t_ns)

    def _control_tick(self, now: float) -> None:
        t_ns = self.clock.time_ns()
        decision = self.safety.tick(now)
        if decision is not None:
            # not a reply to a goal: the feedback keeps echoing the latest goal's seq and time
            self._on_decision(decision, self._feedback.seq, self._feedback.sent_ns, t_ns)
            if decision.outcome == Outcome.HELD_LINK_LOST and self._link_state == LinkState.LIVE:
                self._set_link(LinkState.HOLD, t_ns, decision.reason)  # (no headset yet stays UNKNOWN)
        self._apply_command(t_ns, -1)
        dt = min(now - self._last_advance, MAX_TICK_S)
        self._last_advance = now
        self._advance_serving_goals(dt)
        self._next_control += self._control_dt
        if self._next_control < now:  # fell behind: skip, do not burst
            self._next_control = now + self._control_dt
        if self.transport.wait_readable(0.0):
            self._serve_pending()
        self._objects = self.rig.tracker.update(now)
        tap = self._tap
        if tap is not None:
            arm, grip = self.rig.backend.arm, self.rig.backend.gripper
            robot = RobotSample(arm.get_pose(), grip.get_gripper_width(), arm.get_joint_positions(),
                                arm.get_joint_velocities(), self._sim_step())
            tap.tick(now, t_ns, robot, self._objects, self.transport.stats.counters())
            detections = self.rig.detections() if self.rig.detections is not None else None
            if detections:  # already made off the loop (a detector process or thread): only handed on
                tap.detections(detections, t_ns)

    def _advance_serving_goals(self, dt: float) -> None:
        """Let robot time pass in physics-step slices, answering any goal that arrives between them.

        A goal landing mid-tick then waits for one physics step, not the whole tick.
        """
        backend, stats = self.rig.backend, self.stats
        stats.robot_time_s += dt
        cpu = time.process_time()
        step = getattr(backend, "physics_dt", None)
        if not step:
            backend.advance(dt)
        while step and dt > 1e-9:
            piece = min(step, dt)
            backend.advance(piece)
            dt -= piece
            if self.transport.wait_readable(0.0):
                self._serve_pending()
            else:  # a command source may change with robot time (a replay's recorded commands)
                self._apply_command(self.clock.time_ns(), -1)
        stats.advance_cpu_s += time.process_time() - cpu

    def _serve_pending(self) -> None:
        frames = self.transport.poll()
        if frames:
            now = self.clock.now()
            self._handle_frames(frames, now)
            self._send_update(now)

    def _episode_status(self) -> EpisodeStatus:
        ep = self._episode  # the manager's view; pause and link state are the core's own
        if ep.paused == self._paused and ep.link == self._link_state:
            return ep
        self._episode = replace(ep, paused=self._paused, link=self._link_state)
        return self._episode

    def _send_update(self, now: float) -> None:
        backend = self.rig.backend
        hand = backend.arm.get_pose()
        budget = getattr(self.transport, "scene_budget", None)  # the link's, under its bandwidth cap
        delta = self.sync.step(self._objects, self._headset_known, self._headset_unknown, now=now,
                               hand=hand.position, budget=budget() if budget is not None else None)
        for text in self.sync.take_notices():
            notice = getattr(self.transport, "notice", None)  # the link tells the operator (StationLink.notice)
            if notice is not None:
                notice(text)
        msg = delta.apply_to(
            StationUpdate(
                hand_pose=hand,
                gripper_width=backend.gripper.get_gripper_width(),
                goal=self._feedback,
                episode=self._episode_status(),
            )
        )
        if self.transport.peer is not None:
            self.transport.send(msg)
            self.stats.updates_sent += 1
            self.stats.update_times_ns.append(int(now * 1e9))
        self._last_update_sent = now

    # --- helpers -------------------------------------------------------------------------

    def _sim_step(self) -> int | None:
        return getattr(self.rig.backend, "sim_step", None)

    def _peer_text(self) -> str | None:
        peer = self.transport.peer
        return None if peer is None else str(peer)

    def _note_session(self, frame: HeadsetFrame, t_ns: int, now: float) -> None:
        same_session = self._session_id == frame.session_id
        if not same_session:
            event = "connected" if self._session_id is None else "session_changed"
            self._session_id = frame.session_id
            self._last_buttons = None
            self._headset_known, self._headset_unknown = [], []
            self._feedback = GoalFeedback()  # a new session must not see the old one's goal seq and send time
            if self._tap is not None:
                self._tap.link_event(event, self._peer_text(), f"session {frame.session_id}", t_ns)
        if self._link_state != LinkState.LIVE:
            self._set_link(LinkState.LIVE, t_ns, self._gap_text(frame, now, same_session))

    def _gap_text(self, frame: HeadsetFrame, now: float, same_session: bool) -> str:
        """What the recording says as goals arrive again: how long the headset was silent, what was missed."""
        last = self._last_frame
        if self._link_state != LinkState.HOLD or last is None:
            return "goals arriving"
        text = f"goals arriving again after {now - last[0]:.3f} s silent"
        if same_session and frame.seq > last[1] + 1:
            text += f"; {frame.seq - last[1] - 1} frames missed (seq {last[1] + 1}..{frame.seq - 1})"
        return text

    def _record_wire_events(self) -> None:
        """The wire's own events (its socket failing, reopened: link/reopening_wire.py), recorded as link events."""
        events = self._take_link_events()
        if events and self._tap is not None:
            t_ns = self.clock.time_ns()
            for event, detail in events:
                self._tap.link_event(event, self._peer_text(), detail, t_ns)

    def _set_link(self, state: LinkState, t_ns: int, detail: str) -> None:
        if state == self._link_state:
            return
        previous, self._link_state = self._link_state, state
        if self._tap is not None:
            event = {LinkState.LIVE: "resumed" if previous != LinkState.UNKNOWN else "live", LinkState.HOLD: "lost"}.get(state, state.name.lower())
            self._tap.link_event(event, self._peer_text(), detail, t_ns)

    def _count_presses(self, frame: HeadsetFrame) -> None:
        new = frame.buttons.presses_since(self._last_buttons)
        self._last_buttons = frame.buttons
        for name, n in new.items():
            if n:
                if name == "pause":
                    for _ in range(n):
                        self.set_paused(not self._paused)
                else:
                    self._presses[name] = self._presses.get(name, 0) + n
