"""Errors raised by the hardware backends."""

from __future__ import annotations

from democollect.errors import DemocollectError


class BackendUnavailable(DemocollectError, RuntimeError):
    """A backend's vendor library (FrankaPy, ROS, pyserial ...) is not installed here.

    Raised when the backend is built, never later; the message says what is missing and
    where the set-up is described (docs/hardware.md).
    """


class HardwareError(DemocollectError, RuntimeError):
    """A device answered wrongly or not at all (bad checksum, exception reply, timeout)."""
