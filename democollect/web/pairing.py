"""The pairing code a browser headset must present to open the station's link.

The same code as a UDP v1 headset's (link/pairing.py: 8 characters of Crockford base32,
shown as `K7QM-4XPA`), made at start and printed, and carried by the URL and QR code as
`?token=`; the page sends it with its WebSocket upgrade. A connection without the right
code is refused before any link datagram is read, and counted. Over the WebSocket the code
gates the connection and TLS protects it, so the datagrams themselves carry no tag.
"""

from __future__ import annotations

import hmac

from democollect.link.pairing import PairingError, new_code, normalize_code


def new_pairing_code() -> str:
    """A fresh random code, as shown (`XXXX-XXXX`): the link's code format."""
    return new_code()


def code_matches(expected: str, offered: str | None) -> bool:
    """Whether `offered` is the code, read as a UDP headset's is (case, dashes and spaces
    ignored, O as 0, I and L as 1); constant time."""
    if offered is None:
        return False
    try:
        got = normalize_code(offered)
    except PairingError:
        return False
    return hmac.compare_digest(normalize_code(expected).encode(), got.encode())
