"""Would two model threads on one set of weights serve more commands per second than one?
(issue 28 item 3, before batching). The second Translator shares the first one's weights
(``Translator(share=...)``: its own caches and int8 copy, ~280 MB), each runs in its own Python
thread with one intra-op thread (torch's ops release the GIL; the decoding loop's Python does
not), against one Translator with two intra-op threads translating the same rows in turn.
An untimed pass over the rows first (the grammar walk's caches), then rounds that alternate the
two configurations; the dev set's first ``--rows`` rows (texts of our own and evaluation rows by
reference: only counts and times are written); answers compared with the untimed pass's.

    python benchmarks/two_workers.py [--rows 60] [--rounds 2]

Writes results/two_workers.json.
"""

from __future__ import annotations

import argparse
import json
import sys
import threading
import time
from pathlib import Path

import torch

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from devset import load_dev  # noqa: E402
from run_benchmarks import machine  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rows", type=int, default=60)
    ap.add_argument("--rounds", type=int, default=2)
    a = ap.parse_args()
    from rosgpt_local import Translator

    texts = [r["text"] for r in load_dev()][: a.rows]
    torch.set_num_threads(2)
    one = Translator()
    two = Translator(share=one.backend)
    for tr in (one, two):  # warm: the prompt cache and the int8 copy
        tr.translate("go to the kitchen")
        tr.translate("turn left")

    def in_turn() -> tuple[float, list]:
        torch.set_num_threads(2)
        t = time.perf_counter()
        got = [one.translate(x).raw for x in texts]
        return time.perf_counter() - t, got

    def two_threads() -> tuple[float, list]:
        torch.set_num_threads(1)
        half, out = len(texts) // 2, {}

        def run(tr, key, part):
            out[key] = [tr.translate(x).raw for x in part]

        jobs = [threading.Thread(target=run, args=(one, 0, texts[:half])),
                threading.Thread(target=run, args=(two, 1, texts[half:]))]
        t = time.perf_counter()
        for j in jobs:
            j.start()
        for j in jobs:
            j.join()
        return time.perf_counter() - t, out[0] + out[1]

    res: dict = {"machine": machine(), "rows": len(texts), "rounds": []}
    _, ref = in_turn()  # untimed: the grammar walk's per-state caches fill on a first pass over the rows
    for _ in range(a.rounds):
        (s1, a1), (s2, a2) = in_turn(), two_threads()
        res["rounds"].append({"one_worker_2_threads_s": round(s1, 2), "two_workers_1_thread_s": round(s2, 2),
                              "differ": sum(x != y for x, y in zip(a2, ref, strict=True))
                              + sum(x != y for x, y in zip(a1, ref, strict=True))})
    s1 = sum(r["one_worker_2_threads_s"] for r in res["rounds"])
    s2 = sum(r["two_workers_1_thread_s"] for r in res["rounds"])
    n = len(texts) * a.rounds
    res.update(one_worker_per_s=round(n / s1, 2), two_workers_per_s=round(n / s2, 2), ratio=round(s1 / s2, 2))
    print(json.dumps({k: v for k, v in res.items() if k != "machine"}, indent=1))
    (HERE / "results" / "two_workers.json").write_text(json.dumps(res, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
