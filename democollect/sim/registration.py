"""Gymnasium ids of the sim tasks; registered when democollect.sim is imported.

`gymnasium.make(id)` gives the sim's own observation (`sim.envs.TeleopEnv`);
`gymnasium.make(id, features="lerobot")` the export's features at the dataset's fps
(`learning.env.LeRobotEnv`, docs/learning.md).
"""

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
            gymnasium.register(id=env_id, entry_point="democollect.learning.env:make_env", kwargs={"task": task})
