"""The teleop loop over real UDP on loopback: address learning, scene sync, liveness, pause."""

import socket

import numpy as np

from democollect.link.messages import EpisodeState, GoalStatus, LinkState
from tests.loop_harness import engage, offset, station_and_driver


def test_learns_headset_address_and_creates_the_scene() -> None:
    with station_and_driver() as (station, driver):
        assert station.transport.peer is None
        engage(driver, 0.2)
        assert station.transport.peer == driver.client.address
        recipe = station.recipe
        expected = {o.key for o in recipe.objects} | {t.key for t in recipe.targets}
        driver.run_until(lambda: set(driver.scene.known_keys) >= expected, lambda t, last: (last.hand_pose, 0.04))
        assert set(driver.scene.known_keys) == expected
        block = driver.scene.objects["block"]
        assert np.allclose(block.descriptor.size, recipe.object("block").size)  # f32 on the wire
        assert block.pose is not None and abs(block.pose.position[2] - 0.02) < 0.005


def test_goal_moves_the_arm_and_is_acknowledged() -> None:
    with station_and_driver() as (station, driver):
        hand = engage(driver)
        goal = offset(hand, dz=0.05, dx=0.03)
        driver.run_until(lambda: np.linalg.norm(driver.hand().position - goal.position) < 0.005
                         and abs(driver.last.gripper_width - 0.02) < 0.002, lambda t, last: (goal, 0.02), min_s=2.0)
        assert np.linalg.norm(driver.hand().position - goal.position) < 0.005
        assert abs(driver.last.gripper_width - 0.02) < 0.002
        assert driver.last.goal.status == GoalStatus.ACCEPTED
        assert driver.last.goal.seq == driver.sent_seqs[-1]


def test_link_loss_holds_and_resumes_only_near_the_held_pose() -> None:
    with station_and_driver() as (station, driver):
        hand = engage(driver)
        # moving steadily upward, then the headset falls silent mid-motion
        driver.run(0.5, lambda t, last: (offset(hand, dz=0.1 * t), 0.04))
        driver.run_until(lambda: station.safety.state == "link_lost", min_s=0.45)  # the deadman, however late the loop
        assert station.link_state == LinkState.HOLD
        held = station.rig.backend.arm.get_pose()
        driver.run(0.3)
        assert np.linalg.norm(station.rig.backend.arm.get_pose().position - held.position) < 0.003
        # a stale far-away goal (where the hand was going) is not followed
        far = offset(held, dz=0.12)
        driver.run_until(lambda: driver.last.goal.seq == driver.sent_seqs[-1], lambda t, last: (far, 0.04), min_s=0.6)
        assert np.linalg.norm(station.rig.backend.arm.get_pose().position - held.position) < 0.003
        assert driver.last.goal.status == GoalStatus.BLOCKED
        # fresh goals that start near the held pose are followed again
        target = held.position + [0, 0.04, 0]
        driver.run_until(lambda: np.linalg.norm(station.rig.backend.arm.get_pose().position - target) < 0.006
                         and station.link_state == LinkState.LIVE,
                         lambda t, last: (offset(held, dy=min(0.04, 0.05 * t)), 0.04), min_s=1.5)
        now = station.rig.backend.arm.get_pose().position
        assert np.linalg.norm(now - (held.position + [0, 0.04, 0])) < 0.006
        assert station.link_state == LinkState.LIVE


def test_pause_freezes_the_goal_scene_keeps_coming_and_unpause_clutches() -> None:
    with station_and_driver() as (station, driver):
        hand = engage(driver)
        driver.press("pause")
        driver.run_until(lambda: station.paused and station.safety.state == "paused", lambda t, last: (hand, 0.04), min_s=0.1)
        assert station.paused and station.safety.state == "paused"
        # the operator's hand wanders while paused: nothing moves
        driver.run(0.6, lambda t, last: (offset(hand, dx=0.2 * t), 0.04))
        assert np.linalg.norm(station.rig.backend.arm.get_pose().position - hand.position) < 0.003
        # a paused, silent headset still sees the scene, on the station's fixed tick: updates keep coming
        # (however many a second a loaded machine manages), never faster than the tick
        before, sent_before = driver.updates, station.stats.updates_sent
        driver.run_until(lambda: driver.updates - before >= 10, min_s=0.5)
        assert driver.last.episode.paused
        tick_ns = 1e9 / station.recipe.rates.scene_tick_hz
        sent = list(station.stats.update_times_ns)[sent_before - station.stats.updates_sent:]
        gaps = np.diff(sent[2:])  # (the first may still answer a frame in flight)
        assert len(gaps) >= 5 and gaps.min() >= tick_ns - 1e3, gaps
        # un-pause with the controller 12 cm away: the clutch anchors there, no jump ...
        controller = offset(hand, dx=0.12)
        driver.press("pause")
        driver.run_until(lambda: not station.paused, lambda t, last: (controller, 0.04), min_s=0.4)
        assert not station.paused
        assert np.linalg.norm(station.rig.backend.arm.get_pose().position - hand.position) < 0.003
        # ... and moving the controller 3 cm moves the hand 3 cm
        target = hand.position + [0, 0, 0.03]
        driver.run_until(lambda: np.linalg.norm(station.rig.backend.arm.get_pose().position - target) < 0.006,
                         lambda t, last: (offset(controller, dz=min(0.03, 0.06 * t)), 0.04), min_s=1.5)
        assert np.linalg.norm(station.rig.backend.arm.get_pose().position - target) < 0.006


def test_update_for_an_unknown_key_is_answered_with_a_create() -> None:
    with station_and_driver() as (station, driver):
        engage(driver, 0.2)
        driver.scene.objects.pop("block")  # the headset lost the object
        driver.run_until(lambda: "block" in driver.scene.known_keys, lambda t, last: (last.hand_pose, 0.04), min_s=0.2)
        assert "block" in driver.scene.known_keys


def test_malformed_datagrams_are_counted_and_the_loop_carries_on() -> None:
    with station_and_driver() as (station, driver):
        hand = engage(driver, 0.2)
        raw = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        for junk in (b"", b"\x00" * 3, b"DCL1" + b"\xff" * 40, bytes(range(256)) * 4):
            raw.sendto(junk, ("127.0.0.1", station.transport.address[1]))
        raw.close()
        goal = offset(hand, dz=0.03)
        driver.run_until(lambda: station.transport.stats.malformed >= 4
                         and np.linalg.norm(driver.hand().position - goal.position) < 0.005,
                         lambda t, last: (goal, 0.04), min_s=1.2)
        assert station.transport.stats.malformed >= 4
        assert np.linalg.norm(driver.hand().position - goal.position) < 0.005


def test_no_goal_frames_are_answered_but_never_applied() -> None:
    with station_and_driver() as (station, driver):
        for _ in range(5):
            driver.send(None)
            driver.run(0.02)
        driver.run_until(lambda: driver.last is not None)
        assert driver.last is not None and driver.last.episode.state == EpisodeState.IDLE
        assert station.stats.goals_received == 0 and station.stats.goals_applied == 0
