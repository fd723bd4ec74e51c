"""The REST API against a real uvicorn server: ROSGPT compatibility, every bad input, concurrency."""

from __future__ import annotations

import json
import time
from concurrent.futures import ThreadPoolExecutor

import pytest
import requests

from rosgpt_local.errors import ModelError
from rosgpt_local.server import MAX_BODY_BYTES, ServerConfig, create_app
from rosgpt_local.plans import as_plan
from rosgpt_local.translator import MAX_TEXT_CHARS
from tests.server.live import LiveServer

MOVE = {"action": "move", "params": {"linear_speed": 0.5, "distance": 1, "is_forward": True, "unit": "meter"}}


@pytest.fixture(scope="module")
def server(tiny_translator, tiny_robots):
    cfg = ServerConfig(translator_factory=lambda: tiny_translator, robot_factory=tiny_robots, max_pending=2)
    s = LiveServer(create_app(cfg)).start()
    yield s
    s.stop()


def test_healthz_ready(server):
    r = requests.get(server.url + "/healthz")
    assert r.status_code == 200
    h = r.json()
    assert h["status"] == "ready" and h["ready"] and h["load_seconds"] >= 0 and h["max_pending"] == 2
    assert h["languages"] == server.app.state.worker.obj.languages == ["en"]  # the page warns for others


def test_the_page_has_every_language_the_project_reads(server):
    """api/languages: one entry per language file (units.LANGUAGES), each with its own name, a
    speech recognition tag of that language and every message the English page has, with the same
    {placeholders} (a translation that dropped "{ms}" would print the brace)."""
    import re

    from rosgpt_local.server.routes import STATIC
    from rosgpt_local.units import LANGUAGES

    langs = requests.get(server.url + "/api/languages").json()
    assert [entry["code"] for entry in langs] == list(LANGUAGES) and LANGUAGES[:4] == ("en", "de", "es", "fr")
    english = langs[0]["messages"]
    for entry in langs:
        own = json.loads((STATIC / "i18n" / f"{entry['code']}.json").read_text(encoding="utf-8"))
        assert set(own["messages"]) == set(english), entry["code"]  # none missing, none unknown
        assert entry["speech"].split("-")[0] == entry["code"] and entry["name"] == own["name"]
        for key, text in entry["messages"].items():
            assert sorted(re.findall(r"{\w+}", text)) == sorted(re.findall(r"{\w+}", english[key])), (entry["code"], key)
    names = [entry["name"] for entry in langs]
    assert len(set(names)) == len(names) and "Deutsch" in names
    assert len({entry["messages"]["send"] for entry in langs}) == len(langs)  # really translated


def test_rosgpt_client_protocol_form_and_json(server):
    # What ROSGPT's rosgpt_client.py does: a form post, then json.loads(response['json']).
    r = requests.post(server.url + "/rosgpt", data={"text_command": "Go to the kitchen"})
    assert r.status_code == 200
    d = json.loads(r.content.decode("utf-8"))
    assert isinstance(d["text"], str) and d["valid"] is True
    assert as_plan(json.loads(d["json"])) == d["commands"] and isinstance(d["commands"], list)
    r = requests.post(server.url + "/rosgpt", json={"text_command": "turn left"})
    assert r.status_code == 200 and as_plan(json.loads(r.json()["json"])) == r.json()["commands"]
    r = requests.post(server.url + "/rosgpt", files={"text_command": (None, "turn left")})  # multipart form
    assert r.status_code == 200


