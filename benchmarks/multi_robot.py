"""One server for three robots against three servers: memory, the first request of each robot
(its model's load), and the latency of warm requests that switch robots against ones that do not.

    python benchmarks/multi_robot.py [--rounds 6]

Part A starts one `rosgpt-local serve` (default robot: the ground robot) and sends each other
robot its first text (`/api/translate` with `robot`: the model loads then), then ``rounds`` rounds
of the three robots' texts, interleaved so that every request switches robot, and the same texts
grouped by robot (no switch); twice: as served by default (the other robots' adapters applied at
run time over the ground model's weights) and with `--separate-models` (each robot its own merged
model), and the two must give the same answers. Part B starts three servers, one per robot
(`--robot`), and sends each its robot's texts. Part C, in this process, puts the cost of applying
an adapter at run time apart from the server's: the UAV's and the arm's dev rows of our own
(robot_devsets.py), translated by the robot's own merged model and by the same adapter over the
ground model's weights, interleaved row by row; latency per row, and the rows whose answers differ. Memory is each server process's peak resident set (VmHWM) and its
resident set at the end (VmRSS), from /proc. The texts are our own, none from an evaluation set.
Writes benchmarks/results/multi_robot.json.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

import requests

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from run_benchmarks import machine  # noqa: E402
from server_latency import free_port  # noqa: E402

TEXTS = {
    "ground_robot": ["go to the kitchen", "turn left and move forward 2 meters", "back up one meter"],
    "uav": ["take off to 20 meters", "hover for 5 seconds", "land the drone"],
    "robotic_arm": ["open the gripper", "extend the arm by 10 centimeters", "grip with 5 newtons for 2 seconds"],
}


def memory(pid: int) -> dict:
    status = Path(f"/proc/{pid}/status").read_text().splitlines()
    kb = {ln.split(":")[0]: int(ln.split()[1]) for ln in status if ln.startswith(("VmRSS", "VmHWM"))}
    return {"rss_mb": round(kb["VmRSS"] / 1024, 1), "peak_mb": round(kb["VmHWM"] / 1024, 1)}


class Server:
    def __init__(self, *extra: str, threads: int = 2):
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        t0 = time.perf_counter()
        cmd = [sys.executable, "-m", "rosgpt_local", "serve", "--port", str(self.port), "--threads", str(threads)]
        self.proc = subprocess.Popen([*cmd, *extra], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        while True:
            if self.proc.poll() is not None:
                raise SystemExit(f"server {extra} exited")
            try:
                if requests.get(self.url + "/healthz", timeout=2).json()["status"] == "ready":
                    break
            except requests.ConnectionError:
                pass
            time.sleep(0.05)
        self.ready_s = round(time.perf_counter() - t0, 2)

    def ask(self, text: str, robot: str | None = None) -> tuple[float, list]:
        t0 = time.perf_counter()
        r = requests.post(self.url + "/api/translate", json={"text": text, "robot": robot}, timeout=300)
        r.raise_for_status()
        return (time.perf_counter() - t0) * 1000, [c["action"] for c in r.json()["commands"]]

    def stop(self) -> dict:
        mem = memory(self.proc.pid)
        self.proc.terminate()
        self.proc.wait(30)
        return mem


def _stats(ms: list[float]) -> dict:
    qs = statistics.quantiles(ms, n=20) if len(ms) > 1 else [ms[0]] * 19
    return {"n": len(ms), "p50_ms": round(statistics.median(ms), 1), "p95_ms": round(qs[18], 1),
            "mean_ms": round(statistics.fmean(ms), 1)}


def one_server(rounds: int, *extra: str) -> dict:
    s = Server(*extra)
    try:
        out: dict = {"ready_s": s.ready_s, "memory_ready": memory(s.proc.pid), "first": {}}
        for robot in ("uav", "robotic_arm"):  # its first request loads its model
            ms, actions = s.ask(TEXTS[robot][0], robot)
            out["first"][robot] = {"ms": round(ms, 1), "actions": actions, "memory": memory(s.proc.pid)}
        switching, staying, answers = [], [], {}
        for _ in range(rounds):
            for i in range(3):
                for robot in TEXTS:  # every request switches robot
                    ms, actions = s.ask(TEXTS[robot][i], robot)
                    switching.append(ms)
                    answers.setdefault((robot, i), actions)
            for robot in TEXTS:  # the same requests, grouped: no switch
                for i in range(3):
                    ms, actions = s.ask(TEXTS[robot][i], robot)
                    staying.append(ms)
                    assert answers[(robot, i)] == actions, (robot, i)  # a switch changes no answer
        out["switching"], out["staying"] = _stats(switching), _stats(staying)
        out["healthz_robots"] = requests.get(s.url + "/healthz").json()["robots"]
        out["answers"] = {f"{r}: {TEXTS[r][i]}": a for (r, i), a in answers.items()}
    finally:
        out["memory_end"] = s.stop()
    return out


def three_servers(rounds: int) -> dict:
    out: dict = {}
    servers = {robot: Server("--robot", robot) for robot in TEXTS}
    try:
        for robot, s in servers.items():
            ms = [s.ask(TEXTS[robot][i])[0] for _ in range(rounds) for i in range(3)]
            out[robot] = {"ready_s": s.ready_s, **_stats(ms)}
    finally:
        for robot, s in servers.items():
            out[robot]["memory_end"] = s.stop()
    out["total_rss_mb"] = round(sum(out[r]["memory_end"]["rss_mb"] for r in TEXTS), 1)
    out["total_peak_mb"] = round(sum(out[r]["memory_end"]["peak_mb"] for r in TEXTS), 1)
    return out


def in_process() -> dict:
    import robot_devsets

    from rosgpt_local import Translator

    ground = Translator("ground_robot")
    ground.translate("go to the kitchen")
    out: dict = {}
    for robot in ("uav", "robotic_arm"):
        trs = {"own": Translator(robot), "shared": Translator(robot, share=ground.backend)}
        for tr in trs.values():  # warm: the prompt cache and the int8 copy
            tr.translate("stop")
            tr.translate("wait")
        ms: dict = {k: [] for k in trs}
        differ = []
        for text, _, _ in robot_devsets.ROBOTS[robot][2]:
            raw = {}
            for k, tr in trs.items():
                t0 = time.perf_counter()
                raw[k] = tr.translate(text).raw
                ms[k].append((time.perf_counter() - t0) * 1000)
            if raw["own"] != raw["shared"]:
                differ.append(text)
        out[robot] = {**{k: _stats(v) for k, v in ms.items()}, "differ": differ,
                      "ratio_mean": round(statistics.fmean(ms["shared"]) / statistics.fmean(ms["own"]), 3)}
        del trs
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=6)
    a = ap.parse_args()
    t0 = time.time()
    result = {"machine": machine(), "rounds": a.rounds, "one_server": one_server(a.rounds),
              "one_server_separate": one_server(a.rounds, "--separate-models"),
              "three_servers": three_servers(a.rounds), "in_process": in_process()}
    # sharing the weights changes no answer
    assert result["one_server"]["answers"] == result["one_server_separate"]["answers"]
    result["seconds"] = round(time.time() - t0, 1)
    one, three = result["one_server"], result["three_servers"]
    print(f"one server, three robots: peak {one['memory_end']['peak_mb']} MB, end {one['memory_end']['rss_mb']} MB;"
          f" first request uav {one['first']['uav']['ms']:.0f} ms, arm {one['first']['robotic_arm']['ms']:.0f} ms")
    print(f"  switching robot p50/p95 {one['switching']['p50_ms']}/{one['switching']['p95_ms']} ms,"
          f" staying {one['staying']['p50_ms']}/{one['staying']['p95_ms']} ms")
    sep = result["one_server_separate"]
    print(f"  --separate-models: end {sep['memory_end']['rss_mb']} MB, switching {sep['switching']['p50_ms']} ms")
    for robot, r in result["in_process"].items():
        print(f"  in process, {robot}: own p50 {r['own']['p50_ms']} ms, shared {r['shared']['p50_ms']} ms, "
              f"mean ratio {r['ratio_mean']}, answers differ on {len(r['differ'])}")
    print(f"three servers: peak {three['total_peak_mb']} MB, end {three['total_rss_mb']} MB in all")
    (HERE / "results" / "multi_robot.json").write_text(json.dumps(result, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
