"""Sim camera frames rendered from recorded scenes, in parallel worker processes, in order.

pybullet's CPU renderer (TinyRenderer) takes tens of milliseconds for one 320x240 frame
and uses one core, so an export that re-renders a 30 fps camera keeps up with real time
only with every core rendering. `RenderPool` hands chunks of consecutive frames to worker
processes; each holds a replica of the recipe's workcell (built once per recipe), poses it
from each `SceneSnapshot` exactly as the live sim camera process does (arm joints, finger
opening, object poses; sim/camera_process.py) and renders the cameras with
`Workcell.render`, the function the live frames come from. Frames come back in order,
with a bounded number of chunks in flight, so memory stays small however long the
episode. `workers=0` renders in the calling process (no child processes).
"""

from __future__ import annotations

import multiprocessing as mp
import os
from collections import deque
from collections.abc import Iterator, Sequence
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any

import numpy as np

from democollect.errors import DemocollectError
from democollect.geometry import Pose
from democollect.recipes import CameraSpec, Recipe
from democollect.sim.camera_process import SceneSnapshot

CHUNK_FRAMES = 8  # frames per task: amortises the hand-over, small enough to keep workers even
CHUNKS_IN_FLIGHT_PER_WORKER = 2


class RenderError(DemocollectError, RuntimeError):
    """The renderer processes failed."""


def default_workers() -> int:
    """One render process per core this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def pose_scene(cell: Any, scene: SceneSnapshot) -> None:  # noqa: ANN401 - a sim Workcell
    """Put a workcell's arm, fingers and objects where `scene` says (as the live camera process does)."""
    cell.robot.arm.set_joint_state(scene.joints)
    cell.robot.gripper.reset(scene.gripper_width)
    for key, pose in scene.poses.items():
        cell.set_object_pose(key, Pose.from_list(pose))


class _Replica:
    """One process's workcell for the recipe it was last asked to render."""

    def __init__(self) -> None:
        self.recipe_yaml: str | None = None
        self.cell: Any = None

    def render(self, recipe_yaml: str, cameras: Sequence[CameraSpec], scenes: Sequence[SceneSnapshot]) -> list[list[np.ndarray]]:
        if recipe_yaml != self.recipe_yaml:
            from democollect.recipes import recipe_from_yaml
            from democollect.sim.workcell import Workcell  # lazy: pybullet

            self.close()
            self.cell = Workcell(recipe_from_yaml(recipe_yaml, "<export renderer>"), seed=0)
            self.recipe_yaml = recipe_yaml
        out = []
        for scene in scenes:
            pose_scene(self.cell, scene)
            out.append([self.cell.render(spec) for spec in cameras])
        return out

    def close(self) -> None:
        if self.cell is not None:
            self.cell.close()
        self.cell, self.recipe_yaml = None, None


_WORKER_REPLICA = _Replica()  # each worker process's own


def _render_chunk(recipe_yaml: str, cameras: Sequence[CameraSpec], scenes: Sequence[SceneSnapshot]) -> list[list[np.ndarray]]:
    return _WORKER_REPLICA.render(recipe_yaml, cameras, scenes)


def _ignore_sigint() -> None:
    # Ctrl-C is the parent's to handle (it shuts the pool down); a worker must not print its own traceback.
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)


class RenderPool:
    """Worker processes rendering sim cameras from recorded scenes; use as a context manager or close()."""

    def __init__(self, workers: int | None = None) -> None:
        self.workers = default_workers() if workers is None else int(workers)
        if self.workers < 0:
            raise ValueError(f"workers must be >= 0, got {workers}")
        self._executor: ProcessPoolExecutor | None = None
        self._local = _Replica() if self.workers == 0 else None

    def __enter__(self) -> "RenderPool":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def frames(self, recipe: Recipe, cameras: Sequence[CameraSpec], scenes: Sequence[SceneSnapshot]) -> Iterator[list[np.ndarray]]:
        """For each scene in order, its image (H x W x 3 uint8 RGB) from each of `cameras`."""
        recipe_yaml = recipe.to_yaml()
        cameras = list(cameras)
        chunks = [scenes[i : i + CHUNK_FRAMES] for i in range(0, len(scenes), CHUNK_FRAMES)]
        if self._local is not None:
            for chunk in chunks:
                yield from self._local.render(recipe_yaml, cameras, chunk)
            return
        executor = self._start()
        pending: deque[Future] = deque()
        todo = iter(chunks)
        window = self.workers * CHUNKS_IN_FLIGHT_PER_WORKER
        try:
            for chunk in todo:
                pending.append(executor.submit(_render_chunk, recipe_yaml, cameras, chunk))
                if len(pending) >= window:
                    yield from self._result(pending.popleft())
            while pending:
                yield from self._result(pending.popleft())
        finally:
            for f in pending:  # the consumer stopped early (an error, a skipped episode)
                f.cancel()

    @staticmethod
    def _result(future: Future) -> list[list[np.ndarray]]:
        try:
            return future.result()
        except BrokenProcessPool as e:
            raise RenderError(f"a sim camera renderer process died ({e}); if this runs from a script, put the code "
                              "under `if __name__ == '__main__':`") from None

    def _start(self) -> ProcessPoolExecutor:
        if self._executor is None:
            # spawn: never fork a process that may hold a pybullet client or LeRobot's threads
            self._executor = ProcessPoolExecutor(self.workers, mp_context=mp.get_context("spawn"), initializer=_ignore_sigint)
        return self._executor

    def close(self) -> None:
        """Stop the worker processes (or the in-process replica)."""
        if self._executor is not None:
            self._executor.shutdown(wait=True, cancel_futures=True)
            self._executor = None
        if self._local is not None:
            self._local.close()
