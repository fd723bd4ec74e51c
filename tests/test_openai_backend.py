"""The remote backend (backends/openai_backend.py): for real against our own server's /v1 in a
second process, from the Python API and the CLI; and against small scripted servers for what a
real one does only when it misbehaves (prose instead of the schema, an invented action, 503s,
errors, a hang)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest
import requests

from rosgpt_local import Translator
from rosgpt_local.backends.openai_backend import OpenAIBackend
from rosgpt_local.errors import InputError, ModelError
from tests.conftest import REPO
from tests.server.live import serve_process

TEXTS = ["turn left", "go to the kitchen", "move forward 2 meters and then turn right", "make me a pizza"]


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def remote(tiny_model_dir, tmp_path_factory):
    """`rosgpt-local serve` on the tiny model, a second process on loopback."""
    log = open(tmp_path_factory.mktemp("remote") / "serve.log", "w")
    p, url = serve_process(["--model", str(tiny_model_dir)], log)
    yield url + "/v1"
    p.terminate()
    p.wait(timeout=30)


def test_remote_translations_equal_the_local_ones(remote, tiny_translator):
    tr = Translator(backend=OpenAIBackend(remote))
    assert tr.backend.spec.name == tiny_translator.backend.spec.name   # from /v1/models
    for text in TEXTS:
        got, want = tr.translate(text), tiny_translator.translate(text)
        assert got.valid and got.commands == want.commands, text
        assert got.output_tokens > 0 and got.prompt_tokens > 0


def test_the_cli_against_a_second_server(remote, tiny_translator):
    r = subprocess.run([sys.executable, "-m", "rosgpt_local", "translate", "turn left", "--backend", "openai",
                        "--base-url", remote], capture_output=True, text=True, cwd=REPO, timeout=120)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout) == tiny_translator.translate("turn left").commands   # the served model's answer


class Scripted:
    """A loopback server answering /v1 from a list of (status, body, headers); the last repeats."""

    def __init__(self, replies, delay_s: float = 0.0):
        self.replies, self.delay_s, self.seen = list(replies), delay_s, []
        outer = self

        class H(BaseHTTPRequestHandler):
            def log_message(self, *a):
                pass

            def _send(self, status, body, headers=None):
                raw = body.encode() if isinstance(body, str) else json.dumps(body).encode()
                self.send_response(status)
                for k, v in (headers or {}).items():
                    self.send_header(k, v)
                self.send_header("Content-Length", str(len(raw)))
                self.end_headers()
                self.wfile.write(raw)

            def do_GET(self):
                self._send(200, {"object": "list", "data": [{"id": "scripted", "object": "model"}]})

            def do_POST(self):
                outer.seen.append(json.loads(self.rfile.read(int(self.headers["Content-Length"]))))
                time.sleep(outer.delay_s)
                reply = outer.replies.pop(0) if len(outer.replies) > 1 else outer.replies[0]
                self._send(*reply)

        class Quiet(ThreadingHTTPServer):
            def handle_error(self, request, client_address):
                pass   # the hung-server test's client leaves before the reply: expected

        self.httpd = Quiet(("127.0.0.1", 0), H)
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()

    def __enter__(self):
        return self

    def __exit__(self, *a):
        self.httpd.shutdown()
        self.httpd.server_close()


def completion(content: str) -> tuple:
    return (200, {"choices": [{"message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
                  "usage": {"prompt_tokens": 10, "completion_tokens": 5}})


GOOD = '[{"action":"rotate","direction":"left","angle":null,"duration":null,"speed":null}]'


def test_a_model_served_under_a_registry_name_is_prompted_as_the_registry_says():
    with Scripted([completion(GOOD)]) as s:
        b = OpenAIBackend(s.url, "smollm2-135m-rosgpt")   # e.g. vLLM --served-model-name smollm2-135m-rosgpt
        tr = Translator(backend=b)
        tr.translate("turn left")
        assert OpenAIBackend(s.url).spec.translator == {}   # "scripted", not a registry name: the defaults
    assert (tr.prompt, tr.few_shot, tr.segment, tr.ground) == ("short", False, False, False)
    assert len(s.seen[0]["messages"]) == 2   # the one-line system prompt and the text, as it was trained


def test_a_robot_side_server_on_the_remote_backend(remote):
    """serve --backend openai: a robot's own server (and ROS node) whose model runs elsewhere."""
    from rosgpt_local.server import ServerConfig, create_app
    from tests.server.live import LiveServer

    s = LiveServer(create_app(ServerConfig(backend="openai", base_url=remote))).start()
    try:
        r = requests.post(s.url + "/rosgpt", data={"text_command": "go to the kitchen"})
        assert r.status_code == 200 and r.json()["valid"], r.text
    finally:
        s.stop()
    with pytest.raises(InputError, match="needs base_url"):
        create_app(ServerConfig(backend="openai"))
    with pytest.raises(InputError, match="unknown backend 'remote'"):
        create_app(ServerConfig(backend="remote"))


