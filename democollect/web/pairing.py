"""The pairing code a browser headset must present to open the station's link.

A short random code made at start, printed (and carried by the URL and QR code as
`?token=`); the page sends it with its WebSocket upgrade. A connection without the right
code is refused before any link datagram is read, and counted.
"""

from __future__ import annotations

import hmac
import secrets

# No 0/O or 1/I/L: the code is read off a terminal and may be typed on a headset keyboard.
ALPHABET = "23456789ABCDEFGHJKMNPQRSTUVWXYZ"
CODE_LENGTH = 6


def new_pairing_code(length: int = CODE_LENGTH) -> str:
    """A random code of `length` characters from ALPHABET (about 30 bits for 6)."""
    return "".join(secrets.choice(ALPHABET) for _ in range(length))


def code_matches(expected: str, offered: str | None) -> bool:
    """Whether `offered` is the code (case-insensitive, surrounding spaces ignored); constant time."""
    if offered is None:
        return False
    return hmac.compare_digest(expected.upper().encode(), offered.strip().upper().encode())
