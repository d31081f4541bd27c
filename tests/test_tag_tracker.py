"""The tag tracker on synthetic detections: enter, leave, occlusion, velocity, fusion."""

from __future__ import annotations

import numpy as np
import pytest

from democollect.geometry import Pose, quat_from_euler
from democollect.vision.base import ObjectState
from democollect.vision.detections import ObjectDetection
from democollect.vision.tracker import TagTracker, quat_log, velocities


def det(key: str, t: float, pos, yaw: float = 0.0, camera: str = "front", err: float = 0.2, dist: float = 0.4):
    return ObjectDetection(camera, t, 0, key, Pose(pos, quat_from_euler(0.0, 0.0, yaw)), np.zeros((4, 2)), err, dist)


def feed(tracker: TagTracker, dets, now: float):
    tracker.observe(dets)
    return {s.key: s for s in tracker.update(now)}


def test_enters_after_n_consistent_detections_only():
    tr = TagTracker(["a"], enter_after=3)
    assert feed(tr, [det("a", 0.00, [0.5, 0, 0.02])], 0.00) == {}
    assert feed(tr, [det("a", 0.03, [0.501, 0, 0.02])], 0.03) == {}
    out = feed(tr, [det("a", 0.06, [0.502, 0, 0.02])], 0.06)
    assert list(out) == ["a"]
    assert np.allclose(out["a"].pose.position, [0.502, 0, 0.02])
    assert tr.counts.enters == 1


def test_an_inconsistent_detection_restarts_the_count():
    tr = TagTracker(["a"], enter_after=3, consistency_m=0.03)
    feed(tr, [det("a", 0.00, [0.5, 0, 0.02])], 0.0)
    feed(tr, [det("a", 0.03, [0.5, 0, 0.02])], 0.03)
    assert feed(tr, [det("a", 0.06, [0.6, 0, 0.02])], 0.06) == {}  # a jump of 10 cm: a misread
    assert feed(tr, [det("a", 0.09, [0.6, 0, 0.02])], 0.09) == {}
    assert list(feed(tr, [det("a", 0.12, [0.6, 0, 0.02])], 0.12)) == ["a"]
    assert tr.counts.rejected_enters == 1


def test_unknown_keys_are_ignored():
    tr = TagTracker(["a"], enter_after=1)
    assert feed(tr, [det("zzz", 0.0, [0, 0, 0])], 0.0) == {}


def test_short_occlusion_keeps_the_key_and_holds_the_pose():
    tr = TagTracker(["a"], enter_after=2, leave_after_s=0.5)
    for i in range(5):
        feed(tr, [det("a", 0.03 * i, [0.5 + 0.003 * i, 0, 0.02])], 0.03 * i)
    last = 0.12
    for now in np.arange(last + 0.03, last + 0.49, 0.03):  # hidden (by the gripper) for 0.37 s
        out = feed(tr, [], float(now))
        assert list(out) == ["a"]
        assert np.allclose(out["a"].pose.position, [0.512, 0, 0.02])
    assert np.allclose(out["a"].velocity, 0.0)  # held at rest, not extrapolated
    out = feed(tr, [det("a", 0.6, [0.52, 0, 0.02])], 0.6)  # back in view: same key, no re-enter
    assert list(out) == ["a"] and tr.counts.enters == 1 and tr.counts.leaves == 0


def test_leaves_after_time_unseen_and_must_enter_again():
    tr = TagTracker(["a"], enter_after=2, leave_after_s=0.5)
    feed(tr, [det("a", 0.0, [0.5, 0, 0.02])], 0.0)
    assert "a" in feed(tr, [det("a", 0.03, [0.5, 0, 0.02])], 0.03)
    assert "a" in feed(tr, [], 0.5)
    assert feed(tr, [], 0.55) == {}
    assert tr.counts.leaves == 1
    assert feed(tr, [det("a", 0.6, [0.5, 0, 0.02])], 0.6) == {}  # a new candidate: one sighting is not enough
    assert "a" in feed(tr, [det("a", 0.63, [0.5, 0, 0.02])], 0.63)
    assert tr.counts.enters == 2


def test_results_that_arrive_late_still_enter_and_stay():
    # each detection arrives 2 s after its frame (a loaded machine): twice the leave time
    tr = TagTracker(["a"], enter_after=3, leave_after_s=1.0)
    for i in range(3):
        out = feed(tr, [det("a", 0.1 * i, [0.5, 0, 0.02])], 2.0 + 0.1 * i)
    assert list(out) == ["a"] and tr.counts.enters == 1
    for now in (2.3, 2.9):  # nothing new yet: still within leave_after_s of what the cameras saw
        assert "a" in feed(tr, [], now)
    assert feed(tr, [], 3.3) == {}  # the cameras stopped: it leaves, lag included
    assert tr.counts.leaves == 1


