"""ROS end-to-end latency: a text on /text_cmd -> the JSON on /voice_cmd -> the first non-zero twist
on cmd_vel, in a real ROS 1 graph (roscore, simulated base, executor, translator on the default
model), the same graph the integration test builds. Writes benchmarks/results/ros_latency.json.

    python benchmarks/ros_latency.py [--runs 5]      # needs .venv-ros (make ros-setup)
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from tests.ros.test_ros1_integration import Graph, _free_port  # noqa: E402  (one graph builder)

TEXTS = ["Go to the kitchen", "Go to the living room", "Rotate clockwise by 45 degrees.",
         "go to the bedroom", "Go to the dining room"]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        g = Graph(Path(tmp))
        try:
            g.start("roscore", ["roscore", "-p", str(g.port)])
            g.wait_master()
            g.node("sim-robot")
            g.node("executor")
            rest = _free_port()
            g.node("translator", f"_port:={rest}", "_threads:=2")
            runs = []
            for i in range(args.runs):
                out = g.probe("text", TEXTS[i % len(TEXTS)], "--rest-port", str(rest))
                runs.append({"text": TEXTS[i % len(TEXTS)], "voice_cmd_s": out["voice"][0]["t"],
                             "first_nonzero_twist_s": out["first_nonzero_twist_s"],
                             "ok": out["status"][-1]["report"].get("ok"),
                             "voice_cmd": json.loads(out["voice"][0]["data"]),
                             "steps": [(x["action"], x["status"], x["message"]) for x in out["status"][-1]["report"]["steps"]]})
                print(runs[-1], file=sys.stderr)
        finally:
            g.stop()
    first = [r["first_nonzero_twist_s"] for r in runs if r["first_nonzero_twist_s"] is not None]
    res = {"runs": runs, "first_nonzero_twist_s_p50": round(statistics.median(first), 3),
           "voice_cmd_s_p50": round(statistics.median(r["voice_cmd_s"] for r in runs), 3), "torch_threads": 2}
    (HERE / "results" / "ros_latency.json").write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
