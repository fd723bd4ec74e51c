"""A real uvicorn server on a free loopback port, in a thread, for the API and browser tests."""

from __future__ import annotations

import socket
import threading
import time

import requests


class LiveServer:
    def __init__(self, app):
        import uvicorn

        self.sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.sock.bind(("127.0.0.1", 0))
        self.port = self.sock.getsockname()[1]
        self.url = f"http://127.0.0.1:{self.port}"
        self.app = app
        self.server = uvicorn.Server(uvicorn.Config(app, log_level="warning", lifespan="on"))
        self.thread = threading.Thread(target=self.server.run, kwargs={"sockets": [self.sock]}, daemon=True)

    def start(self, wait_ready: bool = True, timeout: float = 300.0) -> LiveServer:
        self.thread.start()
        t0 = time.time()
        while time.time() - t0 < timeout:
            try:
                r = requests.get(self.url + "/healthz", timeout=5)
                if not wait_ready or r.json()["status"] != "loading":
                    return self
            except requests.ConnectionError:
                pass
            time.sleep(0.1)
        raise TimeoutError(f"server at {self.url} not ready after {timeout} s")

    def stop(self) -> None:
        self.server.should_exit = True
        self.thread.join(timeout=30)
        self.sock.close()


def serve_process(args: list[str], log, timeout: float = 120.0):
    """``rosgpt-local serve ARGS`` as a second process on a free loopback port, returned once its
    /healthz says ready: (the process, its base URL). Its output goes to the open file ``log``."""
    import subprocess
    import sys

    from tests.conftest import REPO

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    p = subprocess.Popen([sys.executable, "-m", "rosgpt_local", "serve", "--port", str(port), *args],
                         stdout=log, stderr=subprocess.STDOUT, cwd=REPO)
    url, t0 = f"http://127.0.0.1:{port}", time.time()
    while time.time() - t0 < timeout:
        try:
            if requests.get(url + "/healthz", timeout=2).json()["status"] == "ready":
                return p, url
        except requests.ConnectionError:
            pass
        assert p.poll() is None, open(log.name).read()
        time.sleep(0.2)
    p.kill()
    raise TimeoutError(f"rosgpt-local serve not ready after {timeout} s")
