"""The browser headset's link: link v1 datagrams over a secure WebSocket, as a DatagramWire.

One TLS port serves both the page (HTTPS GETs, from `assets.load_assets`) and the link
(a WebSocket upgrade at `/link?token=<pairing code>`): each binary WebSocket message is one
v1 datagram (docs/protocol.md), so a `link.endpoint.StationEndpoint` on this wire runs the
same codec, fragments, sessions and stats as over UDP. An upgrade without the pairing
code is refused (HTTP 403) and counted in `refused`.

The server runs its own asyncio loop in a background thread; the station's loop thread
only touches a locked inbox (`recv`, `wait_readable`) and hands sends to the server's
loop without waiting. A connection whose TCP send buffer is backed up past `max_backlog`
bytes (a stalled browser) has sends refused (counted by the endpoint as send errors, as a
full UDP socket's would be), so the station loop never blocks on a browser.

Connections opened with `&watch=1` (a supervisor's tab) get every datagram sent to the
headset as well, and send nothing that counts.
"""

from __future__ import annotations

import asyncio
import errno
import logging
import threading
from collections import deque
from collections.abc import Callable
from http import HTTPStatus
from urllib.parse import parse_qs, urlsplit

from websockets.asyncio.server import ServerConnection, serve
from websockets.datastructures import Headers
from websockets.exceptions import ConnectionClosed
from websockets.http11 import Request, Response

from democollect.link.datagrams import Address
from democollect.switch_interval import hold_switch_interval
from democollect.web.assets import Asset
from democollect.web.pairing import code_matches

LINK_PATH = "/link"
_SWITCH_INTERVAL_S = 0.0005
_MAX_MESSAGE = 1 << 16  # a v1 datagram is at most 1228 bytes; anything far larger is not one