def test_translate_and_execute(server):
    r = requests.post(server.url + "/api/translate", json={"text": "move forward 2 meters"})
    assert r.status_code == 200
    d = r.json()
    assert d["valid"] and d["mode"] == "constrained" and d["latency_ms"] > 0 and isinstance(d["commands"], list)
    r = requests.post(server.url + "/api/translate", json={"text": "move forward 2 meters", "mode": "free"})
    assert r.status_code == 200 and r.json()["mode"] == "free"
    r = requests.post(server.url + "/api/execute", json={"commands": [MOVE]})
    assert r.status_code == 200
    rep = r.json()["report"]
    assert rep["ok"] and rep["steps"][0]["status"] == "done" and abs(rep["steps"][0]["distance"] - 1) < 0.02
    assert len(rep["trajectory"]) > 10 and r.json()["translation"] is None
    # a bad command is reported by the executor (rejected), not a server error
    r = requests.post(server.url + "/api/execute", json={"commands": [{"action": "fly", "params": {}}]})
    assert r.status_code == 200 and r.json()["report"]["steps"][0]["status"] == "rejected"
    r = requests.post(server.url + "/api/execute", json={"text": "go to the kitchen"})
    assert r.status_code == 200 and r.json()["translation"]["valid"]


@pytest.mark.parametrize("number", ["NaN", "Infinity", "-Infinity", "1e999"])
def test_a_non_finite_number_in_a_plan_is_422_naming_it_not_500(server, number):
    body = ('{"commands": [{"action": "move", "params": {"is_forward": true, "distance": NUMBER, '
            '"linear_speed": 0.5}}]}').replace("NUMBER", number)
    r = requests.post(server.url + "/api/execute", data=body, headers={"Content-Type": "application/json"})
    assert r.status_code == 422, r.text
    assert "non-finite number" in r.json()["detail"] and "[0].params.distance" in r.json()["detail"]
    assert requests.post(server.url + "/api/execute", json={"commands": [MOVE]}).status_code == 200  # server fine


def test_world_page_and_docs(server):
    w = requests.get(server.url + "/api/world").json()
    assert len(w["walls"]) > 4 and {"kitchen", "docking station"} <= {p["name"] for p in w["places"]}
    page = requests.get(server.url + "/")
    assert page.status_code == 200 and "text/html" in page.headers["content-type"] and 'id="command"' in page.text
    assert requests.get(server.url + "/static/app.js").status_code == 200
    assert "http://" not in requests.get(server.url + "/static/app.js").text  # relative URLs only
    spec = requests.get(server.url + "/openapi.json").json()
    assert {"/rosgpt", "/api/translate", "/api/execute", "/api/world", "/healthz"} <= set(spec["paths"])
    assert requests.get(server.url + "/docs").status_code == 200


UP = {"action": "fly", "params": {"speed": 3, "altitude": 20, "direction": {"type": "str", "value": "up"},
                                  "duration": None}}


def test_every_packaged_robot_has_its_world_and_runs_its_commands(server):
    served = requests.get(server.url + "/api/world").json()
    assert served["robot"] == "ground_robot" and served["translates"] and served["simulator"] == "ground_robot"
    assert served["robots"] == ["ground_robot", "robotic_arm", "uav"]
    uav = requests.get(server.url + "/api/world", params={"robot": "uav"}).json()
    assert uav["name"] == "uav_field" and uav["simulator"] == "uav" and uav["translates"]
    assert len(uav["geo_origin"]) == 2
    r = requests.post(server.url + "/api/execute", json={"commands": [UP], "robot": "uav"})
    assert r.status_code == 200, r.text
    rep = r.json()["report"]
    assert rep["ok"] and rep["world"] == "uav_field" and rep["steps"][0]["end_altitude"] == pytest.approx(20, abs=0.05)
    grip = {"action": "grip_object", "params": {"force": {"type": "float", "value": 5},
                                                "duration": {"type": "float", "value": 1}}}
    rep = requests.post(server.url + "/api/execute", json={"commands": [grip], "robot": "robotic_arm"}).json()["report"]
    assert rep["world"] == "arm_cell" and rep["steps"][0]["holding"] is False and len(rep["poses"]) == 2
    # The ground robot's commands are refused by the drone's checks, by name.
    rep = requests.post(server.url + "/api/execute", json={"commands": [MOVE], "robot": "uav"}).json()["report"]
    assert rep["steps"][0]["status"] == "rejected" and "unknown action 'move'" in rep["steps"][0]["message"]


