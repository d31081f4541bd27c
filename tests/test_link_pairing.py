"""Pairing for link v1: the tag, who may drive, and what a headset is told about dropped frames.

The last test is the attack from the network: another process on loopback sends well-formed
v1 goals without the key, with a wrong key, and replays of captured authentic datagrams to
a station with the real pybullet sim, and the robot does not move.
"""

from __future__ import annotations

import multiprocessing as mp
import time

import numpy as np
import pytest

from democollect.geometry import Pose
from democollect.link.codec import encode_datagrams
from democollect.link.datagrams import UdpWire, memory_pipe
from democollect.link.endpoint import HeadsetEndpoint, StationEndpoint
from democollect.link.messages import BlockReason, GoalStatus, HeadsetFrame, StationUpdate
from democollect.link.pairing import TAG_SIZE, Pairing, PairingError, new_code, normalize_code, strip_tag
from democollect.link.receiver import Receiver
from democollect.link.stats import LinkStats
from democollect.link.station_link import StationLink
from tests.loop_harness import Driver, engage, offset, station_and_driver

LOCAL = "127.0.0.1"


def _frame(x: float = 0.5, seq: int = 1, session: int = 7, release: bool = False) -> HeadsetFrame:
    f = HeadsetFrame(goal_pose=Pose([x, 0.0, 0.3]), gripper_width=0.04, release=release)
    f.session_id, f.seq, f.sent_ns = session, seq, 1
    return f


def _datagram(pairing: Pairing | None, **kw) -> bytes:  # noqa: ANN003
    (d,) = encode_datagrams(_frame(**kw))
    return d if pairing is None else pairing.seal(d)


# ------------------------------------------------------------------ the code and the tag


def test_codes_are_eight_crockford_characters_and_read_forgivingly() -> None:
    code = new_code()
    assert len(code) == 9 and code[4] == "-" and normalize_code(code) == code.replace("-", "")
    assert normalize_code(" k7qm-4xpa ") == "K7QM4XPA"
    assert normalize_code("K7QM-4XPO") == "K7QM4XP0" and normalize_code("iL00-0000") == "11000000"
    for bad in ("", "K7QM-4XP", "K7QM-4XPAB", "K7QM-4XPU"):
        with pytest.raises(PairingError):
            Pairing(bad)
    assert "K7QM" not in repr(Pairing("K7QM-4XPA"))  # never a code in a log


def test_a_sealed_datagram_opens_only_with_the_same_code_and_unaltered() -> None:
    a, b = Pairing("K7QM-4XPA"), Pairing("K7QM-4XPB")
    plain = _datagram(None)
    sealed = a.seal(plain)
    assert len(sealed) == len(plain) + TAG_SIZE and sealed[26] & 1  # flag bit 0, the tag after the payload
    body, why = a.open(sealed)
    assert why == "ok" and body is not None and strip_tag(sealed) == plain
    assert b.open(sealed) == (None, "bad_tag")
    assert a.open(plain) == (None, "unauthenticated")
    for i in (4, 8, 30, len(sealed) - 1):  # session id, seq, payload, tag: one bit flipped anywhere
        altered = bytearray(sealed)
        altered[i] ^= 0x01
        assert a.open(bytes(altered))[1] == "bad_tag"
    assert a.open(b"junk")[1] == "malformed"


def test_the_tag_is_hmac_sha256_of_the_datagram_keyed_by_pbkdf2_of_the_code() -> None:
    """What docs/protocol.md tells a headset app to compute, recomputed here from the standard library."""
    import hashlib
    import hmac

    key = hashlib.pbkdf2_hmac("sha256", b"K7QM4XPA", b"democollect link v1 pairing", 100_000, 32)
    plain = bytearray(_datagram(None))
    plain[26] |= 1
    expected = hmac.new(key, bytes(plain), hashlib.sha256).digest()[:16]
    assert Pairing("k7qm-4xpa").seal(_datagram(None)) == bytes(plain) + expected


# ------------------------------------------------------------------ the receive path


def _receiver(pairing: Pairing | None) -> tuple[Receiver, LinkStats]:
    st = LinkStats()
    return Receiver(1, st, pairing=pairing), st


def test_a_paired_receiver_drops_and_counts_what_is_not_authentic() -> None:
    p = Pairing.new()
    r, st = _receiver(p)
    assert r.feed(_datagram(None), 0.0) is None and st.unauthenticated == 1
    assert r.feed(_datagram(Pairing.new()), 0.0) is None and st.bad_tag == 1
    assert r.session_id is None and st.accepted == 0  # nothing unauthentic opens a session
    assert r.feed(_datagram(p), 0.0) is not None and r.session_id == 7
    assert r.feed(_datagram(p), 0.01) is None and st.duplicate == 1  # the same datagram again


