"""Splitting a message into datagram-sized fragments and putting it back together.

A message whose payload exceeds one fragment (1200 bytes: a datagram then stays under a
1500-byte Ethernet MTU, so IP never fragments it) is cut into `count` chunks, all
carrying the same sequence number. The receiver holds partial messages in a bounded
buffer; a message missing a fragment is never delivered - it is dropped whole when a
newer message completes, when it expires, or when the buffer is full - because the next
snapshot replaces it anyway.
"""

from __future__ import annotations

from dataclasses import dataclass, field

MAX_FRAGMENT_PAYLOAD = 1200


class FragmentError(ValueError):
    """A fragment that contradicts the protocol (bad index, count mismatch)."""


class DuplicateFragment(Exception):
    """A fragment already held for its message."""


def split(payload: bytes, max_payload: int = MAX_FRAGMENT_PAYLOAD) -> list[bytes]:
    """Cut `payload` into chunks of at most `max_payload` bytes (an empty payload is one empty chunk)."""
    if max_payload <= 0:
        raise ValueError("max_payload must be positive")
    if len(payload) <= max_payload:
        return [payload]
    mv = memoryview(payload)
    return [bytes(mv[i : i + max_payload]) for i in range(0, len(payload), max_payload)]


@dataclass(slots=True)
class _Partial:
    count: int
    started: float
    parts: list[bytes | None] = field(default_factory=list)
    have: int = 0


class Reassembler:
    """Bounded reassembly of fragmented messages of one sender session.

    `add` returns the whole payload when the last missing fragment arrives. Partial
    messages are dropped (and counted in `dropped`) when a newer sequence number completes
    (`discard_older`), after `timeout_s`, or when more than `max_messages` are pending
    (the oldest goes).
    """

    def __init__(self, max_messages: int = 8, max_fragments: int = 1024, timeout_s: float = 0.5) -> None:
        if max_messages < 1 or max_fragments < 1:
            raise ValueError("max_messages and max_fragments must be >= 1")
        self.max_messages = max_messages
        self.max_fragments = max_fragments
        self.timeout_s = timeout_s
        self.dropped = 0  # partial messages thrown away, cumulative
        self._pending: dict[int, _Partial] = {}

    @property
    def pending(self) -> int:
        """Number of partial messages held."""
        return len(self._pending)

    def add(self, seq: int, index: int, count: int, chunk: bytes, now: float) -> bytes | None:
        """Store one fragment; the message's payload once complete, else None.

        Raises FragmentError for an impossible fragment and DuplicateFragment for one
        already held.
        """
        if not 0 < count <= self.max_fragments:
            raise FragmentError(f"fragment count {count} outside 1..{self.max_fragments}")
        if not 0 <= index < count:
            raise FragmentError(f"fragment index {index} outside 0..{count - 1}")
        if count == 1:
            return chunk
        self.expire(now)
        p = self._pending.get(seq)
        if p is None:
            if len(self._pending) >= self.max_messages:
                del self._pending[min(self._pending)]
                self.dropped += 1
            p = self._pending[seq] = _Partial(count, now, [None] * count)
        elif p.count != count:
            raise FragmentError(f"message {seq}: fragment says {count} fragments, earlier ones said {p.count}")
        if p.parts[index] is not None:
            raise DuplicateFragment(f"message {seq} fragment {index}")
        p.parts[index] = chunk
        p.have += 1
        if p.have < count:
            return None
        del self._pending[seq]
        return b"".join(p.parts)  # type: ignore[arg-type]

    def discard_older(self, seq: int) -> int:
        """Drop partial messages older than `seq` (a newer one was delivered); how many."""
        old = [s for s in self._pending if s < seq]
        for s in old:
            del self._pending[s]
        self.dropped += len(old)
        return len(old)

    def expire(self, now: float) -> int:
        """Drop partial messages started more than `timeout_s` before `now`; how many."""
        if not self._pending:
            return 0
        old = [s for s, p in self._pending.items() if now - p.started > self.timeout_s]
        for s in old:
            del self._pending[s]
        self.dropped += len(old)
        return len(old)

    def clear(self) -> int:
        """Drop everything pending (the sender's session ended); how many."""
        n = len(self._pending)
        self._pending.clear()
        self.dropped += n
        return n
