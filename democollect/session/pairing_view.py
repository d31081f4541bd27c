"""What the station shows a person so a headset can pair: the code, and a QR code for a camera.

The QR code holds `Pairing.uri` (the station's address, its port and the code), drawn for a
terminal with Unicode half blocks by `segno`. Without segno the code is still shown, as
text, which is all a headset needs.
"""

from __future__ import annotations

import io

from democollect.link.addresses import listening_addresses
from democollect.link.pairing import Pairing


def qr_text(data: str) -> str | None:
    """`data` as a QR code in terminal text (Unicode half blocks), or None without segno."""
    try:
        import segno
    except ImportError:
        return None
    out = io.StringIO()
    segno.make(data, error="m").terminal(out=out, compact=True, border=2)
    return out.getvalue()


def pairing_lines(pairing: Pairing, host: str, port: int) -> list[str]:
    """The lines that tell a person how to pair a headset with this station."""
    addresses = listening_addresses(host) or [host]
    lines = [f"pairing code: {pairing.code}  (enter it in the headset app, or scan the QR code)"]
    qr = qr_text(pairing.uri(addresses[0], port))
    if qr is None:
        lines.append("(no QR code: the segno package is not installed)")
    else:
        lines.append(qr.rstrip("\n"))
    lines.append(f"a simulated headset in another process: democollect headset --station {addresses[0]}:{port} "
                 f"--pairing-code {pairing.code} ...")
    return lines
