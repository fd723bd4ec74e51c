"""Quick translator benchmark: accuracy on the ROSGPT paper's example commands (labelled below)
for constrained and free decoding with the same model and prompt, latency over >= 20 commands,
peak RSS, and cold start (a fresh process, start -> first result). Prints numbers and writes
benchmarks/results/quick_translate.json. Usage: python benchmarks/quick_translate.py [--no-cold]

Labelling rules used for the gold lists: unspecified speeds take the ontology defaults (0.5 m/s,
30 deg/s); "turn left/right" is 90 degrees; an unspecified turn direction is counterclockwise
(the ontology default); duration-only commands keep distance/angle null; parts outside the
ontology are dropped; "home" is the docking station.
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


def M(d=None, fwd=True, v=0.5, t=None):
    p = {"is_forward": fwd, "distance": d}
    if t is not None:
        p["duration"] = t
    p.update(linear_speed=v, unit="meter")
    return {"action": "move", "params": p}


def R(a=None, cw=False, w=30, t=None):
    p = {"is_clockwise": cw, "angle": a}
    if t is not None:
        p["duration"] = t
    p.update(angular_velocity=w, unit="degrees")
    return {"action": "rotate", "params": p}


def G(place):
    return {"action": "go_to_goal", "params": {"location": {"type": "str", "value": place}}}


PAPER_GOLD = [
    ("Move 1 meter forward for two seconds.", [M(1, v=0.5, t=2)]),
    ("Rotate clockwise by 45 degrees.", [R(45, True)]),
    ("Turn right and move forward for 3 meters.", [R(90, True), M(3)]),
    ("Go to the kitchen and stop.", [G("kitchen")]),
    ("Move forward for 1 meter at a speed of 0.5 meters per second.", [M(1, v=0.5)]),
    ("Rotate 60 degree in clockwise direction at 10 degrees per second and make pizza.", [R(60, True, 10)]),
    ("Hey robot, I want you to go to the living room.", [G("living room")]),
    ("move 10 meter away and take some picture then rotate", [M(10), R(90)]),
    ("Move 2.4 meters for 2 seconds", [M(2.4, v=1.2, t=2)]),
    ("Move backward 15 meters at 20 km per hour", [M(15, False, 5.5556)]),
    ("go to the bathroom", [G("bathroom")]),
    ("Go straight for 3 meters, then turn right and move for 2 meters.", [M(3), R(90, True), M(2)]),
    ("go to the living room, rotate in place for 5 seconds, drink some water and go back home.",
     [G("living room"), R(None, t=5), G("docking station")]),
    ("hello my robot, would you go to the bedroom, check if there is someone and get back to the kitchen. "
     "when you reach the kitchen, rotate for 2 seconds.", [G("bedroom"), G("kitchen"), R(None, t=2)]),
    ("move backward for 2 meter then rotate 20 second unlike the earth around the sun.",
     [M(2, False), R(None, True, t=20)]),
]


def same(a, b) -> bool:
    """Exact sequence match; numbers within 1% (or 0.01 absolute)."""
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, bool) or isinstance(b, bool):
        return a is b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return abs(a - b) <= max(0.01, 0.01 * abs(b))
    return a == b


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
    extra = [line.strip() for line in (HERE.parent.parent / "shared/data/rosgpt_eval/ground_robot_commands.txt")
             .read_text().splitlines()[:25:5]] if (HERE.parent.parent / "shared").exists() else []
    for mode in ("constrained", "free"):
        rows, lat = [], []
        for text, gold in PAPER_GOLD:
            r = tr.translate(text, mode=mode)
            lat.append(r.latency_ms)
            rows.append({"text": text, "ok": r.valid and same(r.commands, gold), "valid": r.valid,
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
            print(f"   {'OK ' if r['ok'] else 'bad'} {r['status']:16s} {r['text'][:60]}")
    print(f"peak RSS {results['peak_rss_mb']} MB; cold start {results.get('cold_start_seconds')} s; "
          f"in-process load {results['load_seconds_in_process']} s")


if __name__ == "__main__":
    main()
