"""SIGTERM has a deadline (issue 31): a client that keeps sending a slow body once held the server's
shutdown as long as it pleased (26 s measured, no limit). `rosgpt-local serve` is a real process
here, and the client a real socket that sends one byte a second."""

from __future__ import annotations

import signal
import socket
import subprocess
import sys
import threading
import time

import requests

from rosgpt_local.service import SHUTDOWN_S
from tests.conftest import REPO


def test_sigterm_does_not_wait_for_a_slow_client_past_its_deadline(tiny_model_dir, tmp_path):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    log = open(tmp_path / "serve.log", "w")
    p = subprocess.Popen([sys.executable, "-m", "rosgpt_local", "serve", "--port", str(port), "--model",
                          str(tiny_model_dir)], stdout=log, stderr=subprocess.STDOUT, cwd=REPO)
    try:
        url, t0 = f"http://127.0.0.1:{port}", time.time()
        while time.time() - t0 < 120:
            try:
                if requests.get(url + "/healthz", timeout=2).json()["status"] == "ready":
                    break
            except requests.ConnectionError:
                pass
            assert p.poll() is None, (tmp_path / "serve.log").read_text()
            time.sleep(0.2)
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
