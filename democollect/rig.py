"""The station's hardware (or its simulation) for one recipe: robot, tracker, cameras.

A `Rig` is what the teleop loop drives. For a simulated backend (`sim_panda`) it wraps the
pybullet workcell (robot backend, ground-truth tracker, rendered cameras, recipe success);
for a real robot it holds the backend its registered factory builds (robots/registry.py)
and knows no success (the operator labels the episode).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from democollect.recipes import Recipe, RecipeError, camera_kind
from democollect.robots.base import Hand, RobotBackend
from democollect.robots.registry import backend_entry, make_backend, make_hand
from democollect.vision.base import CameraSource, ObjectTracker


@dataclass
class Rig:
    """Everything the loop touches, behind protocols."""

    recipe: Recipe
    backend: RobotBackend
    tracker: ObjectTracker
    cameras: CameraSource | None = None
    reset_scene: Callable[[int], None] | None = None
    success: Callable[[], bool] | None = None
    success_details: Callable[[], list[str]] | None = None  # one line per success condition
    close_hooks: list[Callable[[], None]] = field(default_factory=list)
    hand: Hand | None = None  # the recipe's `hand:` (finger bends go here), else the backend's own
    detections: Callable[[], list] | None = None  # tag detections folded in by the last tracker update (recorded)
    objects_source: str = "truth"  # where the objects come from: "truth" (sim state; none on hardware) or "vision"

    def reset(self, seed: int) -> None:
        """Put the scene back for a new episode (sim: re-randomise; hardware: nothing)."""
        if self.reset_scene is not None:
            self.reset_scene(seed)

    def close(self) -> None:
        """Release everything."""
        for hook in self.close_hooks:
            hook()


OBJECT_SOURCES = ("truth", "vision", "auto")


def make_rig(recipe: Recipe, seed: int = 0, cameras: bool = True, lockstep_cameras: bool = False,
             objects: str = "truth") -> Rig:
    """Build the rig the recipe's backend asks for (robots/registry.py knows the backends).

    `cameras=False`: none (nothing is recorded). `lockstep_cameras`: sim cameras render
    every frame due, the loop waiting for them (for runs on a sim clock). `objects`: in the
    sim, "truth" (the simulator's poses) or "vision" (the tag tracker on rendered images);
    "auto": vision when a camera of the recipe can read its tags (vision/tag_view.py), else truth.
    """
    if objects not in OBJECT_SOURCES:
        raise RecipeError(f"objects must be one of {', '.join(OBJECT_SOURCES)}, not {objects!r}")
    entry = backend_entry(recipe.robot.backend)
    if objects == "auto":
        from democollect.vision.tag_view import default_object_source

        objects = default_object_source(recipe, simulated=entry.simulated)
    if cameras:
        _check_cameras(recipe, entry.simulated)
    hand = make_hand(recipe.hand) if recipe.hand is not None else None  # first: a port in use fails early
    try:
        if entry.simulated:
            rig = _make_sim_rig(recipe, seed, cameras, lockstep_cameras, objects)  # the sim shows no hand: bends are recorded
        else:
            # A backend whose end effector is the five-finger hand drives it (and its gripper) itself.
            context = {"hand": hand} if hand is not None and recipe.robot.hand == "five_finger" else {}
            backend = make_backend(recipe, **context)
            try:
                rig = _make_hardware_rig(recipe, backend, cameras, objects)
            except BaseException:
                backend.close()
                raise
    except BaseException:
        if hand is not None and hasattr(hand, "close"):
            hand.close()
        raise
    rig.objects_source = objects
    if hand is not None:
        rig.hand = hand
        if hasattr(hand, "close"):
            rig.close_hooks.append(hand.close)
    return rig


def _check_cameras(recipe: Recipe, simulated: bool) -> None:
    """Every camera must have frames to record here: sim kinds in the sim, the others on hardware."""
    for cam in recipe.cameras:
        if camera_kind(cam.kind).simulated != simulated:
            where = "the simulation" if simulated else f"the {recipe.robot.backend} backend (hardware)"
            raise RecipeError(
                f"{recipe.source or recipe.name}: camera {cam.name!r} is of kind {cam.kind!r}, which {where} "
                f"cannot provide frames; remove it or run with cameras off"
            )


def _make_hardware_rig(recipe: Recipe, backend: RobotBackend, with_cameras: bool, objects: str) -> Rig:
    """A real robot, and its cameras: recorded (`with_cameras`) and, with vision objects, tracked.

    Hardware has no ground truth: with `objects="truth"` the headset is sent no objects."""
    record = [c for c in recipe.cameras if c.record] if with_cameras else []
    detect: list = []
    if objects == "vision":
        from democollect.vision.tag_view import MIN_TAG_PX, detection_cameras

        detect = detection_cameras(recipe, simulated=False)
        if not detect:
            raise RecipeError(f"{recipe.source or recipe.name}: --objects vision: no opencv or realsense camera "
                              f"sees the objects' tags at least {MIN_TAG_PX:.0f} px wide at their recipe poses")
    if not record and not detect:
        return Rig(recipe=recipe, backend=backend, tracker=_NoObjects(), close_hooks=[backend.close])
    from democollect.vision.hardware import HardwareVision

    history = None
    if any(c.mount == "ee" for c in detect):
        from democollect.vision.pose_history import PoseHistory

        history = PoseHistory()  # where the hand was: the wrist camera's frames are placed with it
    vision = HardwareVision(recipe, record, detect, links=history)  # connects the cameras (CameraError when one cannot)
    tracker: ObjectTracker = _NoObjects()
    if detect:
        from democollect.vision.tracker import TagTracker

        tracker = TagTracker([o.key for o in recipe.objects], source=vision)
        if history is not None:
            from democollect.vision.pose_history import EePoseSampler

            tracker = EePoseSampler(tracker, backend.arm, history)  # the loop samples the arm each tick
    return Rig(recipe=recipe, backend=backend, tracker=tracker, cameras=vision if record else None,
               detections=(lambda: vision.recent_detections) if detect else None,
               close_hooks=[vision.close, backend.close])


class _NoObjects:
    """A tracker that sees nothing (hardware without cameras)."""

    def update(self, now_s: float) -> list:
        return []


def _make_sim_rig(recipe: Recipe, seed: int, with_cameras: bool, lockstep_cameras: bool, objects: str) -> Rig:
    from democollect.sim.workcell import Workcell  # lazy: pybullet

    cell = Workcell(recipe, seed=seed)
    cameras = None
    hooks = [cell.close]
    from democollect.sim.tracker import SimObjectTracker

    tracker = SimObjectTracker(cell, include_targets=True)  # targets are shown (and recorded) as static objects
    if objects == "vision":
        from democollect.sim.vision_tracker import SimVisionTracker

        try:
            tracker = SimVisionTracker(cell, recipe, lockstep=lockstep_cameras)
        except ValueError as err:
            cell.close()
            raise RecipeError(f"{recipe.source or recipe.name}: --objects vision: {err}") from None
        hooks.insert(0, tracker.close)

    def reset_scene(seed: int) -> None:
        cell.reset(seed=seed)
        if objects == "vision":
            tracker.reset()  # the objects were placed anew: every one must enter again

    if any(c.record for c in recipe.cameras) and with_cameras:
        from democollect.sim.camera_process import SimCameraProcess, workcell_snapshot

        cameras = SimCameraProcess(recipe, lambda: workcell_snapshot(cell), lockstep=lockstep_cameras)
        hooks.insert(0, cameras.close)
    rig = sim_rig(cell, cameras=cameras, tracker=tracker, reset_scene=reset_scene, close_hooks=hooks)
    if objects == "vision":
        rig.detections = lambda: tracker.recent_detections
    return rig


def sim_rig(cell, *, backend: RobotBackend | None = None, cameras: CameraSource | None = None,
            tracker: ObjectTracker | None = None, reset_scene: Callable[[int], None] | None = None,
            close_hooks: list[Callable[[], None]] | None = None) -> Rig:
    """The rig of a pybullet workcell: its robot (or `backend` standing in for it), success, and by default
    ground truth for the objects (targets included, shown and recorded as static objects)."""
    from democollect.sim.tracker import SimObjectTracker

    return Rig(
        recipe=cell.recipe,
        backend=backend if backend is not None else cell.robot,
        tracker=tracker if tracker is not None else SimObjectTracker(cell, include_targets=True),
        cameras=cameras,
        reset_scene=reset_scene if reset_scene is not None else (lambda s: cell.reset(seed=s)),
        success=cell.is_success,
        success_details=cell.success_details,
        close_hooks=close_hooks if close_hooks is not None else [],
    )
