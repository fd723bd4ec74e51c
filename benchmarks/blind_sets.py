"""The blind sets, scored once: each robot's frozen blind rows on its default model and engine.

    python benchmarks/blind_sets.py --final [--threads 2]

``benchmarks/data/BLIND.md`` says why they exist: the dev sets are read and fixed during
development, these are not, so they measure wording nobody on the project wrote. This script is
the one run that reads their misses: it refuses to run without ``--final``, refuses a second run
once ``results/blind_sets.json`` exists (delete it deliberately, and say so in the commit, to score
models trained after a first scoring; the set's rows then count as seen), and checks that the sets
are the frozen ones first. Writes results/blind_sets.json: per robot the summary, the exact rate
per tag, the model and the commit that froze the sets; REPORT.md shows it beside the dev sets.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

OUT = HERE / "results" / "blind_sets.json"
DATA = HERE / "data"
ROBOTS = ("ground_robot", "uav", "robotic_arm")


def frozen() -> dict[str, str]:
    """The blind files and their frozen sha256 (data/blind.sha256); ValueError if one changed."""
    sums = dict(reversed(line.split()) for line in (DATA / "blind.sha256").read_text(encoding="utf-8").splitlines())
    for name, sha in sums.items():
        if hashlib.sha256((DATA / name).read_bytes()).hexdigest() != sha:
            raise ValueError(f"{name} is not the frozen blind set (blind.sha256): it must not change")
    return sums


def frozen_at() -> str | None:
    """The commit that froze the sets, as BLIND.md records it ("frozen in commit ...")."""
    m = re.search(r"frozen in commit ([0-9a-f]{7,40})", (DATA / "BLIND.md").read_text(encoding="utf-8"))
    return m.group(1) if m else None


def by_tag(records: list[dict], rows: list[dict]) -> dict[str, list[int]]:
    """[exact, rows] per tag."""
    out: dict[str, list[int]] = {}
    for rec, row in zip(records, rows, strict=True):
        for t in row["tags"]:
            n = out.setdefault(t, [0, 0])
            n[0] += bool(rec.get("exact"))
            n[1] += 1
    return dict(sorted(out.items()))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--final", action="store_true", help="this is the one scoring run (required)")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args(argv)
    if not a.final:
        print("blind_sets.py scores the blind sets once, with the models to be measured: pass --final "
              "(benchmarks/data/BLIND.md)", file=sys.stderr)
        return 2
    if OUT.exists():
        print(f"{OUT} exists: the blind sets were scored already; their rows count as seen from then on "
              "(benchmarks/data/BLIND.md)", file=sys.stderr)
        return 2
    sums = frozen()
    import torch

    torch.set_num_threads(a.threads)
    from metrics import summarise
    from run_benchmarks import Executability, machine, run_config

    from rosgpt_local import Translator

    rows = {r: [json.loads(x) for x in (DATA / f"{r}_blind.jsonl").read_text(encoding="utf-8").splitlines()]
            for r in ROBOTS}
    trs = {r: Translator(r, threads=a.threads) for r in ROBOTS}
    for tr in trs.values():
        tr.translate("stop")  # the prompt prefix cache, off the clock
    execs = {r: Executability(tr.ontology.world, tr.ontology) for r, tr in trs.items()}
    recs: dict[str, list[dict]] = {r: [] for r in ROBOTS}
    t0 = time.perf_counter()
    for i in range(max(map(len, rows.values()))):  # interleaved: row i of each robot
        for r, tr in trs.items():
            if i < len(rows[r]):
                row = dict(rows[r][i], source="own")  # our own words: the records keep the text
                recs[r].append(run_config(tr, "constrained", row, tr.ontology.world, execs[r]))
    res = {"machine": machine(), "frozen_at": frozen_at(), "sha256": sums,
           "models": {r: tr.backend.spec.name for r, tr in trs.items()},
           "robots": {r: {"summary": summarise(v), "by_tag": by_tag(v, rows[r]), "records": v} for r, v in recs.items()},
           "seconds": round(time.perf_counter() - t0, 1)}
    OUT.parent.mkdir(exist_ok=True)
    OUT.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    for r, v in res["robots"].items():
        print(f"{r:12s} blind exact {v['summary']['exact_accuracy']:.3f} ({v['summary']['n']} rows)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
