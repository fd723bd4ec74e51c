"""Issue 13's defects, each reproduced: work the executor would do for minutes, a 504 that left the
model thread busy, a client that left, and admission that accepted requests only to time them
out. Regression tests: each fails on the code before the fix."""

from __future__ import annotations

import asyncio
import time
from concurrent.futures import ThreadPoolExecutor

import pytest
import requests

from rosgpt_local.server import ServerConfig, create_app
from rosgpt_local.errors import Busy
from rosgpt_local.service import ModelWorker
from rosgpt_local.sim.executor import PLAN_BUDGET_S, execute_plan
from tests.server.live import LiveServer

SPIN = {"action": "rotate", "params": {"is_clockwise": True, "duration": 600, "angular_velocity": 30, "unit": "degrees"}}


def test_a_step_above_the_ontology_maximum_is_rejected_not_run():
    r = execute_plan([{"action": "rotate", "params": {"is_clockwise": True, "duration": 100000,
                                                      "angular_velocity": 30, "unit": "degrees"}}])
    assert r.steps[0].status == "rejected" and "duration 100000 is above the ontology's maximum 600" in r.steps[0].message
    assert r.sim_time == 0
    for cmd, msg in (({"action": "move", "params": {"is_forward": True, "distance": 5000, "linear_speed": 1}},
                      "distance 5000 is above the ontology's maximum 1000"),
                     ({"action": "rotate", "params": {"is_clockwise": True, "angle": 36000, "angular_velocity": 30}},
                      "angle 36000 is above the ontology's maximum 3600")):
        assert msg in execute_plan([cmd]).steps[0].message


def test_a_plan_gets_a_simulated_time_budget():
    r = execute_plan([SPIN] * 50)   # 50 steps of the longest allowed rotation: 30000 s unbounded
    assert [s.status for s in r.steps[:4]] == ["done", "done", "timeout", "skipped"]
    assert "the plan's budget of 1800 s is spent" in r.steps[2].message
    assert r.sim_time <= PLAN_BUDGET_S + 10
    assert len(r.trajectory) <= PLAN_BUDGET_S * 20 + 100       # memory: 20 Hz samples of the budget at most
    short = execute_plan([SPIN], budget_s=60)
    assert short.steps[0].status == "timeout" and 60 <= short.sim_time < 65


@pytest.fixture
def slow_server(tiny_translator):
    s = LiveServer(create_app(ServerConfig(translator_factory=lambda: tiny_translator, timeout_s=0.3,
                                           max_pending=64))).start()
    yield s
    s.stop()


def wait_idle(s, timeout=30.0):
    t0 = time.time()
    while requests.get(s.url + "/healthz").json()["queued"] and time.time() - t0 < timeout:
        time.sleep(0.02)


def test_a_504_stops_the_work(slow_server):
    """Three 600 s rotations (1800 s simulated, over a second of CPU) against a 0.3 s timeout:
    the 504 comes, and the job stops at its next simulation step instead of finishing."""
    worker = slow_server.app.state.worker
    r = requests.post(slow_server.url + "/api/execute", json={"commands": [SPIN] * 3})
    assert r.status_code == 504 and "the work was stopped" in r.json()["detail"]
    wait_idle(slow_server)
    assert worker.cancelled == 1 and worker.stopped == 1


def test_a_client_that_leaves_stops_the_work(tiny_translator):
    s = LiveServer(create_app(ServerConfig(translator_factory=lambda: tiny_translator, timeout_s=60))).start()
    try:
        worker = s.app.state.worker
        with pytest.raises(requests.exceptions.ReadTimeout):
            requests.post(s.url + "/api/execute", json={"commands": [SPIN] * 3}, timeout=0.3)
        wait_idle(s)
        assert worker.cancelled == 1 and worker.stopped == 1
        r = requests.post(s.url + "/api/translate", json={"text": "turn left"})   # the worker is free
        assert r.status_code == 200
    finally:
        s.stop()


def test_admission_refuses_what_would_time_out():
    """With the service time measured, a request that would wait past half the timeout is refused
    at once (Busy: 503 + Retry-After), never accepted to time out."""
    w = ModelWorker(lambda: object(), max_pending=64, timeout_s=2.0)
    w.start().result()

    async def go():
        first = await w.run(lambda _o: time.sleep(0.3))   # measures ~0.3 s per job
        futs = []
        refused = 0
        for _ in range(10):
            try:
                futs.append(w.submit(lambda _o: time.sleep(0.3)))
            except Busy as e:
                refused += 1
                assert "over half the 2 s timeout" in str(e)
        for f in futs:
            f.result()
        return first, len(futs), refused

    _, accepted, refused = asyncio.run(go())
    assert accepted == 3 and refused == 7   # 3 x 0.3 s fits in half of 2 s, the 4th would not
    assert w.retry_after() >= 1
    w.shutdown()


def test_fifty_parallel_clients_are_answered_or_refused_at_once(tiny_translator):
    s = LiveServer(create_app(ServerConfig(translator_factory=lambda: tiny_translator, timeout_s=5.0,
                                           max_pending=64))).start()
    plan = [{"action": "rotate", "params": {"is_clockwise": True, "angle": 720, "angular_velocity": 30,
                                            "unit": "degrees"}}]   # ~0.1 s of CPU each
    try:
        requests.post(s.url + "/api/execute", json={"commands": plan})   # measure the service time

        def one(_i):
            t0 = time.perf_counter()
            r = requests.post(s.url + "/api/execute", json={"commands": plan}, timeout=60)
            return r.status_code, time.perf_counter() - t0, r.headers.get("Retry-After")

        with ThreadPoolExecutor(50) as pool:
            out = list(pool.map(one, range(50)))
        codes = [c for c, _, _ in out]
        seen = {c: codes.count(c) for c in sorted(set(codes))}
        worker = s.app.state.worker
        slowest = max(t for _, t, _ in out)
        assert set(codes) <= {200, 503}, (seen, f"service {worker.service_s:.3f} s", f"slowest {slowest:.2f} s")
        assert codes.count(200) >= 5
        assert all(ra and int(ra) >= 1 for c, _, ra in out if c == 503)
    finally:
        s.stop()