def test_velocity_of_a_sliding_block():
    tr = TagTracker(["a"], enter_after=2, window_s=0.3)
    v = np.array([0.2, -0.1, 0.05])
    rng = np.random.default_rng(1)
    for i in range(12):
        t = i / 30.0
        out = feed(tr, [det("a", t, np.array([0.5, 0, 0.02]) + v * t + rng.normal(0, 0.0003, 3))], t)
    assert np.allclose(out["a"].velocity, v, atol=0.01)
    assert np.allclose(out["a"].angular_velocity, 0.0, atol=0.02)


def test_angular_velocity_of_a_spinning_block():
    tr = TagTracker(["a"], enter_after=2, window_s=0.3)
    for i in range(12):
        t = i / 30.0
        out = feed(tr, [det("a", t, [0.5, 0, 0.02], yaw=0.1 + 1.5 * t)], t)
    assert np.allclose(out["a"].angular_velocity, [0.0, 0.0, 1.5], atol=1e-3)


def test_angular_velocity_about_a_tilted_axis():
    axis = np.array([1.0, 1.0, 0.0]) / np.sqrt(2)
    from democollect.geometry import quat_from_axis_angle

    samples = [(t, Pose([0, 0, 0], quat_from_axis_angle(axis, 0.8 * t))) for t in np.linspace(0, 0.3, 10)]
    _, w = velocities(samples)
    assert np.allclose(w, 0.8 * axis, atol=1e-6)


def test_two_cameras_fuse_and_an_outlier_is_dropped():
    tr = TagTracker(["a"], enter_after=1, consistency_m=0.03)
    dets = [
        det("a", 0.0, [0.500, 0.0, 0.02], camera="front", dist=0.3),
        det("a", 0.005, [0.504, 0.0, 0.02], camera="wrist", dist=0.3),
        det("a", 0.01, [0.502, 0.0, 0.02], camera="side", dist=0.3),
        det("a", 0.01, [0.700, 0.0, 0.02], camera="bad", dist=0.3),  # a wrong pose (IPPE flip, misread)
    ]
    out = feed(tr, dets, 0.01)
    assert np.allclose(out["a"].pose.position, [0.502, 0.0, 0.02], atol=1e-6)


def test_fusion_weights_the_nearer_camera():
    tr = TagTracker(["a"], enter_after=1)
    out = feed(tr, [det("a", 0.0, [0.50, 0, 0.02], dist=0.2), det("a", 0.0, [0.51, 0, 0.02], dist=1.0)], 0.0)
    assert 0.50 < out["a"].pose.position[0] < 0.502


def test_stale_detections_are_dropped_and_counted():
    tr = TagTracker(["a"], enter_after=1)
    feed(tr, [det("a", 1.0, [0.5, 0, 0.02])], 1.0)
    out = feed(tr, [det("a", 0.5, [0.6, 0, 0.02])], 1.0)
    assert np.allclose(out["a"].pose.position, [0.5, 0, 0.02]) and tr.counts.stale == 1


def test_source_and_extra_states():
    class Source:
        def __init__(self):
            self.batches = [[det("a", 0.0, [0.5, 0, 0.02])], []]

        def poll(self):
            return self.batches.pop(0) if self.batches else []

    target = ObjectState("target_1", Pose([0.7, 0, 0.02]))
    tr = TagTracker(["a"], source=Source(), enter_after=1, extra=lambda: [target])
    keys = [s.key for s in tr.update(0.0)]
    assert keys == ["a", "target_1"]


def test_quat_log_takes_the_short_way():
    q = quat_from_euler(0.0, 0.0, 0.5)
    assert np.allclose(quat_log(q), [0, 0, 0.5]) and np.allclose(quat_log(-q), [0, 0, 0.5])


def test_bad_settings_are_refused():
    with pytest.raises(ValueError):
        TagTracker(["a"], enter_after=0)


def test_a_head_on_detection_takes_the_pose_nearer_the_track():
    """Of a head-on tag's two poses (IPPE's), the one nearer the track's orientation is used, whichever fits
    the corners better; a detection without an alternative is used as it is."""
    from dataclasses import replace

    tr = TagTracker(["a"], enter_after=1)
    feed(tr, [det("a", 0.0, [0.5, 0, 0.02], yaw=0.1)], 0.0)
    right = Pose([0.5, 0, 0.02], quat_from_euler(0.0, 0.0, 0.12))
    tilted = Pose([0.51, 0, 0.02], quat_from_euler(0.5, 0.0, 0.12))  # the wrong tilt fits a little better
    out = feed(tr, [replace(det("a", 0.1, [0, 0, 0]), pose=tilted, alternative=right)], 0.1)
    assert out["a"].pose.distance(right) < 1e-9 and tr.counts.flipped == 1
    out = feed(tr, [replace(det("a", 0.2, [0, 0, 0]), pose=right, alternative=tilted)], 0.2)
    assert out["a"].pose.distance(right) < 1e-9 and tr.counts.flipped == 1  # already the nearer one
