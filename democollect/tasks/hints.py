"""What a condition tells the scripted operator: where its object should end up."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PlaceSpot:
    """Where to put an object: its centre at `position`, its faces square to `orientation`'s yaw."""

    position: np.ndarray  # (3,) world frame
    orientation: np.ndarray  # (4,) quaternion [x, y, z, w] of the reference (a target, a base)
