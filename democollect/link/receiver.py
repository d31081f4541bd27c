"""The receive path of an endpoint, without sockets: datagram bytes in, messages out.

Per datagram: header check, peer session, sequence window (stale / duplicate),
reassembly, payload decode. Everything that goes wrong is counted in `LinkStats` and
dropped; nothing raises.

Sessions: every sender picks a random 32-bit session id when it starts. The first valid
message adopts its session. A datagram from a different session is `foreign` while the
current session is live (a message within `session_takeover_s`); after that, the first
complete message of the new session replaces the old one - a fresh sequence window, so a
restarted headset numbering from 1 again is heard. Retired sessions are never readopted
(their late datagrams count as stale).
"""

from __future__ import annotations

from collections import OrderedDict, deque
from typing import Any

from democollect.link.codec import CodecError, decode_header, decode_payload, stamp
from democollect.link.fragments import DuplicateFragment, FragmentError, Reassembler
from democollect.link.messages import Message
from democollect.link.stats import LinkStats

WINDOW_BITS = 64
NEW, DUPLICATE, STALE = 0, 1, 2


class SequenceWindow:
    """Which sequence numbers of one session were delivered.

    Only a number above the highest delivered is new: an older message is stale even if it
    never arrived before (the newer snapshot replaced it). An older one that was delivered
    (within the last 64) is told apart as a duplicate.
    """

    __slots__ = ("highest", "_seen")

    def __init__(self) -> None:
        self.highest = 0  # 0: nothing delivered yet (numbering starts at 1)
        self._seen = 0  # bit i: highest - 1 - i was delivered

    def classify(self, seq: int) -> int:
        """NEW, DUPLICATE or STALE."""
        if seq > self.highest:
            return NEW
        if seq == self.highest:
            return DUPLICATE
        d = self.highest - seq
        return DUPLICATE if d <= WINDOW_BITS and self._seen >> (d - 1) & 1 else STALE

    def accept(self, seq: int) -> None:
        """Mark `seq` (> highest) delivered."""
        shift = seq - self.highest
        if self.highest:
            self._seen = ((self._seen << shift) | (1 << (shift - 1))) & ((1 << WINDOW_BITS) - 1)
        self.highest = seq


class _Session:
    __slots__ = ("id", "window", "reassembler", "counted_drops")

    def __init__(self, sid: int, reassembler: Reassembler) -> None:
        self.id = sid
        self.window = SequenceWindow()
        self.reassembler = reassembler
        self.counted_drops = 0


class Receiver:
    """Turns datagrams from one peer (of the expected message type) into messages."""

    def __init__(
        self,
        expect_type: int,
        stats: LinkStats,
        *,
        session_takeover_s: float = 0.5,
        reassembly_timeout_s: float = 0.5,
        max_partial_messages: int = 8,
        max_fragments: int = 1024,
        max_candidates: int = 4,
        retired_sessions: int = 16,
    ) -> None:
        self.expect_type = expect_type
        self.stats = stats
        self.session_takeover_s = session_takeover_s
        self._reassembly = dict(max_messages=max_partial_messages, max_fragments=max_fragments, timeout_s=reassembly_timeout_s)
        self._current: _Session | None = None
        self._last_accept: float | None = None
        self._candidates: OrderedDict[int, _Session] = OrderedDict()
        self._max_candidates = max_candidates
        self._retired: deque[int] = deque(maxlen=retired_sessions)

    @property
    def session_id(self) -> int | None:
        """The peer's current session id (None before the first message)."""
        return None if self._current is None else self._current.id

    def feed(self, datagram: bytes, now: float) -> Message | None:
        """Process one datagram received at `now` (s); the message it completes, if any."""
        st = self.stats
        st.received += 1
        st.bytes_in += len(datagram)
        try:
            h, chunk = decode_header(datagram)
        except CodecError:
            st.malformed += 1
            return None
        if h.msg_type != self.expect_type:
            st.malformed += 1
            return None
        sess = self._session_for(h.session_id, now)
        if sess is None:
            return None
        verdict = sess.window.classify(h.seq)
        if verdict != NEW:
            if verdict == DUPLICATE:
                st.duplicate += 1
            else:
                st.stale += 1
            return None
        if h.frag_count == 1:
            payload: bytes | None = chunk
        else:
            try:
                payload = sess.reassembler.add(h.seq, h.frag_index, h.frag_count, chunk, now)
            except DuplicateFragment:
                st.duplicate += 1
                return None
            except FragmentError:
                st.malformed += 1
                return None
            finally:
                self._count_drops(sess)
            if payload is None:
                return None
        try:
            msg = stamp(decode_payload(h.msg_type, payload), h)
        except CodecError:
            st.malformed += 1
            return None
        sess.window.accept(h.seq)
        if sess.reassembler.pending:
            sess.reassembler.discard_older(h.seq)
            self._count_drops(sess)
        if sess is not self._current:
            self._adopt(sess)
        self._last_accept = now
        st.accepted += 1
        st.last_receive_time = now
        return msg

    def expire(self, now: float) -> None:
        """Drop partial messages that waited too long."""
        for sess in self._sessions():
            if sess.reassembler.pending:
                sess.reassembler.expire(now)
                self._count_drops(sess)

    def _sessions(self) -> list[_Session]:
        return ([self._current] if self._current is not None else []) + list(self._candidates.values())

    def _session_for(self, sid: int, now: float) -> _Session | None:
        cur = self._current
        if cur is not None and cur.id == sid:
            return cur
        if sid in self._retired:
            self.stats.stale += 1
            return None
        if cur is not None and self._last_accept is not None and now - self._last_accept < self.session_takeover_s:
            self.stats.foreign += 1
            return None
        cand = self._candidates.get(sid)
        if cand is None:
            if len(self._candidates) >= self._max_candidates:
                _, old = self._candidates.popitem(last=False)
                old.reassembler.clear()
                self._count_drops(old)
            cand = self._candidates[sid] = _Session(sid, Reassembler(**self._reassembly))  # type: ignore[arg-type]
        return cand

    def _adopt(self, sess: _Session) -> None:
        old = self._current
        if old is not None:
            old.reassembler.clear()
            self._count_drops(old)
            self._retired.append(old.id)
        self._candidates.pop(sess.id, None)
        self._current = sess
        self.stats.sessions += 1
        self.stats.peer_session = sess.id

    def _count_drops(self, sess: _Session) -> None:
        d = sess.reassembler.dropped - sess.counted_drops
        if d:
            self.stats.fragments_incomplete += d
            sess.counted_drops = sess.reassembler.dropped

    def describe(self) -> dict[str, Any]:
        """Internal state, for debugging and tests."""
        return {
            "session": self.session_id,
            "highest_seq": None if self._current is None else self._current.window.highest,
            "candidates": list(self._candidates),
            "retired": list(self._retired),
        }
