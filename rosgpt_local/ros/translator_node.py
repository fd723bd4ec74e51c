"""The translator node: text in, ROSGPT JSON on ``/voice_cmd`` out, and the REST API beside it.

Subscribes ``/text_cmd`` (std_msgs/String) and publishes each translation on ``/voice_cmd``
(std_msgs/String) as ROSGPT's server published its replies: the ``{"text", "json"}`` envelope
whose ``json`` is the JSON text of one object (wire.py), so ROSGPT's own parser nodes read it. It also
serves the REST API and web page on ``_host``/``_port`` (default 127.0.0.1:5000; ``_serve:=false``
turns it off), through the app ``rest_app`` builds (the CLI passes the server's: ros/ does not import
server/); a ``POST /rosgpt`` is published on ``/voice_cmd`` too. Topic and REST requests share one
model and one bounded queue (the model service, ``rosgpt_local.service``).
"""

from __future__ import annotations

import json
import socket
import threading
from collections.abc import Callable
from typing import Any

from ..errors import InputError
from ..service import ModelWorker, ServiceConfig, make_loader
from ..wire import envelope
from .adapter import RosAdapter

__all__ = ["TranslatorNode"]


def _bool(v) -> bool:
    return v if isinstance(v, bool) else str(v).strip().lower() in ("1", "true", "yes", "on")


class TranslatorNode:
    """Translates texts on a topic (and the REST API) and publishes ROSGPT's envelope on /voice_cmd."""

    def __init__(self, ad: RosAdapter, rest_app: Callable[[ServiceConfig, ModelWorker, Callable], Any] | None = None):
        """``rest_app(service, worker, on_rosgpt)``: the ASGI app of the REST API over this node's
        model service (``on_rosgpt`` is called with each ``/rosgpt`` translation); None: no REST."""
        self.ad, self.rest_app = ad, rest_app
        self.cfg = ServiceConfig(
            model=ad.param("model", "") or None,
            ontology=ad.param("ontology", "") or None,
            mode=ad.param("mode", "constrained"),
            threads=int(ad.param("threads", 0)) or None,
            engine=ad.param("engine", "") or None,
            wire=ad.param("wire", "full"),
            world=ad.param("world", "") or None,
            place_ids=_bool(ad.param("place_ids", False)),
            backend=ad.param("backend", "local"),
            base_url=ad.param("base_url", "") or None,
            api_model=ad.param("api_model", "") or None,
            max_pending=int(ad.param("max_pending", 8)),
            timeout_s=float(ad.param("timeout", 60.0)),
        )
        self._voice = ad.publisher(ad.param("voice_topic", "/voice_cmd"), "string")
        self._status = ad.publisher(ad.param("translation_topic", "rosgpt_translation"), "string")
        self.worker = ModelWorker(make_loader(self.cfg), max_pending=self.cfg.max_pending, timeout_s=self.cfg.timeout_s)
        self.server: Any = None  # uvicorn.Server, when the REST API is on
        wants = _bool(ad.param("serve", True))
        if wants and rest_app is None:
            ad.log("translator: no REST API (this node was built without an app for it)")
        host, port = ad.param("host", "127.0.0.1"), int(ad.param("port", 5000))
        # bound before the model loads: a taken port stops the node now, with the reason
        sock = _bind(host, port) if wants and rest_app is not None else None
        ad.on_shutdown(self.stop)
        load = self.worker.start()
        if sock is not None:
            self._serve(sock, host, port)
        ad.subscribe(ad.param("text_topic", "/text_cmd"), "string", self.on_text)
        load.add_done_callback(
            lambda _f: ad.log(
                f"translator: model {self.worker.state} in {self.worker.load_seconds:.1f} s {self.worker.error or ''}"
            )
        )

    def _serve(self, sock: socket.socket, host: str, port: int) -> None:
        import uvicorn

        from ..service import SHUTDOWN_S

        assert self.rest_app is not None
        app = self.rest_app(self.cfg, self.worker, self.publish_translation)
        self.server = uvicorn.Server(
            uvicorn.Config(app, host=host, port=port, log_level="warning", timeout_graceful_shutdown=SHUTDOWN_S)
        )
        threading.Thread(target=self.server.run, kwargs={"sockets": [sock]}, name="rosgpt-rest", daemon=True).start()
        self.ad.log(f"translator: REST API and web page on http://{host}:{port}/")

    def publish_translation(self, t) -> None:
        self._voice(json.dumps(envelope(self.worker.obj.ontology, t.commands, t.error, t.dropped), allow_nan=False))
        self._status(json.dumps(t.reply(("text", "commands", "latency_ms", "warnings", "dropped")), allow_nan=False))

    def on_text(self, text: str) -> None:
        try:
            t = self.worker.run_sync(lambda tr, s: tr.translate(s), text)
        except Exception as e:  # noqa: BLE001 - NotReady, Busy, TimedOut or a bad text: report, never die
            self._status(json.dumps({"text": text, "error": f"{type(e).__name__}: {e}"}))
            return
        if t.valid:
            self.publish_translation(t)
        else:
            self._status(json.dumps({"text": text, "error": f"{t.status}: {t.error}"}))

    def stop(self) -> None:
        if self.server is not None:
            self.server.should_exit = True
        self.worker.shutdown()


def _bind(host: str, port: int) -> socket.socket:
    """The REST API's socket, bound before anything else starts. Bound later, by uvicorn in its
    thread, a port another program holds was one logged line, and the node ran on without its
    API: clients got another server's answers (CI, 2026-12-24: /rosgpt answered 404)."""
    if not 0 < port < 65536:
        raise InputError(f"translator: _port must be 1-65535, got {port}")
    sock = socket.socket(socket.AF_INET6 if ":" in host else socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as uvicorn binds: a port in TIME_WAIT is free
    try:
        sock.bind((host, port))
    except OSError as e:
        sock.close()
        raise InputError(
            f"translator: cannot serve the REST API on {host}:{port}: {e.strerror}; "
            "choose another _port, or _serve:=false for no REST API"
        ) from None
    return sock
