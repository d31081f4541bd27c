"""A gymnasium env that speaks the export's features: what a trained policy sees is what it gets.

`LeRobotEnv` (also `gymnasium.make("democollect/PickPlace-v0", features="lerobot")`) runs
the recipe's task in the sim on the station core itself, as `democollect sim` does:

- observations are `observation.state` and `observation.environment_state` with the
  export's names, order, units and quaternion rule, built by the exporter's own code
  (export/instant.py) from the messages the recording tap makes at the frame's control
  tick; `info["action"]` is the command applied, as the export's `action` holds it;
- the action is the export's `action` (goal pose, gripper width); the width is clipped to
  the action space (0 .. the gripper's opening), everything else is the safety filter's;
- one step is one dataset frame (1 / fps, the recipe's `record_fps` by default): the
  action is sent once, as a headset goal through the same `SafetyFilter`, and held over
  the control ticks of the frame (control_hz / fps of them);
- `reset(seed=S)` lays out the layout of seed S, the one `democollect sim --seed S`
  records for its first episode (and the sidecar's `seed`); then the recipe's reset time
  passes on the robot at rest, as before a recording, and frame 0 is observed;
- success is the recipe's condition with the robot touching no object (released), as a
  recording is labelled once the operator has let go; the episode ends on it
  (reward 1) or is truncated at the recipe's time limit (or `time_limit_s`).

With `record_dir` every episode is also written to MCAP (the recorder and tap of
`democollect record`), so it can be exported, inspected and replayed.
"""

from __future__ import annotations

from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from democollect import __version__
from democollect.core.clock import SimClock
from democollect.core.station import StationCore
from democollect.episodes import channels as ch
from democollect.episodes.live_view import TeeSink
from democollect.episodes.mcap_tap import McapTap
from democollect.episodes.recorder import Recorder
from democollect.export.features import ACTION, ENVIRONMENT, STATE, CameraShape, ExportLayout, image_key
from democollect.export.instant import instant_features, objects_row
from democollect.geometry import Pose
from democollect.learning.policy_link import PolicyLink
from democollect.recipes import Recipe, load_recipe
from democollect.rig import make_rig
from democollect.robots.registry import backend_entry
from democollect.session.numbering import episode_path, next_episode_number

BOUND = 10.0  # m: observed positions (a dropped block lands on the floor, 0.8 m down)


class LatestMessages:
    """A RecordSink keeping the latest message of each topic, and how many robot states came."""

    def __init__(self) -> None:
        self.latest: dict[str, tuple[dict, int]] = {}
        self.states = 0

    def log(self, topic: str, message: dict, log_time_ns: int, publish_time_ns: int | None = None) -> None:
        """Keep it as the topic's latest."""
        self.latest[topic] = (message, log_time_ns)
        if topic == ch.ROBOT_STATE:
            self.states += 1

    def message(self, topic: str) -> dict | None:
        """The topic's latest message, or None."""
        item = self.latest.get(topic)
        return item[0] if item is not None else None


