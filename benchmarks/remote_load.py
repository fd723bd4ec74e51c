"""How many commands per second one model host gives a fleet: N robots, each a remote-backend
Translator in its own thread, sending dev-set commands to one OpenAI-compatible server.

    python benchmarks/remote_load.py --base-url http://HOST:PORT/v1 [--clients 4] [--commands 100]
                                     [--api-model NAME] [--start-server]

``--start-server`` starts ``rosgpt-local serve`` (tuned default) on loopback first, which is how
docs/fleet.md's CPU figure was measured; point ``--base-url`` at vLLM or llama.cpp's server on a
GPU host to measure that host the same way. Prints commands/s, per-command latency p50/p95 as
the robots saw it, valid % and actions outside the ontology; writes results/remote_load.json.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import threading
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from devset import load_dev  # noqa: E402
from metrics import percentile  # noqa: E402
from remote_backend import start_server  # noqa: E402
from run_benchmarks import machine  # noqa: E402

OUT = HERE / "results" / "remote_load.json"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--base-url", default=None)
    ap.add_argument("--api-model", default=None)
    ap.add_argument("--clients", type=int, default=4)
    ap.add_argument("--commands", type=int, default=100, help="in total, over all clients")
    ap.add_argument("--start-server", action="store_true")
    ap.add_argument("--threads", type=int, default=2, help="the started server's torch threads")
    a = ap.parse_args(argv)
    if (a.base_url is None) == (not a.start_server):
        ap.error("give exactly one of --base-url or --start-server")
    from rosgpt_local import Translator
    from rosgpt_local.backends.openai_backend import OpenAIBackend
    from rosgpt_local.errors import RosgptLocalError

    server = None
    if a.start_server:
        server, a.base_url = start_server(a.threads)
    try:
        texts = [r["text"] for r in load_dev()][: a.commands]
        robots = [Translator(backend=OpenAIBackend(a.base_url, a.api_model, timeout_s=120)) for _ in range(a.clients)]
        names = set(robots[0].ontology.action_names)
        robots[0].translate("turn left")   # warm the server
        recs: list[dict] = []
        lock = threading.Lock()
        todo = list(enumerate(texts))

        def robot(tr):
            while True:
                with lock:
                    if not todo:
                        return
                    _, text = todo.pop(0)
                t0 = time.perf_counter()
                try:
                    t = tr.translate(text)
                    ok, outside = t.valid, any(c["action"] not in names for c in t.commands or [])
                except RosgptLocalError:
                    ok, outside = False, False
                with lock:
                    recs.append({"ms": (time.perf_counter() - t0) * 1000, "valid": ok, "outside": outside})

        t0 = time.perf_counter()
        threads = [threading.Thread(target=robot, args=(tr,)) for tr in robots]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        wall = time.perf_counter() - t0
    finally:
        if server is not None:
            server.terminate()
            server.wait(timeout=30)
    lat = [r["ms"] for r in recs]
    res = {"machine": machine(), "server": "rosgpt-local serve, started here" if a.start_server else a.base_url,
           "clients": a.clients, "commands": len(recs), "wall_s": round(wall, 1),
           "commands_per_s": round(len(recs) / wall, 2), "latency_ms_p50": round(statistics.median(lat), 1),
           "latency_ms_p95": round(percentile(lat, 0.95), 1),
           "valid_rate": round(sum(r["valid"] for r in recs) / len(recs), 4),
           "outside_ontology": sum(r["outside"] for r in recs)}
    OUT.parent.mkdir(exist_ok=True)
    OUT.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    print(json.dumps({k: v for k, v in res.items() if k != "machine"}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
