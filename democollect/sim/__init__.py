"""The pybullet workcell (Panda, table, blocks, cameras) and the gymnasium environments.

Importing this package registers `democollect/StackBlocks-v0` and
`democollect/PickPlace-v0` with gymnasium.
"""

from democollect.sim.registration import register_envs

register_envs()
