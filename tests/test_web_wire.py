"""The browser headset's link without a browser: the TLS port serves the page and a secure
WebSocket carrying v1 datagrams; the pairing code gates it; a stalled browser never
blocks the station. Real sockets on loopback, a real certificate."""

from __future__ import annotations

import hashlib
import ssl
import time
import urllib.error
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from websockets.exceptions import InvalidStatus
from websockets.sync.client import connect

from democollect.geometry import Pose
from democollect.link.codec import TYPE_STATION_UPDATE, encode_datagrams
from democollect.link.messages import (HeadsetFrame, ObjectCreate, ObjectDescriptor, ObjectUpdate, StationUpdate)
from democollect.link.receiver import Receiver
from democollect.link.stats import LinkStats
from democollect.recipes import load_recipe
from democollect.web.cert import ensure_certificate
from democollect.link.pairing import ALPHABET
from democollect.web.pairing import code_matches, new_pairing_code
from democollect.web.scene_info import scene_info
from democollect.web.station import open_web_link

CODE = "K7MQ-2XPA"


@pytest.fixture
def link(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    monkeypatch.setenv("DEMOCOLLECT_CERT_DIR", str(tmp_path / "cert"))
    notices: list[str] = []
    link = open_web_link(load_recipe("stack_blocks"), "127.0.0.1", 0, pairing_code=CODE, on_notice=notices.append)
    link.notices = notices  # type: ignore[attr-defined]
    yield link
    link.close()


def _client_tls() -> ssl.SSLContext:
    ctx = ssl.create_default_context()
    ctx.check_hostname = False
    ctx.verify_mode = ssl.CERT_NONE  # a self-signed certificate, as a headset's browser is told to accept
    return ctx


def _frame(seq: int, x: float = 0.5) -> HeadsetFrame:
    f = HeadsetFrame(goal_pose=Pose([x, 0.0, 0.3], [1.0, 0.0, 0.0, 0.0]), gripper_width=0.04,
                     controller_pose=Pose([x, 0.0, 0.3], [0.0, 0.0, 0.0, 1.0]), known_keys=["block_1"])
    f.session_id, f.seq, f.sent_ns = 0xBEEF, seq, time.time_ns()
    return f


def _big_update(n: int) -> StationUpdate:
    objects = [ObjectUpdate(f"block_{i}", Pose([0.4 + 0.001 * i, 0.1, 0.02], [0, 0, 0, 1]), np.zeros(3), np.zeros(3))
               for i in range(n)]
    creates = [ObjectCreate(f"block_{i}", ObjectDescriptor("block", (0.04, 0.04, 0.04), (1, 0, 0, 1), "")) for i in range(n)]
    return StationUpdate(hand_pose=Pose([0.5, 0.0, 0.3], [1.0, 0.0, 0.0, 0.0]), gripper_width=0.05,
                         objects=objects, creates=creates)


def test_the_page_and_its_scene_are_served_over_tls(link) -> None:
    port = link.address[1]
    base = f"https://127.0.0.1:{port}"
    page = urllib.request.urlopen(f"{base}/", context=_client_tls()).read()
    assert b'<script type="module" src="app.js">' in page
    app = urllib.request.urlopen(f"{base}/app.js", context=_client_tls())
    assert app.headers["Content-Type"].startswith("text/javascript") and len(app.read()) > 100_000
    scene = urllib.request.urlopen(f"{base}/scene.json", context=_client_tls()).read()
    assert b'"walls"' in scene
    with pytest.raises(urllib.error.HTTPError) as e:
        urllib.request.urlopen(f"{base}/nothing.js", context=_client_tls())
    assert e.value.code == 404
    # the certificate served is the one whose fingerprint is printed
    der = ssl.PEM_cert_to_DER_cert(ssl.get_server_certificate(("127.0.0.1", port)))
    assert hashlib.sha256(der).hexdigest().upper() == link.access.certificate.fingerprint.replace(":", "")
    assert link.access.urls == [f"https://127.0.0.1:{port}/?token={CODE}"]


def test_a_connection_without_the_pairing_code_is_refused_and_counted(link) -> None:
    port = link.address[1]
    for path in ("/link", "/link?token=WRONG1", "/link?token="):
        with pytest.raises(InvalidStatus) as e:
            connect(f"wss://127.0.0.1:{port}{path}", ssl=_client_tls(), open_timeout=60)
        assert e.value.response.status_code == 403
    assert link.web.refused == 3 and link.web.connections == 0
    assert sum("without the pairing code" in n for n in link.notices) == 3
    assert link.poll() == [] and link.stats.received == 0  # nothing of theirs reached the link
    with connect(f"wss://127.0.0.1:{port}/link?token={CODE.lower()}", ssl=_client_tls()) as ws:  # the code is case-blind
        for d in encode_datagrams(_frame(1)):
            ws.send(d)
        assert link.wait_readable(60.0)
        assert len(link.poll()) == 1
    assert link.web.refused == 3 and link.web.connections == 1


def test_v1_datagrams_cross_both_ways_fragmented_and_bad_ones_are_counted(link) -> None:
    port = link.address[1]
    with connect(f"wss://127.0.0.1:{port}/link?token={CODE}", ssl=_client_tls()) as ws:
        ws.send(b"not a datagram")
        ws.send("text is not a datagram either")
        for seq in (1, 2):
            for d in encode_datagrams(_frame(seq, 0.5 + 0.01 * seq)):
                ws.send(d)
        frames: list[HeadsetFrame] = []
        deadline = time.monotonic() + 60  # a hang guard: it stops once both came
        while len(frames) < 2 and time.monotonic() < deadline:
            link.wait_readable(0.1)
            frames += link.poll()
        assert [f.seq for f in frames] == [1, 2]
        assert np.allclose(frames[1].goal_pose.position, [0.52, 0.0, 0.3], atol=1e-6)
        assert link.stats.malformed == 2 and link.peer is not None
        update = _big_update(60)  # several fragments
        sent = link.send(update)
        assert sent > 2 * 1228
        receiver = Receiver(TYPE_STATION_UPDATE, LinkStats())
        got = None
        while got is None:
            got = receiver.feed(ws.recv(timeout=60), time.monotonic())
        assert [o.key for o in got.objects] == [o.key for o in update.objects]
        assert np.allclose(got.objects[-1].pose.position, update.objects[-1].pose.position, atol=1e-6)
        assert len(got.creates) == 60


def test_a_browser_that_stops_reading_never_blocks_the_station(link) -> None:
    port = link.address[1]
    with connect(f"wss://127.0.0.1:{port}/link?token={CODE}", ssl=_client_tls()) as ws:
        for d in encode_datagrams(_frame(1)):
            ws.send(d)
        assert link.wait_readable(60.0)
        assert link.poll()  # the browser is the link's peer
        update = _big_update(200)
        # the client reads nothing: the TCP buffers fill, then the server's backlog; sends are
        # refused (counted), never waited on
        for _ in range(3000):
            link.send(update)
            if link.stats.send_errors:
                break
        assert link.stats.send_errors > 0
        assert link.stats.messages_sent > 0


def test_the_certificate_is_made_once_and_again_when_the_addresses_change(tmp_path: Path) -> None:
    first = ensure_certificate(["10.1.2.3"], tmp_path)
    again = ensure_certificate(["10.1.2.3"], tmp_path)
    assert first.created and not again.created and first.fingerprint == again.fingerprint
    assert (tmp_path / "station-key.pem").stat().st_mode & 0o077 == 0  # the key is the owner's only
    moved = ensure_certificate(["10.9.9.9"], tmp_path)
    assert moved.created and moved.fingerprint != first.fingerprint
    assert len(first.fingerprint.split(":")) == 32


def test_pairing_codes() -> None:
    codes = {new_pairing_code() for _ in range(200)}
    assert len(codes) > 190 and all(len(c) == 9 and c[4] == "-" and set(c.replace("-", "")) <= set(ALPHABET) for c in codes)
    assert code_matches("K7MQ-2XPA", " k7mq2xpa ") and code_matches("K7MQ-2XPA", "K7MQ-2XPA")
    assert not code_matches("K7MQ-2XPA", "K7MQ-2XPB") and not code_matches("K7MQ-2XPA", None)
    assert not code_matches("K7MQ-2XPA", "K7MQ")  # not a code at all


def test_scene_info_walls_are_the_workspace_box_in_the_wire_frame() -> None:
    info = scene_info(load_recipe("stack_blocks"))  # box x 0.35..0.85, y -0.25..0.25, z 0..0.92
    corners = np.array(info["walls"])
    assert corners.shape == (8, 3)
    # Unity (x, y, z) = (-world y, world z, world x)
    assert np.allclose(sorted(set(corners[:, 0])), [-0.25, 0.25])
    assert np.allclose(sorted(set(corners[:, 1])), [0.0, 0.92])
    assert np.allclose(sorted(set(corners[:, 2])), [0.35, 0.85])
    assert info["gripper_max_width"] == 0.08
