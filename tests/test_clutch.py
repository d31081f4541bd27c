"""The clutch maps controller motion after an un-pause onto the held pose."""

import numpy as np

from democollect.clutch import Clutch
from democollect.geometry import Pose, quat_angle, quat_from_euler


def test_absolute_until_engaged_then_relative_to_the_anchor() -> None:
    clutch = Clutch()
    held = Pose([0.5, 0.0, 0.3], quat_from_euler(np.pi, 0, 0))
    far = Pose([0.7, 0.2, 0.5], quat_from_euler(np.pi, 0, 0.5))
    assert np.allclose(clutch.map(far, held).position, far.position)  # not engaged: absolute
    clutch.engage_on_next_goal()
    first = clutch.map(far, held)
    assert np.allclose(first.position, held.position) and quat_angle(first.orientation, held.orientation) < 1e-9
    # moving the controller 3 cm along world y moves the goal 3 cm along world y
    moved = clutch.map(Pose(far.position + [0, 0.03, 0], far.orientation), held)
    assert np.allclose(moved.position, held.position + [0, 0.03, 0])
    # turning the controller 0.2 rad about world z turns the goal 0.2 rad
    turned = clutch.map(Pose(far.position, quat_from_euler(0, 0, 0.2)) .compose(Pose([0, 0, 0], far.orientation)), held)
    assert abs(quat_angle(turned.orientation, held.orientation) - 0.2) < 1e-6
    clutch.release()
    assert np.allclose(clutch.map(far, held).position, far.position)
