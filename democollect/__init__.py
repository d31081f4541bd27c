"""democollect: record robot demonstrations collected by VR teleoperation."""

__version__ = "0.1.0"
