"""The receive path of an endpoint, without sockets: datagram bytes in, messages out.

Per datagram: header check, peer session, sequence window (stale / duplicate),
reassembly, payload decode. Everything that goes wrong is counted in `LinkStats` and
dropped; nothing raises.

Sessions: every sender picks a random 32-bit session id when it starts. The first valid
message adopts its session. A datagram from a different session is `foreign` while the
current session is live (a message within `session_takeover_s`); after that, the first
complete message of the new session replaces the old one - a fresh sequence window, so a
restarted headset numbering from 1 again is heard. Retired sessions are never readopted
(their late datagrams count as stale). A session that sends a frame with the release flag
retires at once, so another headset may drive without waiting.

With a `Pairing` (pairing.py) the receiver is strict: a datagram must carry a tag that
verifies before anything else looks at it (no tag: `unauthenticated`, a wrong one:
`bad_tag`), so only a paired headset can open a session. Then every authentic datagram
ever delivered or refused stays unreplayable for the station's run: the current session's
window, the windows of refused sessions (a refused datagram's number is marked seen), and
the retired sessions (their datagrams count as `replayed`). Without a pairing, a tag a
sender adds is stripped unverified.
"""

from __future__ import annotations

from collections import OrderedDict, deque
from typing import Any

from democollect.link.codec import CodecError, decode_header, decode_payload, stamp
from democollect.link.fragments import DuplicateFragment, FragmentError, Reassembler
from democollect.link.messages import Message
from democollect.link.pairing import Pairing, is_tagged, strip_tag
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
        retired_sessions: int = 4096,
        pairing: Pairing | None = None,
    ) -> None:
        self.expect_type = expect_type
        self.pairing = pairing
        self.refused = False  # the latest feed() refused a datagram of another live-blocked session
        self.stats = stats
        self.session_takeover_s = session_takeover_s
        self._reassembly = dict(max_messages=max_partial_messages, max_fragments=max_fragments, timeout_s=reassembly_timeout_s)
        self._current: _Session | None = None
        self._last_accept: float | None = None
        self._candidates: OrderedDict[int, _Session] = OrderedDict()
        self._max_candidates = max_candidates
        self._retired: deque[int] = deque()
        self._retired_set: set[int] = set()
        self._max_retired = retired_sessions

    @property
    def session_id(self) -> int | None:
        """The peer's current session id (None before the first message)."""
        return None if self._current is None else self._current.id

    def feed(self, datagram: bytes, now: float) -> Message | None:
        """Process one datagram received at `now` (s); the message it completes, if any."""
        st = self.stats
        st.received += 1
        st.bytes_in += len(datagram)
        self.refused = False
        if self.pairing is not None:
            body, why = self.pairing.open(datagram)
            if body is None:
                setattr(st, why, getattr(st, why) + 1)  # malformed, unauthenticated or bad_tag
                return None
            datagram = body
        elif is_tagged(datagram):
            datagram = strip_tag(datagram)
        try:
            h, chunk = decode_header(datagram)
        except CodecError:
            st.malformed += 1
            return None
        if h.msg_type != self.expect_type:
            st.malformed += 1
            return None
        sess = self._session_for(h.session_id, h.seq, now)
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
        if getattr(msg, "release", False):
            self._release(sess)
            return None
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

    def _session_for(self, sid: int, seq: int, now: float) -> _Session | None:
        cur = self._current
        if cur is not None and cur.id == sid:
            return cur
        if sid in self._retired_set:
            if self.pairing is not None:
                self.stats.replayed += 1
            else:
                self.stats.stale += 1
            return None
        if cur is not None and self._last_accept is not None and now - self._last_accept < self.session_takeover_s:
            self.stats.foreign += 1
            self.refused = True
            if self.pairing is not None:  # an authentic refused datagram: never deliverable later
                cand = self._candidate(sid)
                if cand.window.classify(seq) == NEW:
                    cand.window.accept(seq)
            return None
        return self._candidate(sid)

    def _candidate(self, sid: int) -> _Session:
        cand = self._candidates.get(sid)
        if cand is None:
            if len(self._candidates) >= self._max_candidates:
                _, old = self._candidates.popitem(last=False)
                old.reassembler.clear()
                self._count_drops(old)
                if self.pairing is not None:
                    self._retire(old.id)  # its seen numbers go with it: its datagrams now count as replayed
            cand = self._candidates[sid] = _Session(sid, Reassembler(**self._reassembly))  # type: ignore[arg-type]
        return cand

    def _retire(self, sid: int) -> None:
        if sid in self._retired_set:
            return
        self._retired.append(sid)
        self._retired_set.add(sid)
        if len(self._retired) > self._max_retired:
            self._retired_set.discard(self._retired.popleft())

    def _release(self, sess: _Session) -> None:
        """`sess` gave up control: retire it now, so the next session is adopted without waiting."""
        sess.reassembler.clear()
        self._count_drops(sess)
        if sess is self._current:
            self._current = None
            self._last_accept = None
        else:
            self._candidates.pop(sess.id, None)
        self._retire(sess.id)
        self.stats.released += 1

    def _adopt(self, sess: _Session) -> None:
        old = self._current
        if old is not None:
            old.reassembler.clear()
            self._count_drops(old)
            self._retire(old.id)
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
