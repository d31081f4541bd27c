"""UDP endpoints over real loopback sockets, and the socket-free receive path behind them."""

from __future__ import annotations

import inspect
import json
import socket
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from democollect.geometry import Pose
from democollect.link.codec import TYPE_HEADSET_FRAME, encode_datagrams, encode_payload, HEADER
from democollect.link.endpoint import HEADSET_PORT, STATION_PORT, HeadsetEndpoint, StationEndpoint
from democollect.link.messages import GoalFeedback, GoalStatus, HeadsetFrame, ObjectUpdate, StationUpdate
from democollect.link.receiver import DUPLICATE, NEW, STALE, Receiver, SequenceWindow
from democollect.link.stats import RECORDED_COUNTERS, LinkStats

ROOT = Path(__file__).resolve().parent.parent
LOCAL = "127.0.0.1"


class FakeClock:
    """A settable clock (seconds), so session takeover and expiry need no sleeping."""

    def __init__(self, t: float = 100.0) -> None:
        self.t = t

    def __call__(self) -> float:
        return self.t


def pump(ep, until: Callable[[list], bool], timeout: float = 60.0) -> list:  # type: ignore[no-untyped-def]
    """Poll `ep` until `until(messages so far)` holds (or give up after `timeout` s of real time)."""
    out: list = []
    deadline = time.monotonic() + timeout
    while True:
        out += ep.poll()
        if until(out) or time.monotonic() > deadline:
            return out
        time.sleep(0.001)


def received(ep, n: int) -> Callable[[list], bool]:  # type: ignore[no-untyped-def]
    return lambda _msgs: ep.stats.received >= n


def frame(session: int, seq: int, **kw: object) -> HeadsetFrame:
    m = HeadsetFrame(**kw)  # type: ignore[arg-type]
    m.session_id, m.seq, m.sent_ns = session, seq, seq * 1000
    return m


@pytest.fixture
def raw():  # type: ignore[no-untyped-def]
    """A plain UDP socket on loopback, to send hand-made datagrams from."""
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind((LOCAL, 0))
    yield s
    s.close()


@pytest.fixture
def station():  # type: ignore[no-untyped-def]
    clock = FakeClock()
    with StationEndpoint(LOCAL, 0, clock=clock) as ep:
        ep.clock = clock  # type: ignore[attr-defined]
        yield ep


# ---------------------------------------------------------------- real sockets


def test_default_ports_are_the_reference_apps() -> None:
    assert STATION_PORT == 8001 and HEADSET_PORT == 8000
    assert inspect.signature(StationEndpoint.__init__).parameters["port"].default == 8001
    assert inspect.signature(HeadsetEndpoint.__init__).parameters["port"].default == 8000


def test_station_learns_the_headset_and_they_talk() -> None:
    with StationEndpoint(LOCAL, 0) as st_ep, HeadsetEndpoint(station=st_ep.address, host=LOCAL, port=0) as hs:
        assert st_ep.poll() == [] and st_ep.peer is None
        assert st_ep.send(StationUpdate()) == 0  # nobody to talk to yet: nothing sent, no error
        goal = Pose([0.5, 0.1, 0.3], [1.0, 0.0, 0.0, 0.0])
        assert hs.send(HeadsetFrame(goal_pose=goal, gripper_width=0.03, known_keys=["b1"])) > 0
        got = pump(st_ep, lambda m: len(m) >= 1)
        assert len(got) == 1
        f = got[0]
        assert isinstance(f, HeadsetFrame) and f.known_keys == ["b1"]
        assert f.goal_pose.distance(goal) < 1e-6 and f.gripper_width == pytest.approx(0.03)
        assert (f.session_id, f.seq) == (hs.session_id, 1)
        assert st_ep.peer == hs.address and st_ep.peer_session == hs.session_id
        assert st_ep.last_goal_time is not None

        reply = StationUpdate(gripper_width=0.02, goal=GoalFeedback(GoalStatus.ACCEPTED, seq=f.seq, sent_ns=f.sent_ns))
        assert st_ep.send(reply) > 0
        back = pump(hs, lambda m: len(m) >= 1)
        assert len(back) == 1 and back[0].goal.sent_ns == f.sent_ns and back[0].seq == 1
        assert hs.peer == st_ep.address
        s = st_ep.stats
        assert (s.received, s.accepted, s.sent, s.messages_sent, s.malformed) == (1, 1, 1, 1, 0)
        assert s.bytes_out == hs.stats.bytes_in > 0


