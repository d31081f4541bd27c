"""Sim cameras rendered in a child process, so rendering never stalls the teleop loop.

pybullet's CPU renderer takes tens of milliseconds for one 320x240 frame: in the loop it
would cost several headset frames each time. Instead the loop hands a snapshot of the
scene (arm joints, finger opening, object and target poses) to a child process that
holds a replica of the workcell, poses it, renders each camera and JPEG-encodes the
image. At most one snapshot is in flight; a snapshot offered while the child is busy is
skipped (the frame rate drops, the loop does not). Frames carry the time of the snapshot
they show, so they line up with the recorded robot state.

The child reads its replica through `SimCamera`s (the `Camera` protocol of the OpenCV and
RealSense cameras) and treats their frames as the hardware's camera threads treat theirs:
JPEG for the recording, or, with `detect`, `frame_detections` for the tag tracker, sending
back object detections instead of images (the sim's vision object source,
sim/vision_tracker.py).
"""

from __future__ import annotations

import multiprocessing as mp
import signal
import threading
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Callable, Iterator

import numpy as np

from democollect.geometry import Pose
from democollect.recipes import CameraSpec, Recipe
from democollect.vision.base import CameraFrame


READY_TIMEOUT_S = 60.0


@dataclass(frozen=True)
class SceneSnapshot:
    """What the renderer needs to pose its replica."""

    joints: list[float]  # 7 arm joints (rad)
    gripper_width: float  # m, full opening
    poses: dict[str, list[float]]  # key -> [x, y, z, qx, qy, qz, qw], objects and targets


@contextmanager
def _sigint_ignored() -> Iterator[None]:
    """Ctrl-C is the parent's to handle: a child started inside inherits SIGINT ignored.

    A terminal sends SIGINT to the whole process group; the renderer must not die with a
    KeyboardInterrupt traceback of its own, it is stopped by the parent's close()."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def _render_worker(recipe_yaml: str, conn, detect: bool = False) -> None:  # noqa: ANN001 - a multiprocessing Connection
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # (also when started from a thread)
    from democollect.recipes import recipe_from_yaml
    from democollect.sim.sim_camera import SimCamera
    from democollect.sim.workcell import Workcell
    from democollect.vision.camera_model import encode_jpeg
    from democollect.vision.detections import frame_detections
    from democollect.vision.tag_map import tag_map
    from democollect.vision.tags import TagDetector

    recipe = recipe_from_yaml(recipe_yaml, "<renderer>")
    cell = Workcell(recipe, seed=0)
    scene_t_ns = [0]  # the time of the snapshot posed: what the frames are stamped with
    cameras = {s.name: SimCamera(s, cell, clock_ns=lambda: scene_t_ns[0]) for s in recipe.cameras if s.record or detect}
    tags, detector = tag_map(recipe), TagDetector()
    for cam in cameras.values():
        cam.connect()  # one render each: warms the renderer's caches before saying ready
    conn.send("ready")
    while True:
        try:
            request = conn.recv()
        except EOFError:  # the parent is gone
            break
        if request is None:
            break
        t_ns, names, snap = request
        cell.robot.arm.set_joint_state(snap.joints)
        cell.robot.gripper.reset(snap.gripper_width)
        for key, pose in snap.poses.items():
            cell.set_object_pose(key, Pose.from_list(pose))
        scene_t_ns[0] = t_ns
        frames = [cameras[name].read() for name in names]
        if detect:  # the tags' object poses, not the images; a wrist camera is placed by the replica's hand
            conn.send([d for f in frames for d in frame_detections(f, tags, detector, links=cell)])
        else:
            conn.send([(f.camera, f.t_ns, encode_jpeg(f.image)) for f in frames])
    cell.close()


class SimCameraProcess:
    """The recipe's sim cameras, rendered from snapshots in a child process."""

    def __init__(self, recipe: Recipe, snapshot: Callable[[], SceneSnapshot], lockstep: bool = False,
                 detect: bool = False) -> None:
        """`lockstep`: a capture waits for the previous one instead of skipping (a sim clock
        has no deadline, and every frame due should be rendered). `detect`: the child finds
        the AprilTags in its renders and returns object detections (`detections()`) instead
        of JPEG frames."""
        # What a recording captures: its recorded cameras (a detector renders any it is asked for).
        self.specs: dict[str, CameraSpec] = {s.name: s for s in recipe.cameras if s.record or detect}
        self._snapshot = snapshot
        self.lockstep = lockstep
        self.skipped = 0
        self._busy = False
        self._ready: list[CameraFrame] = []
        self.detect = detect
        self._detections: list = []
        ctx = mp.get_context("spawn")  # never fork a process holding a pybullet client
        self._conn, child = ctx.Pipe()
        self._proc = ctx.Process(target=_render_worker, args=(recipe.to_yaml(), child, detect),
                                 name="sim-detector" if detect else "sim-cameras", daemon=True)
        with _sigint_ignored():
            self._proc.start()
        child.close()
        # The first episode must not start before the renderer can draw it.
        try:
            ready = self._conn.poll(READY_TIMEOUT_S) and self._conn.recv() == "ready"
        except EOFError:
            ready = False
        if not ready:
            self.close()
            raise RuntimeError(
                f"the sim camera renderer process did not start (exit code {self._proc.exitcode}); "
                "if this runs from an interactive script, put the code under `if __name__ == '__main__':`"
            )

    def capture(self, t_ns: int, names: list[str]) -> bool:
        """Ask for frames of `names` showing the scene now; False (skipped) while busy."""
        if self._busy and self.lockstep and not self._conn.poll(READY_TIMEOUT_S):
            raise RuntimeError(f"the sim camera renderer gave no frame for {READY_TIMEOUT_S:.0f} s")
        self._receive()
        if self._busy:
            self.skipped += 1
            return False
        self._conn.send((t_ns, names, self._snapshot()))
        self._busy = True
        return True

    def frames(self) -> list[CameraFrame]:
        """Frames finished since the last call."""
        self._receive()
        out, self._ready = self._ready, []
        return out

    def detections(self) -> list:
        """Object detections (ObjectDetection) finished since the last call (with `detect`)."""
        self._receive()
        out, self._detections = self._detections, []
        return out

    def _receive(self) -> None:
        if self._busy and self._conn.poll():
            try:
                batch = self._conn.recv()
            except EOFError:
                raise RuntimeError("the sim camera renderer process died") from None
            self._busy = False
            if self.detect:
                self._detections.extend(batch)
            else:
                self._ready.extend(CameraFrame(name, t_ns, jpeg) for name, t_ns, jpeg in batch)

    def close(self) -> None:
        """Stop the child process."""
        try:
            self._conn.send(None)
        except (OSError, BrokenPipeError):
            pass
        self._proc.join(timeout=5.0)
        if self._proc.is_alive():
            self._proc.kill()
        self._conn.close()


def workcell_snapshot(cell) -> SceneSnapshot:  # noqa: ANN001 - a sim Workcell
    """The snapshot of a live workcell."""
    arm, grip = cell.robot.arm, cell.robot.gripper
    return SceneSnapshot(
        joints=[float(q) for q in np.asarray(arm.get_joint_positions())],
        gripper_width=float(grip.get_gripper_width()),
        poses={k: p.to_list() for k, p in cell.poses().items()},
    )
