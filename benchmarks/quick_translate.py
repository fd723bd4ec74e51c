"""Quick translator benchmark: accuracy on the ROSGPT paper's example commands (labelled below)
for constrained and free decoding with the same model and prompt, latency over >= 20 commands,
peak RSS, and cold start (a fresh process, start -> first result). Prints numbers and writes
benchmarks/results/quick_translate.json. Usage: python benchmarks/quick_translate.py [--no-cold]

The gold lists are the dev set's (benchmarks/devset.py, labelling rules in its docstring).
"""

from __future__ import annotations

import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


sys.path.insert(0, str(HERE))
from devset import eval_dir, load_dev  # noqa: E402  (the labels live in one place: the dev set)
from metrics import exact_match  # noqa: E402


def same(pred, gold) -> bool:
    """Exact sequence match under the dev set's tolerances (metrics.py)."""
    return exact_match(pred, {"gold": gold})


def cold_start() -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "rosgpt_local", "translate", "go to the kitchen"], check=True,
                   capture_output=True, cwd=HERE.parent)
    return time.perf_counter() - t


def main():
    import torch

    from rosgpt_local import Translator

    t0 = time.perf_counter()
    tr = Translator(threads=2)
    tr.constraint
    load_s = time.perf_counter() - t0
    results = {"machine": {"cpus": os.cpu_count(), "torch_threads": torch.get_num_threads(),
                           "python": platform.python_version(), "torch": torch.__version__},
               "load_seconds_in_process": round(load_s, 2), "modes": {}}
    f = eval_dir() / "ground_robot_commands.txt"
    extra = [line.strip() for line in f.read_text().splitlines()[:25:5]] if f.exists() else []
    paper = [r for r in load_dev() if r["source"] == "paper"]   # without the evaluation data: 13 of 15
    for mode in ("constrained", "free"):
        rows, lat = [], []
        for row in paper:
            r = tr.translate(row["text"], mode=mode)
            lat.append(r.latency_ms)
            # a paper quote that is an evaluation line is named by its id only (the file has no licence)
            rows.append({"id": row["id"], **({} if "line" in row else {"text": row["text"]}),
                         "ok": r.valid and same(r.commands, row["gold"]), "valid": r.valid,
                         "status": r.status, "commands": r.commands, "tokens": r.output_tokens})
        for text in extra:
            lat.append(tr.translate(text, mode=mode).latency_ms)
        lat.sort()
        results["modes"][mode] = {
            "exact_accuracy": sum(r["ok"] for r in rows) / len(rows),
            "valid_rate": sum(r["valid"] for r in rows) / len(rows),
            "statuses": {s: sum(r["status"] == s for r in rows) for s in {r["status"] for r in rows}},
            "latency_ms_p50": round(statistics.median(lat), 1),
            "latency_ms_p95": round(lat[int(0.95 * (len(lat) - 1))], 1),
            "n_latency": len(lat), "rows": rows,
        }
    results["peak_rss_mb"] = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)
    if "--no-cold" not in sys.argv:
        results["cold_start_seconds"] = round(cold_start(), 2)
    (HERE / "results").mkdir(exist_ok=True)
    (HERE / "results" / "quick_translate.json").write_text(json.dumps(results, indent=2) + "\n")
    print(f"machine: {results['machine']}")
    for mode, m in results["modes"].items():
        print(f"{mode:12s} exact {m['exact_accuracy']:.0%}  valid {m['valid_rate']:.0%}  "
              f"p50 {m['latency_ms_p50']} ms  p95 {m['latency_ms_p95']} ms (n={m['n_latency']})  {m['statuses']}")
        for r in m["rows"]:
            print(f"   {'OK ' if r['ok'] else 'bad'} {r['status']:16s} {r.get('text', r['id'])[:60]}")
    print(f"peak RSS {results['peak_rss_mb']} MB; cold start {results.get('cold_start_seconds')} s; "
          f"in-process load {results['load_seconds_in_process']} s")


if __name__ == "__main__":
    main()