def test_an_unpaired_receiver_reads_a_tagged_datagram() -> None:
    r, st = _receiver(None)
    assert r.feed(_datagram(Pairing.new()), 0.0) is not None and st.accepted == 1


def test_a_refused_sessions_datagrams_can_not_be_replayed_once_the_driver_is_gone() -> None:
    p = Pairing.new()
    r, st = _receiver(p)
    assert r.feed(_datagram(p, session=1, seq=1), 0.0) is not None
    second = [_datagram(p, session=2, seq=s) for s in (1, 2, 3)]
    for d in second:  # while session 1 drives
        assert r.feed(d, 0.1) is None and r.refused
    assert st.foreign == 3
    for d in second:  # session 1 went quiet: a capture of session 2's refused frames is replayed
        assert r.feed(d, 2.0) is None
    assert st.duplicate + st.stale == 3 and r.session_id == 1
    assert r.feed(_datagram(p, session=2, seq=4), 2.0) is not None and r.session_id == 2  # its fresh frames drive


def test_a_released_session_hands_over_at_once_and_its_replays_count_as_replayed() -> None:
    p = Pairing.new()
    r, st = _receiver(p)
    first = [_datagram(p, session=1, seq=s) for s in (1, 2)]
    for d in first:
        assert r.feed(d, 0.0) is not None
    assert r.feed(_datagram(p, session=1, seq=3, release=True), 0.0) is None and st.released == 1
    assert r.session_id is None
    assert r.feed(_datagram(p, session=2, seq=1), 0.01) is not None and r.session_id == 2  # no 0.5 s wait
    for d in first:
        assert r.feed(d, 5.0) is None
    assert st.replayed == 2 and r.session_id == 2


# ------------------------------------------------------------------ one driver at a time, over UDP


def _poll_until(ep, pred, timeout_s: float = 60.0):  # noqa: ANN001, ANN202 - a hang guard: it returns once pred holds
    end = time.monotonic() + timeout_s
    got = []
    while True:  # polled at least once, however late this thread runs
        ep.wait_readable(0.02)
        got += ep.poll()
        if pred(got) or time.monotonic() >= end:
            return got


def test_a_second_headset_is_refused_and_told_until_the_first_releases() -> None:
    p = Pairing.new()
    with StationEndpoint(LOCAL, 0, pairing=p) as st_ep, \
            HeadsetEndpoint(st_ep.address, host=LOCAL, port=0, pairing=p) as one, \
            HeadsetEndpoint(st_ep.address, host=LOCAL, port=0, pairing=p) as two:
        one.send(HeadsetFrame(goal_pose=Pose([0.5, 0, 0.3])))
        assert len(_poll_until(st_ep, lambda g: g)) == 1
        st_ep.send(StationUpdate(hand_pose=Pose([0.5, 0, 0.3])))
        assert _poll_until(one, lambda g: g)[0].goal.reason == BlockReason.NONE
        two.send(HeadsetFrame(goal_pose=Pose([0.2, 0, 0.3])))
        assert _poll_until(st_ep, lambda g: g or st_ep.stats.foreign) == [] and st_ep.stats.foreign == 1
        told = _poll_until(two, lambda g: g)
        assert told and told[0].goal.status == GoalStatus.BLOCKED and told[0].goal.reason == BlockReason.OTHER_DRIVER
        assert told[0].drops.refused == 1 and st_ep.stats.refusals_sent == 1
        assert st_ep.peer == one.address  # the driver still gets the updates
        one.release()
        two.send(HeadsetFrame(goal_pose=Pose([0.2, 0, 0.3])))
        frames = _poll_until(st_ep, lambda g: g)
        assert len(frames) == 1 and frames[0].session_id == two.session_id and st_ep.peer == two.address
        assert st_ep.stats.released == 1


def test_a_restarted_headset_app_pairs_again_without_restarting_the_station() -> None:
    p = Pairing.new()
    now = [0.0]
    with StationEndpoint(LOCAL, 0, pairing=p, clock=lambda: now[0]) as st_ep:
        with HeadsetEndpoint(st_ep.address, host=LOCAL, port=0, pairing=Pairing(p.code)) as app:
            app.send(HeadsetFrame())
            assert len(_poll_until(st_ep, lambda g: g)) == 1
            first = app.session_id
        now[0] = 3.0  # the app was killed; it comes back with a new session, the same code typed in
        with HeadsetEndpoint(st_ep.address, host=LOCAL, port=0, pairing=Pairing(p.code)) as app:
            app.send(HeadsetFrame())
            frames = _poll_until(st_ep, lambda g: g)
            assert len(frames) == 1 and frames[0].session_id == app.session_id != first
            assert st_ep.stats.sessions == 2


