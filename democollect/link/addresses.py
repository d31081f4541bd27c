"""The addresses a station bound to a host listens on (what to point a headset at)."""

from __future__ import annotations

import socket
import struct
import sys

_SIOCGIFADDR = 0x8915  # Linux: an interface's IPv4 address


def _interface_addresses() -> list[str]:
    """Every interface's IPv4 address (Linux ioctl; elsewhere what the host name resolves to)."""
    found: list[str] = []
    if sys.platform.startswith("linux"):
        import fcntl

        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            for _index, name in socket.if_nameindex():
                try:
                    raw = fcntl.ioctl(s.fileno(), _SIOCGIFADDR, struct.pack("256s", name[:15].encode()))
                except OSError:
                    continue  # down, or no IPv4 address
                found.append(socket.inet_ntoa(raw[20:24]))
    if not found:
        try:
            found = [str(info[4][0]) for info in socket.getaddrinfo(socket.gethostname(), None, socket.AF_INET)]
        except OSError:
            pass
    return found


def listening_addresses(host: str) -> list[str]:
    """The IPv4 addresses a socket bound to `host` receives on: all interfaces' for 0.0.0.0
    (loopback last), else `host` itself."""
    if host not in ("0.0.0.0", ""):
        return [host]
    addresses = list(dict.fromkeys(_interface_addresses()))
    return sorted(addresses, key=lambda a: a.startswith("127."))
