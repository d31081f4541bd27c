"""The teleop loop: headset link -> safety -> robot -> tracker -> scene back to the headset.

One thread, event driven. Each iteration waits (select) for datagrams until the next
control tick, then:

1. every new headset frame goes through the safety filter, in order; button presses are
   counted; the resulting command goes to the arm and gripper at once;
2. a scene update goes back right away (so the headset's round trip is one station pass),
   and otherwise on a fixed tick, so a paused or silent headset still sees the scene;
3. on the control tick the robot time advances (the sim steps in real time), robot state
   and the tracker are sampled, and the deadman is checked.

Recording is a sink that the episode manager attaches; nothing here writes files.
"""

from __future__ import annotations

import select
import time
from collections import deque
from dataclasses import dataclass, field, replace


from democollect import streams
from democollect.episodes import channels as ch
from democollect.episodes import foxglove as fox
from democollect.clutch import Clutch
from democollect.geometry import Pose
from democollect.link.endpoint import StationEndpoint
from democollect.link.messages import (
    BlockReason,
    EpisodeStatus,
    GoalFeedback,
    GoalStatus,
    HeadsetFrame,
    LinkState,
    ObjectDescriptor,
    StationUpdate,
)
from democollect.link.scene_sync import SceneSync
from democollect.rig import Rig
from democollect.safety.filter import SafetyDecision, SafetyFilter
from democollect.vision import camera_model
from democollect.vision.base import ObjectState

FOXGLOVE_HZ = 30.0  # /tf and /scene for viewing; the full-rate data is in /robot/state and /objects/state

_OUTCOME_FEEDBACK: dict[str, tuple[GoalStatus, BlockReason]] = {
    "accepted": (GoalStatus.ACCEPTED, BlockReason.NONE),
    "reengaged": (GoalStatus.ACCEPTED, BlockReason.NONE),
    "limited": (GoalStatus.CLAMPED, BlockReason.STEP_LIMIT),
    "clamped": (GoalStatus.CLAMPED, BlockReason.WORKSPACE),
    "rejected_wall": (GoalStatus.BLOCKED, BlockReason.WORKSPACE),
    "rejected_jump": (GoalStatus.BLOCKED, BlockReason.JUMP),
    "held_link_lost": (GoalStatus.BLOCKED, BlockReason.LINK),
    "held_paused": (GoalStatus.BLOCKED, BlockReason.PAUSED),
    "not_ready": (GoalStatus.BLOCKED, BlockReason.NOT_READY),
}
APPLIED_OUTCOMES = frozenset({"accepted", "reengaged", "limited", "clamped"})


@dataclass
class LoopStats:
    """Counters and recent timings of the loop (for the status view and benchmarks)."""

    goals_received: int = 0
    goals_applied: int = 0
    wall_hits: int = 0
    updates_sent: int = 0
    iterations: int = 0
    update_times_ns: deque = field(default_factory=lambda: deque(maxlen=100_000))
    goal_to_command_ns: deque = field(default_factory=lambda: deque(maxlen=100_000))

    def rate_hz(self, window_s: float = 2.0) -> float:
        """Scene updates per second over the last `window_s`."""
        if len(self.update_times_ns) < 2:
            return 0.0
        last = self.update_times_ns[-1]
        n = 0
        for t in reversed(self.update_times_ns):
            if last - t > window_s * 1e9:
                break
            n += 1
        span = (last - self.update_times_ns[-n]) / 1e9 if n > 1 else 0.0
        return (n - 1) / span if span > 0 else 0.0


