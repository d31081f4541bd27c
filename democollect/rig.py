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

    def reset(self, seed: int) -> None:
        """Put the scene back for a new episode (sim: re-randomise; hardware: nothing)."""
        if self.reset_scene is not None:
            self.reset_scene(seed)

    def close(self) -> None:
        """Release everything."""
        for hook in self.close_hooks:
            hook()


def make_rig(recipe: Recipe, seed: int = 0, cameras: bool = True, lockstep_cameras: bool = False) -> Rig:
    """Build the rig the recipe's backend asks for (robots/registry.py knows the backends).

    `cameras=False`: none (nothing is recorded). `lockstep_cameras`: sim cameras render
    every frame due, the loop waiting for them (for runs on a sim clock).
    """
    entry = backend_entry(recipe.robot.backend)
    if cameras:
        _check_cameras(recipe, entry.simulated)
    hand = make_hand(recipe.hand) if recipe.hand is not None else None  # first: a port in use fails early
    try:
        if entry.simulated:
            rig = _make_sim_rig(recipe, seed, cameras, lockstep_cameras)  # the sim shows no hand: bends are recorded
        else:
            # A backend whose end effector is the five-finger hand drives it (and its gripper) itself.
            context = {"hand": hand} if hand is not None and recipe.robot.hand == "five_finger" else {}
            backend = make_backend(recipe, **context)
            # No camera tracker is built for hardware yet: the scene shows the hand only.
            rig = Rig(recipe=recipe, backend=backend, tracker=_NoObjects(), close_hooks=[backend.close])
    except BaseException:
        if hand is not None and hasattr(hand, "close"):
            hand.close()
        raise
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


class _NoObjects:
    """A tracker that sees nothing (hardware without cameras)."""

    def update(self, now_s: float) -> list:
        return []


def _make_sim_rig(recipe: Recipe, seed: int, with_cameras: bool, lockstep_cameras: bool) -> Rig:
    from democollect.sim.workcell import Workcell  # lazy: pybullet

    cell = Workcell(recipe, seed=seed)
    cameras = None
    hooks = [cell.close]
    if recipe.cameras and with_cameras:
        from democollect.sim.camera_process import SimCameraProcess, workcell_snapshot

        cameras = SimCameraProcess(recipe, lambda: workcell_snapshot(cell), lockstep=lockstep_cameras)
        hooks.insert(0, cameras.close)
    return sim_rig(cell, cameras=cameras, close_hooks=hooks)


def sim_rig(cell, *, backend: RobotBackend | None = None, cameras: CameraSource | None = None,
            close_hooks: list[Callable[[], None]] | None = None) -> Rig:
    """The rig of a pybullet workcell: its robot (or `backend` standing in for it), ground truth, success."""
    from democollect.sim.tracker import SimObjectTracker

    return Rig(
        recipe=cell.recipe,
        backend=backend if backend is not None else cell.robot,
        tracker=SimObjectTracker(cell, include_targets=True),  # targets are shown (and recorded) as static objects
        cameras=cameras,
        reset_scene=lambda s: cell.reset(seed=s),
        success=cell.is_success,
        success_details=cell.success_details,
        close_hooks=close_hooks if close_hooks is not None else [],
    )