def test_the_headset_is_told_how_many_frames_the_station_dropped_and_why() -> None:
    p = Pairing.new()
    station_wire, headset_wire = memory_pipe()
    station = StationEndpoint(wire=station_wire, pairing=p)
    headset = HeadsetEndpoint(station_wire.address, wire=headset_wire, pairing=p)
    headset.send(HeadsetFrame())
    assert len(station.poll()) == 1
    for junk in (b"DC\x01\x01 too short", _datagram(None, session=headset.session_id, seq=9),
                 _datagram(Pairing.new(), session=headset.session_id, seq=9)):
        headset_wire.send(junk, station_wire.address)
    replay = _datagram(p, session=headset.session_id, seq=1)  # seq 1 was delivered: a copy
    headset_wire.send(replay, station_wire.address)
    assert station.poll() == []
    station.send(StationUpdate())
    (u,) = headset.poll()
    assert (u.drops.malformed, u.drops.unauthenticated, u.drops.stale, u.drops.refused) == (1, 2, 1, 0)


def test_openvr_binds_to_the_first_address_heard_and_says_so() -> None:
    from democollect.link.openvr_endpoint import OpenVRHeadsetEndpoint

    notices: list[str] = []
    now = [0.0]
    with StationLink(LOCAL, 0, pairing=Pairing.new(), on_notice=notices.append, clock=lambda: now[0]) as link:
        assert any("cannot authenticate" in line for line in link.security_lines())
        first = OpenVRHeadsetEndpoint(link.address, host=LOCAL, port=0)
        other = OpenVRHeadsetEndpoint(link.address, host=LOCAL, port=0)
        try:
            first.send(HeadsetFrame(goal_pose=Pose([0.5, 0, 0.3])))
            assert len(_poll_until(link, lambda g: g)) == 1
            assert link.openvr_bound == first.address and "bound to" in link.security_status()
            assert any("only from" in n and str(first.address[1]) in n for n in notices)
            now[0] = 60.0  # long silence: still nobody else
            other.send(HeadsetFrame(goal_pose=Pose([0.2, 0, 0.3])))
            assert _poll_until(link, lambda g: g or link.stats.foreign) == [] and link.stats.foreign == 1
            first.send(HeadsetFrame(goal_pose=Pose([0.5, 0, 0.3])))  # the app restarted: same address
            assert len(_poll_until(link, lambda g: g)) == 1
            # a v1 datagram without the key does not take the port over from the openvr headset
            now[0] = 120.0
            raw = UdpWire(LOCAL, 0)
            raw.send(_datagram(None), link.address)
            raw.close()
            assert _poll_until(link, lambda g: g or link.stats.unauthenticated) == [] and link.protocol == "openvr"
            assert link.stats.unauthenticated == 1
        finally:
            first.close()
            other.close()


# ------------------------------------------------------------------ the attack, on the real sim


def _attacker(port: int, hand: list[float], captured: list[bytes], count: int, out) -> None:  # noqa: ANN001
    """Another process on loopback: forged goals 3 cm from the hand, untagged and with a wrong
    key, then the captured authentic datagrams replayed; puts how many it sent of each on `out`."""
    import secrets

    from democollect.link.datagrams import UdpWire

    wire = UdpWire(LOCAL, 0)
    wrong = Pairing.new()
    session = secrets.randbits(32) or 1
    goal = Pose(np.array(hand[:3]) + [0.03, 0.0, 0.0], hand[3:])
    sent = {"untagged": 0, "wrong_key": 0, "replayed": 0}
    for seq in range(1, count + 1):
        frame = HeadsetFrame(goal_pose=goal, gripper_width=0.04, controller_pose=goal)
        frame.session_id, frame.seq, frame.sent_ns = session, seq, time.time_ns()
        (d,) = encode_datagrams(frame)
        wire.send(d, (LOCAL, port))
        sent["untagged"] += 1
        frame.session_id = session + 1 if session < 2**32 - 1 else 1
        wire.send(wrong.seal(encode_datagrams(frame)[0]), (LOCAL, port))
        sent["wrong_key"] += 1
        time.sleep(1 / 180)
    for d in captured:
        wire.send(d, (LOCAL, port))
        sent["replayed"] += 1
        time.sleep(1 / 180)
    wire.close()
    out.put(sent)


