"""A robot's dev set on several models side by side: is a candidate better than the shipped one?

    python benchmarks/robot_candidates.py --robot robotic_arm --model NAME [--model NAME ...]

``robots_accuracy.py`` scores each robot's *default* model in four configurations; this scores
the robot's default and each ``--model`` (registry names; a candidate not shipped is served from
a user models folder, ``ROSGPT_LOCAL_MODELS``), constrained, on every dev row of the robot,
interleaved row by row in one process, and says which rows each got right that the default did
not and the reverse, by id. A candidate that wins here is shipped and then measured by
``robots_accuracy.py`` as every model is; this file only decides. Writes
results/robot_candidates_<robot>.json (or ``--out``: a later round keeps the earlier decision's
file) with each model's recipe, so that a candidate left unshipped can be rebuilt from the results
alone.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from metrics import summarise  # noqa: E402
from robot_devsets import ROBOTS, load_robot_dev  # noqa: E402
from run_benchmarks import Executability, machine, run_config  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--robot", required=True, choices=sorted(ROBOTS))
    ap.add_argument("--model", action="append", required=True, help="a candidate model (repeatable)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", type=Path, default=None,
                    help="results file (default results/robot_candidates_<robot>.json; a later round its own)")
    a = ap.parse_args(argv)
    import torch

    torch.set_num_threads(a.threads)
    from phenomena import recipe

    from rosgpt_local import Translator
    from rosgpt_local.registry import default_model

    rows = load_robot_dev(a.robot)
    if rows.missing:
        print(f"warning: {rows.missing} rows left out without the evaluation data", file=sys.stderr)
    models = [default_model(a.robot), *(m for m in a.model if m != default_model(a.robot))]
    trs = {m: Translator(a.robot, m, threads=a.threads) for m in models}
    for tr in trs.values():
        tr.translate("stop")  # the prompt prefix cache, off the clock
    onto = next(iter(trs.values())).ontology
    execute = Executability(onto.world, onto)
    recs: dict[str, list[dict]] = {m: [] for m in models}
    t0 = time.perf_counter()
    for row in rows:
        for m, tr in trs.items():
            recs[m].append(run_config(tr, "constrained", row, onto.world, execute))
    right = {m: {r["id"] for r in v if r["exact"]} for m, v in recs.items()}
    shipped = models[0]
    res = {"machine": machine(), "robot": a.robot, "rows": len(rows), "default": shipped,
           "models": {m: {"summary": summarise(v), "recipe": recipe(m),
                          "gained": sorted(right[m] - right[shipped]), "lost": sorted(right[shipped] - right[m]),
                          "records": v} for m, v in recs.items()},
           "seconds": round(time.perf_counter() - t0, 1)}
    out = a.out or HERE / "results" / f"robot_candidates_{a.robot}.json"
    out.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    for m, r in res["models"].items():
        s = r["summary"]
        print(f"{m}: exact {s['exact_accuracy']:.3f} of {s['n']}, valid {s['schema_valid_rate']:.3f}; "
              f"gained {len(r['gained'])} {r['gained']}, lost {len(r['lost'])} {r['lost']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
