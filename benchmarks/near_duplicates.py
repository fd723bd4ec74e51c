"""Near-duplicates between each shipped model's training texts and the rows it is measured on.

    python benchmarks/near_duplicates.py      # writes results/near_duplicates.json, prints a table

The generator drops any training text equal to a dev row or an evaluation command after
``heldout.leak_key`` (case, punctuation, number words). That misses a text that differs only in
a filler, a number or a place. Here each robot's training set is regenerated from its shipped
recipe (and checked against the recorded sha256), and every dev and blind row is compared at
three levels, each looser than the last:

- **exact**: ``leak_key`` equal (the generator's own rule: must be 0);
- **fillers**: also the ontology's fillers and politeness words left out ("um", "please");
- **abstract**: also every number as ``#`` and every place word of the world as ``@``, so "go 2 m
  to the kitchen" and "go 5 m to the office" are one text.

A row counted at the last level shares its whole wording with a training text, but not its values;
the counts say how much of a score could be recall of wording. Only counts and row ids are written
(no evaluation text). No model runs; about a minute on 2 cores (the regeneration).
"""

from __future__ import annotations

import hashlib
import json
import re
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

OUT = HERE / "results" / "near_duplicates.json"
ROBOTS = ("ground_robot", "uav", "robotic_arm")
LEVELS = ("exact", "fillers", "abstract")


def keys(text: str, onto) -> tuple[str, str, str]:
    """The three comparison forms of ``text`` (see the module docstring)."""
    from rosgpt_local.training.heldout import leak_key

    exact = leak_key(text)
    ph = onto.phrasing
    t = f" {exact} "
    for f in sorted({leak_key(x) for x in ph.get("fillers", [])} - {""}, key=len, reverse=True):
        t = t.replace(f" {f} ", " ")  # anywhere, as whole words
    for k, at_start in (("prefix", True), ("suffix", False)):
        for f in sorted({leak_key(x) for x in ph.get(k, [])} - {""}, key=len, reverse=True):
            if at_start and t.startswith(f" {f} ") or not at_start and t.endswith(f" {f} "):
                t = f" {t[len(f) + 1:]}" if at_start else f"{t[: -len(f) - 1]} "
    fillers = " ".join(t.split())
    t = f" {fillers} "
    for w in sorted((leak_key(w) for w in onto.world.all_place_words()), key=len, reverse=True):
        t = t.replace(f" {w} ", " @ ")
    abstract = " ".join(re.sub(r"^-?\d+(\.\d+)?$", "#", w) for w in t.split())
    return exact, fillers, abstract


def measure(robot: str) -> dict:
    from rosgpt_local import load_ontology
    from rosgpt_local.registry import default_model, recipe_parts, registry_entry
    from rosgpt_local.training.data import from_recipe
    from rosgpt_local.training.heldout import heldout_texts
    from rosgpt_local.training.train import data_jsonl
    from robot_devsets import load_robot_dev

    import devset

    model = default_model(robot)
    onto = load_ontology(robot)
    samples, verified = [], True
    for rec in recipe_parts(registry_entry(model)["recipe"]):  # a soup: every run's data
        part = from_recipe(rec["settings"], heldout_texts(require_eval=False))
        verified &= hashlib.sha256(data_jsonl(part).encode("utf-8")).hexdigest() == rec["data_sha256"]
        samples += part
    train = [set() for _ in LEVELS]
    for s in samples:
        for level, k in zip(train, keys(s.text, onto), strict=True):
            level.add(k)
    dev = devset.load_dev() if robot == "ground_robot" else load_robot_dev(robot)
    blind = [json.loads(x) for x in (HERE / "data" / f"{robot}_blind.jsonl").read_text(encoding="utf-8").splitlines()]
    out: dict = {"model": model, "training_texts": len(samples), "training_data_verified": verified}
    for name, rows in (("dev", dev), ("blind", blind)):
        hits = {lv: [] for lv in LEVELS}
        for r in rows:
            for lv, k, seen in zip(LEVELS, keys(r["text"], onto), train, strict=True):
                if k in seen:
                    hits[lv].append(r["id"])
        out[name] = {"rows": len(rows), **{lv: len(ids) for lv, ids in hits.items()},
                     "abstract_ids": hits["abstract"]}
    return out


def main() -> int:
    from run_benchmarks import machine

    t0 = time.perf_counter()
    res = {"machine": machine(), "robots": {r: measure(r) for r in ROBOTS}}
    res["seconds"] = round(time.perf_counter() - t0, 1)
    OUT.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    print("| robot | set | rows | exact | fillers | abstract |")
    for r, m in res["robots"].items():
        for s in ("dev", "blind"):
            x = m[s]
            print(f"| {r} | {s} | {x['rows']} | {x['exact']} | {x['fillers']} | {x['abstract']} |")
    print(f"wrote {OUT.relative_to(HERE.parent)} in {res['seconds']} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
