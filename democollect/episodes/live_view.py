"""The recording's channels served live over a Foxglove WebSocket (`record --live PORT`).

Every message the MCAP tap writes to an episode's file also goes to a `LiveView`: the same
topics, schemas and JSON, so Foxglove (or any client of the Foxglove WebSocket protocol)
shows the scene, the robot and the cameras while the episode is recorded. The loop only
enqueues; a background thread encodes and hands messages to foxglove-sdk's server, and a
full queue drops (and counts) live messages, never recorded ones.
"""

from __future__ import annotations

import queue
import threading
from typing import Any

from democollect.episodes.channels import MESSAGE_ENCODING, SCHEMA_ENCODING, encode_message, schema_bytes, schema_name
from democollect.errors import DemocollectError
from democollect.streams import RecordSink

LIVE_QUEUE = 4096  # messages: about 2 s of a recording's streams


class LiveViewUnavailable(DemocollectError):
    """foxglove-sdk is missing or its server cannot start."""


class LiveView:
    """A Foxglove WebSocket server carrying the recording channels; a RecordSink."""

    def __init__(self, host: str = "127.0.0.1", port: int = 8765) -> None:
        try:
            import foxglove
        except ImportError:
            raise LiveViewUnavailable("--live needs foxglove-sdk: pip install 'democollect[lerobot]' or foxglove-sdk") from None
        self._foxglove = foxglove
        self._context = foxglove.Context()
        try:
            self._server = foxglove.start_server(name="democollect", host=host, port=port, context=self._context)
        except Exception as e:  # the SDK raises its own error types (port in use, bad host)
            raise LiveViewUnavailable(f"the live view cannot listen on {host}:{port}: {e}") from None
        self._channels: dict[str, Any] = {}
        self._queue: queue.Queue = queue.Queue(maxsize=LIVE_QUEUE)
        self.dropped = 0
        self.sent = 0
        self._thread = threading.Thread(target=self._run, name="live-view", daemon=True)
        self._thread.start()

    @property
    def port(self) -> int:
        """The port the server listens on (the one asked for, or the OS's pick for 0)."""
        return int(self._server.port)

    def log(self, topic: str, message: Any, log_time_ns: int, publish_time_ns: int | None = None) -> None:
        """Queue a message for the live view (never blocks; dropped and counted when the queue is full)."""
        try:
            self._queue.put_nowait((topic, message, log_time_ns))
        except queue.Full:
            self.dropped += 1

    def close(self) -> None:
        """Stop the server and the sender thread."""
        self._queue.put(None)
        self._thread.join(timeout=5.0)
        self._server.stop()

    def _run(self) -> None:
        while True:
            item = self._queue.get()
            if item is None:
                return
            topic, message, log_time_ns = item
            try:
                self._channel(topic).log(encode_message(message), log_time=int(log_time_ns))
                self.sent += 1
            except (TypeError, ValueError, KeyError):  # a message the recorder would count as invalid too
                self.dropped += 1

    def _channel(self, topic: str) -> Any:
        channel = self._channels.get(topic)
        if channel is None:
            fox = self._foxglove
            name = schema_name(topic)
            schema = fox.Schema(name=name, encoding=SCHEMA_ENCODING, data=schema_bytes(name))
            channel = fox.Channel(topic, schema=schema, message_encoding=MESSAGE_ENCODING, context=self._context)
            self._channels[topic] = channel
        return channel


class TeeSink:
    """Writes each message to the recording and to the live view."""

    def __init__(self, recording: RecordSink, live: RecordSink) -> None:
        self.recording = recording
        self.live = live

    def log(self, topic: str, message: Any, log_time_ns: int, publish_time_ns: int | None = None) -> None:
        """The recording first: the live view can never hold it up."""
        self.recording.log(topic, message, log_time_ns, publish_time_ns)
        self.live.log(topic, message, log_time_ns, publish_time_ns)
