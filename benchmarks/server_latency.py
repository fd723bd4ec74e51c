"""Server benchmark: time from `rosgpt-local serve` to ready, and warm request latency.

    python benchmarks/server_latency.py [--requests 20]

Starts the real server as a subprocess on a free loopback port (default model), polls /healthz
until ready, then sends ROSGPT-style form posts to /rosgpt one after another (client-side wall
time, HTTP included) and writes benchmarks/results/server_latency.json.
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path

import requests

HERE = Path(__file__).resolve().parent
TEXTS = ["Go to the kitchen", "Turn left and roll forward 2 meters.", "Rotate clockwise by 45 degrees.",
         "go to the bathroom", "Move backward 15 meters at 20 km per hour"]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--requests", type=int, default=20)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    port = free_port()
    url = f"http://127.0.0.1:{port}"
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "rosgpt_local", "serve", "--port", str(port),
                             "--threads", str(args.threads)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        listening = None
        while True:
            if proc.poll() is not None:
                raise SystemExit(f"server exited: {proc.stderr.read().decode()[-2000:]}")
            try:
                h = requests.get(url + "/healthz", timeout=2).json()
                listening = listening or time.perf_counter() - t0
                if h["status"] == "ready":
                    break
                if h["status"] == "failed":
                    raise SystemExit(f"model failed to load: {h['error']}")
            except requests.ConnectionError:
                pass
            time.sleep(0.05)
        ready = time.perf_counter() - t0
        lat = []
        for i in range(args.requests):
            t = time.perf_counter()
            r = requests.post(url + "/rosgpt", data={"text_command": TEXTS[i % len(TEXTS)]}, timeout=120)
            lat.append((time.perf_counter() - t) * 1000)
            assert r.status_code == 200 and json.loads(r.json()["json"]) is not None, r.text
        res = {"cpus": os.cpu_count(), "torch_threads": args.threads, "serve_to_listening_s": round(listening, 2),
               "serve_to_ready_s": round(ready, 2), "model_load_s_reported": h["load_seconds"],
               "requests": args.requests, "latency_ms_p50": round(statistics.median(lat), 1),
               "latency_ms_p95": round(sorted(lat)[int(0.95 * (len(lat) - 1))], 1),
               "latency_ms_min": round(min(lat), 1), "texts": TEXTS}
    finally:
        proc.terminate()
        proc.wait(timeout=30)
    (HERE / "results").mkdir(exist_ok=True)
    (HERE / "results" / "server_latency.json").write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
