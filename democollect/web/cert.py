"""The station's self-signed TLS certificate for the browser headset, made on first run.

A headset browser only offers WebXR on a secure origin, so the page and its WebSocket go
over TLS. The certificate is kept (with its key) in `cert_dir()` and reused, so a headset
that accepted it once keeps trusting it; it names every IPv4 address of the machine (and
localhost), and is made again when the machine's addresses change. Its SHA-256
fingerprint is printed at start so the operator can compare it with what the headset's
browser shows before accepting it.
"""

from __future__ import annotations

import datetime
import ipaddress
import os
from dataclasses import dataclass
from pathlib import Path

from democollect.errors import DemocollectError

CERT_FILE, KEY_FILE = "station-cert.pem", "station-key.pem"
_VALID_DAYS = 3650


class CertificateError(DemocollectError):
    """The certificate cannot be made or read (cryptography missing, folder not writable ...)."""


@dataclass(frozen=True)
class StationCertificate:
    """Where the certificate and key are, and the certificate's SHA-256 fingerprint."""

    cert_path: Path
    key_path: Path
    fingerprint: str  # "AB:CD:..." (32 bytes, colon separated, as browsers show it)
    created: bool  # made on this run (False: reused)


def cert_dir() -> Path:
    """Where the certificate lives: $DEMOCOLLECT_CERT_DIR, else $XDG_DATA_HOME/democollect/web
    (~/.local/share/democollect/web)."""
    explicit = os.environ.get("DEMOCOLLECT_CERT_DIR")
    if explicit:
        return Path(explicit).expanduser()
    data = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(data) / "democollect" / "web"


def _crypto():  # noqa: ANN202 - the cryptography modules used here
    try:
        from cryptography import x509
        from cryptography.hazmat.primitives import hashes, serialization
        from cryptography.hazmat.primitives.asymmetric import ec
        from cryptography.x509.oid import NameOID
    except ImportError:
        raise CertificateError("--headset web needs the 'cryptography' package for its TLS certificate: "
                               "pip install cryptography") from None
    return x509, hashes, serialization, ec, NameOID


def fingerprint_of(cert_pem: bytes) -> str:
    """The SHA-256 fingerprint of a PEM certificate, as "AB:CD:..."."""
    x509, hashes, *_ = _crypto()
    digest = x509.load_pem_x509_certificate(cert_pem).fingerprint(hashes.SHA256())
    return ":".join(f"{b:02X}" for b in digest)


def _names_in(cert_pem: bytes) -> set[str]:
    x509, *_ = _crypto()
    cert = x509.load_pem_x509_certificate(cert_pem)
    try:
        san = cert.extensions.get_extension_for_class(x509.SubjectAlternativeName).value
    except x509.ExtensionNotFound:
        return set()
    return {str(n) for n in san.get_values_for_type(x509.IPAddress)} | set(san.get_values_for_type(x509.DNSName))


def ensure_certificate(addresses: list[str], folder: Path | None = None) -> StationCertificate:
    """The station's certificate in `folder` (default `cert_dir()`), made if missing or if it
    does not name every one of `addresses` (IPv4 strings; localhost and 127.0.0.1 always)."""
    folder = cert_dir() if folder is None else folder
    cert_path, key_path = folder / CERT_FILE, folder / KEY_FILE
    wanted = set(addresses) | {"127.0.0.1", "localhost"}
    if cert_path.is_file() and key_path.is_file():
        pem = cert_path.read_bytes()
        try:
            if wanted <= _names_in(pem):
                return StationCertificate(cert_path, key_path, fingerprint_of(pem), created=False)
        except ValueError:
            pass  # unreadable: make a new one
    pem, key_pem = _make(sorted(wanted))
    try:
        folder.mkdir(parents=True, exist_ok=True)
        key_path.write_bytes(key_pem)
        os.chmod(key_path, 0o600)
        cert_path.write_bytes(pem)
    except OSError as e:
        raise CertificateError(f"cannot write the station certificate to {folder}: {e.strerror or e} "
                               f"(set DEMOCOLLECT_CERT_DIR to a writable folder)") from None
    return StationCertificate(cert_path, key_path, fingerprint_of(pem), created=True)


def _make(names: list[str]) -> tuple[bytes, bytes]:
    """A new P-256 key and a self-signed certificate naming `names` (IP addresses or DNS names)."""
    x509, hashes, serialization, ec, NameOID = _crypto()
    key = ec.generate_private_key(ec.SECP256R1())
    subject = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "democollect station")])
    alt: list = []
    for n in names:
        try:
            alt.append(x509.IPAddress(ipaddress.ip_address(n)))
        except ValueError:
            alt.append(x509.DNSName(n))
    now = datetime.datetime.now(datetime.timezone.utc)
    cert = (
        x509.CertificateBuilder()
        .subject_name(subject)
        .issuer_name(subject)
        .public_key(key.public_key())
        .serial_number(x509.random_serial_number())
        .not_valid_before(now - datetime.timedelta(days=1))
        .not_valid_after(now + datetime.timedelta(days=_VALID_DAYS))
        .add_extension(x509.SubjectAlternativeName(alt), critical=False)
        .add_extension(x509.BasicConstraints(ca=False, path_length=None), critical=True)
        .sign(key, hashes.SHA256())
    )
    key_pem = key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                serialization.NoEncryption())
    return cert.public_bytes(serialization.Encoding.PEM), key_pem
