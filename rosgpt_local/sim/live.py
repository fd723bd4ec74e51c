"""A run shown live in Foxglove: the recording's channels (sim/mcap_record.py) over the Foxglove
WebSocket protocol, played at the simulator's pace.

    view = LiveView(8765)          # ws://127.0.0.1:8765: in Foxglove, Open connection -> Foxglove WebSocket
    view.wait_for_client(60)       # True once a client subscribed to a channel
    view.play(world, report, commands, text)

The channels, schemas and messages are the MCAP file's (``run_messages``), so a layout made for a
recording works on the live view and back. Times are the wall clock at the start of each run plus
the simulated time, so Foxglove's live timeline follows. The scene and the plan are sent once per
run; a client that subscribes later gets the last of each at once (latched), so it sees the house
and the plan it is watching, not an empty map.

The server is foxglove-sdk's (the ``foxglove`` extra), bound to 127.0.0.1 unless told otherwise:
the view is for the person at the machine, and it takes no input.
"""

from __future__ import annotations

import json
import threading
import time
from typing import Any

from ..errors import InputError
from ..extras import require
from ..world import World
from .mcap_record import TOPICS, run_messages, schema_of
from .report import ExecutionReport

__all__ = ["LiveView", "LATCHED"]

LATCHED = ("/scene", "/commands")  # sent to a client that subscribes after they were played
SETTLE_S = 1.0  # after a client's first subscription, how long its others may take (one message each)
FLUSH_S = 0.5  # after a run, how long close() lets the last messages reach the clients (stop drops them)


class LiveView:
    """A Foxglove WebSocket server with the run's channels; ``play`` streams one run on it.

    ``port`` 0 picks a free port (``url`` says which). ``pace`` is simulated seconds per wall
    second (1: real time). Runs play one at a time: a second ``play`` waits for the first."""

    def __init__(self, port: int = 8765, host: str = "127.0.0.1", pace: float = 1.0):
        fg = require("foxglove", "--foxglove")
        if not pace > 0:
            raise InputError(f"the live view's pace must be above 0, not {pace!r}")
        self.pace = pace
        self._ctx = fg.Context()
        self._latched: dict[str, dict] = {}
        self._subscribed = threading.Event()
        self._topics_of: dict[int, set[str]] = {}  # per client, the topics it subscribed to
        self._playing = threading.Lock()
        self._played = 0.0  # when the last run ended (time.monotonic)
        try:
            self._server = fg.start_server(
                name="rosgpt_local", host=host, port=port, context=self._ctx, server_listener=_listener(self)
            )
        except Exception as e:  # the SDK raises its own error type for a port in use or refused
            raise InputError(f"cannot start the Foxglove live view on {host}:{port}: {e}") from None
        self.host = host
        self._channels = {
            topic: fg.Channel(
                topic,
                schema=fg.Schema(name=name, encoding="jsonschema", data=json.dumps(schema_of(topic)).encode()),
                message_encoding="json",
                context=self._ctx,
            )
            for topic, name in TOPICS.items()
        }

    @property
    def url(self) -> str:
        return f"ws://{self.host}:{self._server.port}"

    def wait_for_client(self, timeout: float | None = None) -> bool:
        """Whether a client has subscribed to a channel (waiting up to ``timeout`` seconds). A
        client subscribes channel by channel (Foxglove: those its panels show), so after its
        first one this waits until one client has them all, or ``SETTLE_S``."""
        if not self._subscribed.wait(timeout):
            return False
        settled = time.monotonic() + SETTLE_S
        while time.monotonic() < settled and not any(len(t) == len(TOPICS) for t in list(self._topics_of.values())):
            time.sleep(0.02)
        return True

    def play(self, world: World, report: ExecutionReport, commands: list | None = None, text: str | None = None) -> int:
        """Stream the run, each message at its simulated time (over ``pace``); the messages sent."""
        with self._playing:
            origin, start = time.time(), time.monotonic()
            n = 0
            for topic, t, msg in sorted(run_messages(world, report, commands, text, origin), key=lambda m: m[1]):
                wait = start + (t - origin) / self.pace - time.monotonic()
                if wait > 0:
                    time.sleep(wait)
                if topic in LATCHED:
                    self._latched[topic] = msg
                self._channels[topic].log(msg, log_time=int(t * 1e9))
                n += 1
            self._played = time.monotonic()
            return n

    def _on_subscribe(self, client_id: int, topic: str) -> None:
        self._topics_of.setdefault(client_id, set()).add(topic)
        self._subscribed.set()
        if topic in self._latched:  # to that client only: the others have it
            self._channels[topic].log(self._latched[topic], log_time=time.time_ns(), sink_id=client_id)

    def close(self) -> None:
        """Stop the server, once the last run's messages had ``FLUSH_S`` to go out: stopping drops
        what is still queued (a CLI run's last steps never reached a client, seen on CI)."""
        if self._played:
            time.sleep(max(0.0, self._played + FLUSH_S - time.monotonic()))
        self._server.stop()

    def __enter__(self) -> LiveView:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


def _listener(view: LiveView) -> Any:
    """A foxglove-sdk ServerListener (its protocol class gives every other callback a default)."""
    base = require("foxglove.websocket", "--foxglove").ServerListener

    class Listener(base):  # type: ignore[misc, valid-type]
        def on_subscribe(self, client: Any, channel: Any) -> None:
            view._on_subscribe(client.id, channel.topic)

    return Listener()
