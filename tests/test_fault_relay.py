"""The lossy relay on loopback, and the station driven through it: no stale goal applied, no jump, gaps marked."""

from __future__ import annotations

import socket
import time
from pathlib import Path

import numpy as np
import pytest

from democollect.episodes import channels as ch
from democollect.episodes.link_check import check_link_faults
from democollect.episodes.reader import read_episode
from democollect.link.endpoint import HeadsetEndpoint
from democollect.link.fault_relay import FaultModel, FaultRelay
from democollect.link.messages import HeadsetFrame, LinkState
from democollect.recipes import load_recipe
from democollect.session import open_station
from tests.loop_harness import Driver, engage, offset
from tests.recording_harness import recording


def _pair() -> tuple[socket.socket, socket.socket]:
    a, b = (socket.socket(socket.AF_INET, socket.SOCK_DGRAM) for _ in range(2))
    for s in (a, b):
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 20)  # a burst of 400 must not overflow it
        s.bind(("127.0.0.1", 0))
        s.settimeout(0.5)
    return a, b


def _settled(relay: FaultRelay, sent: int) -> bool:
    """The relay has read all `sent` datagrams headed for the station and holds none of them back."""
    up = relay.stats()["upstream"]
    held = up["received"] - up["blacked_out"] - up["dropped"] + up["duplicated"] - up["delivered"] - up["send_errors"]
    return up["received"] >= sent and held == 0


def _receive_all(sock: socket.socket, relay: FaultRelay, sent: int, quiet_s: float = 0.3) -> list[bytes]:
    """What the relay delivers to `sock` of `sent` datagrams: until it has read them all, holds none
    back, and `quiet_s` passed without one (a stalled relay thread is waited for, up to a hang guard)."""
    sock.settimeout(quiet_s)
    out: list[bytes] = []
    end = time.monotonic() + 60
    while True:
        try:
            out.append(sock.recv(65535))
        except socket.timeout:
            if _settled(relay, sent) or time.monotonic() > end:
                return out


def _v1(seq: int) -> bytes:
    from democollect.link.codec import encode_datagrams
    from democollect.geometry import Pose

    f = HeadsetFrame(goal_pose=Pose(), gripper_width=0.0, controller_pose=Pose())
    f.session_id, f.seq, f.sent_ns = 5, seq, 1
    return encode_datagrams(f)[0]


def test_a_clean_relay_forwards_both_ways_in_order() -> None:
    headset, station = _pair()
    with FaultRelay(station.getsockname()).start() as relay:
        for i in range(1, 51):
            headset.sendto(_v1(i), relay.address)
        got = _receive_all(station, relay, 50)
        assert got == [_v1(i) for i in range(1, 51)]
        station.sendto(b"reply", relay.station_side)  # the station answers whoever sent
        assert headset.recv(100) == b"reply"
        st = relay.stats()
    assert st["upstream"]["delivered"] == 50 and st["upstream"]["late"] == 0
    assert st["downstream"]["delivered"] == 1


def test_loss_duplicates_and_reordering_are_what_the_model_says() -> None:
    headset, station = _pair()
    model = FaultModel(loss=0.3, duplicate=0.2, reorder=0.2, reorder_delay_s=0.02)
    with FaultRelay(station.getsockname(), model, seed=3).start() as relay:
        for i in range(1, 401):
            headset.sendto(_v1(i), relay.address)
            time.sleep(0.001)
        got = _receive_all(station, relay, 400)
        up = relay.stats()["upstream"]
    assert up["received"] == 400
    assert 80 <= up["dropped"] <= 160  # ~30 %
    assert up["delivered"] == len(got) == 400 - up["dropped"] + up["duplicated"]
    seqs = [int.from_bytes(d[8:12], "little") for d in got]
    assert len(seqs) > len(set(seqs))  # duplicates arrived
    late = sum(1 for i, s in enumerate(seqs) if s < max(seqs[:i], default=0))
    assert late == up["late"] > 0  # some arrived after a newer one: the relay counts what it did


