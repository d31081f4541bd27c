"""Real cameras on a hardware station: recorded frames and AprilTag detections, off the loop.

Each recipe camera of kind `opencv` or `realsense` gets a thread that reads its frames
(the blocking `Camera.read`), finds the tags in each one when the camera is a detection
camera (vision/tag_view.py; `frame_detections`, as the sim's render process does with its
SimCameras' frames), and JPEG-encodes a frame when the recording asked for one. A wrist
camera's frames are placed with the end effector's pose at their capture time
(vision/pose_history.py).
The loop only drains what the threads produced: `HardwareVision` is the rig's
`CameraSource` (recorded frames) and the `TagTracker`'s `DetectionSource`.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

from democollect.recipes import CameraSpec, OpenCVCameraSpec, RealSenseCameraSpec, Recipe
from democollect.vision.base import CameraFrame
from democollect.vision.camera_model import camera_pose, encode_jpeg, intrinsics
from democollect.vision.cameras.base import Camera, CameraError, Frame, LinkPoses, Mount
from democollect.vision.cameras.opencv_camera import OpenCVCamera, OpenCVCameraConfig
from democollect.vision.cameras.realsense_camera import RealSenseCamera, RealSenseCameraConfig
from democollect.vision.detections import DetectionCounts, ObjectDetection, frame_detections
from democollect.vision.tag_map import tag_map
from democollect.vision.tags import TagDetector


def make_camera(spec: CameraSpec) -> Camera:
    """The Camera a recipe camera of kind opencv or realsense describes (not yet connected)."""
    # position / look_at in the world, or (a wrist camera) in the end effector's frame
    mount = Mount(camera_pose(spec), "ee" if spec.mount == "ee" else None)
    if isinstance(spec, OpenCVCameraSpec):
        # The recipe's intrinsics (calibrated, or the nominal ones it records) are the ones detection uses.
        return OpenCVCamera(OpenCVCameraConfig(
            spec.name, spec.device, spec.width, spec.height, spec.fps, spec.fov_deg,
            camera_matrix=intrinsics(spec).tolist(), dist_coeffs=list(spec.dist_coeffs), mount=mount))
    if isinstance(spec, RealSenseCameraSpec):
        return RealSenseCamera(RealSenseCameraConfig(spec.name, spec.serial_number, spec.width, spec.height,
                                                     int(round(spec.fps)), mount))
    raise CameraError(f"camera {spec.name!r}: kind {spec.kind!r} is not a hardware camera")


@dataclass
class CameraStats:
    """What one camera's thread did."""

    frames: int = 0
    detections: int = 0
    encoded: int = 0
    error: str | None = None  # why the thread stopped (end of a video file, an unplugged camera)
    counts: DetectionCounts = field(default_factory=DetectionCounts)


class HardwareVision:
    """Threads over a recipe's real cameras: a CameraSource for the recording, a DetectionSource for the tracker."""

    def __init__(self, recipe: Recipe, record: list[CameraSpec], detect: list[CameraSpec],
                 links: LinkPoses | None = None) -> None:
        """`record`: the cameras whose frames the recording captures; `detect`: those searched for tags;
        `links`: where the end effector was (a wrist camera's frames are placed with it). Connects every
        camera now (CameraError when one cannot be opened)."""
        self.specs: dict[str, CameraSpec] = {s.name: s for s in record}
        wanted = {s.name: s for s in [*record, *detect]}
        self._detect = {s.name for s in detect}
        self._fps = {name: s.fps for name, s in wanted.items()}
        self._tags = tag_map(recipe)
        self._links = links
        self._lock = threading.Lock()
        self._requested: set[str] = set()  # cameras the recording asked a frame of
        self._frames: list[CameraFrame] = []
        self._detections: list[ObjectDetection] = []
        self.recent_detections: list[ObjectDetection] = []  # those of the last poll (recorded)
        self.stats = {name: CameraStats() for name in wanted}
        self._stop = threading.Event()
        self._cameras: list[Camera] = []
        try:
            for spec in wanted.values():
                cam = make_camera(spec)
                cam.connect()
                self._cameras.append(cam)
        except BaseException:
            self.close()
            raise
        self._threads = [threading.Thread(target=self._run, args=(cam,), name=f"vision-{cam.name}", daemon=True)
                         for cam in self._cameras]
        for t in self._threads:
            t.start()

    def _run(self, cam: Camera) -> None:
        stats, detector = self.stats[cam.name], TagDetector()  # a detector per thread: no shared state
        detecting = cam.name in self._detect
        period_s, next_s = 1.0 / float(self._fps[cam.name]), time.monotonic()
        while not self._stop.is_set():
            # At most the recipe's rate: a device blocks on its own, a video file would be read flat out.
            delay = next_s - time.monotonic()
            if delay > 0 and self._stop.wait(delay):
                return
            next_s = max(next_s + period_s, time.monotonic() - period_s)  # after a stall: no burst
            try:
                frame = cam.read()
            except CameraError as err:
                stats.error = str(err)
                return
            try:
                self._handle(cam.name, frame, detecting, detector, stats)
            except Exception as err:  # noqa: BLE001 - a bad frame must not die silently: say why it stopped
                stats.error = f"{type(err).__name__}: {err}"
                return

    def _handle(self, name: str, frame: Frame, detecting: bool, detector: TagDetector, stats: CameraStats) -> None:
        """Detect in one frame, and encode it when the recording asked for one."""
        stats.frames += 1
        log_ns = time.time_ns() - (time.monotonic_ns() - frame.t_ns)  # capture time on the recording's clock
        found = []
        if detecting:
            found = frame_detections(frame, self._tags, detector, self._links, stats.counts)
            stats.detections += len(found)
        with self._lock:
            self._detections.extend(found)
            wanted = name in self._requested
            self._requested.discard(name)
        if wanted:
            jpeg = encode_jpeg(frame.image)
            stats.encoded += 1
            with self._lock:
                self._frames.append(CameraFrame(name, log_ns, jpeg))

    # --- CameraSource ---------------------------------------------------------------------

    def capture(self, t_ns: int, names: list[str]) -> bool:
        """Ask for the next frame of each named camera (never blocks); it carries its own capture time."""
        with self._lock:
            self._requested.update(n for n in names if n in self.specs)
        return True

    def frames(self) -> list[CameraFrame]:
        """Frames encoded since the last call."""
        with self._lock:
            out, self._frames = self._frames, []
        return out

    # --- DetectionSource ------------------------------------------------------------------

    def poll(self) -> list[ObjectDetection]:
        """Detections made since the last call (kept as `recent_detections` for the recording)."""
        with self._lock:
            out, self._detections = self._detections, []
        self.recent_detections = out
        return out

    def close(self) -> None:
        """Stop the threads and release the cameras."""
        self._stop.set()
        for t in getattr(self, "_threads", []):  # first: a capture must not be released under a read
            t.join(timeout=2.0)
        for cam in self._cameras:
            cam.disconnect()
        self._cameras = []