class LeRobotEnv(gymnasium.Env):
    """A recipe's task in the sim with the export's features, stepping at the dataset's fps."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, task: str | Recipe = "pick_place", fps: int | None = None, render_mode: str | None = None,
                 record_dir: str | Path | None = None, images: bool = False, time_limit_s: float | None = None) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']}, got {render_mode!r}")
        self.recipe = task if isinstance(task, Recipe) else load_recipe(task)
        if not backend_entry(self.recipe.robot.backend).simulated:
            raise ValueError(f"{self.recipe.name}: backend {self.recipe.robot.backend!r} is hardware; the env runs the sim")
        self.fps = int(fps or self.recipe.rates.record_fps)
        ticks = self.recipe.rates.control_hz / self.fps
        if self.fps <= 0 or abs(ticks - round(ticks)) > 1e-9:
            raise ValueError(f"fps {self.fps} must divide the recipe's control rate ({self.recipe.rates.control_hz:g} Hz)")
        self.ticks_per_frame = int(round(ticks))
        self.time_limit_s = float(time_limit_s if time_limit_s is not None else self.recipe.episode.time_limit_s)
        if not self.time_limit_s > 0:
            raise ValueError(f"time_limit_s must be > 0, got {self.time_limit_s}")
        # images: the recipe's recorded cameras, rendered at every frame (as `export --render` re-renders them)
        self.cameras = [c for c in self.recipe.cameras if c.record] if images else []
        self.layout = ExportLayout.from_recipe(self.recipe, [CameraShape(c.name, c.height, c.width) for c in self.cameras])
        if self.layout.hand:
            raise ValueError(f"{self.recipe.name}: the sim has no five-finger hand; its finger bends cannot be applied")
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": self.fps}
        self.record_dir = Path(record_dir) if record_dir is not None else None
        self.clock = SimClock()
        # objects: the simulator's ground truth (as `democollect sim --objects truth` records them)
        self.rig = make_rig(self.recipe, seed=0, cameras=False, objects="truth")
        self.cell = self.rig.backend.world  # the workcell behind the sim robot
        self.link = PolicyLink(self.clock)
        self.core = StationCore(self.rig, self.link, self.clock)
        self.seed_used: int | None = None
        self.frame = 0
        self._sink = LatestMessages()
        self._recorder: Recorder | None = None
        self._start_ns = 0
        self._last_seen: dict[str, np.ndarray] = {}
        features = self.layout.features()
        obs = {STATE: spaces.Box(-BOUND, BOUND, features[STATE]["shape"], np.float32)}
        if ENVIRONMENT in features:
            obs[ENVIRONMENT] = spaces.Box(-BOUND, BOUND, features[ENVIRONMENT]["shape"], np.float32)
        for cam in self.cameras:
            obs[image_key(cam.name)] = spaces.Box(0, 255, (cam.height, cam.width, 3), np.uint8)
        self.observation_space = spaces.Dict(obs)
        # the gripper width within 0 .. the gripper's opening: a policy's regression overshoots it a little,
        # and the safety filter rejects a width out of range (a headset's trigger cannot give one)
        high = np.full(features[ACTION]["shape"], BOUND, np.float32)
        high[7] = self.recipe.robot.gripper_max_width
        low = -high
        low[7] = 0.0
        self.action_space = spaces.Box(low, high, dtype=np.float32)
        self.feature_names = {key: list(features[key]["names"]) for key in (STATE, ENVIRONMENT, ACTION) if key in features}

    # --- gymnasium ------------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """The layout of `seed` (without one: the next seed after the last, or a drawn one), then frame 0."""
        super().reset(seed=seed)
        if seed is None:
            seed = self.seed_used + 1 if self.seed_used is not None else int(self.np_random.integers(2**31))
        self._finish_recording()
        self.seed_used = int(seed)
        core = self.core
        core.end_recording()
        core.accept_goals(False)
        self.rig.reset(self.seed_used)
        core.reset_robot_reference()
        self._sink = LatestMessages()
        self._last_seen = {}
        sink = self._sink
        if self.record_dir is not None:
            self._recorder = self._open_recorder()
            sink = TeeSink(self._recorder, self._sink)
        core.begin_recording(McapTap(sink, self.recipe))
        # The pre-roll: the recipe's reset time on the robot at rest, as the episode manager runs before a recording.
        end = self.clock.now() + self.recipe.episode.reset_time_s
        while self.clock.now() < end:
            core.step(end)
        core.accept_goals(True)
        core.reset_robot_reference()
        self._run_ticks(1)  # frame 0 is observed at a control tick
        self.frame = 0
        self._start_ns = self._sink.latest[ch.ROBOT_STATE][1]
        self._start_goals = core.stats.goals_applied
        self._start_walls = core.stats.wall_hits
        return self._observation(), self._info()

    def step(self, action):
        """Send the action as a goal, hold it for one frame (control_hz / fps ticks), observe."""
        pose, width = self._goal(action)
        self.link.send_goal(pose, width)
        self.core.step()  # the goal is taken at the frame's time, through the safety filter
        applied = self._applied()
        self._run_ticks(self.ticks_per_frame)
        self.frame += 1
        info = self._info()
        info["action"] = applied
        terminated = bool(info["is_success"])
        truncated = bool(self.frame / self.fps >= self.time_limit_s)
        obs = self._observation()
        if terminated or truncated:
            self._finish_recording()
        return obs, float(terminated), terminated, truncated, info

    def render(self):
        """An RGB image (HxWx3 uint8) from the recipe's first camera, when render_mode is rgb_array."""
        if self.render_mode != "rgb_array":
            return None
        from democollect.sim.envs import DEFAULT_CAMERA

        return self.cell.render(self.recipe.cameras[0] if self.recipe.cameras else DEFAULT_CAMERA)

    def close(self) -> None:
        """Finish a recording in progress and release the sim."""
        self._finish_recording()
        self.rig.close()

    # --- internals ------------------------------------------------------------------------

    def _run_ticks(self, n: int) -> None:
        """Run the core until n more control ticks have sampled the robot."""
        want = self._sink.states + n
        while self._sink.states < want:
            self.core.step()

    def _features(self, with_action: bool = False) -> dict[str, np.ndarray]:
        sink = self._sink
        objects = sink.message(ch.OBJECT_STATES)
        out = instant_features(self.layout, self.recipe, sink.message(ch.ROBOT_STATE), objects,
                               sink.message(ch.ROBOT_COMMAND) if with_action else None, self._last_seen)
        if objects is not None:  # where an object that leaves the view was last seen
            self._last_seen.update({k: np.asarray(v[0]) for k, v in objects_row(objects).items()})
        return out

    def _observation(self) -> dict[str, np.ndarray]:
        features = self._features()
        for cam in self.cameras:
            features[image_key(cam.name)] = self.cell.render(cam)
        return {key: features[key] for key in self.observation_space.spaces}

    def _applied(self) -> np.ndarray:
        """The command in force now, in the export's action form."""
        return self._features(with_action=True)[ACTION]

    def _info(self) -> dict[str, Any]:
        stats = self.core.stats
        return {
            "is_success": self.cell.is_released_success(),
            "conditions_hold": self.cell.is_success(),
            "seed": self.seed_used,
            "frame": self.frame,
            "time": self.frame / self.fps,
            "goals_applied": stats.goals_applied - self._start_goals if self.frame else 0,
            "wall_hits": stats.wall_hits - self._start_walls if self.frame else 0,
        }

    def _goal(self, action) -> tuple[Pose, float]:
        a = np.asarray(action, dtype=float).reshape(-1)
        if a.shape != self.action_space.shape or not np.all(np.isfinite(a)):
            raise ValueError(f"action must be {self.action_space.shape[0]} finite numbers {self.feature_names[ACTION]}, "
                             f"got {action!r}")
        q = a[3:7]
        if np.linalg.norm(q) < 1e-6:  # no direction: keep the commanded orientation
            q = self.core.safety.command[0].orientation
        width = float(np.clip(a[7], self.action_space.low[7], self.action_space.high[7]))
        return Pose(a[:3], q), width

    def _open_recorder(self) -> Recorder:
        assert self.record_dir is not None
        task_dir = self.record_dir / self.recipe.name
        stamp = datetime.now(timezone.utc).strftime("%Y%m%dT%H%M%S")
        path = episode_path(task_dir, next_episode_number(task_dir), stamp)  # numbers continue, as `record`'s
        metadata = {
            "recipe": self.recipe.to_yaml(), "task": self.recipe.name, "task_sentence": self.recipe.task,
            "operator": "policy", "seed": str(self.seed_used), "democollect_version": __version__,
            "backend": self.recipe.robot.backend, "headset": "policy", "headset_protocol": "none",
            "start_time_ns": str(self.clock.time_ns()),
        }
        return Recorder(path, metadata)

    def _finish_recording(self) -> None:
        """Close the episode's file: frame 0 is its start, the label the success test's."""
        rec, self._recorder = self._recorder, None
        if rec is None:
            return
        label = "success" if self.cell.is_released_success() else "failure"
        # One tick more: the exporter's grid never extrapolates the robot state, and the last
        # frame's own sample may be logged a nanosecond before the grid's time for it.
        self._run_ticks(1)
        self.core.end_recording()
        rec.close({"start_time_ns": str(self._start_ns), "stop_time_ns": str(self.clock.time_ns()), "label": label})


def make_env(task: str | Recipe, features: str = "sim", **kwargs: Any) -> gymnasium.Env:
    """The entry point of the registered ids: `features="lerobot"` gives `LeRobotEnv`, "sim" the sim's `TeleopEnv`."""
    if features == "lerobot":
        return LeRobotEnv(task, **kwargs)
    if features == "sim":
        from democollect.sim.envs import TeleopEnv

        return TeleopEnv(task, **kwargs)
    raise ValueError(f"features must be 'lerobot' (the export's features) or 'sim' (the sim's own), not {features!r}")