def test_malformed_datagrams_are_counted_and_ignored(station: StationEndpoint, raw: socket.socket) -> None:
    good = encode_datagrams(frame(5, 1))[0]
    wrong_type = encode_datagrams(_station_update(5, 1))[0]
    bad = [
        b"",
        b"hello",
        bytes(range(256)),
        good[:-3],  # truncated
        b"XX" + good[2:],  # magic
        good[:2] + b"\x07" + good[3:],  # version
        wrong_type,  # a station update sent to the station
        good[:28] + b"\xff" * (len(good) - 28),  # header fine, payload garbage
    ]
    for d in bad:
        raw.sendto(d, station.address)
    pump(station, received(station, len(bad)))
    assert station.stats.malformed == len(bad) and station.stats.accepted == 0
    assert station.peer is None and station.peer_session is None  # garbage teaches nothing
    raw.sendto(good, station.address)
    got = pump(station, lambda m: len(m) >= 1)
    assert len(got) == 1 and station.peer == raw.getsockname()


def test_stale_and_duplicate_datagrams_are_dropped(station: StationEndpoint, raw: socket.socket) -> None:
    delivered = []
    for i, seq in enumerate([5, 5, 3, 6, 4, 6, 9]):
        raw.sendto(encode_datagrams(frame(11, seq))[0], station.address)
        delivered += pump(station, received(station, i + 1))  # one at a time: arrival order is send order
    assert [m.seq for m in delivered] == [5, 6, 9]
    s = station.stats
    assert (s.duplicate, s.stale, s.accepted, s.malformed) == (2, 2, 3, 0)


def test_a_big_update_is_fragmented_and_reassembled() -> None:
    with StationEndpoint(LOCAL, 0) as st_ep, HeadsetEndpoint(station=st_ep.address, host=LOCAL, port=0) as hs:
        hs.send(HeadsetFrame())
        pump(st_ep, lambda m: len(m) >= 1)
        objs = [ObjectUpdate(f"block_{i}", Pose([0.3 + i * 1e-3, 0.0, 0.02]), np.array([0.1, 0, 0])) for i in range(300)]
        st_ep.send(StationUpdate(objects=objs))
        assert st_ep.stats.sent > 10 and st_ep.stats.messages_sent == 1
        got = pump(hs, lambda m: len(m) >= 1)
        assert len(got) == 1 and [o.key for o in got[0].objects] == [o.key for o in objs]
        assert np.allclose(got[0].objects[299].pose.position, objs[299].pose.position, atol=1e-6)
        assert hs.stats.received == st_ep.stats.sent and hs.stats.fragments_incomplete == 0


def _station_update(session: int, seq: int, n_objects: int = 0) -> StationUpdate:
    m = StationUpdate(objects=[ObjectUpdate(f"object_{i:04d}", Pose()) for i in range(n_objects)])
    m.session_id, m.seq, m.sent_ns = session, seq, 0
    return m


