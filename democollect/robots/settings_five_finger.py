"""The five-finger hand's keys in `robot.settings` (Inspire RH56, see docs/hardware.md).

A backend that can drive the hand (`robot.hand: five_finger`) makes its settings model a
subclass of `FiveFingerOptions`; the keys are checked when the recipe loads.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field

from democollect.robots.five_finger import HandSettings
from democollect.robots.settings import BackendOptions

RegisterScale = Annotated[int, Field(ge=0, le=1000)]  # the RH56's register scale


class FiveFingerOptions(BackendOptions):
    """The `hand_*` keys; unset ones take HandSettings' defaults."""

    hand_port: str = HandSettings.port
    hand_baudrate: Annotated[int, Field(gt=0)] = HandSettings.baudrate
    hand_slave_id: Annotated[int, Field(ge=1, le=247)] = HandSettings.slave_id
    hand_timeout_s: Annotated[float, Field(gt=0)] = HandSettings.timeout_s
    hand_speed: RegisterScale | None = None  # written to SPEED_SET at start
    hand_force: RegisterScale | None = None  # written to FORCE_SET at start
    hand_thumb_rotation: Annotated[float, Field(ge=0, le=1)] = HandSettings.thumb_rotation