class _CapturingWire(UdpWire):
    """A UDP wire that keeps a copy of every datagram it sends (what a sniffer on the network sees)."""

    def __init__(self, host: str, port: int) -> None:
        super().__init__(host, port)
        self.sent: list[bytes] = []

    def send(self, data: bytes, peer: tuple[str, int]) -> None:
        self.sent.append(bytes(data))
        super().send(data, peer)


def _attack(station, driver: Driver, captured: list[bytes], count: int) -> dict:  # noqa: ANN001
    """Run the attacker process while the station loop runs here; what it sent."""
    ctx = mp.get_context("spawn")
    out = ctx.Queue()
    hand = driver.hand()
    proc = ctx.Process(target=_attacker, args=(station.transport.address[1], [*hand.position, *hand.orientation],
                                               captured, count, out), daemon=True)
    proc.start()
    sent = None
    end = time.monotonic() + 60.0
    while sent is None and time.monotonic() < end:
        station.step(time.monotonic() + 0.02)
        if not out.empty():
            sent = out.get()
    proc.join(10)
    for _ in range(20):  # what is still in flight
        station.step(time.monotonic() + 0.01)
    assert sent is not None, "the attacker process did not finish"
    return sent


def test_forged_and_replayed_goals_from_another_process_never_move_the_sim_robot() -> None:
    with station_and_driver("pick_place") as (station, _driver):
        link = station.transport
        assert link.secure
        wire = _CapturingWire(LOCAL, 0)
        driver = Driver(station, client=HeadsetEndpoint(link.address, wire=wire, pairing=link.pairing))
        try:
            start = engage(driver)
            # the paired headset moves the hand 6 cm; everything it sends is captured
            driver.run(1.0, lambda t, last: (offset(start, dx=0.06 * min(t / 0.8, 1.0)), 0.04))
            # held there until the robot has followed and over 100 datagrams are captured (however slowly they go)
            driver.run_until(lambda: np.linalg.norm(station.rig.backend.arm.get_pose().position - start.position) > 0.04
                             and len(wire.sent) > 100, lambda t, last: (offset(start, dx=0.06), 0.04), min_s=0.5)
            moved = station.rig.backend.arm.get_pose()
            assert np.linalg.norm(moved.position - start.position) > 0.04  # the captured goals moved the robot
            captured = list(wire.sent)
            assert len(captured) > 100
            driver.run(1.0, None)  # the headset goes quiet (its session stays current); the arm settles
            held = station.rig.backend.arm.get_pose()
            joints = station.rig.backend.arm.get_joint_positions().copy()
            goals, applied, st = station.stats.goals_received, station.stats.goals_applied, link.stats.copy()
            (pose, width) = station.safety.command

            sent = _attack(station, driver, captured, count=60)
            assert sent == {"untagged": 60, "wrong_key": 60, "replayed": len(captured)}
            assert link.stats.unauthenticated - st.unauthenticated == 60
            assert link.stats.bad_tag - st.bad_tag == 60
            # the replays of the current session's datagrams: copies of delivered ones, or older
            assert (link.stats.duplicate + link.stats.stale) - (st.duplicate + st.stale) == len(captured)
            assert link.stats.accepted == st.accepted and station.stats.goals_received == goals

            driver.client.release()  # now the capture's session is retired: its replays count as replayed
            for _ in range(10):
                station.step(time.monotonic() + 0.01)
            st = link.stats.copy()
            _attack(station, driver, captured, count=1)
            assert link.stats.replayed - st.replayed == len(captured)
            assert link.stats.accepted == st.accepted and station.stats.goals_received == goals

            # no command came from any of it: the one in force is the hold the headset left
            assert station.stats.goals_applied == applied
            assert station.safety.command[0].distance(pose) == 0.0 and station.safety.command[1] == width
            driver.run(0.2, None)
            after = station.rig.backend.arm.get_pose()
            assert np.linalg.norm(after.position - held.position) < 1e-3
            assert np.abs(station.rig.backend.arm.get_joint_positions() - joints).max() < 1e-3
        finally:
            driver.close()
        # the app restarted (a new session, the same code): it drives again, the station was not restarted
        again = Driver(station, client=HeadsetEndpoint(link.address, host=LOCAL, port=0, pairing=Pairing(link.pairing.code)))
        try:
            hand = engage(again)
            again.run_until(lambda: np.linalg.norm(station.rig.backend.arm.get_pose().position - hand.position) > 0.02,
                            lambda t, last: (offset(hand, dx=-0.03 * min(t / 0.6, 1.0)), 0.04), min_s=1.0)
            assert np.linalg.norm(station.rig.backend.arm.get_pose().position - hand.position) > 0.02
            assert link.stats.sessions == 2
        finally:
            again.close()


