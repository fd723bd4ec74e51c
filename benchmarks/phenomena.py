"""The ground robot's phenomena dev set: how people really talk, scored per phenomenon.

    python benchmarks/phenomena.py [--model NAME ...] [--threads 2]

The ground dev set (228 rows) has no repetition, no self-correction, no return home, no place left
behind: it cannot see what the phenomena training (``training/phenomena.py``) is for.
``data/ground_robot_phenomena.jsonl`` (46 rows, written for it in December 2026, after the
generator learned the phenomena and before any model was run on it) has each of them: repetition,
correction, return, leave, long_sequence, mixed, speech, ordering. It is a dev set, not a blind
one: its author wrote the generator's phrasing too, so it measures that the phenomena were learned
in words near the generator's, not how unseen wording fares (that is what the blind sets are for).

Each ``--model`` (default: the ground robot's default model) translates every row, the models
interleaved row by row on the default engine, and is scored as the dev sets are
(``metrics.exact_match``); ``--dev`` scores the ground dev set too, in the same run, so that a
candidate model's gain here and its cost on ordinary commands are read side by side. Writes
results/phenomena.json.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

DATA = HERE / "data" / "ground_robot_phenomena.jsonl"
OUT = HERE / "results" / "phenomena.json"


def load_rows(path: Path = DATA) -> list[dict]:
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]


def recipe(model: str) -> str | None:
    """How a registry model was trained (its ``recipe.command``), so that a candidate scored here
    and not shipped can be rebuilt from the results alone."""
    from rosgpt_local.registry import registry_entry

    return ((registry_entry(model) or {}).get("recipe") or {}).get("command")


def by_tag(records: list[dict]) -> dict[str, list[int]]:
    """Per tag: [exact, rows]."""
    out: dict[str, list[int]] = {}
    for r in records:
        for t in r["tags"]:
            out.setdefault(t, [0, 0])
            out[t][0] += int(r["exact"])
            out[t][1] += 1
    return dict(sorted(out.items()))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", action="append", help="a model to score (repeatable; default: the default model)")
    ap.add_argument("--dev", action="store_true", help="score the ground dev set too (228 rows)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", type=Path, default=OUT,
                    help="results file (default results/phenomena.json, which REPORT.md shows; a later candidate its own)")
    a = ap.parse_args(argv)
    import torch

    torch.set_num_threads(a.threads)
    from metrics import summarise
    from run_benchmarks import Executability, machine, run_config

    from rosgpt_local import Translator
    from rosgpt_local.registry import default_model

    rows = load_rows()
    models = a.model or [default_model("ground_robot")]
    trs = {m: Translator("ground_robot", m, threads=a.threads) for m in models}
    for tr in trs.values():
        tr.translate("stop")  # the prompt prefix cache, off the clock
    world = next(iter(trs.values())).ontology.world
    execute = Executability(world)
    recs: dict[str, list[dict]] = {m: [] for m in models}
    dev_recs: dict[str, list[dict]] = {m: [] for m in models}
    t0 = time.perf_counter()
    for row in rows:
        for m, tr in trs.items():
            rec = run_config(tr, "constrained", row, world, execute)
            rec.update(tags=row["tags"], text=row["text"])
            recs[m].append(rec)
    if a.dev:
        from devset import load_dev

        for row in load_dev():
            for m, tr in trs.items():
                dev_recs[m].append(run_config(tr, "constrained", row, world, execute))
    res = {"machine": machine(), "rows": len(rows), "data": DATA.name,
           "models": {m: {"summary": summarise(v), "by_tag": by_tag(v), "records": v, "recipe": recipe(m),
                          **({"dev": summarise(dev_recs[m]), "dev_missed": [r["id"] for r in dev_recs[m]
                                                                           if not r["exact"]]} if a.dev else {})}
                      for m, v in recs.items()},
           "seconds": round(time.perf_counter() - t0, 1)}
    a.out.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    for m, r in res["models"].items():
        tags = ", ".join(f"{t} {a}/{n}" for t, (a, n) in r["by_tag"].items())
        dev = f"; dev set exact {r['dev']['exact_accuracy']:.3f} of {r['dev']['n']}" if "dev" in r else ""
        print(f"{m}: exact {r['summary']['exact_accuracy']:.3f} of {len(rows)}{dev}; {tags}")
    misses = Counter(t for r in recs[models[0]] if not r["exact"] for t in r["tags"])
    print("misses by tag (first model):", dict(misses))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
