"""The station core's events as MCAP messages: the recording tap behind `democollect record`.

Maps each event of `core.tap.RecordingTap` to the channels of docs/recording.md and
writes them to a sink (the episode's `Recorder`, or a test's list). It also keeps what
only a recording needs: object creates and deletes from visibility changes, the
Foxglove /tf and /scene at FOXGLOVE_HZ, camera captures at each camera's rate, link
counters once a second.
"""

from __future__ import annotations

from collections.abc import Mapping

from democollect import streams
from democollect.core.descriptors import object_descriptors
from democollect.core.tap import RecordingStart, RobotSample
from democollect.episodes import channels as ch
from democollect.episodes import foxglove as fox
from democollect.geometry import Pose
from democollect.link.messages import HeadsetFrame, ObjectDescriptor
from democollect.recipes import Recipe
from democollect.safety.filter import SafetyDecision
from democollect.streams import RecordSink
from democollect.vision import camera_model
from democollect.vision.base import CameraSource, ObjectState

FOXGLOVE_MAX_OBJECTS = 500  # /tf and /scene show at most this many objects (/objects/state holds every one)
FOXGLOVE_HZ = 30.0  # /tf and /scene for viewing; the full-rate data is in /robot/state and /objects/state
LINK_STATS_INTERVAL_S = 1.0


