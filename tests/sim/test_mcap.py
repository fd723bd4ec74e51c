"""MCAP recordings (sim/mcap_record.py), read back with mcap's own reader: channels, schemas,
counts, timing and the final pose; through the CLI too (`execute --mcap`, `run --mcap`)."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import pytest
from mcap.reader import make_reader

from rosgpt_local import load_world
from rosgpt_local.sim.executor import execute_plan
from rosgpt_local.sim.mcap_record import TOPICS, write_mcap
from tests.conftest import REPO

PLAN = [{"action": "move", "params": {"linear_speed": 0.5, "distance": 1.0, "is_forward": True, "unit": "meter"}},
        {"action": "rotate", "params": {"angular_velocity": 30, "angle": 90, "is_clockwise": False, "unit": "degrees"}},
        {"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}}]


def read(path):
    with open(path, "rb") as f:
        r = make_reader(f)
        summary = r.get_summary()
        msgs: dict[str, list] = {}
        for schema, channel, message in r.iter_messages(log_time_order=True):
            msgs.setdefault(channel.topic, []).append((message.log_time, schema.name, json.loads(message.data)))
    return summary, msgs


def test_a_run_reads_back_with_every_channel(tmp_path):
    world = load_world()
    report = execute_plan(PLAN, world)
    path = tmp_path / "run.mcap"
    write_mcap(str(path), world, report, PLAN, "move, turn left, go to the kitchen")
    summary, msgs = read(path)
    assert {c.topic: summary.schemas[c.schema_id].name for c in summary.channels.values()} == TOPICS
    assert all(c.message_encoding == "json" for c in summary.channels.values())
    assert all(s.encoding == "jsonschema" for s in summary.schemas.values())
    n = len(report.trajectory)
    assert [len(msgs[t]) for t in ("/pose", "/tf", "/cmd_vel", "/step_status", "/log", "/commands", "/scene")] == \
        [n, n, n, 3, 3, 1, 1]
    # the last pose is the report's final pose
    _, _, last = msgs["/pose"][-1]
    x, y, yaw = report.final_pose
    p = last["pose"]
    assert (p["position"]["x"], p["position"]["y"]) == pytest.approx((x, y), abs=1e-9)
    assert 2 * math.atan2(p["orientation"]["z"], p["orientation"]["w"]) == pytest.approx(math.atan2(math.sin(yaw), math.cos(yaw)))
    # simulated time, from 0, in order; the steps end when the report says
    times = [t for t, _, _ in msgs["/pose"]]
    assert times[0] == 0 and times == sorted(times) and times[-1] == pytest.approx(report.sim_time * 1e9, rel=1e-3)
    ends = [t / 1e9 for t, _, _ in msgs["/step_status"]]
    assert ends == pytest.approx([sum(s.sim_time for s in report.steps[:i + 1]) for i in range(3)])
    assert [m["status"] for _, _, m in msgs["/step_status"]] == ["done"] * 3
    assert msgs["/commands"][0][2] == {"text": "move, turn left, go to the kitchen", "commands": PLAN}
    # the commanded twists: forward at 0.5 m/s during the move, turning left during the rotate, a stop at the end
    twists = [m for _, _, m in msgs["/cmd_vel"]]
    assert max(t["linear"]["x"] for t in twists) == pytest.approx(0.5, abs=0.01)
    assert max(t["angular"]["z"] for t in twists) == pytest.approx(math.radians(30), abs=0.01)
    assert twists[-1] == {"linear": {"x": 0.0, "y": 0.0, "z": 0.0}, "angular": {"x": 0.0, "y": 0.0, "z": 0.0}}
    # the house: every wall a segment, every place a label
    entity = msgs["/scene"][0][2]["entities"][0]
    assert len(entity["lines"][0]["points"]) == 2 * len(world.walls)
    assert sorted(t["text"] for t in entity["texts"]) == sorted(world.place_names)


def test_a_blocked_step_is_a_warning_in_the_log(tmp_path):
    world = load_world()
    report = execute_plan([{"action": "move", "params": {"linear_speed": 0.5, "distance": 30, "is_forward": True,
                                                         "unit": "meter"}}], world)
    write_mcap(str(tmp_path / "b.mcap"), world, report)
    _, msgs = read(tmp_path / "b.mcap")
    (_, _, log), = msgs["/log"]
    assert log["level"] == 3 and log["message"].startswith("step 1 (move): blocked")


def cli(*args):
    return subprocess.run([sys.executable, "-m", "rosgpt_local", *args], capture_output=True, text=True, cwd=REPO,
                          timeout=600)


def test_execute_mcap_and_its_bad_paths(tmp_path):
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(PLAN))
    r = cli("execute", str(plan), "--mcap", str(tmp_path / "out.mcap"))
    assert r.returncode == 0 and "recording:" in r.stderr, r.stderr
    summary, _ = read(tmp_path / "out.mcap")
    assert summary.statistics.message_count > 0
    for bad, msg in ((tmp_path / "missing" / "x.mcap", "No such file or directory"), (tmp_path, "is a directory")):
        r = cli("execute", str(plan), "--mcap", str(bad))
        assert r.returncode == 2 and msg in r.stderr and "Traceback" not in r.stderr, r.stderr


@pytest.mark.slow
def test_run_go_to_the_kitchen_records_the_drive(tmp_path):
    out = tmp_path / "out" / "run.mcap"
    out.parent.mkdir()
    r = cli("run", "go to the kitchen", "--mcap", str(out))
    assert r.returncode == 0, r.stderr
    _, msgs = read(out)
    p = msgs["/pose"][-1][2]["pose"]["position"]
    kitchen = load_world().resolve("kitchen")
    assert math.hypot(p["x"] - kitchen.x, p["y"] - kitchen.y) < 0.1
    assert msgs["/commands"][0][2]["text"] == "go to the kitchen"
