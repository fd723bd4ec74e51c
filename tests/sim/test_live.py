"""The live view (sim/live.py): a run played over Foxglove's WebSocket protocol, read back by a
real WebSocket client speaking that protocol (advertise, subscribe, binary message frames), on
the same channels and messages as the MCAP recording."""

from __future__ import annotations

import json
import re
import struct
import subprocess
import sys
import threading
import time

import pytest

pytest.importorskip("foxglove")
websocket = pytest.importorskip("websocket")

from rosgpt_local.ontology import load_ontology  # noqa: E402
from rosgpt_local.sim.live import LiveView  # noqa: E402
from rosgpt_local.sim.mcap_record import TOPICS, run_messages  # noqa: E402
from rosgpt_local.sim.simulate import simulate  # noqa: E402

PLAN = [
    {"action": "move", "params": {"linear_speed": 1.0, "distance": 0.5, "is_forward": True, "unit": "meter"}},
    {"action": "rotate", "params": {"angular_velocity": 90, "angle": 45, "is_clockwise": True, "unit": "degrees"}},
]


class Client:
    """A Foxglove WebSocket client: the server's channels, subscribed to, and what arrives on them."""

    def __init__(self, url: str):
        self.ws = websocket.create_connection(url, subprotocols=["foxglove.sdk.v1"], timeout=10)
        self.channels: dict[int, dict] = {}
        while len(self.channels) < len(TOPICS):
            msg = json.loads(self.ws.recv())
            if msg["op"] == "advertise":
                self.channels.update({c["id"]: c for c in msg["channels"]})
        self.topic_of: dict[int, str] = {}
        subs = []
        for i, (cid, c) in enumerate(sorted(self.channels.items())):
            subs.append({"id": i, "channelId": cid})
            self.topic_of[i] = c["topic"]
        self.ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))

    def read(self, until, timeout: float = 20.0) -> list[tuple[str, int, dict]]:
        """(topic, log time in ns, message) as they arrive, until ``until(received)`` is true."""
        got: list[tuple[str, int, dict]] = []
        deadline = time.monotonic() + timeout
        while not until(got):
            assert time.monotonic() < deadline, f"only {len(got)} messages arrived"
            frame = self.ws.recv()
            if isinstance(frame, bytes) and frame[0] == 1:  # a message data frame
                _op, sub, ns = struct.unpack_from("<BIQ", frame)
                got.append((self.topic_of[sub], ns, json.loads(frame[13:])))
        return got

    def close(self) -> None:
        self.ws.close()


def _topics(msgs) -> dict[str, int]:
    out: dict[str, int] = {}
    for m in msgs:
        out[m[0]] = out.get(m[0], 0) + 1
    return out


def test_a_run_plays_on_the_recordings_channels_and_a_late_client_gets_the_scene():
    onto = load_ontology()
    report = simulate(PLAN, onto)
    assert report.ok
    want = list(run_messages(onto.world, report, PLAN, "go"))
    with LiveView(0, pace=10.0) as view:
        assert not view.wait_for_client(0.05)  # nobody yet
        client = Client(view.url)
        assert view.wait_for_client(5)
        played = []
        player = threading.Thread(target=lambda: played.append(view.play(onto.world, report, PLAN, "go")))
        t0 = time.monotonic()
        player.start()
        got = client.read(lambda got: len(got) >= len(want))
        player.join(10)
        took = time.monotonic() - t0
        assert played == [len(want)]
        assert {c["topic"] for c in client.channels.values()} == set(TOPICS)
        assert {c["schemaName"] for c in client.channels.values()} == set(TOPICS.values())
        assert _topics(got) == _topics(want)  # every message of the recording, on its channel
        assert [m for t, _, m in got if t == "/commands"] == [{"text": "go", "commands": PLAN}]
        steps = [m for t, _, m in got if t == "/step_status"]
        assert [(s["index"], s["action"], s["status"]) for s in steps] == [(1, "move", "done"), (2, "rotate", "done")]
        last = [m for t, _, m in got if t == "/pose"][-1]["pose"]["position"]
        x, y = report.trajectory[-1][1:3]
        assert (last["x"], last["y"]) == pytest.approx((x, y))
        # in time order, at the simulator's pace (over 10) on the wall clock
        times = [ns for _, ns, _ in got]
        assert times == sorted(times) and abs(times[0] / 1e9 - time.time()) < 60
        sim_s = sum(s.sim_time for s in report.steps)
        assert took >= 0.8 * sim_s / 10
        client.close()

        late = Client(view.url)  # after the run: the scene and the plan it missed, at once
        latched = late.read(lambda got: {"/scene", "/commands"} <= {t for t, _, _ in got}, timeout=5)
        assert [m for t, _, m in latched if t == "/commands"] == [{"text": "go", "commands": PLAN}]
        assert [m for t, _, m in latched if t == "/scene"][0]["entities"][0]["id"]
        late.close()


