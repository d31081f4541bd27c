"""The `pi_udp` hand's recipe section (the reference rig's Raspberry Pi hand) and its registration."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from democollect.robots.base import Hand
from democollect.robots.pi_hand import PI_CLOSED_ANGLES, PI_OPEN_ANGLES
from democollect.robots.registry import register_hand
from democollect.robots.settings import HandSpec, NonNegative

Port = Annotated[int, Field(ge=0, le=65535)]
FiveAngles = Annotated[list[float], Field(min_length=5, max_length=5)]


class PiHandSettings(HandSpec):
    """`hand:` for a five-finger hand on a Raspberry Pi over UDP (docs/hardware.md)."""

    kind: Literal["pi_udp"]
    address: Annotated[str, Field(min_length=1)]  # the Pi's IP address
    angles_port: Port = 8010  # the Pi listens for the angles here
    counter_host: str = "0.0.0.0"  # this station listens for the Pi's counter on ...
    counter_port: Port = 8011  # ... this port
    open_angles: FiveAngles = list(PI_OPEN_ANGLES)  # rad: the Pi script's OPEN_ANGLES
    closed_angles: FiveAngles = list(PI_CLOSED_ANGLES)  # rad: its CLOSED_ANGLES
    deadband_rad: NonNegative = 0.0  # a goal within this of the last one sent is not sent again

    @model_validator(mode="after")
    def _distinct(self) -> "PiHandSettings":
        if any(abs(o - c) < 1e-6 for o, c in zip(self.open_angles, self.closed_angles)):
            raise ValueError("each finger's open and closed angles must differ")
        return self


def make_pi_hand(settings: PiHandSettings, **_context: Any) -> Hand:
    """The Pi hand client for these settings (binds the counter port now)."""
    from democollect.robots.pi_hand import PiHand

    return PiHand(settings.address, settings.angles_port, settings.counter_host, settings.counter_port,
                  tuple(settings.open_angles), tuple(settings.closed_angles), settings.deadband_rad)


register_hand("pi_udp", PiHandSettings, make_pi_hand)
