"""`record --live`: a Foxglove WebSocket client receives the scene while an episode is recorded."""

import json
import struct
import threading
import time
from pathlib import Path

import pytest

pytest.importorskip("foxglove")
from websockets.sync.client import connect  # noqa: E402

from democollect.episodes import channels as ch  # noqa: E402
from democollect.episodes.live_view import LiveView  # noqa: E402
from democollect.recipes import load_recipe  # noqa: E402
from democollect.session import run_record  # noqa: E402

MESSAGE_DATA = 0x01  # the Foxglove WebSocket protocol's binary opcode for a message


class FoxgloveClient(threading.Thread):
    """A client written from the Foxglove WebSocket protocol: subscribes to every advertised channel."""

    def __init__(self, port: int) -> None:
        super().__init__(daemon=True)
        self.port = port
        self.topics: dict[int, str] = {}
        self.received: dict[str, list[dict]] = {}
        self.stop = threading.Event()
        self.connected = threading.Event()
        self.ops: list[dict] = []

    def run(self) -> None:
        with connect(f"ws://127.0.0.1:{self.port}", subprotocols=["foxglove.sdk.v1"]) as ws:
            self.connected.set()
            next_id = 1
            subs: dict[int, str] = {}
            while not self.stop.is_set():
                try:
                    msg = ws.recv(timeout=0.2)
                except TimeoutError:
                    continue
                if isinstance(msg, str):
                    op = json.loads(msg)
                    retry: list[int] = []
                    if op.get("op") == "advertise":
                        for c in op["channels"]:
                            self.topics[c["id"]] = c["topic"]
                            retry.append(c["id"])
                    elif op.get("op") == "status" and op.get("message", "").startswith("Unknown channel ID:"):
                        # foxglove-sdk may advertise a channel a moment before it takes subscriptions to it
                        time.sleep(0.05)
                        retry.append(int(op["message"].rsplit(":", 1)[1]))
                    elif op.get("op") != "serverInfo":
                        self.ops.append(op)
                    for channel_id in retry:  # one subscription a message: a refusal touches only that one
                        subs[next_id] = self.topics[channel_id]
                        ws.send(json.dumps({"op": "subscribe", "subscriptions": [{"id": next_id, "channelId": channel_id}]}))
                        next_id += 1
                elif msg and msg[0] == MESSAGE_DATA:
                    sub_id, _log_time = struct.unpack_from("<IQ", msg, 1)
                    topic = subs.get(sub_id, "?")
                    self.received.setdefault(topic, []).append(json.loads(msg[13:]))


def test_a_client_receives_the_scene_while_recording(tmp_path: Path) -> None:
    live = LiveView("127.0.0.1", 0)
    client = FoxgloveClient(live.port)
    client.start()
    assert client.connected.wait(60)

    def enough() -> bool:  # the scene and the robot, over a while
        scenes, states = client.received.get(ch.SCENE, []), client.received.get(ch.ROBOT_STATE, [])
        return len(scenes) > 10 and len(states) > 50

    def stop_when_seen(manager) -> None:  # noqa: ANN001 - the episode lasts until the client has seen enough
        def watch() -> None:
            end = time.monotonic() + 120  # a hang guard: however slowly a loaded machine gets there
            while not enough() and time.monotonic() < end:
                time.sleep(0.05)
            manager.submit("start_stop")
        threading.Thread(target=watch, daemon=True).start()

    try:
        summary = run_record(load_recipe("stack_blocks"), headset="sim", operator="scripted", host="127.0.0.1",
                             port=0, episodes=1, out_dir=tmp_path, time_limit_s=150.0, reset_time_s=0.0, live=live,
                             on_manager=stop_when_seen)
    finally:
        client.stop.set()
        client.join(5)
        live.close()
    assert summary.episodes and summary.episodes[0].path.exists()
    scenes = client.received.get(ch.SCENE, [])
    assert len(scenes) > 10, sorted(client.received)
    names = {e["id"] for s in scenes for e in s.get("entities", [])}
    assert any("block_1" in n for n in names), names
    assert len(client.received.get(ch.ROBOT_STATE, [])) > 50, {k: len(v) for k, v in client.received.items()}
    assert live.dropped == 0


def test_a_port_in_use_is_a_clear_error() -> None:
    first = LiveView("127.0.0.1", 0)
    try:
        with pytest.raises(Exception, match="cannot listen"):
            LiveView("127.0.0.1", first.port)
    finally:
        first.close()
