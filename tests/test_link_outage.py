"""A station whose socket fails, or whose headset goes away for minutes: held, recorded, and picked up again."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from democollect.episodes import channels as ch
from democollect.episodes.link_check import check_link_faults
from democollect.episodes.reader import read_episode
from democollect.link.endpoint import new_session_id
from democollect.link.messages import LinkState
from democollect.link.reopening_wire import ReopeningUdpWire
from tests.loop_harness import engage, offset, sim_station_and_driver, station_and_driver
from tests.recording_harness import recording


def _break_socket(fd: int) -> None:
    """Put a pipe where the socket's descriptor was: every socket call on it now fails (ENOTSOCK),
    and the port is free again, as after an interface that went away and came back."""
    r, w = os.pipe()
    os.dup2(r, fd)
    os.close(r)
    os.close(w)


def test_a_socket_error_holds_the_robot_is_recorded_and_the_headset_is_heard_again(tmp_path: Path) -> None:
    path = tmp_path / "socket.mcap"
    notices: list[str] = []
    with station_and_driver() as (station, driver):
        link = station.transport
        link.on_notice = notices.append
        wire = link.wire  # the station link's own wire, as open_station binds it
        assert isinstance(wire, ReopeningUdpWire)
        wire.retry_s = 3.0  # well after the hold is seen, however slowly the loop sees it
        with recording(station, path):
            hand = engage(driver)
            driver.run(0.3, lambda t, last: (offset(hand, dz=0.02 * t), 0.04))
            _break_socket(wire.fileno())
            driver.run_until(lambda: station.safety.state == "link_lost",  # sent, never heard: the deadman holds
                             lambda t, last: (offset(hand, dz=0.006 + 0.02 * t), 0.04), min_s=0.5)
            assert not wire.up and wire.errors == 1
            assert station.link_state == LinkState.HOLD and station.safety.state == "link_lost"
            held = station.rig.backend.arm.get_pose().position
            # the same headset keeps sending; once the socket is reopened it is heard again
            driver.run_until(lambda: wire.up and station.link_state == LinkState.LIVE and station.safety.state == "engaged",
                             lambda t, last: (last.hand_pose, 0.04) if last is not None else None, min_s=2.0)
            assert wire.up and wire.reopens == 1
            assert station.link_state == LinkState.LIVE and station.safety.state == "engaged"
            assert np.linalg.norm(station.rig.backend.arm.get_pose().position - held) < 0.01
            goal = offset(driver.hand(), dy=0.03)
            driver.run_until(lambda: np.linalg.norm(driver.hand().position - goal.position) < 0.006,
                             lambda t, last: (goal, 0.04), min_s=1.0)
            assert np.linalg.norm(driver.hand().position - goal.position) < 0.006  # it drives again
        assert link.stats.socket_errors == 1
    ep = read_episode(path, [ch.LINK_EVENT, ch.LINK_STATS])
    events = [m["event"] for _, m in ep.topic(ch.LINK_EVENT)]
    after = events[events.index("socket_error"):]  # (a loaded machine may have held the link before, too)
    reopened = after.index("socket_reopened")
    assert "lost" in after[:reopened] and "resumed" in after[reopened:]
    assert ep.topic(ch.LINK_STATS)[-1][1]["socket_errors"] == 1
    assert any("socket error" in n for n in notices) and any("socket reopened" in n for n in notices)
    check = check_link_faults(path, station.recipe.safety)
    assert check.complete and check.moved_while_held == 0 and check.steps_over_limit == 0


def test_a_port_taken_while_down_is_retried_until_free() -> None:
    import socket

    wire = ReopeningUdpWire("127.0.0.1", 0, retry_s=0.0)
    port = wire.address[1]
    _break_socket(wire.fileno())
    assert wire.recv() is None and not wire.up
    squatter = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    squatter.bind(("127.0.0.1", port))
    assert wire.recv() is None and not wire.up  # the port is someone else's: still down, no exception
    squatter.close()
    assert wire.recv() is None and wire.up and wire.address == ("127.0.0.1", port)
    events = [e for e, _ in wire.take_events()]
    assert events == ["socket_error", "socket_reopened"]
    wire.close()


def test_a_headset_gone_for_minutes_leaves_the_robot_held_the_recording_going_and_is_picked_up_again(tmp_path: Path) -> None:
    """On the sim clock: two minutes of silence, then a restarted headset app (a new session)."""
    path = tmp_path / "away.mcap"
    with sim_station_and_driver() as (station, driver):
        with recording(station, path):
            hand = engage(driver)
            driver.run(0.5, lambda t, last: (offset(hand, dx=0.04 * t), 0.04))
            gone_at = station.clock.now()
            driver.run(120.0)  # nothing from the headset
            assert station.link_state == LinkState.HOLD
            held = station.rig.backend.arm.get_pose().position
            # the headset app restarts: a new session on the same link
            driver.client.session_id = new_session_id()
            driver.run(1.0, lambda t, last: (last.hand_pose, 0.04) if last is not None else None)
            assert station.link_state == LinkState.LIVE and station.safety.state == "engaged"
            goal = offset(driver.hand(), dz=0.03)
            driver.run(1.0, lambda t, last: (goal, 0.04))
            assert np.linalg.norm(driver.hand().position - goal.position) < 0.006
    ep = read_episode(path, [ch.LINK_EVENT, ch.LINK_STATS, ch.ROBOT_STATE])
    t0 = ep.topic(ch.ROBOT_STATE)[0][0]
    gap = [(t, m) for t, m in ep.topic(ch.ROBOT_STATE) if gone_at + 1.0 < (t - t0) / 1e9 < gone_at + 119.0]
    positions = np.array([m["ee_pose"]["position"] for _, m in gap])
    assert len(gap) > 110 * 80  # robot state kept at the control rate ...
    assert np.abs(positions - held).max() < 0.002  # ... and the robot held where it stopped
    stats_times = [(t - t0) / 1e9 for t, _ in ep.topic(ch.LINK_STATS)]
    assert sum(1 for t in stats_times if gone_at < t < gone_at + 120) >= 115  # the link's counters, about 1 Hz
    events = [(m["event"], m["detail"]) for _, m in ep.topic(ch.LINK_EVENT)]
    names = [e for e, _ in events]
    assert names.index("lost") < names.index("session_changed")
    check = check_link_faults(path, station.recipe.safety)
    assert check.complete and check.moved_while_held == 0 and check.steps_over_limit == 0
