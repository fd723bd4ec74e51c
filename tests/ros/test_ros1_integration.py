"""The ROS bridge in a real ROS 1 graph: roscore on a free port, our simulated base, the executor
and the translator (real default model) as separate node processes on Debian's python3 with
rospy (.venv-ros, see the Makefile), and a probe node that publishes and records."""

from __future__ import annotations

import json
import os
import random
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.compat import rosgpt_protocol as rosgpt
from tests.conftest import REPO

ROS_PY = Path(os.environ.get("ROSGPT_ROS_PYTHON", REPO / ".venv-ros" / "bin" / "python"))
PROBE = Path(__file__).with_name("probe.py")
KITCHEN = [{"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}}]


def _free_port() -> int:
    """A free port below the kernel's ephemeral range. A port the kernel hands out (bind to 0) is
    released before the node that is to listen on it starts, and the ROS nodes started meanwhile
    bind their XML-RPC and TCPROS servers to port 0, in that very range: one took the translator's
    REST port once (CI, 2026-12-24: "address already in use", and the probe waited out its 240 s)."""
    ranges = Path("/proc/sys/net/ipv4/ip_local_port_range")
    first = int(ranges.read_text().split()[0]) if ranges.is_file() else 32768
    for port in random.Random().sample(range(20000, max(first, 20100)), 100):
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
            return port
    raise RuntimeError("no free port below the ephemeral range")


def _need_ros():
    why = None
    if not shutil.which("roscore"):
        why = "roscore not found (Debian ros-core)"
    elif not ROS_PY.exists():
        why = f"{ROS_PY} not found (make ros-setup)"
    elif subprocess.run([str(ROS_PY), "-c", "import rospy, rosgpt_local"], capture_output=True).returncode:
        why = f"{ROS_PY} cannot import rospy and rosgpt_local"
    if why:
        if os.environ.get("ROSGPT_REQUIRE_ROS"):
            pytest.fail(why)  # CI installs ROS; missing there is a failure, not a skip
        pytest.skip(why)


class Graph:
    def __init__(self, tmp: Path):
        self.port = _free_port()
        self.env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{self.port}", ROS_IP="127.0.0.1",
                        ROS_HOME=str(tmp), ROS_LOG_DIR=str(tmp / "log"), PYTHONUNBUFFERED="1")
        self.env.pop("ROS_HOSTNAME", None)
        self.tmp = tmp
        self.procs: dict[str, subprocess.Popen] = {}

    def start(self, name: str, cmd: list[str]) -> subprocess.Popen:
        log = open(self.tmp / f"{name}.log", "w")
        p = subprocess.Popen(cmd, env=self.env, stdout=log, stderr=subprocess.STDOUT, cwd=REPO)
        self.procs[name] = p
        return p

    def node(self, name: str, *args: str) -> subprocess.Popen:
        return self.start(name, [str(ROS_PY), "-m", "rosgpt_local", "ros", name, *args])

    def probe(self, *args: str, timeout: float = 300, may_die: tuple = ()) -> dict:
        """Run the probe; fail at once, with the logs, if a node dies meanwhile."""
        p = subprocess.Popen([str(ROS_PY), str(PROBE), *args], env=self.env, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, cwd=REPO)
        t0 = time.time()
        while p.poll() is None:
            dead = [n for n, q in self.procs.items() if q.poll() is not None and n not in may_die]
            if dead or time.time() - t0 > timeout:
                p.kill()
                pytest.fail((f"node(s) {dead} exited" if dead else f"probe timed out after {timeout} s") + self.logs())
            time.sleep(0.2)
        stdout, stderr = p.communicate()
        assert p.returncode == 0, stderr[-3000:] + self.logs()
        return json.loads(stdout.strip().splitlines()[-1])

    def logs(self) -> str:
        return "".join(f"\n--- {f.name}\n" + f.read_text()[-1500:] for f in self.tmp.glob("*.log"))

    def wait_master(self) -> None:
        t0 = time.time()
        while time.time() - t0 < 30:
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", self.port)) == 0:
                    return
            time.sleep(0.2)
        raise TimeoutError("roscore did not start" + self.logs())

    def stop(self) -> None:
        for p in reversed(list(self.procs.values())):
            if p.poll() is None:
                p.terminate()
        for p in self.procs.values():
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                p.kill()


@pytest.fixture
def graph(tmp_path):
    _need_ros()
    g = Graph(tmp_path)
    g.start("roscore", ["roscore", "-p", str(g.port)])
    g.wait_master()
    g.node("sim-robot")
    g.node("executor", f"_mcap_dir:={tmp_path / 'mcap'}")
    yield g
    g.stop()


@pytest.mark.slow
def test_text_topic_to_voice_cmd_to_cmd_vel_reaches_the_kitchen(graph):
    rest = _free_port()
    graph.node("translator", f"_port:={rest}", "_threads:=2")
    out = graph.probe("text", "Go to the kitchen", "--rest-port", str(rest))
    assert out["voice"], "nothing on /voice_cmd" + graph.logs()
    # ROSGPT's envelope, read as ROSGPT's own parsers read it (tests/compat/rosgpt_protocol.py)
    voice = out["voice"][0]["data"]
    assert rosgpt.turtlesim(voice) == [("go_to_goal", "kitchen")] and rosgpt.tb3_goal(voice) == "kitchen"
    assert json.loads(voice) == {"text": "1. go to goal: place kitchen", "json": json.dumps(KITCHEN[0])}
    assert out["status"], "no executor report" + graph.logs()
    rep = out["status"][-1]["report"]
    assert rep["ok"] and [s["status"] for s in rep["steps"]] == ["done"], rep
    x, y, _ = out["pose"]  # ground truth from the simulated base, in map coordinates
    assert abs(x - 10.0) < 0.1 and abs(y - 1.5) < 0.1, out["pose"]
    assert out["first_nonzero_twist_s"] is not None and out["twists"][-1] == [0.0, 0.0]
    print(f"\nROS end-to-end: text on /text_cmd -> /voice_cmd {out['voice'][0]['t']:.3f} s, "
          f"-> first non-zero twist on cmd_vel {out['first_nonzero_twist_s']:.3f} s")
    # a sequence and zero steps, through the real /voice_cmd, read as ROSGPT's parsers read them
    out = graph.probe("text", "Turn left and move 0.5 meters", "--rest-port", str(rest))
    voice = out["voice"][0]["data"]
    cmd = json.loads(json.loads(voice)["json"])
    assert cmd["action"] == "sequence" and [c["action"] for c in rosgpt.steps(cmd)] == ["rotate", "move"], voice
    assert rosgpt.turtlesim(voice) == [] and rosgpt.tb3_goal(voice) is None
    rep = out["status"][-1]["report"]
    assert [st["status"] for st in rep["steps"]] == ["done", "done"], rep   # our executor runs the envelope
    out = graph.probe("text", "make me a pizza", "--rest-port", str(rest))
    voice = out["voice"][0]["data"]
    assert json.loads(json.loads(voice)["json"]) == {"action": "sequence", "params": []}
    assert rosgpt.turtlesim(voice) == [] and rosgpt.tb3_goal(voice) is None
    rep = out["status"][-1]["report"]
    assert rep["ok"] and rep["steps"] == [] and out["first_nonzero_twist_s"] is None, rep
    # the REST API of the same node publishes too (ROSGPT's behaviour)
    import requests

    r = requests.post(f"http://127.0.0.1:{rest}/rosgpt", data={"text_command": "turn right"})
    assert r.status_code == 200 and json.loads(r.json()["json"])["action"] == "rotate"


def test_a_translator_whose_rest_port_is_taken_stops_at_once_and_says_why(graph):
    """Before, uvicorn found the port taken in its own thread, logged it, and the node ran on
    without its REST API while another server answered on that port."""
    with socket.socket() as held:
        held.bind(("127.0.0.1", 0))
        held.listen()
        port = held.getsockname()[1]
        p = graph.node("translator", f"_port:={port}", "_threads:=1")
        p.wait(timeout=120)
    log = (graph.tmp / "translator.log").read_text()
    assert p.returncode == 2, log
    assert f"cannot serve the REST API on 127.0.0.1:{port}" in log and "choose another _port" in log, log


def test_voice_cmd_plan_runs_closed_loop_on_odometry(graph):
    plan = [{"action": "move", "params": {"linear_speed": 0.5, "distance": 1.0, "is_forward": True, "unit": "meter"}},
            {"action": "rotate", "params": {"angular_velocity": 30, "angle": 90, "is_clockwise": False, "unit": "degrees"}}]
    out = graph.probe("voice", json.dumps(plan), timeout=120)
    rep = out["status"][-1]["report"]
    assert rep["ok"], rep
    x, y, yaw = out["pose"]
    # Real time over IPC at 50 Hz on a shared 2-core machine: a late control tick near the end
    # costs a few cm (seen: 4.6 cm once in six runs); the lock-step simulator tests hold 2 mm.
    assert abs(x - 2.0) < 0.06 and abs(y - 1.0) < 0.03 and abs(yaw - 1.5708) < 0.05, out["pose"]
    assert out["twists"][-1] == [0.0, 0.0]
    # the executor recorded the plan (_mcap_dir): the same channels as `run --mcap`, its last pose the report's
    from mcap.reader import make_reader

    assert rep["mcap"] == str(graph.tmp / "mcap" / "plan-0001.mcap")
    with open(rep["mcap"], "rb") as f:
        msgs = [(c.topic, json.loads(m.data)) for _, c, m in make_reader(f).iter_messages(log_time_order=True)]
    poses = [m["pose"]["position"] for t, m in msgs if t == "/pose"]
    assert len(poses) == len(rep["trajectory"])
    assert [m["status"] for t, m in msgs if t == "/step_status"] == ["done", "done"]
    assert abs(poses[-1]["x"] - rep["final_pose"]["x"]) < 1e-3 and abs(poses[-1]["y"] - rep["final_pose"]["y"]) < 1e-3
    assert any(m["linear"]["x"] > 0.4 for t, m in msgs if t == "/cmd_vel")


def test_rosgpt_envelopes_run_as_our_translator_and_rosgpt_server_publish_them(graph):
    """The {"text", "json"} envelope with ROSGPT's sequence form drives the robot; the empty
    sequence (zero steps) is a done plan and nothing moves."""
    move = {"action": "move", "params": {"linear_speed": 0.5, "distance": 1.0, "is_forward": True, "unit": "meter"}}
    left = {"action": "rotate", "params": {"angular_velocity": 30, "angle": 90, "is_clockwise": False, "unit": "degrees"}}
    seq = {"text": "1. move forward\n2. rotate counterclockwise",
           "json": json.dumps({"action": "sequence", "params": [move, left]})}
    out = graph.probe("voice", json.dumps(seq), timeout=120)
    rep = out["status"][-1]["report"]
    assert rep["ok"] and [s["status"] for s in rep["steps"]] == ["done", "done"], rep
    x, y, yaw = out["pose"]
    assert abs(x - 2.0) < 0.06 and abs(y - 1.0) < 0.03 and abs(yaw - 1.5708) < 0.05, out["pose"]
    empty = {"text": "Nothing to do", "json": json.dumps({"action": "sequence", "params": []})}
    out = graph.probe("voice", json.dumps(empty), timeout=60)
    rep = out["status"][-1]["report"]
    assert rep["ok"] and rep["steps"] == [] and out["first_nonzero_twist_s"] is None, rep


def test_bad_voice_cmd_is_reported_and_nothing_moves(graph):
    out = graph.probe("voice", "not json at all", timeout=60)
    rep = out["status"][-1]["report"]
    assert not rep["ok"] and "not JSON" in rep["error"]
    out = graph.probe("voice", json.dumps([{"action": "fly", "params": {}}]), timeout=60)
    rep = out["status"][-1]["report"]
    assert rep["steps"][0]["status"] == "rejected" and "unknown action 'fly'" in rep["steps"][0]["message"]
    assert out["first_nonzero_twist_s"] is None


def test_base_disappearing_mid_plan_stops_the_executor(graph):
    plan = [{"action": "move", "params": {"linear_speed": 0.5, "distance": 3.0, "is_forward": True, "unit": "meter"}},
            {"action": "rotate", "params": {"angular_velocity": 30, "angle": 90, "is_clockwise": True, "unit": "degrees"}}]
    out = graph.probe("voice", json.dumps(plan), "--kill-pid", str(graph.procs["sim-robot"].pid),
                      "--kill-after", "1.5", timeout=60, may_die=("sim-robot",))
    rep = out["status"][-1]["report"]
    assert [s["status"] for s in rep["steps"]] == ["blocked", "skipped"], rep
    assert "no odometry" in rep["steps"][0]["message"]
    assert out["twists"][-1] == [0.0, 0.0]  # the executor's last word is a stop


def test_ros2_adapter_is_covered_where_rclpy_exists():
    pytest.importorskip("rclpy", reason="ROS 2 (rclpy) is not installable on this machine; the ROS 2 adapter "
                                        "shares every node's logic with ROS 1 and is only a message-conversion layer")
    from rosgpt_local.ros.adapter import make_adapter

    assert make_adapter("rosgpt_test", 2, [sys.argv[0]]).version == 2


MESSAGES_PROBE = r"""
import json, rospy
from rosgpt_local.geometry import Odom
from rosgpt_local.ros.messages import PUBLISH_KINDS, from_msg, msg_class, to_msg
stamp = lambda s: rospy.Time.from_sec(s or 7.25)
secs = lambda st: st.to_sec()
out = {}
values = {"string": "hi", "twist": (0.5, -0.25), "pose2d": (1.0, 2.0, 0.5),
          "odom": Odom(1.0, 2.0, 0.5, 0.3, -0.1, 3.5)}
for kind in PUBLISH_KINDS:
    m = to_msg(kind, values[kind], stamp)
    assert isinstance(m, msg_class(kind)), kind
    back = from_msg(kind, m, secs, lambda: 0.0)
    if isinstance(back, Odom):
        back = (back.x, back.y, back.yaw, back.v, back.w, back.stamp)
    out[kind] = list(back) if isinstance(back, tuple) else back
for bad in ("pose", "odometry"):
    for fn in (lambda: to_msg(bad, None, stamp), lambda: from_msg(bad, None, secs, None), lambda: msg_class(bad)):
        try:
            fn()
            out[bad] = "accepted"
        except ValueError as e:
            out[bad] = str(e)
print(json.dumps(out))
"""


def test_message_conversion_round_trips_and_refuses_unknown_kinds():
    """messages.py, the one conversion both adapters use, on real ROS 1 message classes."""
    _need_ros()
    r = subprocess.run([str(ROS_PY), "-c", MESSAGES_PROBE], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["string"] == "hi" and out["twist"] == [0.5, -0.25] and out["pose2d"] == [1.0, 2.0, 0.5]
    odom = out["odom"]
    assert odom[:5] == pytest.approx([1.0, 2.0, 0.5, 0.3, -0.1]) and odom[5] == pytest.approx(3.5)
    assert "unknown message kind 'pose'" in out["pose"] and "unknown message kind 'odometry'" in out["odometry"]
