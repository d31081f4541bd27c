"""A scripted operator: a simulated person doing a recipe's task through the goal pose.

It works only from what a person at the headset sees (its hand pose, the gripper width
and the object/target poses it is shown), never from simulator state, so the same
script can later drive the rig through the headset link. What it does follows from the
recipe's task (democollect/tasks, `Task.plan`): each object a success condition names is
picked (approach, descend, close, lift, check), carried to where its condition's plan
hint puts it, lowered, released, and the hand retreats; bases go before what goes on
them. Each seed is a different person-day: peak speed, tremor and reaction time vary;
the tremor is smooth and calmer when the hand is near an object.

It tolerates a safety layer that refuses or limits goals (moves restart from where the
hand really is), objects that vanish for a moment (the last seen pose is used, and a held
block is taken to stay where the hand holds it), and a grasp that fails (the block is not
in the hand after lifting, or it drops: the hand backs off and tries again).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from democollect.geometry import Pose
from democollect.operators.base import OperatorAction, OperatorObservation
from democollect.operators.motion import Segment, SmoothNoise, grasp_yaw, move_duration, top_down, wrap_quarter, yaw_of
from democollect.recipes import Recipe
from democollect.safety.ee_polytope import EEPolytope
from democollect.tasks import PlaceStep, Task, half_height

WALL_MARGIN = 0.01  # m kept inside every workspace wall
HOVER = 0.06  # m between a block's top and the EE before descending
RETREAT = 0.08  # m the hand rises after releasing
CARRY_CLEARANCE = 0.05  # m between the carried block's bottom and anything it passes over
RELEASE_GAP = 0.004  # m between the placed block's bottom and its support at release
REENGAGE = 0.03  # m: a move starts from the real hand when the last goal is further than this from it
LAG_RESTART = 0.06  # m: a move restarts from the real hand when it lags this far behind ...
LAG_TIME = 0.4  # s ... for this long (goals refused by the safety layer)
LAG_ANGLE_DEG = 45.0  # deg: ... or turned this far from it during a move
LAG_ANGLE_END_DEG = 20.0  # deg: after a move, within the safety filter's 30 deg to re-engage
SETTLE_TIMEOUT = 2.0  # s waited after a move for the hand to arrive before going on anyway
MAX_RETRIES = 3  # grasp attempts per object before giving up on it
CAREFUL_NOISE = 0.35  # tremor scale when the hand is near an object
NOISE_TAU = 0.3  # s, how fast the tremor scale follows the phase


@dataclass(frozen=True)
class Style:
    """How this person moves today."""

    peak_speed: float  # m/s of a free move
    careful_factor: float  # speed factor of moves close to an object
    peak_ang_speed: float  # rad/s
    noise_sigma: float  # m RMS tremor per axis
    reaction_s: float  # pause between finishing one step and starting the next
    min_move_s: float

    @classmethod
    def draw(cls, rng: np.random.Generator) -> "Style":
        """A random person within human ranges."""
        return cls(
            peak_speed=float(rng.uniform(0.2, 0.4)),
            careful_factor=float(rng.uniform(0.5, 0.7)),
            peak_ang_speed=float(rng.uniform(1.2, 2.0)),
            noise_sigma=float(rng.uniform(0.001, 0.003)),
            reaction_s=float(rng.uniform(0.05, 0.2)),
            min_move_s=float(rng.uniform(0.35, 0.5)),
        )


class ScriptedOperator:
    """A simulated human doing the recipe's task by sending goal poses and gripper widths."""

    def __init__(self, recipe: Recipe, seed: int) -> None:
        self.recipe = recipe
        self.tasks: list[PlaceStep] = Task(recipe).plan()  # one step per object, bases first
        # the hand as the safety layer sees it (the recipe's polytope, or the Panda's)
        self.polytope = EEPolytope.from_spec(recipe.workspace)
        fingers = self.polytope.fingers if len(self.polytope.fingers) else self.polytope.hand
        self.finger_reach = float(max(fingers[:, 2].max(), 0.0))  # how far the fingertips reach below the EE point
        self.open_width = float(recipe.robot.gripper_max_width)
        self.seed = seed
        self.reset(seed)

    # --- episode ---------------------------------------------------------------------
    def reset(self, seed: int | None = None) -> None:
        """Start a new episode; without a seed the next one (seed + 1) is used."""
        self.seed = self.seed + 1 if seed is None else int(seed)
        rng = np.random.default_rng(self.seed)
        self.style = Style.draw(rng)
        self._noise = SmoothNoise(rng, self.style.noise_sigma)
        self.phase = "start"
        self.task_index = 0
        self.retries = 0  # failed grasps this episode
        self._task_retries = 0
        self._seen: dict[str, Pose] = {}
        self._nominal: Pose | None = None  # goal before tremor and wall clamping
        self._width = self.open_width
        self._segment: Segment | None = None
        self._segment_end_phase = ""  # which phase started the current move
        self._phase_t = 0.0
        self._arrived_t: float | None = None
        self._lag_since: float | None = None
        self._restarted_after_end = False  # the current move was restarted once after it ended
        self._noise_scale = 1.0
        self._last_t: float | None = None
        self._width_ref = (0.0, 0.0)
        self._lift_start_z = 0.0
        self._seen_width = 0.0
        self._fresh: set[str] = set()  # keys seen in the latest observation
        self._grip: Pose | None = None  # the held block in the EE frame, as last seen

    @property
    def done(self) -> bool:
        """True once every task has been attempted and the hand has retreated."""
        return self.phase == "done"

    def act(self, obs: OperatorObservation) -> OperatorAction:
        """The goal pose and gripper width for this instant."""
        t = float(obs.t)
        self._seen_width = float(obs.gripper_width)
        self._fresh = set(obs.objects)
        for key, pose in obs.objects.items():
            self._seen[key] = pose
        if self._nominal is None:
            self._nominal = Pose(obs.ee_pose.position, top_down(yaw_of(obs.ee_pose.orientation)))
            self._phase_t = t
        getattr(self, f"_phase_{self.phase}")(obs, t)
        if self._segment is not None:
            self._nominal = self._segment.at(t)
            self._watch_lag(obs, t)
        goal = self._with_tremor(self._nominal, t)
        return OperatorAction(self._clamp(goal, self._width), self._width, self.done)

    # --- phases ----------------------------------------------------------------------
    def _enter(self, phase: str, t: float) -> None:
        self.phase = phase
        self._phase_t = t
        self._arrived_t = None

    def _phase_start(self, obs: OperatorObservation, t: float) -> None:
        self._next_task(t)

    def _next_task(self, t: float) -> None:
        if self.task_index >= len(self.tasks):
            self._segment = None
            self._enter("done", t)
            return
        self._task_retries = 0
        self._enter("approach", t)

    @property
    def task(self) -> PlaceStep:
        """The task being worked on."""
        return self.tasks[min(self.task_index, len(self.tasks) - 1)]

    def _phase_approach(self, obs: OperatorObservation, t: float) -> None:
        block = self._seen.get(self.task.obj)
        if block is None:
            return  # not seen yet: wait where we are
        if self._segment_end_phase != "approach":
            self._width = self.open_width
            self._move(obs, t, self._pregrasp(block, obs), careful=False, tag="approach")
        if self._arrived(obs, t, 0.015):
            self._enter("descend", t)

    def _phase_descend(self, obs: OperatorObservation, t: float) -> None:
        block = self._seen.get(self.task.obj)
        if block is None:
            return
        if self._segment_end_phase != "descend":
            target = self._grasp_pose(block, obs)
            if np.linalg.norm(target.position[:2] - self._nominal.position[:2]) > 0.015:
                self._enter("approach", t)  # the block moved: line up again
                self._segment_end_phase = ""
                return
            self._move(obs, t, target, careful=True, tag="descend")
        if self._arrived(obs, t, 0.005):
            self._width = 0.0
            self._width_ref = (t, obs.gripper_width)
            self._segment_end_phase = ""
            self._enter("close", t)

    def _phase_close(self, obs: OperatorObservation, t: float) -> None:
        if abs(obs.gripper_width - self._width_ref[1]) > 0.0005:
            self._width_ref = (t, obs.gripper_width)
        still = t - self._width_ref[0] >= 0.15
        if (still and t - self._phase_t >= 0.3) or t - self._phase_t >= 1.5:
            if obs.gripper_width < 0.004:  # closed on nothing: the grasp missed
                self._enter("retry", t)
                return
            block = self._seen.get(self.task.obj)
            self._lift_start_z = float(block.position[2]) if block is not None else -math.inf
            self._grip = obs.ee_pose.inverse().compose(block) if block is not None else None
            self._enter("lift", t)

    def _phase_lift(self, obs: OperatorObservation, t: float) -> None:
        if self._segment_end_phase != "lift":
            up = self._nominal.position.copy()
            up[2] = self._carry_z(obs)
            self._move(obs, t, Pose(up, self._nominal.orientation), careful=False, tag="lift")
        if self._arrived(obs, t, 0.02):
            key = self.task.obj
            if key not in self._fresh and t - self._arrived_t < 1.0:
                return  # not in sight: look a moment longer before judging the grasp
            if key not in self._fresh:
                lifted = True  # still unseen: trust the feel of the gripper (it did not shut)
            else:
                block = self._seen[key]
                lifted = block.position[2] > self._lift_start_z + 0.03 and self._holding(obs)
                self._grip = obs.ee_pose.inverse().compose(block)
            if lifted:
                self._segment_end_phase = ""
                self._enter("carry", t)
            else:
                self._enter("retry", t)

    def _phase_retry(self, obs: OperatorObservation, t: float) -> None:
        self._segment = None  # stop where the hand is, let go and look again
        self._width = self.open_width
        if t - self._phase_t < 0.5:
            return
        self.retries += 1
        self._task_retries += 1
        self._segment_end_phase = ""
        self._enter("back_off", t)

    def _phase_back_off(self, obs: OperatorObservation, t: float) -> None:
        """Straight up before trying again, so the open hand does not sweep into anything."""
        if self._segment_end_phase != "back_off":
            up = self._nominal.position.copy()
            up[2] = max(up[2], self._carry_z(obs))
            self._move(obs, t, Pose(up, self._nominal.orientation), careful=False, tag="back_off")
        if self._arrived(obs, t, 0.02):
            self._segment_end_phase = ""
            if self._task_retries >= MAX_RETRIES:
                self.task_index += 1  # give up on this object
                self._next_task(t)
            else:
                self._enter("approach", t)

    def _phase_carry(self, obs: OperatorObservation, t: float) -> None:
        if not self._holding(obs):
            self._enter("retry", t)  # dropped it
            return
        if self._segment_end_phase != "carry":
            place = self._place_ee_pose(obs, release=False)
            if place is None:
                return
            self._move(obs, t, place, careful=False, tag="carry")
        if self._arrived(obs, t, 0.015):
            self._segment_end_phase = ""
            self._enter("lower", t)

    def _phase_lower(self, obs: OperatorObservation, t: float) -> None:
        if not self._holding(obs):
            self._enter("retry", t)
            return
        if self._segment_end_phase != "lower":
            place = self._place_ee_pose(obs, release=True)
            if place is None:
                return
            self._move(obs, t, place, careful=True, tag="lower")
        if self._arrived(obs, t, 0.004):
            self._width = self.open_width
            self._enter("release", t)

    def _phase_release(self, obs: OperatorObservation, t: float) -> None:
        size = self.recipe.object(self.task.obj).size
        opened = obs.gripper_width > min(size[0], size[1]) + 0.01
        if (opened and t - self._phase_t >= 0.3) or t - self._phase_t >= 1.5:
            self._segment_end_phase = ""
            self._enter("retreat", t)

    def _phase_retreat(self, obs: OperatorObservation, t: float) -> None:
        if self._segment_end_phase != "retreat":
            up = self._nominal.position.copy()
            up[2] += RETREAT
            self._move(obs, t, Pose(up, self._nominal.orientation), careful=False, tag="retreat")
        if self._arrived(obs, t, 0.02):
            self._segment_end_phase = ""
            self.task_index += 1
            self._next_task(t)

    def _phase_done(self, obs: OperatorObservation, t: float) -> None:
        self._segment = None  # hold still

    # --- moves -----------------------------------------------------------------------
    def _move(self, obs: OperatorObservation, t: float, end: Pose, careful: bool, tag: str) -> None:
        """Start a minimum-jerk move to `end` from the last goal (or from the real hand if far)."""
        start = self._nominal
        if obs.ee_pose.distance(start) > REENGAGE:
            start = Pose(obs.ee_pose.position, start.orientation)
        factor = self.style.careful_factor if careful else 1.0
        duration = move_duration(start, end, self.style.peak_speed * factor, self.style.peak_ang_speed, self.style.min_move_s)
        self._segment = Segment(start, end, t + self.style.reaction_s, duration)
        self._segment_end_phase = tag
        self._arrived_t = None
        self._lag_since = None
        self._restarted_after_end = False

    def _arrived(self, obs: OperatorObservation, t: float, tol: float) -> bool:
        """The move is over and the hand is there (or has had SETTLE_TIMEOUT to get there)."""
        seg = self._segment
        if seg is None or not seg.finished(t):
            return False
        if self._arrived_t is None:
            self._arrived_t = t
        close = obs.ee_pose.distance(seg.end) <= tol and obs.ee_pose.angle_to(seg.end) <= math.radians(3.0)
        return close or t - self._arrived_t >= SETTLE_TIMEOUT

    def _watch_lag(self, obs: OperatorObservation, t: float) -> None:
        """Restart the move from the real hand when the robot stopped following (refused goals).

        During a move that is when the hand lags LAG_RESTART behind (or LAG_ANGLE_DEG turned);
        once the move is over, when it is still more than REENGAGE (or LAG_ANGLE_END_DEG) from
        where the move ended (the robot held while the hand went on: a lost link, a jump),
        once per move - as a person brings the controller back to the gripper they see stopped.
        """
        seg = self._segment
        finished = seg is None or seg.finished(t)
        if seg is None or (finished and self._restarted_after_end):
            self._lag_since = None
            return
        near = obs.ee_pose.distance(self._nominal) <= (REENGAGE if finished else LAG_RESTART)
        square = obs.ee_pose.angle_to(self._nominal) <= math.radians(LAG_ANGLE_END_DEG if finished else LAG_ANGLE_DEG)
        if near and square:
            self._lag_since = None
            return
        if self._lag_since is None:
            self._lag_since = t
        elif t - self._lag_since >= LAG_TIME:
            # from where the hand really is, turned as it really is (top down at its yaw)
            start = Pose(obs.ee_pose.position, top_down(yaw_of(obs.ee_pose.orientation)))
            duration = move_duration(start, seg.end, self.style.peak_speed, self.style.peak_ang_speed, self.style.min_move_s)
            self._segment = Segment(start, seg.end, t, duration)
            self._nominal = self._segment.at(t)
            self._lag_since = None
            self._arrived_t = None
            self._restarted_after_end = self._restarted_after_end or finished

    def _with_tremor(self, pose: Pose, t: float) -> Pose:
        careful = self.phase in ("descend", "close", "lower", "release")
        target = 0.0 if self.done else CAREFUL_NOISE if careful else 1.0  # done: the hand rests
        dt = 0.0 if self._last_t is None else max(0.0, t - self._last_t)
        self._last_t = t
        self._noise_scale += (target - self._noise_scale) * (1.0 - math.exp(-dt / NOISE_TAU))
        return Pose(pose.position + self._noise_scale * self._noise.at(t), pose.orientation)

    def _clamp(self, pose: Pose, width: float) -> Pose:
        """Shift the goal so every point of the hand stays WALL_MARGIN inside the workspace walls."""
        return Pose(pose.position + self._wall_shift(pose, width), pose.orientation)

    def _wall_shift(self, pose: Pose, width: float) -> np.ndarray:
        """The smallest translation (near enough) that brings the hand's points inside the walls."""
        ws = self.recipe.workspace
        pts = self.polytope.vertices_world(pose, max(width, self._seen_width))
        shift = np.zeros(3)
        if ws.box is not None:
            lo = np.asarray(ws.box.min) + WALL_MARGIN
            hi = np.asarray(ws.box.max) - WALL_MARGIN
            low, high = pts.min(axis=0), pts.max(axis=0)
            shift = np.maximum(lo - low, 0.0) - np.maximum(high - hi, 0.0)
            wide = (high - low) > (hi - lo)  # a hand wider than the box cannot fit: centre it
            shift[wide] = ((lo + hi) / 2 - (low + high) / 2)[wide]
        for _ in range(3):  # half-spaces: push back along each violated normal, a few rounds
            for h in ws.half_spaces:
                n = np.asarray(h.normal, dtype=float)
                over = float(np.max((pts + shift) @ n)) - (h.offset - WALL_MARGIN * np.linalg.norm(n))
                if over > 0:
                    shift -= over * n / float(n @ n)
        return shift

    # --- geometry of the task -------------------------------------------------------
    def _size(self, key: str) -> np.ndarray:
        return np.asarray(self.recipe.object(key).size, dtype=float)

    def _hand_yaw(self) -> float:
        return yaw_of(self._nominal.orientation)

    def _grasp_yaw(self, block: Pose) -> float:
        """Hand yaw square to the block's faces: the quarter turn closest to the hand's own yaw
        among those that keep the open hand inside the walls above the block (else the one
        needing the least shift)."""
        current = self._hand_yaw()
        first = grasp_yaw(yaw_of(block.orientation), current)
        options = sorted((first + k * math.pi / 2 for k in (-2, -1, 0, 1, 2)), key=lambda y: abs(y - current))[:4]
        above = block.position + [0.0, 0.0, half_height(self._size(self.task.obj), block) + HOVER]
        need = [float(np.linalg.norm(self._wall_shift(Pose(above, top_down(y)), self.open_width))) for y in options]
        for yaw, shift in zip(options, need):
            if shift <= 1e-6:
                return yaw
        return options[int(np.argmin(need))]

    def _pregrasp(self, block: Pose, obs: OperatorObservation) -> Pose:
        yaw = self._grasp_yaw(block)
        z = block.position[2] + half_height(self._size(self.task.obj), block) + HOVER
        return Pose([block.position[0], block.position[1], z], top_down(yaw))

    def _grasp_pose(self, block: Pose, obs: OperatorObservation) -> Pose:
        yaw = self._grasp_yaw(block)
        # EE at the block's centre height, but the fingertips a margin above the table
        floor = self.recipe.table_height + self.finger_reach + WALL_MARGIN
        return Pose([block.position[0], block.position[1], max(block.position[2], floor)], top_down(yaw))

    def _top_of_everything(self, exclude: str) -> float:
        tops = [self.recipe.table_height]
        for spec in self.recipe.objects:
            pose = self._seen.get(spec.key)
            if spec.key != exclude and pose is not None:
                tops.append(pose.position[2] + half_height(np.asarray(spec.size), pose))
        return max(tops)

    def _carry_z(self, obs: OperatorObservation) -> float:
        """EE height that carries the block's bottom CARRY_CLEARANCE over every other object."""
        key = self.task.obj
        block = self._held_block(obs) or obs.ee_pose
        below_ee = obs.ee_pose.position[2] - block.position[2]  # how far the block centre hangs below the EE
        bottom = self._top_of_everything(key) + CARRY_CLEARANCE
        return max(bottom + half_height(self._size(key), block) + below_ee, 0.12)

    def _place_spot(self) -> tuple[np.ndarray, float] | None:
        """Where the block's centre should end up, and the yaw its faces should line up with."""
        spot = self.task.spot(self._seen)
        return None if spot is None else (spot.position, yaw_of(spot.orientation))

    def _place_ee_pose(self, obs: OperatorObservation, release: bool) -> Pose | None:
        """EE pose that puts the held block at the place spot (over it at carry height, or at release)."""
        spot = self._place_spot()
        block = self._held_block(obs)
        if spot is None or block is None:
            return None
        where, ref_yaw = spot
        ee = obs.ee_pose
        # turn the hand so the block's faces line up with the spot's, by the smallest turn
        turn = wrap_quarter(ref_yaw - yaw_of(block.orientation))
        offset = block.position - ee.position
        c, s = math.cos(turn), math.sin(turn)
        offset_xy = np.array([c * offset[0] - s * offset[1], s * offset[0] + c * offset[1]])
        pos = np.empty(3)
        pos[:2] = where[:2] - offset_xy
        if release:
            pos[2] = where[2] + RELEASE_GAP - offset[2]
        else:
            pos[2] = max(self._carry_z(obs), where[2] - offset[2] + HOVER)
        return Pose(pos, top_down(yaw_of(ee.orientation) + turn))

    def _held_block(self, obs: OperatorObservation) -> Pose | None:
        """Where the block of the task is: as seen now, else (while held) where the hand holds it, else last seen."""
        key = self.task.obj
        if key in self._fresh:
            return self._seen[key]
        if self._grip is not None and self.phase in ("lift", "carry", "lower"):
            return obs.ee_pose.compose(self._grip)
        return self._seen.get(key)

    def _holding(self, obs: OperatorObservation) -> bool:
        """The block looks to be in the hand: close to the EE point and the fingers not shut."""
        if obs.gripper_width < 0.004:
            return False  # the fingers shut: nothing between them
        if self.task.obj not in self._fresh:
            return True  # out of sight for a moment: assume nothing changed
        block = self._seen[self.task.obj]
        size = self._size(self.task.obj)
        near = np.linalg.norm(block.position - obs.ee_pose.position) <= 0.5 * float(np.max(size)) + 0.02
        return bool(near and obs.gripper_width > 0.3 * float(min(size[0], size[1])))
