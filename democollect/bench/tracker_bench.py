"""`democollect bench tracker`: AprilTag detection and pose accuracy on rendered sim frames.

Each frame places the recipe's tagged blocks at a random layout (any yaw) and a camera
at a random distance, elevation and azimuth, looking at one block; the same view is
rendered at 320x240 and 640x480 with TinyRenderer. A tag is "in view" when its four
corners project inside the image and its face turns towards the camera (less than
`MAX_VIEW_ANGLE_DEG` off the line of sight). Accuracy compares the object pose from the
tag (detection, solvePnP IPPE square, the tag map's offset) with the simulator's, in
world coordinates; speed times detection plus pose alone (rendering excluded).
"""

from __future__ import annotations

import time

import numpy as np

from democollect.geometry import Pose, quat_from_euler
from democollect.recipes import CameraSpec, Recipe
from democollect.sim import tag_blocks
from democollect.sim.bullet import BulletClient
from democollect.sim.camera import intrinsics, render
from democollect.vision.camera_model import camera_pose
from democollect.vision.tag_map import face_tags, tag_map
from democollect.vision.tags import TagDetector, estimate_tag_pose, tag_object_points

RESOLUTIONS = ((320, 240), (640, 480))
DISTANCE_M = (0.15, 0.45)  # camera to the looked-at block
ELEVATION_DEG = (35.0, 88.0)
MAX_VIEW_ANGLE_DEG = 70.0
FOV_DEG = 60.0
EDGE_PX = 2.0


def _scene(recipe: Recipe) -> tuple[BulletClient, dict[str, int]]:
    c = BulletClient()
    bodies = {}
    for o in recipe.objects:
        vis = tag_blocks.tagged_visual(c, face_tags(o), list(o.size), o.color)
        body = c.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=-1, baseVisualShapeIndex=vis)
        tag_blocks.add_tag_texture(c, body, face_tags(o), list(o.size), o.color)
        bodies[o.key] = body
    return c, bodies


def _in_view(tag_world: Pose, size: float, cam: Pose, k: np.ndarray, w: int, h: int) -> bool:
    pts = cam.inverse().compose(tag_world).transform_points(tag_object_points(size))
    if np.any(pts[:, 2] <= 0):
        return False
    uv = (k @ pts.T).T
    uv = uv[:, :2] / uv[:, 2:]
    inside = np.all((uv >= EDGE_PX) & (uv <= np.array([w - 1 - EDGE_PX, h - 1 - EDGE_PX])))
    normal = tag_world.transform_points(np.array([[0.0, 0.0, 1.0]]))[0] - tag_world.position
    to_cam = cam.position - tag_world.position
    angle = np.degrees(np.arccos(np.dot(normal, to_cam) / np.linalg.norm(to_cam)))
    return bool(inside and angle < MAX_VIEW_ANGLE_DEG)


def sample_views(recipe: Recipe, frames: int, seed: int) -> list[tuple[dict[str, Pose], np.ndarray, np.ndarray]]:
    """`frames` random (object poses, camera eye, look-at point) views of the recipe's blocks."""
    rng = np.random.default_rng(seed)
    views = []
    for i in range(frames):
        poses = {}
        for o in recipe.objects:
            p = np.asarray(o.pose.position, dtype=float) + rng.uniform(-1, 1, 3) * np.array([0.05, 0.04, 0.0])
            poses[o.key] = Pose(p, quat_from_euler(0.0, 0.0, rng.uniform(-np.pi, np.pi)))
        centre = poses[recipe.objects[i % len(recipe.objects)].key].position + rng.uniform(-0.01, 0.01, 3)
        d = rng.uniform(*DISTANCE_M)
        el, az = np.radians(rng.uniform(*ELEVATION_DEG)), rng.uniform(-np.pi, np.pi)
        eye = centre + d * np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        views.append((poses, eye, centre))
    return views


def _percentile(values: list[float], q: float) -> float | None:
    return float(np.percentile(values, q)) if values else None


def bench_tracker(recipe: Recipe, frames: int = 200, seed: int = 0) -> dict:
    """Detection rate, pose errors and detection+pose speed over `frames` rendered views."""
    tags = tag_map(recipe)
    by_key = {e.key: e for e in tags.values()}
    client, bodies = _scene(recipe)
    detector = TagDetector()
    out: dict = {"detector": detector.name, "frames": frames, "distance_m": list(DISTANCE_M),
                 "elevation_deg": list(ELEVATION_DEG)}
    try:
        per_res = {}
        for w, h in RESOLUTIONS:
            in_view = found = false_ids = 0
            pos_err, rot_err, seconds = [], [], 0.0
            for poses, eye, centre in sample_views(recipe, frames, seed):
                for key, pose in poses.items():
                    client.resetBasePositionAndOrientation(bodies[key], pose.position.tolist(), pose.orientation.tolist())
                spec = CameraSpec(name="bench", width=w, height=h, fov_deg=FOV_DEG, position=eye.tolist(),
                                  look_at=centre.tolist(), up=[0.0, 0.0, 1.0] if abs(eye[2] - centre[2]) < 0.99 * np.linalg.norm(eye - centre) else [1.0, 0.0, 0.0])
                k, cam = intrinsics(spec), camera_pose(spec)
                image = render(client, spec)
                visible = {e.tag_id for key, e in by_key.items()
                           if _in_view(poses[key].compose(e.tag_in_object), e.size, cam, k, w, h)}
                t0 = time.perf_counter()
                results = []
                for det in detector.detect(image):
                    entry = tags.get(det.tag_id)
                    tp = estimate_tag_pose(det, entry.size, k) if entry is not None else None
                    results.append((det.tag_id, entry, tp))
                seconds += time.perf_counter() - t0
                in_view += len(visible)
                for tag_id, entry, tp in results:
                    if entry is None:
                        false_ids += 1
                        continue
                    if tag_id not in visible or tp is None:
                        continue
                    found += 1
                    est = entry.object_pose(cam.compose(tp.pose))
                    truth = poses[entry.key]
                    pos_err.append(1000.0 * est.distance(truth))
                    rot_err.append(float(np.degrees(est.angle_to(truth))))
            per_res[f"{w}x{h}"] = {
                "tags_in_view": in_view,
                "detection_rate": found / in_view if in_view else None,
                "false_ids": false_ids,
                "pos_err_mm_median": _percentile(pos_err, 50),
                "pos_err_mm_p95": _percentile(pos_err, 95),
                "rot_err_deg_median": _percentile(rot_err, 50),
                "rot_err_deg_p95": _percentile(rot_err, 95),
                "fps": frames / seconds if seconds > 0 else None,
            }
    finally:
        client.disconnect()
    main = per_res["640x480"]
    out.update({k: main[k] for k in ("detection_rate", "pos_err_mm_median", "pos_err_mm_p95",
                                      "rot_err_deg_median", "rot_err_deg_p95")})
    out["fps_320x240"] = per_res["320x240"]["fps"]
    out["fps_640x480"] = per_res["640x480"]["fps"]
    out["accuracy_at"] = "640x480"
    out["by_resolution"] = per_res
    return out
