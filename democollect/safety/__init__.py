"""Safety between the operator's goals and the robot: walls, speed limits, jumps, deadman.

The teleop loop uses one object, `SafetyFilter`; the pieces it is built from are public
for tests, tools and other end-effectors. See docs/safety.md.
"""

from democollect.safety.deadman import Deadman
from democollect.safety.ee_polytope import PANDA_FINGER_VERTICES, PANDA_HAND_VERTICES, EEPolytope
from democollect.safety.filter import LAG_S, OUTCOMES, STATES, FilterState, Outcome, SafetyDecision, SafetyFilter
from democollect.safety.motion_limits import JumpRule, MotionLimits
from democollect.safety.path import Config
from democollect.safety.walls import PathResult, WallCheck, WallGuard
from democollect.safety.workspace import Workspace

__all__ = [
    "Config",
    "Deadman",
    "EEPolytope",
    "JumpRule",
    "LAG_S",
    "MotionLimits",
    "OUTCOMES",
    "FilterState",
    "Outcome",
    "PANDA_FINGER_VERTICES",
    "PANDA_HAND_VERTICES",
    "PathResult",
    "STATES",
    "SafetyDecision",
    "SafetyFilter",
    "WallCheck",
    "WallGuard",
    "Workspace",
]
