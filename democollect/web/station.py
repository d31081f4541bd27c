"""The station's side of the browser headset: a StationEndpoint on the WebSocket wire, and
what the operator needs to connect (the URL with the pairing code, the certificate's
fingerprint, a QR code of the URL)."""

from __future__ import annotations

import ssl
import time
from collections.abc import Callable
from dataclasses import dataclass

from democollect.link.addresses import listening_addresses
from democollect.link.endpoint import LinkBindError, StationEndpoint
from democollect.recipes import Recipe
from democollect.web.assets import CONTENT_TYPES, Asset, load_assets
from democollect.web.cert import StationCertificate, ensure_certificate
from democollect.web.pairing import new_pairing_code
from democollect.web.scene_info import scene_json
from democollect.web.wire import WebSocketWire

WEB_PORT = 8443


@dataclass(frozen=True)
class WebHeadsetAccess:
    """How a browser reaches the station: its URLs (one per address), the pairing code, the certificate."""

    urls: list[str]
    pairing_code: str
    certificate: StationCertificate | None  # None: served without TLS (tests of the wire alone)

    def lines(self) -> list[str]:
        """What to print at start (the QR code aside)."""
        first, *others = self.urls
        out = [f"web headset: open {first} on the headset (same network)"]
        out += [f"  or {u}" for u in others]
        c = self.certificate
        out.append(f"  pairing code {self.pairing_code}"
                   + (f"; certificate SHA-256 {c.fingerprint}" if c else "; no TLS")
                   + (" (made now: accept it in the browser once)" if c and c.created else ""))
        return out

    def qr_text(self) -> str | None:
        """The first URL as a QR code for the terminal, or None without the 'segno' package."""
        try:
            import segno
        except ImportError:
            return None
        import io

        buf = io.StringIO()
        segno.make(self.urls[0], error="m").terminal(out=buf, compact=True, border=1)
        return buf.getvalue()


class WebStationLink(StationEndpoint):
    """The station's link v1 endpoint on the browser's secure WebSocket (a core Transport).

    `access` says how to connect; `wire.refused` counts connections refused for a missing
    or wrong pairing code.
    """

    def __init__(self, wire: WebSocketWire, access: WebHeadsetAccess, **options) -> None:  # type: ignore[no-untyped-def]
        super().__init__(wire=wire, **options)
        self.access = access
        self.web = wire

    def counters(self) -> dict[str, int]:
        """The web server's own counters (beside the link's)."""
        return {"refused": self.web.refused, "connections": self.web.connections, "inbox_dropped": self.web.inbox_dropped}


def open_web_link(recipe: Recipe, host: str = "0.0.0.0", port: int = WEB_PORT, *, pairing_code: str | None = None,
                  on_notice: Callable[[str], None] | None = None, clock: Callable[[], float] = time.monotonic,
                  time_ns: Callable[[], int] = time.time_ns, tls: bool = True) -> WebStationLink:
    """Serve the page (with `recipe`'s walls, /scene.json) and the link on (host, port) over
    TLS, with a certificate made on first run.

    `pairing_code`: the code the page must present (default: a new random one).
    `tls=False` serves plain HTTP (the wire's own tests only: a headset browser needs TLS).
    """
    code = pairing_code or new_pairing_code()
    addresses = listening_addresses(host)
    assets = load_assets()
    assets["/scene.json"] = Asset(scene_json(recipe), CONTENT_TYPES[".json"])
    context, certificate = None, None
    if tls:
        certificate = ensure_certificate(addresses)
        context = ssl.SSLContext(ssl.PROTOCOL_TLS_SERVER)
        context.load_cert_chain(certificate.cert_path, certificate.key_path)
    try:
        wire = WebSocketWire(host, port, pairing_code=code, assets=assets, ssl_context=context,
                             on_notice=on_notice)
    except OSError as e:
        raise LinkBindError.from_os_error(e, host, port, what="serve the web headset on TCP",
                                          port_option="--web-port") from None
    scheme = "https" if tls else "http"
    bound = wire.address[1]
    urls = [f"{scheme}://{a}:{bound}/?token={code}" for a in addresses or [host]]
    return WebStationLink(wire, WebHeadsetAccess(urls, code, certificate), clock=clock, time_ns=time_ns)