def test_lost_and_reordered_fragments_over_udp(raw: socket.socket) -> None:
    clock = FakeClock()
    with HeadsetEndpoint(station=raw.getsockname(), host=LOCAL, port=0, clock=clock) as hs:
        first = encode_datagrams(_station_update(3, 1, 100))
        second = encode_datagrams(_station_update(3, 2, 100))
        assert len(first) >= 4
        for d in first[:2] + first[3:]:  # fragment 2 lost
            raw.sendto(d, hs.address)
        for d in reversed(second):  # arrives in reverse order
            raw.sendto(d, hs.address)
        got = pump(hs, received(hs, len(first) - 1 + len(second)))
        assert [m.seq for m in got] == [2]
        assert len(got[0].objects) == 100
        assert hs.stats.fragments_incomplete == 1  # message 1, dropped whole when 2 completed
        # the lost fragment turning up late is stale: message 1 was superseded
        raw.sendto(first[2], hs.address)
        pump(hs, received(hs, len(first) + len(second)))
        assert hs.stats.stale == 1 and hs.stats.accepted == 1


def test_a_partial_message_expires(raw: socket.socket) -> None:
    clock = FakeClock()
    with HeadsetEndpoint(station=raw.getsockname(), host=LOCAL, port=0, clock=clock, reassembly_timeout_s=0.5) as hs:
        d = encode_datagrams(_station_update(3, 1, 100))
        raw.sendto(d[0], hs.address)
        pump(hs, received(hs, 1))
        assert hs.stats.fragments_incomplete == 0
        clock.t += 1.0
        hs.poll()
        assert hs.stats.fragments_incomplete == 1
        for x in d[1:]:  # the rest, too late: a fresh partial that never completes
            raw.sendto(x, hs.address)
        assert pump(hs, received(hs, len(d))) == []


def test_new_session_resets_the_window_and_live_sessions_cannot_be_hijacked(
    station: StationEndpoint, raw: socket.socket
) -> None:
    clock = station.clock  # type: ignore[attr-defined]
    other = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    other.bind((LOCAL, 0))
    try:
        n = 0

        def send(sock: socket.socket, m: HeadsetFrame) -> list:
            nonlocal n
            sock.sendto(encode_datagrams(m)[0], station.address)
            n += 1
            return pump(station, received(station, n))

        assert [m.seq for m in send(raw, frame(111, 100))] == [100]
        # another session while the first is live: ignored, peer unchanged
        clock.t += 0.1
        assert send(other, frame(222, 1)) == []
        assert station.stats.foreign == 1 and station.peer == raw.getsockname()
        # the first session goes quiet for longer than the takeover time: the restarted
        # headset (new session, numbering from 1) is heard, from its new address
        clock.t += 1.0
        assert [m.seq for m in send(other, frame(222, 1))] == [1]
        assert station.peer_session == 222 and station.peer == other.getsockname() and station.stats.sessions == 2
        # late datagrams of the replaced session are stale, even after a long silence
        clock.t += 5.0
        assert send(raw, frame(111, 101)) == []
        assert station.stats.stale == 1 and station.peer_session == 222
    finally:
        other.close()


def test_same_session_from_a_new_address_moves_the_peer(station: StationEndpoint, raw: socket.socket) -> None:
    other = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    other.bind((LOCAL, 0))
    try:
        raw.sendto(encode_datagrams(frame(7, 1))[0], station.address)
        pump(station, lambda m: len(m) >= 1)
        other.sendto(encode_datagrams(frame(7, 2))[0], station.address)
        pump(station, lambda m: len(m) >= 1)
        assert station.peer == other.getsockname() and station.stats.sessions == 1
    finally:
        other.close()


def test_send_checks_types_and_survives_os_errors() -> None:
    with StationEndpoint(LOCAL, 0, peer=(LOCAL, 0)) as st_ep:  # port 0: the OS refuses the send
        with pytest.raises(TypeError, match="sends StationUpdate"):
            st_ep.send(HeadsetFrame())  # type: ignore[arg-type]
        assert st_ep.send(StationUpdate()) == 0
        assert st_ep.stats.send_errors == 1 and st_ep.stats.sent == 0


def test_bind_conflict_is_a_clear_error() -> None:
    with StationEndpoint(LOCAL, 0) as a:
        with pytest.raises(OSError, match="cannot bind the link"):
            StationEndpoint(LOCAL, a.address[1])