class McapTap:
    """A RecordingTap writing the recording channels to `sink`."""

    def __init__(self, sink: RecordSink, recipe: Recipe, cameras: CameraSource | None = None,
                 descriptors: Mapping[str, ObjectDescriptor] | None = None) -> None:
        """`descriptors`: key -> looks of the objects (default: the recipe's); a scene that grows
        (the overload bench's) passes its own, shared, so objects added later are described."""
        self.sink = sink
        self._descriptors: Mapping[str, ObjectDescriptor] = (object_descriptors(recipe) if descriptors is None
                                                             else descriptors)
        self._cameras = cameras
        self._camera_specs = cameras.specs if cameras is not None else {}
        self._next_camera: dict[str, float] = {name: 0.0 for name in self._camera_specs}
        self._next_foxglove = 0.0
        self._last_stats = 0.0
        self._known_keys: set[str] = set()
        self._table_keys: list[str] | None = None  # the key list of the last ObjectTable seen
        self._scene_deletes: list[str] = []
        self._table_cubes = fox.TableCubes()

    # --- RecordingTap ---------------------------------------------------------------------

    def started(self, start: RecordingStart, t_ns: int) -> None:
        """Object creates, the link state and counters, camera calibrations, the sim's state."""
        self._lifecycle_changes(start.objects, t_ns)
        # where the link stands as the recording begins (later events record only changes)
        self.sink.log(ch.LINK_EVENT, streams.link_event(start.link_state, start.peer, "link state at recording start"), t_ns)
        self.sink.log(ch.LINK_STATS, start.link_counters, t_ns)
        for name, spec in self._camera_specs.items():
            calibration = fox.camera_calibration(t_ns, fox.camera_frame(name), spec.width, spec.height,
                                                 camera_model.intrinsics(spec))
            self.sink.log(ch.camera_calibration_topic(name), calibration, t_ns)
        if start.sim_snapshot is not None:
            self.sink.log(ch.SIM_SNAPSHOT, streams.sim_snapshot(start.sim_step or 0, start.sim_snapshot), t_ns)

    def goal(self, frame: HeadsetFrame, t_ns: int) -> None:
        """/headset/goal, with the headset's own send time as publish time."""
        self.sink.log(ch.HEADSET_GOAL, streams.headset_goal(frame), t_ns, frame.sent_ns or None)  # 0: no sender time (openvr)

    def decision(self, decision: SafetyDecision, t_ns: int) -> None:
        """/safety/decision."""
        self.sink.log(ch.SAFETY_DECISION, decision.to_dict(), t_ns)

    def command(self, goal_seq: int, pose: Pose, width: float, safety_state: str, sim_step: int | None, t_ns: int) -> None:
        """/robot/command."""
        self.sink.log(ch.ROBOT_COMMAND, streams.robot_command(goal_seq, pose, width, safety_state, sim_step=sim_step), t_ns)

    def hand_command(self, goal_seq: int, bends, t_ns: int) -> None:  # type: ignore[no-untyped-def]
        """/hand/command."""
        self.sink.log(ch.HAND_COMMAND, streams.hand_command(goal_seq, bends), t_ns)

    def tick(self, now: float, t_ns: int, robot: RobotSample, objects: list[ObjectState], link_counters: dict) -> None:
        """/robot/state, /objects/state, lifecycle changes; /tf, /scene, cameras and link stats when due."""
        self.sink.log(ch.ROBOT_STATE, streams.robot_state(robot.ee_pose, robot.gripper_width, robot.joint_positions,
                                                          robot.joint_velocities, sim_step=robot.sim_step), t_ns)
        self.sink.log(ch.OBJECT_STATES, streams.object_states(objects), t_ns)
        self._lifecycle_changes(objects, t_ns)
        self._foxglove(now, t_ns, robot, objects)
        self._capture_cameras(now, t_ns)
        if now - self._last_stats >= LINK_STATS_INTERVAL_S:
            self._last_stats = now
            self.sink.log(ch.LINK_STATS, link_counters, t_ns)

    def detections(self, detections: list, t_ns: int) -> None:
        """/objects/detections."""
        self.sink.log(ch.OBJECT_DETECTIONS, streams.object_detections(detections), t_ns)

    def link_event(self, event: str, peer: str | None, detail: str, t_ns: int) -> None:
        """/link/event."""
        self.sink.log(ch.LINK_EVENT, streams.link_event(event, peer, detail), t_ns)

    def episode_event(self, event: str, index: int, t_ns: int) -> None:
        """/episode/event (pause, resume)."""
        self.sink.log(ch.EPISODE_EVENT, streams.episode_event(event, index), t_ns)

    # --- internals ------------------------------------------------------------------------

    def _lifecycle_changes(self, objects: list[ObjectState], t_ns: int) -> None:
        table_keys = getattr(objects, "keys", None)  # an ObjectTable: every object visible
        if table_keys is not None and table_keys is self._table_keys:
            return  # the same key list as at the last tick: nothing came or went
        self._table_keys = table_keys
        keys = set(table_keys) if table_keys is not None else {s.key for s in objects if s.visible}
        for key in sorted(keys - self._known_keys):
            d = self._descriptors.get(key, ObjectDescriptor())
            self.sink.log(ch.OBJECT_LIFECYCLE, streams.object_lifecycle("create", key, d.type, d.size, d.color, d.name), t_ns)
        for key in sorted(self._known_keys - keys):
            self.sink.log(ch.OBJECT_LIFECYCLE, streams.object_lifecycle("delete", key), t_ns)
            self._scene_deletes.append(key)
        self._known_keys = keys

    def _foxglove(self, now: float, t_ns: int, robot: RobotSample, objects: list[ObjectState]) -> None:
        if now < self._next_foxglove:
            return
        self._next_foxglove = max(self._next_foxglove + 1.0 / FOXGLOVE_HZ, now - 1.0 / FOXGLOVE_HZ)
        # a wrist camera (mount: ee) follows the hand
        cams = {name: camera_model.camera_in_world(spec, robot.ee_pose) for name, spec in self._camera_specs.items()}
        if len(objects) > FOXGLOVE_MAX_OBJECTS:  # a scene of thousands: the viewer gets the first ones
            objects = objects[:FOXGLOVE_MAX_OBJECTS]
        rows = getattr(objects, "rows", None)
        if rows is not None:  # an ObjectTable: built from its array, no ObjectState per object
            self._foxglove_table(t_ns, robot, objects.keys, rows, cams)  # type: ignore[attr-defined]
            return
        self.sink.log(ch.TF, fox.frame_transforms(t_ns, robot.ee_pose, objects, cams), t_ns)
        shown = []
        for s in objects:
            d = self._descriptors.get(s.key)
            if d is not None and s.visible:
                shown.append({"key": s.key, "pose": s.pose, "size": d.size, "color": d.color, "name": d.name})
        self.sink.log(ch.SCENE, fox.scene_update(t_ns, shown, self._scene_deletes, robot.gripper_width), t_ns)
        self._scene_deletes = []

    def _foxglove_table(self, t_ns: int, robot: RobotSample, keys: list[str], rows, cams: dict) -> None:  # type: ignore[no-untyped-def]
        # built in the writer thread, from a copy of the rows (a few kB)
        self.sink.log(ch.TF, fox.TableFrameTransforms(t_ns, robot.ee_pose, keys, rows[:, 0:7].copy(), cams), t_ns)
        self._table_cubes.forget(self._scene_deletes)
        cubes = self._table_cubes.encoded(t_ns, keys, self._descriptors)
        self.sink.log(ch.SCENE, fox.TableSceneUpdate(t_ns, cubes, self._scene_deletes, robot.gripper_width), t_ns)
        self._scene_deletes = []

    def _capture_cameras(self, now: float, t_ns: int) -> None:
        source = self._cameras
        if source is None:
            return
        for frame in source.frames():  # finished frames, stamped with the scene time they show
            image = fox.compressed_image(frame.t_ns, fox.camera_frame(frame.camera), frame.jpeg)
            self.sink.log(ch.camera_image_topic(frame.camera), image, frame.t_ns)
        due = [name for name, t in self._next_camera.items() if now >= t]
        if due and source.capture(t_ns, due):
            for name in due:
                spec = self._camera_specs[name]
                self._next_camera[name] = max(self._next_camera[name] + 1.0 / spec.fps, now)