class WebSocketWire:
    """The page and the link on one TLS port; see the module docstring.

    `ssl_context`: the server's (None: plain HTTP and ws://, for tests of the wire alone);
    `on_notice` hears, from the server thread, each refused connection and each headset
    connecting or leaving.
    """

    def __init__(self, host: str, port: int, *, pairing_code: str, assets: dict[str, Asset],
                 ssl_context=None, on_notice: Callable[[str], None] | None = None,  # noqa: ANN001 - ssl.SSLContext
                 max_backlog: int = 1 << 18, max_inbox: int = 4096) -> None:
        self.pairing_code = pairing_code
        self.refused = 0  # upgrades without the right pairing code
        self.inbox_dropped = 0  # datagrams dropped because the station did not read them in time
        self.connections = 0  # link connections accepted, cumulative
        self._assets = assets
        self._ssl = ssl_context
        self._notice = on_notice
        self._max_backlog, self._max_inbox = max_backlog, max_inbox
        self._inbox: deque[tuple[bytes, Address]] = deque()
        self._ready = threading.Condition()
        self._open: dict[Address, ServerConnection] = {}
        self._watchers: set[Address] = set()
        self._loop = asyncio.new_event_loop()
        self._stop: asyncio.Future | None = None
        self._address: Address | None = None
        self._error: BaseException | None = None
        # The server thread shares the GIL with the station's loop (pybullet steps hold it):
        # switch often, or a datagram waits up to the default 5 ms for its turn each way.
        self._release_switch_interval = hold_switch_interval(_SWITCH_INTERVAL_S)
        started = threading.Event()
        self._thread = threading.Thread(target=self._run, args=(host, port, started), name="web-headset", daemon=True)
        self._thread.start()
        started.wait()
        if self._error is not None:
            self._thread.join()
            self._release_switch_interval()
            raise self._error

    # --- the DatagramWire -------------------------------------------------------------

    @property
    def address(self) -> Address:
        """The bound (host, port) of the TLS port (the real port when 0 was asked for)."""
        assert self._address is not None
        return self._address

    @property
    def peers(self) -> list[Address]:
        """The addresses of the open link connections (headsets and watchers)."""
        return list(self._open)

    def recv(self) -> tuple[bytes, Address] | None:
        """The oldest datagram from any connection, with its connection's address."""
        with self._ready:
            return self._inbox.popleft() if self._inbox else None

    def send(self, data: bytes, peer: Address) -> None:
        """Queue `data` as one binary message to `peer` (and to every watcher); OSError when
        `peer` is not connected or its connection is backed up."""
        ws = self._open.get(peer)
        if ws is None:
            raise OSError(errno.ENOTCONN, f"no browser connected from {peer[0]}:{peer[1]}")
        if self._backed_up(ws):
            raise OSError(errno.ENOBUFS, "the browser is not reading: its connection is backed up")
        targets = [ws] + [w for a in self._watchers if a != peer and (w := self._open.get(a)) is not None
                          and not self._backed_up(w)]
        try:
            self._loop.call_soon_threadsafe(self._send_now, targets, data)
        except RuntimeError:  # the loop is closed
            raise OSError(errno.ENOTCONN, "the web headset server is closed") from None

    def wait_readable(self, timeout_s: float) -> bool:
        """Block up to `timeout_s` for a datagram; True when one is pending."""
        with self._ready:
            if not self._inbox and timeout_s > 0:
                self._ready.wait(timeout_s)
            return bool(self._inbox)

    def close(self) -> None:
        """Stop the server and close every connection."""
        if self._thread.is_alive():
            try:
                self._loop.call_soon_threadsafe(self._request_stop)
            except RuntimeError:
                pass
            self._thread.join(timeout=5.0)
            self._release_switch_interval()

    # --- the server thread --------------------------------------------------------------

    def _run(self, host: str, port: int, started: threading.Event) -> None:
        asyncio.set_event_loop(self._loop)
        try:
            self._loop.run_until_complete(self._serve(host, port, started))
        except BaseException as e:  # noqa: BLE001 - handed to the constructor's thread
            self._error = e
        finally:
            started.set()
            self._loop.close()

    async def _serve(self, host: str, port: int, started: threading.Event) -> None:
        self._stop = self._loop.create_future()
        async with serve(self._handle, host, port, ssl=self._ssl, process_request=self._process_request,
                         compression=None, max_size=_MAX_MESSAGE, ping_interval=5.0, ping_timeout=10.0,
                         logger=_QUIET) as server:
            sock = next(iter(server.sockets))
            self._address = tuple(sock.getsockname()[:2])  # type: ignore[assignment]
            started.set()
            await self._stop

    def _request_stop(self) -> None:
        if self._stop is not None and not self._stop.done():
            self._stop.set_result(None)

    def _process_request(self, connection: ServerConnection, request: Request) -> Response | None:
        """The page's files for plain GETs; the pairing check for the link's upgrade."""
        url = urlsplit(request.path)
        if url.path == LINK_PATH:
            token = parse_qs(url.query).get("token", [None])[0]
            if code_matches(self.pairing_code, token):
                return None  # go on with the WebSocket handshake
            self.refused += 1
            where = connection.remote_address
            self._say(f"web headset: refused a connection from {where[0]} without the pairing code "
                      f"({self.refused} refused so far)")
            return connection.respond(HTTPStatus.FORBIDDEN, "pairing code missing or wrong\n")
        asset = self._assets.get(url.path)
        if asset is None:
            return connection.respond(HTTPStatus.NOT_FOUND, "not found\n")
        headers = Headers([("Content-Type", asset.content_type), ("Content-Length", str(len(asset.body))),
                           ("Cache-Control", "no-cache"), ("Connection", "close")])
        return Response(HTTPStatus.OK.value, HTTPStatus.OK.phrase, headers, asset.body)

    async def _handle(self, ws: ServerConnection) -> None:
        addr: Address = (str(ws.remote_address[0]), int(ws.remote_address[1]))
        watch = parse_qs(urlsplit(ws.request.path).query).get("watch", ["0"])[0] == "1"
        self._open[addr] = ws
        if watch:
            self._watchers.add(addr)
        self.connections += 1
        self._say(f"web headset: {'a watcher' if watch else 'a browser'} connected from {addr[0]}:{addr[1]}")
        try:
            async for message in ws:
                if watch:
                    continue
                data = message.encode() if isinstance(message, str) else bytes(message)  # text: malformed downstream
                with self._ready:
                    if len(self._inbox) >= self._max_inbox:
                        self.inbox_dropped += 1
                        continue
                    self._inbox.append((data, addr))
                    self._ready.notify_all()
        except ConnectionClosed:
            pass
        finally:
            self._open.pop(addr, None)
            self._watchers.discard(addr)
            self._say(f"web headset: {addr[0]}:{addr[1]} disconnected")

    def _backed_up(self, ws: ServerConnection) -> bool:
        transport = ws.transport
        return transport is None or transport.get_write_buffer_size() > self._max_backlog

    def _send_now(self, targets: list[ServerConnection], data: bytes) -> None:
        for ws in targets:
            task = self._loop.create_task(ws.send(data))
            task.add_done_callback(_ignore_closed)

    def _say(self, text: str) -> None:
        if self._notice is not None:
            self._notice(text)


def _ignore_closed(task: asyncio.Task) -> None:
    """A send to a connection that closed meanwhile is lost, as a datagram would be."""
    if not task.cancelled():
        task.exception()


# The server's log: handshake failures of browsers that have not accepted the certificate yet
# (every TLS attempt before that) would print a traceback each over the status view.
_QUIET = logging.getLogger("democollect.web.wire")
_QUIET.addHandler(logging.NullHandler())
_QUIET.propagate = False