@pytest.mark.parametrize("kwargs, needle", [
    ({"params": {"robot": "submarine"}}, "unknown robot 'submarine'; this server's: ground_robot, robotic_arm, uav"),
])
def test_an_unknown_robot_is_refused(server, kwargs, needle):
    r = requests.get(server.url + "/api/world", **kwargs)
    assert r.status_code == 422 and needle in r.json()["detail"]
    r = requests.post(server.url + "/api/execute", json={"commands": [MOVE], "robot": "submarine"})
    assert r.status_code == 422 and needle in r.json()["detail"]


def test_one_server_translates_for_every_robot(server):
    """``robot`` in /api/translate, /api/execute and /rosgpt, and the ``model`` of /v1: each robot's
    text is translated under its own grammar and run by its own simulator (issue 30 item 1). Its
    Translator is built at its first request (the tiny model here, each robot's tuned one in use)."""
    from rosgpt_local.ontology import load_ontology

    actions = {r: set(load_ontology(r).action_names) for r in ("uav", "robotic_arm", "ground_robot")}
    r = requests.post(server.url + "/api/translate", json={"text": "climb to 20 meters", "robot": "uav"})
    assert r.status_code == 200, r.text
    d = r.json()
    assert d["robot"] == "uav" and d["valid"] and {c["action"] for c in d["commands"]} <= actions["uav"]
    assert requests.post(server.url + "/api/translate", json={"text": "go to the kitchen"}).json()["robot"] == "ground_robot"
    r = requests.post(server.url + "/api/execute", json={"text": "open the gripper", "robot": "robotic_arm"})
    assert r.status_code == 200, r.text
    assert r.json()["report"]["world"] == "arm_cell" and r.json()["translation"]["valid"]
    r = requests.post(server.url + "/rosgpt", data={"text_command": "land now", "robot": "uav"})
    assert r.status_code == 200 and {c["action"] for c in r.json()["commands"]} <= actions["uav"]
    r = requests.post(server.url + "/rosgpt", json={"text_command": "land now", "robot": "submarine"})
    assert r.status_code == 422 and "unknown robot 'submarine'" in r.json()["detail"]
    health = requests.get(server.url + "/healthz").json()
    assert set(health["robots"]) == {"uav", "robotic_arm"} and all(s is not None for s in health["robots"].values())
    models = requests.get(server.url + "/v1/models").json()["data"]
    assert [m["rosgpt_local"]["robot"] for m in models] == ["ground_robot", "robotic_arm", "uav"]
    by_robot = {m["rosgpt_local"]["robot"]: m for m in models}
    assert by_robot["uav"]["rosgpt_local"]["loaded"] and len({m["id"] for m in models}) == 3
    for model in (by_robot["uav"]["id"], "uav"):  # a listed id, or the robot's name
        r = requests.post(server.url + "/v1/chat/completions",
                          json={"model": model, "messages": [{"role": "user", "content": "hover for 5 seconds"}]})
        assert r.status_code == 200, r.text
        assert r.json()["model"] == by_robot["uav"]["id"]
        assert {c["action"] for c in json.loads(r.json()["choices"][0]["message"]["content"])} <= actions["uav"]


