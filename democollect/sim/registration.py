"""Gymnasium ids of the sim tasks; registered when democollect.sim is imported."""

from __future__ import annotations

import gymnasium

ENVS = {
    "democollect/StackBlocks-v0": "stack_blocks",
    "democollect/PickPlace-v0": "pick_place",
}


def register_envs() -> None:
    """Register every democollect env id once (a second call changes nothing)."""
    for env_id, task in ENVS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="democollect.sim.envs:TeleopEnv", kwargs={"task": task})
