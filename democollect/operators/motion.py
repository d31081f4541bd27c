"""Human-like motion pieces: minimum-jerk segments, smooth hand tremor, top-down grasp yaw."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from democollect.geometry import Pose, quat_from_axis_angle, quat_multiply, quat_to_matrix

# Hand pointing down: the EE z axis along world -z (a half turn about x), then a yaw about world z.
_DOWN = np.array([1.0, 0.0, 0.0, 0.0])
MIN_JERK_PEAK = 1.875  # peak speed of a minimum-jerk move = 1.875 * distance / duration


def min_jerk(s: float) -> float:
    """Minimum-jerk profile 0..1 over s in 0..1 (zero velocity and acceleration at both ends)."""
    s = min(max(s, 0.0), 1.0)
    return s * s * s * (10.0 + s * (-15.0 + 6.0 * s))


def top_down(yaw: float) -> np.ndarray:
    """Quaternion of a hand pointing straight down, turned by yaw about world z."""
    return quat_multiply(quat_from_axis_angle([0.0, 0.0, 1.0], yaw), _DOWN)


def yaw_of(q: np.ndarray) -> float:
    """Heading (rad) of the frame's x axis projected on the table plane."""
    m = quat_to_matrix(q)
    return math.atan2(m[1, 0], m[0, 0])


def wrap_quarter(a: float) -> float:
    """Angle wrapped to (-pi/4, pi/4]: a square block looks the same every quarter turn."""
    return a - (math.pi / 2) * math.floor(a / (math.pi / 2) + 0.5)


def grasp_yaw(block_yaw: float, current_yaw: float) -> float:
    """The hand yaw aligned with the block's faces (mod 90 deg) closest to the current yaw."""
    return current_yaw + wrap_quarter(block_yaw - current_yaw)


@dataclass
class Segment:
    """A minimum-jerk move from `start` to `end` beginning at time t0, lasting `duration` s."""

    start: Pose
    end: Pose
    t0: float
    duration: float

    def at(self, t: float) -> Pose:
        """The pose at time t (start before t0, end after t0 + duration)."""
        s = 1.0 if self.duration <= 0 else min_jerk((t - self.t0) / self.duration)
        return self.start.interpolate(self.end, s)

    def finished(self, t: float) -> bool:
        """True once the move's time is up."""
        return t >= self.t0 + self.duration


def move_duration(start: Pose, end: Pose, peak_speed: float, peak_ang_speed: float, min_duration: float) -> float:
    """Duration of a minimum-jerk move that peaks at the given linear / angular speeds."""
    return max(
        MIN_JERK_PEAK * start.distance(end) / peak_speed,
        MIN_JERK_PEAK * start.angle_to(end) / peak_ang_speed,
        min_duration,
    )


class SmoothNoise:
    """Hand tremor and drift: a sum of slow sinusoids per axis, a deterministic function of t.

    The RMS per axis is `sigma` (m); frequencies are drawn in `band` (Hz), so the noise is
    smooth (no jumps) and the same seed gives the same noise whatever the call rate.
    """

    def __init__(self, rng: np.random.Generator, sigma: float, band: tuple[float, float] = (0.2, 1.5), terms: int = 4) -> None:
        self.freq = rng.uniform(band[0], band[1], (3, terms)) * 2 * math.pi
        self.phase = rng.uniform(0.0, 2 * math.pi, (3, terms))
        weights = rng.uniform(0.5, 1.0, (3, terms))
        # a sinusoid of amplitude a has RMS a / sqrt(2); scale the sum to RMS sigma
        self.amp = sigma * weights * math.sqrt(2.0) / np.sqrt((weights**2).sum(axis=1, keepdims=True))

    def at(self, t: float) -> np.ndarray:
        """Offset (m), shape (3,)."""
        return (self.amp * np.sin(self.freq * t + self.phase)).sum(axis=1)
