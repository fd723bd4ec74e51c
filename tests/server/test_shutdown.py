"""SIGTERM has a deadline (issue 31): a client that keeps sending a slow body once held the server's
shutdown as long as it pleased (26 s measured, no limit). `rosgpt-local serve` is a real process
here, and the client a real socket that sends one byte a second."""

from __future__ import annotations

import signal
import socket
import threading
import time

from rosgpt_local.service import SHUTDOWN_S
from tests.server.live import serve_process


def test_sigterm_does_not_wait_for_a_slow_client_past_its_deadline(tiny_model_dir, tmp_path):
    log = open(tmp_path / "serve.log", "w")
    p, url = serve_process(["--model", str(tiny_model_dir)], log)
    port = int(url.rsplit(":", 1)[1])
    try:
        slow = socket.create_connection(("127.0.0.1", port))
        slow.sendall(b"POST /api/translate HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                     b"Content-Length: 1000\r\n\r\n{")
        stop = threading.Event()

        def trickle():  # one byte a second, for far longer than the deadline
            while not stop.wait(1.0):
                try:
                    slow.sendall(b" ")
                except OSError:
                    return

        threading.Thread(target=trickle, daemon=True).start()
        time.sleep(1.5)
        t_term = time.time()
        p.send_signal(signal.SIGTERM)
        p.wait(timeout=SHUTDOWN_S + 20)
        took = time.time() - t_term
        stop.set()
        slow.close()
        assert took < SHUTDOWN_S + 5, took
        assert "timeout graceful shutdown exceeded" in (tmp_path / "serve.log").read_text()
    finally:
        if p.poll() is None:
            p.kill()
        log.close()
