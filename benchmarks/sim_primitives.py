"""Simulator numbers: primitive accuracy and sim-speed ratio (sim seconds per wall second) for a
plan that visits every room. Single-threaded pure Python + pymunk. Writes results/sim_primitives.json
and docs/tour_every_room.png. Usage: python benchmarks/sim_primitives.py"""

from __future__ import annotations

import json
import math
import os
import time
from pathlib import Path

from rosgpt_local import load_world
from rosgpt_local.sim.executor import execute_plan
from rosgpt_local.sim.render import render_png

HERE = Path(__file__).resolve().parent
W = load_world()
FREE = (3.0, 2.0, 0.0)


def mv(d, fwd=True):
    return {"action": "move", "params": {"linear_speed": 0.5, "distance": d, "is_forward": fwd, "unit": "meter"}}


def rot(a, cw):
    return {"action": "rotate", "params": {"angular_velocity": 30, "angle": a, "is_clockwise": cw, "unit": "degrees"}}


def main():
    out = {"machine": {"cpus": os.cpu_count()}}
    r = execute_plan([mv(1.0)], W, start_pose=FREE)
    out["move_1m_error_m"] = abs(math.hypot(r.final_pose[0] - 3.0, r.final_pose[1] - 2.0) - 1.0)
    r = execute_plan([mv(2.5, False)], W, start_pose=(4.0, 2.0, 0.0))
    out["move_back_2.5m_error_m"] = abs(4.0 - r.final_pose[0] - 2.5)
    for a, cw in ((90, True), (90, False), (450, False)):
        r = execute_plan([rot(a, cw)], W, start_pose=FREE)
        out[f"rotate_{a}_{'cw' if cw else 'ccw'}_error_deg"] = abs(abs(math.degrees(r.final_pose[2])) - a)
    tour = [{"action": "go_to_goal", "params": {"location": {"type": "str", "value": p}}}
            for p in ["kitchen", "office", "bathroom", "bedroom", "dining room", "living room", "home"]]
    t = time.perf_counter()
    r = execute_plan(tour, W)
    wall = time.perf_counter() - t
    out.update(tour_ok=r.ok, tour_sim_s=round(r.sim_time, 1), tour_wall_s=round(wall, 3),
               tour_speedup=round(r.sim_time / wall, 1), tour_contacts=r.contacts,
               tour_min_clearance_m=round(r.min_clearance, 3))
    render_png(W, r, HERE.parent / "docs" / "tour_every_room.png")
    (HERE / "results").mkdir(exist_ok=True)
    (HERE / "results" / "sim_primitives.json").write_text(json.dumps(out, indent=2) + "\n")
    for k, v in out.items():
        print(f"{k}: {v}")


if __name__ == "__main__":
    main()
