"""Pairing for link v1: a short code shown by the station, the key derived from it, the tag on every datagram.

The station makes a fresh random code at every start (8 characters of Crockford base32,
40 bits, shown as `K7QM-4XPA` and as a QR code). Both sides derive the same 32-byte key
from it with PBKDF2-HMAC-SHA256 (a slow derivation, so a captured datagram does not let
anyone try every code), and every datagram a paired endpoint sends carries a tag:
HMAC-SHA256 with that key over the whole datagram (header with flag bit 0 set, then the
payload chunk), truncated to its first 16 bytes and appended after the payload. The
header's payload length does not count the tag. Byte layout: docs/protocol.md, part 1,
section 4a. Since the code is new at every station start, datagrams captured in an earlier
run never verify; replays within a run are the sequence window's business (receiver.py).
"""

from __future__ import annotations

import hashlib
import hmac
import secrets
import struct
from functools import lru_cache

from democollect.link.codec import HEADER_SIZE, MAGIC, VERSION

ALPHABET = "0123456789ABCDEFGHJKMNPQRSTVWXYZ"  # Crockford base32: no I, L, O, U
CODE_LENGTH = 8
KDF_SALT = b"democollect link v1 pairing"
KDF_ITERATIONS = 100_000
TAG_SIZE = 16
FLAG_TAGGED = 0x0001  # header flags bit 0: a tag follows the payload
_FLAGS_OFFSET = 26
_U16 = struct.Struct("<H")
_V1_START = MAGIC + bytes([VERSION])
_SIMILAR = str.maketrans({"O": "0", "I": "1", "L": "1"})


class PairingError(ValueError):
    """A pairing code that is not one (wrong length or characters)."""


def normalize_code(code: str) -> str:
    """The code's 8 characters, upper case, without separators; O read as 0, I and L as 1."""
    c = "".join(code.split()).replace("-", "").upper().translate(_SIMILAR)
    if len(c) != CODE_LENGTH or any(ch not in ALPHABET for ch in c):
        raise PairingError(f"a pairing code is {CODE_LENGTH} characters of {ALPHABET} (e.g. K7QM-4XPA), got {code!r}")
    return c


def new_code() -> str:
    """A fresh random code, as shown: XXXX-XXXX."""
    c = "".join(secrets.choice(ALPHABET) for _ in range(CODE_LENGTH))
    return f"{c[:4]}-{c[4:]}"


@lru_cache(maxsize=16)
def derive_key(code: str) -> bytes:
    """PBKDF2-HMAC-SHA256(normalised code as ASCII, KDF_SALT, KDF_ITERATIONS) -> 32 bytes."""
    return hashlib.pbkdf2_hmac("sha256", normalize_code(code).encode("ascii"), KDF_SALT, KDF_ITERATIONS, 32)


def is_tagged(datagram: bytes) -> bool:
    """Whether a v1 datagram's header says a tag follows (flag bit 0)."""
    return len(datagram) >= HEADER_SIZE and bool(_U16.unpack_from(datagram, _FLAGS_OFFSET)[0] & FLAG_TAGGED)


def strip_tag(datagram: bytes) -> bytes:
    """The datagram without its tag and flag, unverified (what an endpoint without pairing reads)."""
    if not is_tagged(datagram) or len(datagram) < HEADER_SIZE + TAG_SIZE:
        return datagram
    body = bytearray(datagram[:-TAG_SIZE])
    _U16.pack_into(body, _FLAGS_OFFSET, _U16.unpack_from(body, _FLAGS_OFFSET)[0] & ~FLAG_TAGGED)
    return bytes(body)


class Pairing:
    """The shared secret of one station run: its code and the key derived from it."""

    def __init__(self, code: str) -> None:
        c = normalize_code(code)
        self.code = f"{c[:4]}-{c[4:]}"
        self._key = derive_key(self.code)

    @classmethod
    def new(cls) -> "Pairing":
        """A pairing with a fresh random code (what a station makes at start)."""
        return cls(new_code())

    def __repr__(self) -> str:
        return "Pairing(<code hidden>)"  # never a code in a log or a traceback

    def tag(self, body: bytes) -> bytes:
        """The 16-byte tag of a datagram body (header with flag bit 0 set, then the payload chunk)."""
        return hmac.digest(self._key, body, "sha256")[:TAG_SIZE]  # OpenSSL's one-shot: half hmac.new's cost

    def seal(self, datagram: bytes) -> bytes:
        """A datagram with flag bit 0 set and its tag appended."""
        body = bytearray(datagram)
        _U16.pack_into(body, _FLAGS_OFFSET, _U16.unpack_from(body, _FLAGS_OFFSET)[0] | FLAG_TAGGED)
        return bytes(body) + self.tag(body)

    def open(self, datagram: bytes) -> tuple[bytes | None, str]:
        """(the datagram without its tag, "ok"), or (None, why): "malformed" (not a v1 datagram),
        "unauthenticated" (no tag) or "bad_tag" (a tag that does not verify: wrong key or altered)."""
        if len(datagram) < HEADER_SIZE or not datagram.startswith(_V1_START):
            return None, "malformed"
        if not is_tagged(datagram):
            return None, "unauthenticated"
        if len(datagram) < HEADER_SIZE + TAG_SIZE:
            return None, "bad_tag"
        body, tag = datagram[:-TAG_SIZE], datagram[-TAG_SIZE:]
        if not hmac.compare_digest(tag, self.tag(body)):
            return None, "bad_tag"
        return body, "ok"  # flag bit 0 still set: decode_header ignores the flags

    def verifies(self, datagram: bytes) -> bool:
        """Whether `datagram` carries a valid tag."""
        return self.open(datagram)[1] == "ok"

    def uri(self, host: str, port: int) -> str:
        """What the QR code holds: the station's address and the code."""
        return f"democollect://pair?host={host}&port={port}&code={self.code}"
