"""How well ``rosgpt_local.dropped`` reports what was not done, on the three dev sets.

    python benchmarks/dropped_parts.py      # writes results/dropped_parts.json, prints a table

The pass is given each row's gold steps (the wire commands written back in the decode format), so
this measures the pass itself, not the model. Per robot:

- **reported**: of the rows whose text has a part outside the ontology or asks for nothing
  (tags ``out_of_ontology``, ``nothing``), the share with at least one part reported;
- **silent**: of the other rows (every part is a step), the share with nothing reported: a report
  there is a false alarm.

No model runs; a second or two on 2 cores.
"""

from __future__ import annotations

import json
import sys
import time
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

OUT = HERE / "results" / "dropped_parts.json"
ROBOTS = ("ground_robot", "uav", "robotic_arm")
OUTSIDE = {"out_of_ontology", "nothing"}


def decoded(onto, commands: list[dict]) -> list[dict]:
    """Wire commands in the decode format, as the model would have written them: quantities in
    the wire unit ("17.8816 m/s"), the first word of a bool, a place by its name."""
    steps = []
    for c in commands:
        action = onto.action(c["action"])
        params = c["params"]
        step: dict = {"action": action.name}
        for p in action.params:
            if p.type == "const":
                continue
            v = params.get(p.name)
            v = v.get("value") if isinstance(v, dict) else v
            if v is None:
                step[p.key] = None
            elif p.type == "quantity":
                step[p.key] = f"{v} {p.unit_symbol}"
            elif p.type == "bool":
                step[p.key] = p.words[bool(v)][0]
            elif p.type == "place":
                step[p.key] = onto.world.resolve(str(v)).name
            else:
                step[p.key] = str(v)
        steps.append(step)
    return steps


def main() -> int:
    from devset import load_dev
    from robot_devsets import load_robot_dev
    from run_benchmarks import machine

    from rosgpt_local import load_ontology
    from rosgpt_local.dropped import dropped_parts

    res: dict = {"machine": machine(), "robots": {}}
    t0 = time.perf_counter()
    for robot in ROBOTS:
        onto = load_ontology(robot)
        rows = load_dev() if robot == "ground_robot" else load_robot_dev(robot)
        outside, inside, reasons = [], [], Counter()
        examples = []
        for row in rows:
            parts = dropped_parts(onto, row["text"], decoded(onto, row["gold"] or []))
            reasons.update(d.reason for d in parts)
            (outside if OUTSIDE & set(row.get("tags", [])) else inside).append(bool(parts))
            if parts and not OUTSIDE & set(row.get("tags", [])):
                examples.append({"id": row["id"], "dropped": [d.to_dict() for d in parts]})
        res["robots"][robot] = {
            "rows": len(rows),
            "outside_rows": len(outside),
            "reported": round(sum(outside) / max(1, len(outside)), 4),
            "inside_rows": len(inside),
            "silent": round(1 - sum(inside) / max(1, len(inside)), 4),
            "reasons": dict(reasons),
            "false_alarms": examples,  # ids only with our own words' reasons: no evaluation text stored
        }
    res["seconds"] = round(time.perf_counter() - t0, 2)
    for r in res["robots"].values():
        for ex in r["false_alarms"]:
            for d in ex["dropped"]:
                d.pop("text")  # the part is evaluation text (no licence): keep only the reason
    OUT.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    print(f"{'robot':12s} {'outside rows':>12s} {'reported':>9s} {'other rows':>10s} {'silent':>7s}")
    for robot, r in res["robots"].items():
        print(f"{robot:12s} {r['outside_rows']:12d} {r['reported']:9.3f} {r['inside_rows']:10d} {r['silent']:7.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
