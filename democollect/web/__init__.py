"""The browser headset (`--headset web`): an HTTPS page (WebXR, or a desktop gizmo) and a
secure WebSocket carrying link v1 datagrams to the station core (docs/webxr.md).

    cert.py       the self-signed certificate, made on first run, and its fingerprint
    pairing.py    the pairing code the page must present (the URL's token)
    assets.py     the built page (static/, from the repository's web/ folder)
    server.py     one TLS port: the page's files over HTTPS, the link over wss:// at /link
    wire.py       WebSocketWire: that link as a link.datagrams.DatagramWire
    station.py    the StationEndpoint on it, and what to print (URL, fingerprint, QR code)
"""
