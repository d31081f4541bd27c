"""What the page needs of the recipe beside the link: the workspace walls as a convex
polytope's corners, the gripper's range, the headset rate. Served as /scene.json, in the
wire's Unity frame (docs/protocol.md, section 3), as the link's poses are."""

from __future__ import annotations

import itertools
import json

import numpy as np

from democollect.link.codec import to_wire_frame
from democollect.recipes import Recipe
from democollect.safety.workspace import Workspace

_CAP = 2.0  # m: walls drawn within this box around the robot base (half-spaces may leave it open)


def workspace_corners(workspace: Workspace) -> np.ndarray:
    """The corners of the walls' polytope (capped at +-_CAP m), world frame, (n, 3)."""
    cap = Workspace.box(np.full(3, -_CAP), np.full(3, _CAP))
    normals = np.vstack((workspace.normals, cap.normals))
    offsets = np.concatenate((workspace.offsets, cap.offsets))
    corners = []
    for i, j, k in itertools.combinations(range(len(offsets)), 3):
        a = normals[[i, j, k]]
        if abs(np.linalg.det(a)) < 1e-9:
            continue
        p = np.linalg.solve(a, offsets[[i, j, k]])
        if np.all(normals @ p <= offsets + 1e-7):
            corners.append(p)
    if not corners:
        return np.zeros((0, 3))
    return np.unique(np.round(np.array(corners), 6), axis=0)


def scene_info(recipe: Recipe) -> dict:
    """The page's /scene.json: task, gripper range, headset rate and the walls' corners (Unity frame)."""
    corners = workspace_corners(Workspace.from_spec(recipe.workspace))
    # the link's one frame change (codec.py), on the corners as poses with no rotation
    rows = np.hstack((corners, np.tile([0.0, 0.0, 0.0, 1.0], (len(corners), 1))))
    unity = to_wire_frame(rows)[:, :3] if len(corners) else corners
    return {
        "task": recipe.name,
        "instruction": recipe.task,
        "gripper_max_width": recipe.robot.gripper_max_width,
        "headset_hz": recipe.rates.headset_hz,
        "table_height": recipe.table_height,
        "walls": [[round(float(v), 6) for v in c] for c in unity],
    }


def scene_json(recipe: Recipe) -> bytes:
    """`scene_info` as the bytes served."""
    return json.dumps(scene_info(recipe)).encode()
