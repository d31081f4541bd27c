"""A station's UDP wire that outlives its socket: a socket error closes it and a new one is bound.

A station whose network interface goes away (a cable pulled, Wi-Fi gone, the interface
reconfigured) sees errors from its socket. The reference station's receive thread died
there. This wire reads any error from receiving or waiting as the socket lost: it closes
it, and every `retry_s` tries to bind the same host and port again, until it can. While it
is down nothing is received (the loop's deadman holds the robot), sends raise OSError
(counted by the endpoint), and waiting sleeps the time asked for so the loop keeps its
pace. The same session goes on when the socket is back: the headset's next datagram
is heard.

Each change is queued as a link event (`take_events`: ("socket_error", detail) and
("socket_reopened", detail)) for the core to record, and counted in `errors` / `reopens`.
"""

from __future__ import annotations

import errno
import time
from collections import deque
from collections.abc import Callable

from democollect.link.datagrams import Address, UdpWire

#: errors of a send that mean the socket itself is gone (others, e.g. no route, are only counted)
_BROKEN_ON_SEND = frozenset({errno.EBADF, errno.ENOTSOCK})


class ReopeningUdpWire:
    """A UdpWire that is reopened after a socket error (see the module docstring).

    The first bind raises as UdpWire does (a port in use is the user's to fix); later
    binds are retried quietly.
    """

    def __init__(self, host: str, port: int, *, rcvbuf: int = 1 << 20, retry_s: float = 1.0,
                 clock: Callable[[], float] = time.monotonic, sleep: Callable[[float], None] = time.sleep) -> None:
        self._host, self._rcvbuf = host, rcvbuf
        self.retry_s = retry_s
        self._clock, self._sleep = clock, sleep
        self._wire: UdpWire | None = UdpWire(host, port, rcvbuf=rcvbuf, strict=True)
        self._address = self._wire.address
        self._port = self._address[1]  # the port actually bound: a reopen takes the same one
        self._next_try = 0.0
        self.errors = 0
        self.reopens = 0
        self.last_error: str | None = None
        self._events: deque[tuple[str, str]] = deque(maxlen=64)

    # --- state -----------------------------------------------------------------------------

    @property
    def up(self) -> bool:
        """A socket is bound now."""
        return self._wire is not None

    @property
    def address(self) -> Address:
        """The bound (host, port) (the last one while down)."""
        return self._address

    def take_events(self) -> list[tuple[str, str]]:
        """The (event, detail) pairs since the last call."""
        out = list(self._events)
        self._events.clear()
        return out

    # --- the DatagramWire ------------------------------------------------------------------

    def fileno(self) -> int:
        """The socket's descriptor (OSError while down)."""
        if self._wire is None:
            raise OSError(errno.ENOTCONN, "the link's socket is down (reopening)")
        return self._wire.fileno()

    def recv(self) -> tuple[bytes, Address] | None:
        """The next datagram; None when none is pending or the socket is down."""
        wire = self._wire if self._wire is not None else self._try_reopen()
        if wire is None:
            return None
        try:
            return wire.recv()
        except OSError as e:
            self._lost(e, "receiving")
            return None

    def send(self, data: bytes, peer: Address) -> None:
        """sendto; OSError while down or when the OS refuses (a send that finds the socket gone closes it)."""
        wire = self._wire
        if wire is None:
            raise OSError(errno.ENOTCONN, "the link's socket is down (reopening)")
        try:
            wire.send(data, peer)
        except OSError as e:
            if e.errno in _BROKEN_ON_SEND:
                self._lost(e, "sending")
            raise

    def wait_readable(self, timeout_s: float) -> bool:
        """select() on the socket; while down, sleep out the timeout (trying to reopen when due)."""
        wire = self._wire if self._wire is not None else self._try_reopen()
        if wire is None:
            self._sleep(max(0.0, min(timeout_s, self._next_try - self._clock())))
            return False
        try:
            return wire.wait_readable(timeout_s)
        except (OSError, ValueError) as e:  # ValueError: select() on a descriptor closed under it
            self._lost(e, "waiting on")
            return False

    def close(self) -> None:
        """Close the socket for good."""
        if self._wire is not None:
            self._wire.close()
            self._wire = None
        self._next_try = float("inf")

    # --- internals -------------------------------------------------------------------------

    def _lost(self, e: Exception, doing: str) -> None:
        self.errors += 1
        what = getattr(e, "strerror", None) or str(e) or type(e).__name__
        self.last_error = f"{doing} the socket: {what}"
        wire, self._wire = self._wire, None
        if wire is not None:
            try:
                wire.close()
            except OSError:
                pass
        self._next_try = self._clock() + self.retry_s
        self._events.append(("socket_error", f"{self.last_error}; the robot holds; reopening "
                                             f"{self._host}:{self._port} every {self.retry_s:g} s"))

    def _try_reopen(self) -> UdpWire | None:
        now = self._clock()
        if now < self._next_try:
            return None
        try:
            self._wire = UdpWire(self._host, self._port, rcvbuf=self._rcvbuf, strict=True)
        except OSError as e:
            self._next_try = now + self.retry_s
            self.last_error = f"reopening the socket: {e.strerror or e}"
            return None
        self.reopens += 1
        self._address = self._wire.address
        self._events.append(("socket_reopened", f"listening again on {self._address[0]}:{self._address[1]}"))
        return self._wire