def test_broadcast_discovery_when_no_station_address_is_given() -> None:
    try:
        st_ep = StationEndpoint("0.0.0.0", STATION_PORT)
    except OSError:
        pytest.skip("port 8001 is in use on this machine")
    with st_ep, HeadsetEndpoint(host="0.0.0.0", port=0) as hs:
        hs.send(HeadsetFrame())
        if hs.stats.send_errors:
            pytest.skip("this machine cannot broadcast")
        got = pump(st_ep, lambda m: len(m) >= 1)
        if not got:
            pytest.skip("broadcast did not reach this host's own station")
        st_ep.send(StationUpdate())
        assert len(pump(hs, lambda m: len(m) >= 1)) == 1
        assert hs.peer is not None and hs.peer[0] != "255.255.255.255" and hs.peer[1] == STATION_PORT


def test_stats_forms() -> None:
    s = LinkStats(received=3, peer=("10.0.0.2", 8000))
    c = s.copy()
    s.received += 1
    assert c.received == 3 and c.to_dict()["peer"] == "10.0.0.2:8000"
    schema = ROOT / "schemas" / "mcap" / "democollect.LinkStats.json"
    if schema.exists():  # the recording schema of /link/stats takes exactly these counters (the pairing ones optional)
        loaded = json.loads(schema.read_text())
        assert set(loaded["properties"]) == set(RECORDED_COUNTERS)
        assert set(RECORDED_COUNTERS) - set(loaded["required"]) == {"foreign", "unauthenticated", "bad_tag", "replayed", "send_errors", "socket_errors"}
    assert set(c.counters()) == set(RECORDED_COUNTERS)


# ---------------------------------------------------------------- the receive path, no sockets


def _model_classify(delivered: set[int], highest: int, seq: int) -> int:
    if seq > highest:
        return NEW
    return DUPLICATE if seq in delivered and highest - seq <= 64 else STALE


@settings(max_examples=200, deadline=None)
@given(st.lists(st.integers(1, 200), max_size=80))
def test_sequence_window_matches_its_definition(seqs: list[int]) -> None:
    w, delivered, highest = SequenceWindow(), set(), 0
    for s in seqs:
        verdict = w.classify(s)
        assert verdict == _model_classify(delivered, highest, s)
        if verdict == NEW:
            w.accept(s)
            delivered.add(s)
            highest = s
    assert w.highest == highest


def test_receiver_counts_duplicate_fragments_and_contradictions() -> None:
    stats = LinkStats()
    r = Receiver(TYPE_HEADSET_FRAME, stats)
    m = frame(4, 1, known_keys=[f"k{i:03d}" for i in range(700)])
    datagrams = encode_datagrams(m)
    assert len(datagrams) >= 3
    assert r.feed(datagrams[0], 0.0) is None
    assert r.feed(datagrams[0], 0.0) is None
    assert stats.duplicate == 1
    h = list(HEADER.unpack_from(datagrams[1]))
    h[7] += 1  # a sibling that claims a different fragment count
    assert r.feed(HEADER.pack(*h) + datagrams[1][HEADER.size :], 0.0) is None
    assert stats.malformed == 1
    for d in datagrams[1:]:
        out = r.feed(d, 0.0)
    assert out is not None and out.known_keys == m.known_keys and stats.accepted == 1


def test_a_broken_message_of_a_new_session_does_not_take_over() -> None:
    stats = LinkStats()
    r = Receiver(TYPE_HEADSET_FRAME, stats)
    assert r.feed(encode_datagrams(frame(1, 1))[0], 0.0) is not None
    good = encode_datagrams(frame(2, 1))[0]
    broken = good[:28] + b"\xff" * (len(good) - 28)
    assert r.feed(broken, 10.0) is None
    assert stats.malformed == 1 and r.session_id == 1
    assert r.feed(encode_datagrams(frame(1, 2))[0], 10.1) is not None  # the old session carries on
    assert len(encode_payload(frame(2, 1))) == len(good) - 28
