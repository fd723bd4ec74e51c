"""The remote backend against a second server, beside the local path, on the dev set.

    python benchmarks/remote_backend.py [--every 1] [--threads 2]

Starts ``rosgpt-local serve`` (the tuned default model) as a second process on loopback, then, in
this process, interleaved row by row on the same dev rows: the remote path
(``Translator(backend=OpenAIBackend(url))``: our prompt and decode schema over /v1, parsing,
grounding, conversion and validation here) and the local path (the default Translator). Prints,
and writes to results/remote_backend.json (REPORT.md shows it): validity, actions outside the
ontology, exact accuracy, latency p50/p95 (the remote figure includes HTTP and the server's
queue), answers that differ between the two, and the HTTP requests and retries made.
"""

from __future__ import annotations

import argparse
import json
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

from devset import load_dev  # noqa: E402
from metrics import exact_match, percentile  # noqa: E402
from run_benchmarks import machine  # noqa: E402

OUT = HERE / "results" / "remote_backend.json"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(threads: int) -> tuple[subprocess.Popen, str]:
    import requests

    port = _free_port()
    p = subprocess.Popen([sys.executable, "-m", "rosgpt_local", "serve", "--port", str(port), "--threads",
                          str(threads)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT)
    url = f"http://127.0.0.1:{port}"
    t0 = time.time()
    while time.time() - t0 < 300:
        try:
            if requests.get(url + "/healthz", timeout=2).json()["status"] == "ready":
                return p, url + "/v1"
        except requests.ConnectionError:
            pass
        if p.poll() is not None:
            raise SystemExit("the server exited while loading")
        time.sleep(0.2)
    raise SystemExit("the server did not become ready in 300 s")


def summary(recs: list[dict]) -> dict:
    lat = [r["latency_ms"] for r in recs]
    n = len(recs)
    return {"n": n, "valid_rate": round(sum(r["valid"] for r in recs) / n, 4),
            "outside_ontology": sum(r["outside"] for r in recs), "errors": sum(r["error"] is not None for r in recs),
            "exact_accuracy": round(sum(r["exact"] for r in recs) / n, 4),
            "latency_ms_p50": round(statistics.median(lat), 1), "latency_ms_p95": round(percentile(lat, 0.95), 1)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--every", type=int, default=1, help="every k-th dev row (default 1: all)")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args(argv)
    import torch

    from rosgpt_local import Translator
    from rosgpt_local.backends.openai_backend import OpenAIBackend
    from rosgpt_local.errors import RosgptLocalError

    torch.set_num_threads(a.threads)
    dev = [r for i, r in enumerate(load_dev()) if i % a.every == 0]
    server, url = start_server(a.threads)
    try:
        backend = OpenAIBackend(url, timeout_s=60)
        remote, local = Translator(backend=backend), Translator(threads=a.threads)
        names = set(local.ontology.action_names)
        for tr in (remote, local):   # warm both (prompt caches, the int8 drafter) before timing
            tr.translate("move forward 1 meter")
            tr.translate("turn left")
        recs: dict[str, list[dict]] = {"remote": [], "local": []}
        differ = []
        for i, row in enumerate(dev):
            got = {}
            for name, tr in (("remote", remote), ("local", local)):
                t0 = time.perf_counter()
                try:
                    t = tr.translate(row["text"])
                    commands, valid, error = t.commands, t.valid, None
                except RosgptLocalError as e:
                    commands, valid, error = None, False, str(e)
                ms = (time.perf_counter() - t0) * 1000
                outside = any(c.get("action") not in names for c in commands or [])
                recs[name].append({"valid": valid, "outside": outside, "error": error, "latency_ms": ms,
                                   "exact": bool(valid and exact_match(commands, row, local.ontology.world))})
                got[name] = commands
            if got["remote"] != got["local"]:
                differ.append({"text": row["text"], "remote": got["remote"], "local": got["local"]})
            if (i + 1) % 25 == 0:
                print(f"{i + 1}/{len(dev)}", file=sys.stderr)
    finally:
        server.terminate()
        server.wait(timeout=30)
    res = {"machine": machine(), "every": a.every, "server": "rosgpt-local serve (tuned default, engine fast), "
           "a second process on loopback", "remote": summary(recs["remote"]), "local": summary(recs["local"]),
           "answers_differ": len(differ), "differ": differ[:20], "http_requests": backend.requests,
           "http_retries": backend.retried}
    res["ratio_p50_remote_over_local"] = round(res["remote"]["latency_ms_p50"] / res["local"]["latency_ms_p50"], 2)
    OUT.parent.mkdir(exist_ok=True)
    OUT.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    print(json.dumps({k: v for k, v in res.items() if k != "differ"}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
