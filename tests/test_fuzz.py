"""Bad datagrams of both protocols: into each decoder directly (hypothesis), and at a running station over UDP."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings

from democollect.bench.fuzz_bench import REASONS, bench_fuzz
from democollect.link.codec import TYPE_HEADSET_FRAME, CodecError
from democollect.link.datagrams import memory_pipe
from democollect.link.fuzz import RandomChoices, fuzz_datagrams, mutate, random_datagrams, seed_datagrams
from democollect.link.messages import HeadsetFrame
from democollect.link.receiver import Receiver
from democollect.link.station_link import StationLink
from democollect.link.stats import LinkStats
from democollect.link.text_codec import decode_headset_text

FUZZ = settings(max_examples=300, deadline=None, database=None, suppress_health_check=list(HealthCheck))


@FUZZ
@given(fuzz_datagrams())
def test_the_v1_receive_path_counts_or_delivers_every_datagram_and_never_raises(datagram: bytes) -> None:
    """A fresh receiver adopts the first session it hears, so the payload decoder runs too."""
    stats = LinkStats()
    msg = Receiver(TYPE_HEADSET_FRAME, stats).feed(datagram, 0.0)
    dropped = stats.malformed + stats.stale + stats.duplicate + stats.foreign
    if msg is None:
        assert dropped == 1 or (stats.received == 1 and datagram[:3] == b"DC\x01")  # dropped, or a fragment held
    else:
        assert isinstance(msg, HeadsetFrame) and stats.accepted == 1 and dropped == 0
        assert np.isfinite(msg.goal_pose.position).all() and np.isfinite(msg.gripper_width)


@FUZZ
@given(fuzz_datagrams())
def test_the_text_decoder_raises_only_codec_errors(datagram: bytes) -> None:
    try:
        frame = decode_headset_text(datagram)
    except CodecError:
        return
    assert np.isfinite(frame.goal_pose.position).all()


@FUZZ
@given(fuzz_datagrams())
def test_the_station_link_takes_any_datagram_as_a_first_one(datagram: bytes) -> None:
    """The link's sniffing and either endpoint, as they meet a first datagram: a frame, or a count."""
    station_wire, other = memory_pipe()
    link = StationLink(wire=station_wire)
    other.send(datagram, station_wire.address)
    frames = link.poll()
    st = link.stats
    assert st.received == 1
    assert len(frames) == st.accepted
    if not frames:
        assert st.malformed + st.foreign + st.stale + st.duplicate == 1 or datagram[:3] == b"DC\x01"


def test_mutations_of_valid_datagrams_change_them_and_both_engines_make_both_protocols() -> None:
    seeds = seed_datagrams()
    c = RandomChoices(1)
    changed = sum(bytes(mutate(bytearray(s), seeds, c)) != s for s in seeds for _ in range(10))
    assert changed > 0.8 * 10 * len(seeds)
    source = random_datagrams(0)
    first = [next(source) for _ in range(2000)]
    assert sum(d.startswith(b"DC\x01") for d in first) > 500
    assert sum(d.startswith(b"_inventory") for d in first) > 200
    assert first[:50] == [d for d, _ in zip(random_datagrams(0), range(50))]  # seeded: the same run again


def _check(result: dict, count: int) -> None:
    assert result["datagrams"] == count
    assert result["crashes"] == 0, result["crash_tracebacks"]
    assert result["commands_from_fuzz"] == 0 and result["frames_from_fuzz"] == 0
    # every datagram the station read was delivered or counted by a reason (a fragment may wait)
    assert 0 <= result["unaccounted"] <= 2
    assert sum(result["reasons"][k] for k in REASONS) >= 0.95 * count
    assert result["headset_goals_applied"] > 0  # the headset drove the robot all along


def test_a_running_v1_station_beside_its_headset_survives_thousands_of_bad_datagrams() -> None:
    result = bench_fuzz(count=3000, rate_hz=2000)  # paired: the tag check drops them first
    _check(result, 3000)
    assert result["by_kind"]["v1"] > 0 and result["by_kind"]["openvr"] > 0 and result["by_kind"]["other"] > 0
    assert result["reasons"]["unauthenticated"] > 0


def test_an_insecure_station_reads_every_fuzzed_datagram_with_its_decoder() -> None:
    result = bench_fuzz(count=3000, rate_hz=2000, insecure=True)  # no tag check: the decoder and window see all
    _check(result, 3000)
    assert result["reasons"]["unauthenticated"] == 0 and result["reasons"]["malformed"] > 0


def test_a_running_openvr_station_reads_hypothesis_datagrams_with_its_text_decoder() -> None:
    result = bench_fuzz(count=200, rate_hz=1000, protocol="openvr", engine="hypothesis")
    _check(result, 200)
