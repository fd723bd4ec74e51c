"""ROSGPT's other robots under the grammar: the UAV's and the robotic arm's evaluation commands,
translated constrained by each robot's own ontology file.

    python benchmarks/robots_stress.py [--every 1] [--threads 2]

Every line of both files, so no accuracy (that is robots_accuracy.py, on the labelled rows):
validity, actions outside the ontology, errors, latency. One process, the two robots interleaved
line by line, each on the model ``--robot`` picks by default (its own tuned model).
Writes results/robots_stress.json (partial results every 50 lines, so a cut-off run keeps
them); REPORT.md shows it.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from devset import eval_dir  # noqa: E402
from metrics import percentile  # noqa: E402
from run_benchmarks import machine  # noqa: E402

OUT = HERE / "results" / "robots_stress.json"
FILES = {"uav": "uav_commands.txt", "robotic_arm": "robotic_arm_commands.txt"}


def summary(recs: list[dict], total: int, every: int) -> dict:
    lat = [r["latency_ms"] for r in recs if r["latency_ms"] is not None]
    return {
        "lines_in_file": total,
        "every": every,
        "inputs": len(recs),
        "valid": sum(r["valid"] for r in recs),
        "outside_ontology": sum(r["outside"] for r in recs),
        "errors": sum(r["error"] is not None for r in recs),
        "empty": sum(r["steps"] == 0 for r in recs),
        "steps_mean": round(sum(r["steps"] for r in recs) / max(1, len(recs)), 2),
        "p50_ms": round(percentile(lat, 0.5) or 0, 1),
        "p95_ms": round(percentile(lat, 0.95) or 0, 1),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--every", type=int, default=1, help="every k-th line of each file (default all)")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args(argv)
    import torch

    from rosgpt_local import Translator

    torch.set_num_threads(a.threads)
    lines = {r: [x for x in (eval_dir() / f).read_text(encoding="utf-8").splitlines() if x.strip()]
             for r, f in FILES.items()}
    trs = {r: Translator(r, threads=a.threads) for r in FILES}  # each on the model --robot picks
    for tr in trs.values():
        tr.translate("stop")                                   # warm-up off the clock
    recs: dict[str, list[dict]] = {r: [] for r in FILES}
    res = {"machine": machine(), "models": {r: tr.backend.spec.name for r, tr in trs.items()},
           "prompts": {r: "short, trained" if not tr.few_shot else "few-shot" for r, tr in trs.items()}}
    t0 = time.perf_counter()
    n = max(len(v) for v in lines.values())
    for i in range(0, n, a.every):
        for r, tr in trs.items():
            if i >= len(lines[r]):
                continue
            names = set(tr.ontology.action_names)
            try:
                t = tr.translate(lines[r][i])
                cmds = t.commands or []
                tr.compiled.validate_wire(cmds)
                recs[r].append({"line": i + 1, "valid": t.valid, "steps": len(cmds), "error": None,
                                "outside": sum(c.get("action") not in names for c in cmds),
                                "latency_ms": t.latency_ms})
            except Exception as e:  # noqa: BLE001 - counted, and the run goes on
                recs[r].append({"line": i + 1, "valid": False, "steps": 0, "outside": 0, "latency_ms": None,
                                "error": f"{type(e).__name__}: {e}"})
        if (i // a.every) % 50 == 49 or i + a.every >= n:
            res["robots"] = {r: summary(v, len(lines[r]), a.every) for r, v in recs.items()}
            res["errors"] = {r: [x for x in v if x["error"]][:10] for r, v in recs.items()}
            res["seconds"] = round(time.perf_counter() - t0, 1)
            OUT.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
            print(f"  line {i + 1}/{n}  {res['seconds']:.0f} s", file=sys.stderr)
    print(json.dumps(res["robots"], indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
