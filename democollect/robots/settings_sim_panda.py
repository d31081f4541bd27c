"""The sim_panda backend's recipe settings and its registration (no pybullet here)."""

from __future__ import annotations

from typing import Annotated, Any, ClassVar, Literal

from pydantic import Field

from democollect.robots.base import RobotBackend
from democollect.robots.panda import HOME_JOINTS, URDF_JOINTS
from democollect.robots.registry import register_backend
from democollect.robots.settings import BackendOptions, Joint, Positive, RobotSettings


class SimPandaOptions(BackendOptions):
    """`robot.settings` of the sim Panda; unset (None) keys take the sim's own defaults."""

    ik_hz: Positive | None = None  # IK updates per second; None: the control rate (at most physics_hz)
    finger_force: Positive = 20.0  # N per finger
    finger_speed: Positive = 0.05  # m/s per finger
    solver_iterations: Annotated[int, Field(ge=1)] | None = None  # pybullet's; None: the workcell's (20)


class SimPandaSettings(RobotSettings):
    """`robot:` for the pybullet Panda (pybullet_data's URDF, its joint limits)."""

    JOINTS: ClassVar[tuple[Joint, ...]] = URDF_JOINTS

    backend: Literal["sim_panda"]
    robot_type: str = "panda"
    home_joints: list[float] = list(HOME_JOINTS)
    hand: Literal["parallel"] = "parallel"
    settings: SimPandaOptions = SimPandaOptions()


def make_sim_panda(settings: RobotSettings, *, client: Any, physics_hz: float = 240.0,
                   ik_hz: float | None = None) -> RobotBackend:
    """The sim Panda in the pybullet world of `client` (the workcell's)."""
    from democollect.robots.sim_panda import SimPandaBackend  # imports settings_sim_panda: not at the top

    return SimPandaBackend(client, settings, physics_hz, ik_hz)


register_backend("sim_panda", SimPandaSettings, make_sim_panda, simulated=True)