class TeleopStation:
    """The station side of the rig: owns the loop, not the episode lifecycle."""

    def __init__(self, rig: Rig, endpoint: StationEndpoint, safety: SafetyFilter | None = None) -> None:
        self.rig = rig
        self.recipe = rig.recipe
        self.endpoint = endpoint
        self.safety = safety or SafetyFilter(
            rig.recipe.workspace, rig.recipe.safety, rig.recipe.robot.gripper_max_width
        )
        self._descriptors = _descriptors(rig)
        self.sync = SceneSync(self._descriptors)
        self._headset_known: list[str] = []
        self._headset_unknown: list[str] = []
        self.stats = LoopStats()
        self.sink: streams.RecordSink | None = None
        self.clutch = Clutch()
        self.episode = EpisodeStatus()
        self.accepting_goals = True  # False while resetting: goals are answered, not applied
        self.paused = False
        self.pending_presses: dict[str, int] = {}
        self.link_state = LinkState.UNKNOWN
        self._last_buttons = None
        self._session_id: int | None = None
        self._feedback = GoalFeedback()
        self._control_dt = 1.0 / rig.recipe.rates.control_hz
        self._scene_dt = 1.0 / rig.recipe.rates.scene_tick_hz
        self._last_advance = time.monotonic()
        self._next_control = self._last_advance
        self._last_update_sent = 0.0
        self._last_stats_log = 0.0
        self._objects: list[ObjectState] = []
        self._known_object_keys: set[str] = set()
        self._camera_specs = rig.cameras.specs if rig.cameras is not None else {}
        self._next_camera: dict[str, float] = {name: 0.0 for name in self._camera_specs}
        self._next_foxglove = 0.0
        self._scene_deletes: list[str] = []
        self._sent_command: tuple[Pose, float] | None = None
        self.reset_robot_reference()

    # --- lifecycle hooks used by the episode manager -------------------------------------

    def reset_robot_reference(self) -> None:
        """Make the robot's present pose the safe command (after a reset or at start)."""
        arm, grip = self.rig.backend.arm, self.rig.backend.gripper
        self.safety.reset(arm.get_pose(), grip.get_gripper_width(), time.monotonic())
        self.clutch.release()
        self._sent_command = None
        self._objects = self._observe(time.monotonic())

    def hold(self) -> None:
        """Stop the robot where it is (recording failure, quit)."""
        self.rig.backend.arm.hold()
        self.reset_robot_reference()

    def take_presses(self) -> dict[str, int]:
        """Button presses counted since the last call (from headset frames)."""
        presses, self.pending_presses = self.pending_presses, {}
        return presses

    def log_recording_start(self, t_ns: int) -> None:
        """Record what a new recording needs up front: object creates and camera calibrations."""
        if self.sink is None:
            return
        self._known_object_keys = set()
        self._log_lifecycle_changes(t_ns)
        # where the link stands as the recording begins (later events record only changes)
        self.sink.log(ch.LINK_EVENT, streams.link_event(
            self.link_state.name.lower(), str(self.endpoint.peer), "link state at recording start"), t_ns)
        self.sink.log(ch.LINK_STATS, self.endpoint.stats.counters(), t_ns)
        for name, spec in self._camera_specs.items():
            self.sink.log(
                ch.camera_calibration_topic(name),
                fox.camera_calibration(t_ns, fox.camera_frame(name), spec.width, spec.height, camera_model.intrinsics(spec)),
                t_ns,
            )
            self._next_camera[name] = 0.0
        self._next_foxglove = 0.0

    # --- the loop ------------------------------------------------------------------------

    def run_for(self, seconds: float) -> None:
        """Run the loop for a while (no episode logic)."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.step(end)

    def step(self, deadline: float | None = None) -> None:
        """One loop iteration: wait for datagrams until the next tick, then do the work due."""
        now = time.monotonic()
        wake = min(self._next_control, self._last_update_sent + self._scene_dt)
        if deadline is not None:
            wake = min(wake, deadline)
        timeout = max(0.0, wake - now)
        if timeout > 0:
            select.select([self.endpoint.fileno()], [], [], timeout)
        self.stats.iterations += 1
        frames = self.endpoint.poll()
        now = time.monotonic()
        if frames:
            self._handle_frames(frames, now)
            self._send_update(now)
        if now >= self._next_control:
            self._control_tick(now)
        if now - self._last_update_sent >= self._scene_dt:
            self._send_update(now)

    def _handle_frames(self, frames: list[HeadsetFrame], now: float) -> None:
        t_ns = time.time_ns()
        sink = self.sink
        for frame in frames:
            self._note_session(frame, t_ns)
            self._count_presses(frame)
            if not frame.goal_valid:
                continue  # a hello or lost tracking: answered, never applied; the deadman runs on
            self.stats.goals_received += 1
            if sink is not None:
                sink.log(ch.HEADSET_GOAL, streams.headset_goal(frame), t_ns, frame.sent_ns)
            if not self.accepting_goals:
                self._feedback = GoalFeedback(GoalStatus.BLOCKED, BlockReason.NOT_READY, "station resetting", frame.seq, frame.sent_ns)
                continue
            decision = self.safety.on_goal(self.clutch.map(frame.goal_pose, self.safety.command[0]), frame.gripper_width, now, frame.seq)
            self._on_decision(decision, frame.seq, frame.sent_ns, t_ns)
        latest = frames[-1]
        self._headset_known, self._headset_unknown = latest.known_keys, latest.unknown_keys
        self._apply_command(t_ns, latest.seq)
        hand = getattr(self.rig.backend, "hand", None)
        if hand is not None and latest.finger_bends is not None and self.accepting_goals and not self.paused:
            hand.set_finger_bends(latest.finger_bends)
        received = self.endpoint.last_receive_time
        if received is not None:
            self.stats.goal_to_command_ns.append(int((time.monotonic() - received) * 1e9))

    def _on_decision(self, d: SafetyDecision, seq: int, sent_ns: int, t_ns: int) -> None:
        if d.outcome in APPLIED_OUTCOMES:
            self.stats.goals_applied += 1
        if d.violated_walls:
            self.stats.wall_hits += 1
        status, reason = _OUTCOME_FEEDBACK.get(d.outcome, (GoalStatus.BLOCKED, BlockReason.OTHER))
        self._feedback = GoalFeedback(status, reason, d.reason[:200], seq, sent_ns)
        if self.sink is not None:
            self.sink.log(ch.SAFETY_DECISION, d.to_dict(), t_ns)

    def _apply_command(self, t_ns: int, seq: int) -> None:
        pose, width = self.safety.command
        if self._sent_command is not None and self._sent_command[0] is pose and self._sent_command[1] == width:
            return
        backend = self.rig.backend
        backend.arm.go_to_pose(pose)
        backend.gripper.goto_gripper(width)
        self._sent_command = (pose, width)
        if self.sink is not None:
            self.sink.log(ch.ROBOT_COMMAND, streams.robot_command(seq, pose, width, self.safety.state), t_ns)

    def _control_tick(self, now: float) -> None:
        t_ns = time.time_ns()
        decision = self.safety.tick(now)
        if decision is not None:
            # not a reply to a goal: the feedback keeps echoing the latest goal's seq and time
            self._on_decision(decision, self._feedback.seq, self._feedback.sent_ns, t_ns)
            if decision.outcome == "held_link_lost" and self.link_state == LinkState.LIVE:
                self._set_link(LinkState.HOLD, t_ns, decision.reason)  # (no headset yet stays UNKNOWN)
        self._apply_command(t_ns, -1)
        dt = min(now - self._last_advance, 0.1)  # a stalled machine must not make the sim leap
        self._last_advance = now
        self._advance_serving_goals(dt)
        self._next_control += self._control_dt
        if self._next_control < now:  # fell behind: skip, do not burst
            self._next_control = now + self._control_dt
        if select.select([self.endpoint.fileno()], [], [], 0)[0]:
            self._serve_pending()
        self._objects = self._observe(now)
        sink = self.sink
        if sink is not None:
            arm, grip = self.rig.backend.arm, self.rig.backend.gripper
            sink.log(
                ch.ROBOT_STATE,
                streams.robot_state(arm.get_pose(), grip.get_gripper_width(), arm.get_joint_positions(), arm.get_joint_velocities()),
                t_ns,
            )
            sink.log(ch.OBJECT_STATES, streams.object_states(self._objects), t_ns)
            self._log_lifecycle_changes(t_ns)
            self._log_foxglove(now, t_ns)
            self._log_cameras(now, t_ns)
            if now - self._last_stats_log >= 1.0:
                self._last_stats_log = now
                sink.log(ch.LINK_STATS, self.endpoint.stats.counters(), t_ns)

    def _episode_status(self) -> EpisodeStatus:
        ep = self.episode  # the manager's view; pause and link state are the loop's own
        if ep.paused == self.paused and ep.link == self.link_state:
            return ep
        self.episode = replace(ep, paused=self.paused, link=self.link_state)
        return self.episode

    def _advance_serving_goals(self, dt: float) -> None:
        """Let robot time pass in physics-step slices, answering any goal that arrives between them.

        A goal landing mid-tick then waits for one physics step, not the whole tick.
        """
        backend = self.rig.backend
        step = getattr(backend, "physics_dt", None)
        if not step:
            backend.advance(dt)
            return
        fd = self.endpoint.fileno()
        while dt > 1e-9:
            piece = min(step, dt)
            backend.advance(piece)
            dt -= piece
            if select.select([fd], [], [], 0)[0]:
                self._serve_pending()

    def _serve_pending(self) -> None:
        frames = self.endpoint.poll()
        if frames:
            now = time.monotonic()
            self._handle_frames(frames, now)
            self._send_update(now)

    def _send_update(self, now: float) -> None:
        backend = self.rig.backend
        delta = self.sync.step(self._objects, self._headset_known, self._headset_unknown)
        msg = delta.apply_to(
            StationUpdate(
                hand_pose=backend.arm.get_pose(),
                gripper_width=backend.gripper.get_gripper_width(),
                goal=self._feedback,
                episode=self._episode_status(),
            )
        )
        if self.endpoint.peer is not None:
            self.endpoint.send(msg)
            self.stats.updates_sent += 1
            self.stats.update_times_ns.append(time.monotonic_ns())
        self._last_update_sent = now

    # --- helpers -------------------------------------------------------------------------

    def _note_session(self, frame: HeadsetFrame, t_ns: int) -> None:
        if self._session_id != frame.session_id:
            event = "connected" if self._session_id is None else "session_changed"
            self._session_id = frame.session_id
            self._last_buttons = None
            self._headset_known, self._headset_unknown = [], []
            if self.sink is not None:
                self.sink.log(ch.LINK_EVENT, streams.link_event(event, str(self.endpoint.peer), f"session {frame.session_id}"), t_ns)
        if self.link_state != LinkState.LIVE:
            self._set_link(LinkState.LIVE, t_ns, "goals arriving")

    def _set_link(self, state: LinkState, t_ns: int, detail: str) -> None:
        if state == self.link_state:
            return
        previous, self.link_state = self.link_state, state
        if self.sink is not None:
            event = {LinkState.LIVE: "resumed" if previous != LinkState.UNKNOWN else "live", LinkState.HOLD: "lost"}.get(state, state.name.lower())
            self.sink.log(ch.LINK_EVENT, streams.link_event(event, str(self.endpoint.peer), detail), t_ns)

    def _count_presses(self, frame: HeadsetFrame) -> None:
        new = frame.buttons.presses_since(self._last_buttons)
        self._last_buttons = frame.buttons
        for name, n in new.items():
            if n:
                if name == "pause":
                    for _ in range(n):
                        self.set_paused(not self.paused)
                else:
                    self.pending_presses[name] = self.pending_presses.get(name, 0) + n

    def set_paused(self, paused: bool) -> None:
        """Pause or resume control (A button, or the terminal)."""
        self.paused = paused
        decision = self.safety.set_paused(paused, time.monotonic())
        if decision is not None:
            self._on_decision(decision, self._feedback.seq, self._feedback.sent_ns, time.time_ns())
        if not paused:
            self.clutch.engage_on_next_goal()
        if self.sink is not None:
            self.sink.log(ch.EPISODE_EVENT, streams.episode_event("pause" if paused else "resume", self.episode.index), time.time_ns())

    def _log_create(self, key: str, t_ns: int) -> None:
        d = self._descriptors.get(key, ObjectDescriptor())
        self.sink.log(ch.OBJECT_LIFECYCLE, streams.object_lifecycle("create", key, d.type, d.size, d.color, d.name), t_ns)  # type: ignore[union-attr]

    def _log_lifecycle_changes(self, t_ns: int) -> None:
        keys = {s.key for s in self._objects if s.visible}
        for key in sorted(keys - self._known_object_keys):
            self._log_create(key, t_ns)
        for key in sorted(self._known_object_keys - keys):
            self.sink.log(ch.OBJECT_LIFECYCLE, streams.object_lifecycle("delete", key), t_ns)  # type: ignore[union-attr]
            self._scene_deletes.append(key)
        self._known_object_keys = keys

    def _observe(self, now: float) -> list[ObjectState]:
        return self.rig.tracker.update(now)

    def _log_foxglove(self, now: float, t_ns: int) -> None:
        if now < self._next_foxglove:
            return
        self._next_foxglove = max(self._next_foxglove + 1.0 / FOXGLOVE_HZ, now - 1.0 / FOXGLOVE_HZ)
        arm = self.rig.backend.arm
        cams = {name: camera_model.camera_pose(spec) for name, spec in self._camera_specs.items()}
        self.sink.log(ch.TF, fox.frame_transforms(t_ns, arm.get_pose(), self._objects, cams), t_ns)  # type: ignore[union-attr]
        objs = []
        for s in self._objects:
            d = self._descriptors.get(s.key)
            if d is not None and s.visible:
                objs.append({"key": s.key, "pose": s.pose, "size": d.size, "color": d.color, "name": d.name})
        gripper_width = self.rig.backend.gripper.get_gripper_width()
        self.sink.log(ch.SCENE, fox.scene_update(t_ns, objs, self._scene_deletes, gripper_width), t_ns)  # type: ignore[union-attr]
        self._scene_deletes = []

    def _log_cameras(self, now: float, t_ns: int) -> None:
        source = self.rig.cameras
        if source is None:
            return
        for frame in source.frames():  # finished frames, stamped with the scene time they show
            self.sink.log(  # type: ignore[union-attr]
                ch.camera_image_topic(frame.camera),
                fox.compressed_image(frame.t_ns, fox.camera_frame(frame.camera), frame.jpeg),
                frame.t_ns,
            )
        due = [name for name, t in self._next_camera.items() if now >= t]
        if due and source.capture(t_ns, due):
            for name in due:
                spec = self._camera_specs[name]
                self._next_camera[name] = max(self._next_camera[name] + 1.0 / spec.fps, now)


def _descriptors(rig: Rig) -> dict[str, ObjectDescriptor]:
    out = {o.key: ObjectDescriptor(o.type, tuple(o.size), tuple(o.color), o.display_name) for o in rig.recipe.objects}
    out.update({t.key: ObjectDescriptor(t.type, tuple(t.size), tuple(t.color), t.name or t.key) for t in rig.recipe.targets})
    return out