def test_a_server_translates_for_the_ontologies_it_is_given_too(tiny_translator, tiny_robots, tmp_path):
    """``serve --ontology A --ontology B``: B (a robot of one's own, scaffolded by new-robot) is a
    robot of the server beside the packaged ones, on every route that takes a robot; an ontology
    that takes a robot's name another already has is refused before anything loads."""
    from pathlib import Path

    from rosgpt_local.errors import InputError
    from rosgpt_local.scaffold import new_robot

    vacuum = str(new_robot("vacuum", tmp_path)[0])
    cfg = ServerConfig(translator_factory=lambda: tiny_translator, robot_factory=tiny_robots, ontologies=(vacuum,))
    s = LiveServer(create_app(cfg)).start()
    try:
        world = requests.get(s.url + "/api/world", params={"robot": "vacuum"}).json()
        assert world["robot"] == "vacuum" and world["robots"] == ["ground_robot", "robotic_arm", "uav", "vacuum"]
        r = requests.post(s.url + "/api/translate", json={"text": "clean the kitchen", "robot": "vacuum"})
        assert r.status_code == 200 and r.json()["robot"] == "vacuum", r.text
        assert set(requests.get(s.url + "/healthz").json()["robots"]) == {"uav", "robotic_arm", "vacuum"}
        models = requests.get(s.url + "/v1/models").json()["data"]
        assert [m["rosgpt_local"]["robot"] for m in models][-1] == "vacuum"
        r = requests.post(s.url + "/v1/chat/completions",
                          json={"model": "vacuum", "messages": [{"role": "user", "content": "dock"}]})
        assert r.status_code == 200, r.text
        r = requests.post(s.url + "/api/translate", json={"text": "dock", "robot": "submarine"})
        assert r.status_code == 422 and "this server's: ground_robot, robotic_arm, uav, vacuum" in r.json()["detail"]
    finally:
        s.stop()
    clash = tmp_path / "clash.yaml"
    clash.write_text(Path(vacuum).read_text(encoding="utf-8").replace("name: vacuum", "name: uav", 1), encoding="utf-8")
    with pytest.raises(InputError, match="names its robot 'uav', as uav does"):
        create_app(ServerConfig(translator_factory=lambda: tiny_translator, ontologies=(str(clash),)))
    create_app(ServerConfig(translator_factory=lambda: tiny_translator, ontologies=("uav", vacuum, vacuum)))


@pytest.mark.parametrize("path,kwargs,status,needle", [
    ("/rosgpt", {"data": {}}, 422, "missing field 'text_command'"),
    ("/rosgpt", {"data": {"text_command": "   "}}, 422, "empty"),
    ("/rosgpt", {"data": {"text_command": "x" * (MAX_TEXT_CHARS + 1)}}, 413, "limit"),
    ("/rosgpt", {"data": "{not json", "headers": {"Content-Type": "application/json"}}, 400, "malformed JSON"),
    ("/rosgpt", {"json": ["text_command"]}, 422, "must be an object"),
    ("/rosgpt", {"data": "[" * 30000 + "]" * 30000, "headers": {"Content-Type": "application/json"}}, 400,
     "nested too deeply"),
    ("/rosgpt", {"json": {"text_command": 5}}, 422, "must be a string"),
    ("/rosgpt", {"data": "text_command=hi", "headers": {"Content-Type": "text/plain"}}, 415, "unsupported content type"),
    ("/api/translate", {"json": {}}, 422, "text"),
    ("/api/translate", {"json": {"text": ""}}, 422, "empty"),
    ("/api/translate", {"json": {"text": "go", "mode": "creative"}}, 422, "unknown mode 'creative'"),
    ("/api/translate", {"json": {"text": "turn left \ud800"}}, 422, "lone surrogate U+D800"),
    ("/rosgpt", {"json": {"text_command": "\udcff go home"}}, 422, "lone surrogate U+DCFF"),
    ("/api/translate", {"data": "{\"text\": ", "headers": {"Content-Type": "application/json"}}, 400, "malformed JSON"),
    ("/api/translate", {"json": {"text": "y" * (MAX_TEXT_CHARS + 5)}}, 413, "limit"),
    ("/api/translate", {"data": "z" * (MAX_BODY_BYTES + 1), "headers": {"Content-Type": "application/json"}}, 413, "byte limit"),
    ("/api/execute", {"json": {}}, 422, "exactly one"),
    ("/api/execute", {"json": {"commands": [MOVE], "text": "go"}}, 422, "exactly one"),
    ("/api/execute", {"json": {"commands": "move"}}, 422, "commands"),
    ("/api/execute", {"json": {"commands": [MOVE] * 51}}, 413, "limit is 50"),
])
def test_bad_input(server, path, kwargs, status, needle):
    r = requests.post(server.url + path, **kwargs)
    assert r.status_code == status, r.text
    detail = r.json()["detail"]
    assert needle in detail and "Traceback" not in detail
    # ... and the OpenAPI document says so: this status is documented, with the shape it has
    documented = requests.get(server.url + "/openapi.json").json()["paths"][path]["post"]["responses"]
    assert str(status) in documented, (path, status, sorted(documented))
    assert isinstance(detail, str) and set(r.json()) == {"detail"}


