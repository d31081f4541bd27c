"""What carries the link's datagrams: a UDP socket, or an in-memory pipe between two endpoints.

A `LinkEndpoint` (endpoint.py) does everything above the datagram — codec, fragments,
sessions, stats, learning the peer — over any `DatagramWire`. UDP is the real wire; the
in-memory pipe is the same link without a socket, for sim runs on the sim clock and for
tests, so those run the station core with the very code path a headset uses.
"""

from __future__ import annotations

import socket
import threading
from collections import deque
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from democollect.link.stats import LinkStats

Address = tuple[str, int]
BROADCAST = "255.255.255.255"
_RECV_SIZE = 65535


class DatagramWire(Protocol):
    """Unreliable, message-oriented, non-blocking: what UDP gives."""

    @property
    def address(self) -> Address:
        """This side's own address."""

    def recv(self) -> tuple[bytes, Address] | None:
        """The next pending datagram and its sender, or None when none is pending."""

    def send(self, data: bytes, peer: Address) -> None:
        """Send one datagram (OSError when the wire refuses it)."""

    def wait_readable(self, timeout_s: float) -> bool:
        """Block up to `timeout_s` for a datagram; True when one is pending."""

    def close(self) -> None:
        """Release the wire."""


class OnWire:
    """What every endpoint on a wire has: its address, its peer and liveness (from `self.stats`,
    a LinkStats), the socket's descriptor, waiting, closing. Subclasses set `_wire` and `stats`."""

    _wire: DatagramWire
    stats: "LinkStats"

    @property
    def address(self) -> Address:
        """The bound (host, port); the port is the real one when 0 was asked for."""
        return self._wire.address

    @property
    def peer(self) -> Address | None:
        """Where `send` goes (None: nobody heard yet)."""
        return self.stats.peer

    @property
    def last_receive_time(self) -> float | None:
        """Clock time of the latest delivered message (None: none yet)."""
        return self.stats.last_receive_time

    def fileno(self) -> int:
        """The socket's descriptor, for select()/selectors (UDP wires only)."""
        fileno = getattr(self._wire, "fileno", None)
        if fileno is None:
            raise TypeError(f"a {type(self._wire).__name__} has no file descriptor: use wait_readable")
        return fileno()

    def wait_readable(self, timeout_s: float) -> bool:
        """Block up to `timeout_s` for a datagram; True when one is pending."""
        return self._wire.wait_readable(timeout_s)

    def close(self) -> None:
        """Close the wire (the socket)."""
        self._wire.close()

    def __enter__(self):  # type: ignore[no-untyped-def]
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class UdpWire:
    """A bound non-blocking UDP socket."""

    def __init__(self, host: str, port: int, *, broadcast: bool = False, rcvbuf: int = 1 << 20,
                 strict: bool = False) -> None:
        """Bind (host, port); OSError as the socket raised it (the endpoint words it).

        `strict`: `recv` raises the socket's errors (other than ICMP reports of earlier sends)
        instead of reading them as "nothing pending", for a wire that reopens a failed
        socket (link/reopening_wire.py)."""
        self.strict = strict
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self._sock.setblocking(False)
            try:
                self._sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)
            except OSError:
                pass  # a smaller buffer only means more drops under a flood
            if broadcast:
                self._sock.setsockopt(socket.SOL_SOCKET, socket.SO_BROADCAST, 1)
            self._sock.bind((host, port))
        except OSError:
            self._sock.close()
            raise

    @property
    def address(self) -> Address:
        """The bound (host, port); the real port when 0 was asked for."""
        host, port = self._sock.getsockname()[:2]
        return host, port

    def fileno(self) -> int:
        """The socket's descriptor, for select()/selectors."""
        return self._sock.fileno()

    def recv(self) -> tuple[bytes, Address] | None:
        """The next datagram, skipping ICMP errors some platforms report for earlier sends."""
        while True:
            try:
                data, addr = self._sock.recvfrom(_RECV_SIZE)
                return data, (addr[0], addr[1])
            except BlockingIOError:
                return None
            except (ConnectionResetError, ConnectionRefusedError):
                continue
            except OSError:
                if self.strict:
                    raise
                return None

    def send(self, data: bytes, peer: Address) -> None:
        """sendto; OSError passes up (counted by the endpoint)."""
        self._sock.sendto(data, peer)

    def wait_readable(self, timeout_s: float) -> bool:
        """select() on the socket."""
        import select

        return bool(select.select([self._sock], [], [], max(0.0, timeout_s))[0])

    def close(self) -> None:
        """Close the socket."""
        self._sock.close()


class MemoryWire:
    """One end of an in-memory datagram pipe (see `memory_pipe`); thread-safe."""

    def __init__(self, address: Address, inbox: deque, lock: threading.Condition) -> None:
        self._address = address
        self._inbox = inbox
        self._lock = lock
        self._peer: MemoryWire | None = None
        self.closed = False

    @property
    def address(self) -> Address:
        """A made-up loopback address naming this end."""
        return self._address

    def recv(self) -> tuple[bytes, Address] | None:
        """The oldest undelivered datagram."""
        with self._lock:
            return self._inbox.popleft() if self._inbox else None

    def send(self, data: bytes, peer: Address) -> None:
        """Deliver to the other end (whatever `peer` says: a pipe has one other end)."""
        other = self._peer
        if other is None or other.closed:
            raise ConnectionRefusedError("the other end of the pipe is closed")
        with other._lock:
            other._inbox.append((bytes(data), self._address))
            other._lock.notify_all()

    def wait_readable(self, timeout_s: float) -> bool:
        """Wait for a datagram (a sim clock passes 0 and never blocks)."""
        with self._lock:
            if not self._inbox and timeout_s > 0:
                self._lock.wait(timeout_s)
            return bool(self._inbox)

    def close(self) -> None:
        """Later sends to this end are refused."""
        self.closed = True


def memory_pipe(a: Address = ("127.0.0.1", 8001), b: Address = ("127.0.0.1", 8000)) -> tuple[MemoryWire, MemoryWire]:
    """Two connected in-memory wires, at made-up addresses `a` and `b`."""
    wa = MemoryWire(a, deque(), threading.Condition())
    wb = MemoryWire(b, deque(), threading.Condition())
    wa._peer, wb._peer = wb, wa
    return wa, wb