def test_the_tag_vector_in_docs_protocol_md_is_what_the_station_computes() -> None:
    import re
    from pathlib import Path

    from democollect.link.pairing import derive_key
    from tests.test_link_codec import example_headset_frame

    text = (Path(__file__).resolve().parent.parent / "docs" / "protocol.md").read_text()
    tag = re.search(r"<!-- tag-example -->\s*```text\n(.*?)```", text, re.S)
    key = re.search(r"The key is\s*`([0-9a-f ]+)`", text)
    assert tag and key, "docs/protocol.md lost its tag test vector"
    assert derive_key("K7QM-4XPA") == bytes.fromhex(key.group(1))
    (plain,) = encode_datagrams(example_headset_frame())
    sealed = Pairing("K7QM-4XPA").seal(plain)
    assert len(sealed) == 142 and sealed[26] == 1 and sealed[:26] == plain[:26] and sealed[27:126] == plain[27:]
    assert sealed[126:] == bytes.fromhex(tag.group(1))


def test_the_station_says_who_may_drive_and_insecure_says_so_loudly() -> None:
    station_wire, _ = memory_pipe()
    paired = StationLink(wire=station_wire, pairing=Pairing("K7QM-4XPA"))
    assert paired.secure and paired.security_status() == "paired (code K7QM-4XPA)"
    assert any("must pair" in line for line in paired.security_lines())
    open_link = StationLink(wire=station_wire)
    assert not open_link.secure and open_link.security_status().startswith("INSECURE")
    assert any(line.startswith("INSECURE") for line in open_link.security_lines())
    text_only = StationLink(wire=station_wire, protocol="openvr", pairing=Pairing("K7QM-4XPA"))
    assert text_only.security_lines() == [line for line in text_only.security_lines() if "openvr" in line]
    assert "first headset address" in text_only.security_status()


def test_the_headset_command_needs_the_code_or_insecure() -> None:
    from click.testing import CliRunner

    from democollect.cli import main

    result = CliRunner().invoke(main, ["headset", "--station", "127.0.0.1:9", "--duration", "0.1"])
    assert result.exit_code == 2 and "--pairing-code" in result.output
    result = CliRunner().invoke(main, ["headset", "--station", "127.0.0.1:9", "--pairing-code", "nope"])
    assert result.exit_code == 2 and "pairing code" in result.output


def test_the_qr_code_holds_the_address_and_the_code() -> None:
    pytest.importorskip("segno")
    from democollect.session.pairing_view import pairing_lines, qr_text

    p = Pairing("K7QM-4XPA")
    assert p.uri("10.0.0.5", 8001) == "democollect://pair?host=10.0.0.5&port=8001&code=K7QM-4XPA"
    qr = qr_text(p.uri("10.0.0.5", 8001))
    assert qr is not None and len(qr.splitlines()) > 10 and "█" in qr
    lines = pairing_lines(p, "10.0.0.5", 8001)
    assert lines[0].startswith("pairing code: K7QM-4XPA") and lines[1] == qr.rstrip("\n")


def test_unauthenticated_text_never_takes_the_port_from_a_paired_headset() -> None:
    from democollect.link.openvr_endpoint import OpenVRHeadsetEndpoint

    p = Pairing.new()
    now = [0.0]
    station_wire, headset_wire = memory_pipe()
    link = StationLink(wire=station_wire, pairing=p, clock=lambda: now[0])
    HeadsetEndpoint(station_wire.address, wire=headset_wire, pairing=p).send(HeadsetFrame(goal_pose=Pose([0.5, 0, 0.3])))
    assert len(link.poll()) == 1 and link.protocol == "v1"
    now[0] = 60.0  # the paired headset went quiet long ago
    OpenVRHeadsetEndpoint(station_wire.address, wire=headset_wire).send(HeadsetFrame(goal_pose=Pose([0.2, 0, 0.3])))
    assert link.poll() == [] and link.protocol == "v1" and link.stats.foreign == 1


def test_bench_pairing_feeds_every_stream_and_drops_the_unkeyed_one() -> None:
    from democollect.bench.pairing_bench import bench_pairing

    out = bench_pairing(datagrams=200, rounds=1)  # it checks what each receiver accepted itself
    assert out["datagrams"] == 200 and out["paired_over_plain"] > 0 and out["unkeyed_over_plain"] > 0