def test_the_openapi_document_describes_the_errors_the_server_sends(server):
    spec = requests.get(server.url + "/openapi.json").json()
    schemas = spec["components"]["schemas"]
    assert schemas["ErrorBody"]["properties"]["detail"]["type"] == "string"
    assert "HTTPValidationError" not in schemas      # FastAPI's list-of-errors shape is never sent
    for path in ("/rosgpt", "/api/translate", "/api/execute"):
        responses = spec["paths"][path]["post"]["responses"]
        for code in ("413", "422", "503", "504"):
            ref = responses[code]["content"]["application/json"]["schema"]["$ref"]
            assert ref.endswith("/ErrorBody"), (path, code, ref)
    responses = spec["paths"]["/v1/chat/completions"]["post"]["responses"]   # OpenAI's shape under /v1
    for code in ("400", "413", "422", "503", "504"):
        assert responses[code]["content"]["application/json"]["schema"]["$ref"].endswith("/OpenAIErrorBody")
    ok = spec["paths"]["/rosgpt"]["post"]["responses"]["200"]["content"]["application/json"]["schema"]["$ref"]
    assert set(schemas[ok.rsplit("/", 1)[1]]["properties"]) >= {"text", "json", "commands", "valid"}


def test_chunked_body_over_limit(server):
    def chunks():
        for _ in range(MAX_BODY_BYTES // 1000 + 2):
            yield b"x" * 1000

    r = requests.post(server.url + "/api/translate", data=chunks(), headers={"Content-Type": "application/json"})
    assert r.status_code == 413


def test_concurrent_requests_answered_or_cleanly_refused(server):
    def one(i):
        return requests.post(server.url + "/api/translate", json={"text": f"move forward {i} meters"}, timeout=120)

    with ThreadPoolExecutor(12) as pool:
        rs = list(pool.map(one, range(12)))
    codes = [r.status_code for r in rs]
    assert set(codes) <= {200, 503}, codes
    assert codes.count(200) >= 2
    for r in rs:
        if r.status_code == 503:
            assert r.headers["Retry-After"] and "busy" in r.json()["detail"]
    time.sleep(0.5)
    assert requests.get(server.url + "/healthz").json()["queued"] == 0  # the bound is released


def test_model_failure_is_503_with_a_message(tiny_model_dir):
    from rosgpt_local import Translator

    tr = Translator(model=str(tiny_model_dir))
    s = LiveServer(create_app(ServerConfig(translator_factory=lambda: tr))).start()
    try:
        def broken(*a, **k):
            raise ModelError("injected failure: out of memory")

        tr.backend.generate = broken
        r = requests.post(s.url + "/rosgpt", data={"text_command": "go to the kitchen"})
        assert r.status_code == 503 and "injected failure" in r.json()["detail"] and r.headers["Retry-After"]
        tr.backend.generate = lambda *a, **k: 1 / 0  # an unexpected bug: 500, a message, no traceback
        r = requests.post(s.url + "/api/translate", json={"text": "go to the kitchen"})
        assert r.status_code == 500 and "ZeroDivisionError" in r.json()["detail"] and "Traceback" not in r.text
    finally:
        s.stop()


def test_timeout_is_504(tiny_translator):
    s = LiveServer(create_app(ServerConfig(translator_factory=lambda: tiny_translator, timeout_s=0.001))).start()
    try:
        r = requests.post(s.url + "/api/translate", json={"text": "move forward 3 meters and turn left"})
        assert r.status_code == 504 and "timed out" in r.json()["detail"]
    finally:
        s.stop()


def test_model_that_cannot_load_reports_failed():
    s = LiveServer(create_app(ServerConfig(model="/nonexistent/model.gguf"))).start()
    try:
        h = requests.get(s.url + "/healthz")
        assert h.status_code == 503 and h.json()["status"] == "failed" and "does not exist" in h.json()["error"]
        r = requests.post(s.url + "/rosgpt", data={"text_command": "go"})
        assert r.status_code == 503 and "failed to load" in r.json()["detail"] and r.headers["Retry-After"]
    finally:
        s.stop()


def test_cors_off_by_default_and_on_for_named_origins(server, tiny_translator):
    """ROSGPT's page calls the server from another origin: the browser needs the CORS headers,
    and only for the origins named with --cors-origin (a preflight, then the POST itself)."""
    page = "http://page.example:8080"
    r = requests.post(server.url + "/rosgpt", data={"text_command": "turn left"}, headers={"Origin": page})
    assert r.status_code == 200 and "access-control-allow-origin" not in r.headers   # off by default
    s = LiveServer(create_app(ServerConfig(translator_factory=lambda: tiny_translator, cors_origins=(page,)))).start()
    try:
        pre = requests.options(s.url + "/rosgpt", headers={"Origin": page, "Access-Control-Request-Method": "POST",
                                                           "Access-Control-Request-Headers": "content-type"})
        assert pre.status_code == 200 and pre.headers["access-control-allow-origin"] == page
        assert "POST" in pre.headers["access-control-allow-methods"]
        r = requests.post(s.url + "/rosgpt", data={"text_command": "turn left"}, headers={"Origin": page})
        assert r.status_code == 200 and r.headers["access-control-allow-origin"] == page
        big = requests.post(s.url + "/rosgpt", data=b"x" * (MAX_BODY_BYTES + 1), headers={"Origin": page})
        assert big.status_code == 413 and big.headers["access-control-allow-origin"] == page   # refusals too
        other = requests.post(s.url + "/rosgpt", data={"text_command": "turn left"}, headers={"Origin": "http://evil.example"})
        assert "access-control-allow-origin" not in other.headers
    finally:
        s.stop()


@pytest.mark.parametrize("bad", ["page.example", "http://page.example/", "http://page.example/path", "ftp://x", ""])
def test_a_malformed_cors_origin_is_refused_by_name(bad):
    from rosgpt_local.errors import InputError

    with pytest.raises(InputError, match="is not scheme://host"):
        create_app(ServerConfig(cors_origins=(bad,)))


def test_the_schema_lists_the_robots_given_with_ontology(tiny_translator, tmp_path):
    """/openapi.json states ``robot`` as an enum: with --ontology's robots in it (a client or a
    fuzzer reading it may send them), with the served robot where it is one of one's own, and only
    the packaged ones otherwise."""
    from fastapi.testclient import TestClient

    from rosgpt_local.scaffold import new_robot

    vacuum = str(new_robot("vacuum", tmp_path)[0])
    cases = (
        (None, (vacuum,), ["ground_robot", "robotic_arm", "uav", "vacuum"]),
        (vacuum, (), ["vacuum", "ground_robot", "robotic_arm", "uav"]),
        (None, (), None),
    )
    for served, extra, want in cases:
        cfg = ServerConfig(translator_factory=lambda: tiny_translator, ontology=served, ontologies=extra)
        app = create_app(cfg)
        schema = TestClient(app).get("/openapi.json").json()
        param = next(p for p in schema["paths"]["/api/world"]["get"]["parameters"] if p["name"] == "robot")
        enum = param["schema"].get("enum") or next(s["enum"] for s in param["schema"]["anyOf"] if "enum" in s)
        assert enum == (want or ["ground_robot", "robotic_arm", "uav"]), enum
        body = json.dumps(schema["components"]["schemas"]["TranslateRequest"])
        assert ('"vacuum"' in body) == bool(want)