def test_a_blackout_drops_everything_both_ways_for_its_length() -> None:
    headset, station = _pair()
    now = [100.0]  # the relay's clock: a blackout's length is the relay's time, whenever its thread runs
    with FaultRelay(station.getsockname(), clock=lambda: now[0]).start() as relay:
        headset.sendto(b"first", relay.address)
        assert station.recv(100) == b"first"
        relay.black_out(0.3)
        headset.sendto(b"lost", relay.address)
        station.sendto(b"lost too", relay.station_side)
        end = time.monotonic() + 60
        while relay.stats()["upstream"]["received"] < 2 or relay.stats()["downstream"]["received"] < 1:
            assert time.monotonic() < end, relay.stats()
            time.sleep(0.01)
        now[0] += 0.4
        headset.sendto(b"back", relay.address)
        assert _receive_all(station, relay, 3) == [b"back"]
        st = relay.stats()
    assert st["upstream"]["blacked_out"] == 1 and st["downstream"]["blacked_out"] == 1


def test_the_fault_model_refuses_impossible_values() -> None:
    with pytest.raises(ValueError, match="loss"):
        FaultModel(loss=1.0)
    with pytest.raises(ValueError, match="outage_every_s"):
        FaultModel(outage_every_s=0.2, outage_s=0.5)


def test_a_station_through_a_bad_network_applies_no_stale_goal_holds_and_resumes_without_a_jump(tmp_path: Path) -> None:
    """Loss, reordering and duplicates both ways, then a blackout mid-motion: the recording shows what happened."""
    recipe = load_recipe("pick_place")
    path = tmp_path / "faults.mcap"
    model = FaultModel(loss=0.2, duplicate=0.1, reorder=0.1, delay_s=0.002, jitter_s=0.004, reorder_delay_s=0.03)
    with open_station(recipe, host="127.0.0.1", port=0) as station:
        relay = FaultRelay(("127.0.0.1", station.transport.address[1]), model, seed=1).start()
        try:
            client = HeadsetEndpoint(relay.address, host="127.0.0.1", port=0, pairing=station.transport.pairing)
            driver = Driver(station, client=client)
            try:
                with recording(station, path):
                    driver.run_until(lambda: driver.last is not None,  # hellos until one gets through the loss
                                     lambda t, last: (None,) if last is None else None, rate_hz=20)
                    hand = engage(driver, 0.6)
                    driver.run(1.0, lambda t, last: (offset(hand, dy=0.05 * t), 0.04))  # moving through the faults
                    relay.black_out(0.6)  # the headset is cut off mid-motion: the deadman holds
                    driver.run(0.6, lambda t, last: (offset(hand, dy=0.05 + 0.05 * t), 0.04))
                    assert station.link_state == LinkState.HOLD
                    held = station.rig.backend.arm.get_pose().position
                    driver.run_until(lambda: station.link_state == LinkState.LIVE,  # re-engage at the hand
                                     lambda t, last: (last.hand_pose, 0.04) if last is not None else None, min_s=1.2)
                    assert station.link_state == LinkState.LIVE
                    assert np.linalg.norm(station.rig.backend.arm.get_pose().position - held) < 0.02
            finally:
                driver.close()
        finally:
            relay.close()
        up = relay.stats()["upstream"]
        dropped = station.transport.stats
    check = check_link_faults(path, recipe.safety)
    assert check.complete, check.error
    assert up["late"] > 0 and dropped.stale + dropped.duplicate > 0  # reordered and doubled goals reached the station ...
    assert check.stale_goals_recorded == 0 and check.stale_goals_applied == 0  # ... and none of them was taken
    assert check.steps_over_limit == 0 and check.max_step_ratio <= 1.0
    assert check.holds >= 1 and check.resumes >= 1 and check.moved_while_held == 0
    resumed = [e for e in check.link_events if e.startswith("resumed")]
    assert any("silent" in e for e in resumed), check.link_events
    stats = read_episode(path, [ch.LINK_STATS]).topic(ch.LINK_STATS)
    assert stats and stats[-1][1]["duplicate"] + stats[-1][1]["stale"] > 0  # the drops are recorded too
