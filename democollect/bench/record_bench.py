"""How many messages per second the MCAP recorder sustains (`democollect bench record`).

The producer pushes a realistic mix, what one control tick of a 4-object episode logs
(goal, safety decision, command, robot state, object states, /tf) plus a SceneUpdate
every 3rd tick, a camera frame every 9th, and link stats every 90th, as fast as the
writer keeps up: it only waits while the queue is more than half full, so nothing is
dropped and the figure is the writer's sustained rate, encoding and compression included.
"""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from democollect.episodes import channels as ch
from democollect.episodes import foxglove as fox
from democollect.episodes.recorder import Recorder
from democollect.link.stats import RECORDED_COUNTERS

CONTROL_HZ = 90.0
N_OBJECTS = 4
JPEG_BYTES = 20_000  # a 320x240 JPEG is about this size; random bytes compress no better


def _pose(rng: np.random.Generator) -> dict[str, list[float]]:
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    return {"position": rng.uniform(-0.5, 0.9, 3).tolist(), "orientation": q.tolist()}


def sample_tick(i: int, t_ns: int, rng: np.random.Generator | None = None) -> list[tuple[str, dict[str, Any]]]:
    """The (topic, message) pairs of control tick `i`, every field of the recording contract filled."""
    rng = rng or np.random.default_rng(i)
    ee = _pose(rng)
    goal = _pose(rng)
    keys = [f"block_{k + 1}" for k in range(N_OBJECTS)]
    objects = [
        {
            "key": k,
            "pose": _pose(rng),
            "velocity": rng.normal(0, 0.01, 3),  # numpy arrays are fine: the encoder handles them
            "angular_velocity": rng.normal(0, 0.1, 3),
            "visible": bool(rng.random() > 0.1),
        }
        for k in keys
    ]
    out: list[tuple[str, dict[str, Any]]] = [
        (
            ch.HEADSET_GOAL,
            {
                "session_id": 7,
                "seq": i,
                "headset_time_ns": t_ns - 3_000_000,
                "goal_pose": goal,
                "gripper_width": 0.04,
                "controller_pose": _pose(rng),
                "buttons": {"pause": False, "start_stop": False, "success": False, "failure": False, "discard": False},
                "finger_bends": None,
                "known_keys": keys,
                "unknown_keys": [],
            },
        ),
        (
            ch.SAFETY_DECISION,
            {
                "t_s": t_ns / 1e9,
                "seq": i,
                "outcome": "accepted",
                "reason": None,
                "state": "engaged",
                "goal_pose": goal,
                "goal_width": 0.04,
                "command_pose": goal,
                "command_width": 0.04,
                "target_pose": goal,
                "target_width": 0.04,
                "violating_vertices": [],
                "violated_walls": [],
                "vertex_indices": [],
            },
        ),
        (ch.ROBOT_COMMAND, {"goal_seq": i, "pose": goal, "gripper_width": 0.04, "outcome": "accepted"}),
        (
            ch.ROBOT_STATE,
            {
                "ee_pose": ee,
                "gripper_width": 0.039,
                "joint_positions": rng.uniform(-2, 2, 7),
                "joint_velocities": rng.normal(0, 0.2, 7),
            },
        ),
        (ch.OBJECT_STATES, {"objects": objects}),
        (ch.TF, fox.frame_transforms(t_ns, ee, objects)),
    ]
    if i % 3 == 0:
        cubes = [{"key": o["key"], "pose": o["pose"], "size": [0.04] * 3, "color": [0.8, 0.1, 0.1, 1.0]} for o in objects]
        out.append((ch.SCENE, fox.scene_update(t_ns, cubes, gripper_width=0.039)))
    if i % 9 == 0:
        out.append((ch.camera_image_topic("front"), fox.compressed_image(t_ns, fox.camera_frame("front"), rng.bytes(JPEG_BYTES))))
    if i % 90 == 0:
        stats = dict.fromkeys(RECORDED_COUNTERS, i)
        out.append((ch.LINK_STATS, stats))
    return out


def bench_recorder(
    seconds: float = 3.0,
    chunked: bool = True,
    compression: str = "zstd",
    directory: str | Path | None = None,
    queue_size: int = 20_000,
) -> dict[str, Any]:
    """Push the sample mix for `seconds`, close, and report the sustained rate.

    Returns messages_per_s (written / time from first log to closed file), ticks_per_s
    (control ticks of the mix per second), mb_per_s, messages, bytes, seconds, dropped,
    failed, chunked, compression. The file goes to a temporary directory unless `directory`.
    """
    pool = [sample_tick(i, 0) for i in range(90)]  # prebuilt: measure the writer, not the dict building
    with tempfile.TemporaryDirectory(dir=directory) as tmp:
        path = Path(tmp) / "bench.mcap"
        rec = Recorder(path, {"task": "bench"}, queue_size=queue_size, chunked=chunked, compression=compression)
        high_water = queue_size // 2
        t0_ns = time.time_ns()
        start = time.perf_counter()
        ticks = 0
        while time.perf_counter() - start < seconds:
            t_ns = t0_ns + int(ticks * 1e9 / CONTROL_HZ)
            for topic, msg in pool[ticks % len(pool)]:
                rec.log(topic, msg, t_ns)
            ticks += 1
            while rec.pending > high_water:
                time.sleep(0.0005)
        summary = rec.close({"stop_time_ns": str(time.time_ns())})
        elapsed = time.perf_counter() - start
        size = os.path.getsize(path)
    return {
        "messages_per_s": summary.written / elapsed,
        "ticks_per_s": ticks / elapsed,
        "mb_per_s": size / elapsed / 1e6,
        "messages": summary.written,
        "bytes": size,
        "seconds": elapsed,
        "dropped": summary.dropped,
        "failed": summary.failed,
        "chunked": chunked,
        "compression": compression,
    }

