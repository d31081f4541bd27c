"""`--objects vision` in the sim: the tag tracker on images the recipe's cameras render.

A child process (SimCameraProcess with `detect`) holds a replica of the workcell, renders
each sim camera from a snapshot of the scene, finds the AprilTags and sends back object
detections; the loop only hands over snapshots and folds in the detections that have
arrived, so neither rendering nor detection runs in the loop. Targets are not physical
(no camera sees them): they are reported from the task, as with ground truth.
"""

from __future__ import annotations

from democollect.recipes import Recipe
from democollect.sim.camera_process import SimCameraProcess, workcell_snapshot
from democollect.vision.base import ObjectState
from democollect.vision.tag_view import MIN_TAG_PX, detection_cameras
from democollect.vision.tracker import TagTracker

DETECT_HZ = 10.0  # snapshots offered per second of station time (fewer when the child is busy)


class SimVisionTracker:
    """Objects from AprilTags on rendered sim images (implements ObjectTracker)."""

    def __init__(self, cell, recipe: Recipe, lockstep: bool = False, rate_hz: float = DETECT_HZ,  # noqa: ANN001
                 **tracker_options) -> None:
        """`cell`: the live Workcell; `lockstep`: on a sim clock, wait for each detection
        instead of skipping (the clock has no deadline; without it detections would be
        sparse in sim time). `tracker_options` go to TagTracker."""
        self.names = [c.name for c in detection_cameras(recipe, simulated=True)]
        if not self.names:
            raise ValueError(f"recipe {recipe.name!r} has no sim camera that can read its tags "
                             f"(each at least {MIN_TAG_PX:.0f} px wide at the objects' nominal poses)")
        self.period_s = 1.0 / rate_hz
        self._next_s: float | None = None
        self.process = SimCameraProcess(recipe, lambda: workcell_snapshot(cell), lockstep=lockstep, detect=True)
        self.tracker = TagTracker(
            [o.key for o in recipe.objects],
            extra=lambda: [ObjectState(k, p) for k, p in cell.target_poses().items()],
            **tracker_options,
        )
        self.recent_detections: list = []  # those folded in by the last update (for the recording)

    def update(self, now_s: float) -> list[ObjectState]:
        """Offer a snapshot when one is due, fold in finished detections, return the tracked objects."""
        if self._next_s is None or now_s >= self._next_s:
            if self.process.capture(int(round(now_s * 1e9)), self.names):
                self._next_s = now_s + self.period_s
        self.recent_detections = self.process.detections()
        self.tracker.observe(self.recent_detections)
        return self.tracker.update(now_s)

    def reset(self) -> None:
        """Forget every track (a new episode placed the objects anew)."""
        self.tracker.tracks.clear()
        self._next_s = None

    def close(self) -> None:
        """Stop the detector process."""
        self.process.close()
