"""The browser headset (`--headset web`): an HTTPS page (WebXR, or a desktop gizmo) and a
secure WebSocket carrying link v1 datagrams to the station core (docs/webxr.md).

    cert.py       the self-signed certificate, made on first run, and its fingerprint
    pairing.py    the pairing code the page must present (the URL's token)
    assets.py     the built page (static/, from the repository's web/ folder)
    scene_info.py what the page needs of the recipe (the walls' corners), served as /scene.json
    wire.py       WebSocketWire: one TLS port, the page's files over HTTPS and the link over
                  wss:// at /link, as a link.datagrams.DatagramWire
    station.py    the StationEndpoint on it, and what to print (URL, fingerprint, QR code)
    browser.py    headless Chromium for the benchmark and the tests (Debian's package, Playwright)
"""