def test_execute_foxglove_plays_the_run_once_a_client_is_there(tmp_path):
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(PLAN))
    p = subprocess.Popen([sys.executable, "-m", "rosgpt_local", "execute", str(plan), "--foxglove", "0",
                          "--foxglove-wait", "30"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        lines = []
        while not (m := re.search(r"live view: (ws://\S+)", "".join(lines))):
            line = p.stderr.readline()
            assert line, "".join(lines)
            lines.append(line)
        client = Client(m.group(1))
        got = client.read(lambda got: sum(t == "/log" for t, _, _ in got) == len(PLAN))
        out, err = p.communicate(timeout=30)
        assert p.returncode == 0, err
        assert "live view: played" in err, err
        assert {t for t, _, _ in got} == set(TOPICS)
        client.close()
    finally:
        p.kill()


def test_foxglove_options_are_checked_before_anything_runs(tmp_path):
    from rosgpt_local.cli import main

    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(PLAN))
    with pytest.raises(SystemExit) as e:
        main(["execute", str(plan), "--foxglove", "70000"])
    assert e.value.code == 2
    assert main(["execute", str(plan), "--foxglove", "0", "--foxglove-wait", "-1"]) == 2
    with LiveView(0) as taken:
        port = int(taken.url.rsplit(":", 1)[1])
        assert main(["execute", str(plan), "--foxglove", str(port), "--foxglove-wait", "0"]) == 2


def test_nobody_connecting_is_said_and_the_run_still_succeeds(tmp_path, capsys):
    from rosgpt_local.cli import main

    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(PLAN))
    assert main(["execute", str(plan), "--foxglove", "0", "--foxglove-wait", "0.2"]) == 0
    assert "no Foxglove client subscribed in 0.2 s; the run was not shown" in capsys.readouterr().err


def test_serve_plays_each_executed_run_on_the_live_view(tiny_translator):
    """``serve --foxglove PORT``: a run of /api/execute is played on the live view while the reply
    goes back at once (a real uvicorn server and a real Foxglove client)."""
    import requests

    from rosgpt_local.server import ServerConfig, create_app
    from tests.server.live import LiveServer

    with LiveView(0, pace=10.0) as view:
        client = Client(view.url)
        app = create_app(ServerConfig(translator_factory=lambda: tiny_translator, live=view))
        server = LiveServer(app).start()
        try:
            r = requests.post(server.url + "/api/execute", json={"commands": PLAN}, timeout=60)
            assert r.status_code == 200 and r.json()["report"]["ok"]
            got = client.read(lambda got: sum(t == "/step_status" for t, _, _ in got) == len(PLAN))
            assert [m["commands"] for t, _, m in got if t == "/commands"] == [PLAN]
            assert len([1 for t, _, _ in got if t == "/pose"]) == len(r.json()["report"]["trajectory"])
        finally:
            server.stop()
            client.close()
