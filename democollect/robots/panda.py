"""The Franka Panda's joints, shared by the sim and the FrankaPy backends' settings."""

from __future__ import annotations

from democollect.robots.settings import Joint

JOINT_NAMES = tuple(f"panda_joint{i}" for i in range(1, 8))
# Hand at (0.5, 0, 0.35) pointing down: inside the reference workspace box.
HOME_JOINTS = (0.0, -0.16, 0.0, -2.19, 0.0, 2.03, 0.785)
# The position limits of the real arm (Franka's datasheet; FrankaPy's JOINT_LIMITS_MIN / MAX).
_REAL = ((-2.8973, 2.8973), (-1.7628, 1.7628), (-2.8973, 2.8973), (-3.0718, -0.0698),
         (-2.8973, 2.8973), (-0.0175, 3.7525), (-2.8973, 2.8973))
# The limits of pybullet_data's franka_panda/panda.urdf (what the sim arm enforces).
_URDF = ((-2.9671, 2.9671), (-1.8326, 1.8326), (-2.9671, 2.9671), (-3.1416, 0.0),
         (-2.9671, 2.9671), (-0.0873, 3.8223), (-2.9671, 2.9671))

REAL_JOINTS = tuple(Joint(n, lo, hi) for n, (lo, hi) in zip(JOINT_NAMES, _REAL))
URDF_JOINTS = tuple(Joint(n, lo, hi) for n, (lo, hi) in zip(JOINT_NAMES, _URDF))
