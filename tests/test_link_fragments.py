"""Fragmentation: split, reassembly in any order, lost fragments, bounded buffers, expiry."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from democollect.geometry import Pose
from democollect.link.codec import HEADER_SIZE, decode_header, decode_payload, encode_datagrams
from democollect.link.fragments import MAX_FRAGMENT_PAYLOAD, DuplicateFragment, FragmentError, Reassembler, split
from democollect.link.messages import ObjectUpdate, StationUpdate


def test_split_sizes() -> None:
    assert split(b"") == [b""]
    assert split(b"x" * 1200) == [b"x" * 1200]
    parts = split(bytes(range(256)) * 10)  # 2560 bytes
    assert [len(p) for p in parts] == [1200, 1200, 160]
    assert b"".join(parts) == bytes(range(256)) * 10
    with pytest.raises(ValueError):
        split(b"abc", 0)


@settings(max_examples=100, deadline=None)
@given(st.binary(min_size=0, max_size=6000), st.integers(1, 1500), st.randoms(use_true_random=False))
def test_reassembly_in_any_order(payload: bytes, max_payload: int, rnd) -> None:  # type: ignore[no-untyped-def]
    parts = split(payload, max_payload)
    assert all(0 < len(p) <= max_payload for p in parts) or payload == b""
    order = list(range(len(parts)))
    rnd.shuffle(order)
    r = Reassembler(max_fragments=10000)
    results = [r.add(7, i, len(parts), parts[i], now=0.0) for i in order]
    assert results[-1] == payload
    assert all(x is None for x in results[:-1])
    assert r.pending == 0 and r.dropped == 0


@settings(max_examples=50, deadline=None)
@given(st.integers(2, 30), st.data())
def test_a_lost_fragment_drops_the_whole_message(n: int, data: st.DataObject) -> None:
    lost = data.draw(st.integers(0, n - 1))
    r = Reassembler()
    chunks = [bytes([i]) * 10 for i in range(n)]
    for i in data.draw(st.permutations(range(n))):
        if i != lost:
            assert r.add(5, i, n, chunks[i], now=0.0) is None
    assert r.pending == 1
    # the next message completes: the partial older one is dropped, never delivered
    assert r.add(6, 0, 1, b"next", now=0.1) == b"next"
    assert r.discard_older(6) == 1
    assert r.pending == 0 and r.dropped == 1
    # its missing fragment arriving late starts a new partial, which can only expire
    assert r.add(5, lost, n, chunks[lost], now=0.2) is None
    assert r.expire(now=0.2 + r.timeout_s + 0.01) == 1 and r.dropped == 2


def test_interleaved_messages_reassemble_independently() -> None:
    r = Reassembler()
    a, b = split(b"A" * 3000), split(b"B" * 2500)
    assert r.add(1, 0, 3, a[0], 0.0) is None
    assert r.add(2, 2, 3, b[2], 0.0) is None
    assert r.add(1, 2, 3, a[2], 0.0) is None
    assert r.add(2, 0, 3, b[0], 0.0) is None
    assert r.add(2, 1, 3, b[1], 0.0) == b"B" * 2500
    assert r.add(1, 1, 3, a[1], 0.0) == b"A" * 3000


def test_duplicates_and_contradictions() -> None:
    r = Reassembler()
    r.add(1, 0, 2, b"a", 0.0)
    with pytest.raises(DuplicateFragment):
        r.add(1, 0, 2, b"a", 0.0)
    with pytest.raises(FragmentError, match="earlier ones said 2"):
        r.add(1, 1, 3, b"b", 0.0)
    with pytest.raises(FragmentError, match="index"):
        r.add(1, 2, 2, b"b", 0.0)
    with pytest.raises(FragmentError, match="count"):
        r.add(1, 0, 0, b"b", 0.0)
    with pytest.raises(FragmentError, match="count"):
        Reassembler(max_fragments=4).add(1, 0, 5, b"b", 0.0)
    assert r.add(1, 1, 2, b"b", 0.0) == b"ab"


def test_buffer_is_bounded_oldest_goes_first() -> None:
    r = Reassembler(max_messages=3)
    for seq in (10, 11, 12, 13):
        assert r.add(seq, 0, 2, b"x", 0.0) is None
    assert r.pending == 3 and r.dropped == 1
    # 10 was evicted: completing it now only starts it again
    assert r.add(10, 1, 2, b"y", 0.0) is None
    assert r.add(13, 1, 2, b"y", 0.0) == b"xy"


def test_expiry_happens_on_add_too() -> None:
    r = Reassembler(timeout_s=0.5)
    r.add(1, 0, 2, b"x", now=0.0)
    r.add(2, 0, 2, b"x", now=0.4)
    r.add(3, 0, 2, b"x", now=0.6)  # 1 is now older than 0.5 s
    assert r.pending == 2 and r.dropped == 1
    assert r.clear() == 2 and r.dropped == 3


def test_real_message_through_datagrams_with_reordering() -> None:
    m = StationUpdate(objects=[ObjectUpdate(f"object_{i:03d}", Pose([i * 0.01, 0, 0])) for i in range(120)])
    m.session_id, m.seq, m.sent_ns = 9, 3, 0
    datagrams = encode_datagrams(m)
    assert len(datagrams) >= 6
    assert all(len(d) - HEADER_SIZE <= MAX_FRAGMENT_PAYLOAD for d in datagrams)
    r = Reassembler()
    out = None
    for d in reversed(datagrams):
        h, chunk = decode_header(d)
        assert (h.seq, h.frag_count) == (3, len(datagrams))
        out = r.add(h.seq, h.frag_index, h.frag_count, chunk, 0.0)
    assert out is not None
    back = decode_payload(h.msg_type, out)
    assert [o.key for o in back.objects] == [o.key for o in m.objects]  # type: ignore[union-attr]