def test_the_request_carries_the_decode_schema_and_the_local_prompt():
    with Scripted([completion(GOOD)]) as s:
        tr = Translator(backend=OpenAIBackend(s.url), segment=False)
        t = tr.translate("turn left")
    body = s.seen[0]
    assert body["model"] == "scripted" and body["temperature"] == 0 and body["messages"][-1]["content"] == "turn left"
    assert body["response_format"]["json_schema"]["schema"] == tr.compiled.decode_schema()
    assert t.commands == [{"action": "rotate", "params": {"is_clockwise": False, "angle": 90, "angular_velocity": 30,
                                                           "unit": "degrees"}}]


@pytest.mark.parametrize("content,msg", [
    ("Sure! The robot should turn left.", "ignored the response_format json schema"),
    ('[{"action":"fly","altitude":"10 m"}]', "constrained reply failed to parse"),
])
def test_a_server_that_ignores_the_schema_is_an_error_never_a_command(content, msg):
    with Scripted([completion(content)]) as s:
        tr = Translator(backend=OpenAIBackend(s.url), segment=False)
        with pytest.raises(ModelError, match=msg):
            tr.translate("fly up ten meters")


def test_a_server_that_knows_only_json_object_with_a_schema_gets_that_form():
    """llama-cpp-python's server refuses json_schema but takes {"type": "json_object", "schema": ...}."""
    refused = (400, {"error": {"message": "response_format.type: Input should be 'text' or 'json_object'"}}, {})
    with Scripted([refused, completion(GOOD), completion(GOOD)]) as s:
        tr = Translator(backend=OpenAIBackend(s.url), segment=False)
        assert tr.translate("turn left").valid and tr.translate("turn left").valid
    assert [b["response_format"]["type"] for b in s.seen] == ["json_schema", "json_object", "json_object"]
    assert s.seen[1]["response_format"]["schema"] == tr.compiled.decode_schema()


def test_429_and_503_are_retried_with_backoff():
    busy = (503, {"error": {"message": "overloaded"}}, {"Retry-After": "0"})
    with Scripted([busy, (429, {"error": "slow down"}, {}), completion(GOOD)]) as s:
        b = OpenAIBackend(s.url, backoff_s=0.01)
        t = Translator(backend=b, segment=False).translate("turn left")
    assert t.valid and b.retried == 2 and len(s.seen) == 3


@pytest.mark.parametrize("reply,kw,msg", [
    ((400, {"error": {"message": "bad schema"}}, {}), {}, "HTTP 400: bad schema"),
    ((503, {"detail": "still loading"}, {"Retry-After": "0"}), {"retries": 1, "backoff_s": 0.01},
     "HTTP 503: still loading, after 2 tries"),
    ((200, "<html>hello</html>", {}), {}, "not JSON"),
    ((200, {"choices": []}, {}), {}, "not a chat completion"),
])
def test_server_errors_are_one_clear_model_error(reply, kw, msg):
    with Scripted([reply]) as s:
        with pytest.raises(ModelError, match=msg):
            Translator(backend=OpenAIBackend(s.url, **kw), segment=False).translate("turn left")


def test_a_hung_server_times_out():
    with Scripted([completion(GOOD)], delay_s=2.0) as s:
        b = OpenAIBackend(s.url, timeout_s=0.3, retries=1, backoff_s=0.01)
        t0 = time.perf_counter()
        with pytest.raises(ModelError, match="after 2 tries"):
            Translator(backend=b, segment=False).translate("turn left")
        assert time.perf_counter() - t0 < 2.0


def test_a_server_that_is_down_or_a_bad_url_is_named():
    with pytest.raises(ModelError, match=r"cannot reach the server .*is the server running at http://127.0.0.1:9/v1"):
        OpenAIBackend("http://127.0.0.1:9/v1", retries=0)
    with pytest.raises(InputError, match="must be an http"):
        OpenAIBackend("127.0.0.1:5000/v1")


@pytest.mark.llamacpp
def test_llama_cpp_server_on_the_same_gguf(tmp_path):
    """llama-cpp-python's own OpenAI-compatible server (the `llamacpp` extra with [server]) decoding
    the base model under our schema; `make test-llamacpp` runs it where that is installed."""
    pytest.importorskip("llama_cpp.server.app", reason="llama-cpp-python[server] is not installed")
    from rosgpt_local.registry import resolve_model

    spec = resolve_model("smollm2-135m-instruct")
    port = _free_port()
    gguf = os.path.join(spec.path, spec.gguf_file)
    p = subprocess.Popen([sys.executable, "-m", "llama_cpp.server", "--model", gguf, "--port", str(port),
                          "--n_ctx", "4096"], stdout=open(tmp_path / "llama.log", "w"), stderr=subprocess.STDOUT)
    try:
        t0 = time.time()
        while True:
            try:
                requests.get(f"http://127.0.0.1:{port}/v1/models", timeout=2)
                break
            except requests.ConnectionError:
                assert time.time() - t0 < 120 and p.poll() is None, (tmp_path / "llama.log").read_text()
                time.sleep(0.5)
        tr = Translator(backend=OpenAIBackend(f"http://127.0.0.1:{port}/v1", timeout_s=120))
        for text in TEXTS:
            t = tr.translate(text)
            assert t.valid and all(c["action"] in ("move", "rotate", "go_to_goal") for c in t.commands), text
    finally:
        p.terminate()
        p.wait(timeout=30)
