"""/v1/models and /v1/chat/completions, through the real ``openai`` SDK on loopback: plain and
streaming replies, ROSGPT's prompt, every refusal in OpenAI's error shape; then the real default
model answering "Go to the kitchen" both ways."""

from __future__ import annotations

import json

import openai
import pytest
import requests

from rosgpt_local.compiler import compile_ontology
from rosgpt_local.server import MAX_BODY_BYTES, ServerConfig, create_app
from rosgpt_local.translator import MAX_TEXT_CHARS
from tests.server.live import LiveServer

KITCHEN = [{"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}}]
# Written by us in the shape ROSGPT's server sends (its whole prompt as one user message).
ROSGPT_STYLE_PROMPT = """Consider the following ontology:
    {"action": "move", "params": {"linear_speed": linear_speed, "distance": distance, "is_forward": is_forward}}
    Return JSON conformant to the ontology.

    prompt: "Back up two meters."
    returns: {"action": "move", "params": {"linear_speed": 0.5, "distance": 2, "is_forward": false}}

prompt: turn left and go to the kitchen"""


@pytest.fixture(scope="module")
def server(tiny_translator):
    s = LiveServer(create_app(ServerConfig(translator_factory=lambda: tiny_translator))).start()
    yield s
    s.stop()


@pytest.fixture(scope="module")
def client(server):
    return openai.OpenAI(base_url=server.url + "/v1", api_key="unused", max_retries=0, timeout=60)


def ask(client, text="go to the kitchen", **kw):
    return client.chat.completions.create(model="anything", messages=[{"role": "user", "content": text}], **kw)


def test_models_lists_the_served_model_and_its_wire_schema(client, tiny_translator):
    """The served model first, then one per other robot: its tuned model, listed before it is
    loaded with the wire schema and prompt settings its Translator will have."""
    from rosgpt_local.ontology import load_ontology
    from rosgpt_local.registry import default_model

    models = client.models.list().data
    assert [m.id for m in models] == [tiny_translator.backend.spec.name, "smollm2-135m-rosgpt-arm",
                                      "smollm2-135m-rosgpt-uav"]
    assert [m.rosgpt_local["robot"] for m in models] == ["ground_robot", "robotic_arm", "uav"]
    assert models[0].rosgpt_local["wire_schema"] == compile_ontology(tiny_translator.ontology).wire_schema()
    assert models[0].rosgpt_local["loaded"] and not models[2].rosgpt_local["loaded"]
    assert models[2].id == default_model("uav")
    assert models[2].rosgpt_local["wire_schema"] == compile_ontology(load_ontology("uav")).wire_schema()
    assert models[2].rosgpt_local["translator"] == {"few_shot": False, "ground": False, "prompt": "short",
                                                    "segment": False, "languages": ["en", "de", "es", "fr"]}
    # as its yaml says: English itself, the other three through its language_model


def test_a_completion_is_the_command_list(client, tiny_translator):
    r = ask(client, "turn right and move 2 meters")
    commands = json.loads(r.choices[0].message.content)
    compile_ontology(tiny_translator.ontology).validate_wire(commands)   # raises if not the wire schema
    assert commands == tiny_translator.translate("turn right and move 2 meters").commands
    assert r.id.startswith("chatcmpl-") and r.object == "chat.completion" and r.created > 0
    assert r.model == tiny_translator.backend.spec.name and r.choices[0].finish_reason == "stop"
    assert r.usage.prompt_tokens > 0 and r.usage.completion_tokens > 0
    assert r.usage.total_tokens == r.usage.prompt_tokens + r.usage.completion_tokens


def test_streaming_gives_the_same_content_and_usage(client):
    plain = ask(client, "rotate 45 degrees").choices[0].message.content
    chunks = list(ask(client, "rotate 45 degrees", stream=True, stream_options={"include_usage": True}))
    assert chunks[0].choices[0].delta.role == "assistant"
    content = "".join(c.choices[0].delta.content or "" for c in chunks if c.choices)
    assert content == plain
    assert [c.choices[0].finish_reason for c in chunks if c.choices][-1] == "stop"
    assert chunks[-1].choices == [] and chunks[-1].usage.completion_tokens > 0
    assert len({c.id for c in chunks}) == 1 and all(c.object == "chat.completion.chunk" for c in chunks)


def test_the_last_user_message_is_the_command(client, tiny_translator):
    r = client.chat.completions.create(model="x", messages=[
        {"role": "system", "content": "You are a helpful assistant."},
        {"role": "user", "content": "make me a pizza"},
        {"role": "assistant", "content": "[]"},
        {"role": "user", "content": [{"type": "text", "text": "go to the"}, {"type": "text", "text": "office"}]}])
    assert json.loads(r.choices[0].message.content) == tiny_translator.translate("go to the\noffice").commands


def test_rosgpt_prompt_gets_rosgpt_one_object(client, tiny_translator):
    content = ask(client, ROSGPT_STYLE_PROMPT).choices[0].message.content
    obj = json.loads(content)
    expected = tiny_translator.translate("turn left and go to the kitchen").commands
    assert isinstance(obj, dict)   # the one object ROSGPT's server extracts with find("{")/rfind("}")
    assert (obj["params"] if obj["action"] == "sequence" else [obj]) == expected
    assert json.loads(content[content.find("{"):content.rfind("}") + 1]) == obj


def test_our_wire_schema_as_response_format_is_honoured(client, tiny_translator):
    schema = compile_ontology(tiny_translator.ontology).wire_schema()
    r = ask(client, response_format={"type": "json_schema", "json_schema": {"name": "commands", "schema": schema}})
    assert isinstance(json.loads(r.choices[0].message.content), list)
    r = ask(client, response_format={"type": "text"})
    assert isinstance(json.loads(r.choices[0].message.content), list)


@pytest.mark.parametrize("text", ["turn left", "turn left and go to the kitchen", "take a photo"])
def test_json_object_gives_an_object_rosgpts_one(client, tiny_translator, text):
    """OpenAI's json_object contract is an object (it was a JSON array): ROSGPT's one object."""
    r = ask(client, text, response_format={"type": "json_object"})
    obj = json.loads(r.choices[0].message.content)
    assert isinstance(obj, dict) and r.choices[0].finish_reason == "stop"
    expected = tiny_translator.translate(text).commands
    assert (obj["params"] if obj["action"] == "sequence" else [obj]) == expected


def test_json_object_with_our_schema_is_llama_cpps_form_of_json_schema(client, tiny_translator):
    schema = compile_ontology(tiny_translator.ontology).decode_schema()
    r = ask(client, "go to the office", response_format={"type": "json_object", "schema": schema})
    assert isinstance(json.loads(r.choices[0].message.content), list)
    with pytest.raises(openai.BadRequestError, match="only this ontology's wire schema"):
        ask(client, response_format={"type": "json_object", "schema": {"type": "object"}})


@pytest.mark.parametrize("kwargs,status,param,needle", [
    ({"n": 2}, 400, "n", "one answer"),
    ({"tools": [{"type": "function", "function": {"name": "f", "parameters": {}}}]}, 400, "tools", "not supported"),
    ({"logprobs": True}, 400, "logprobs", "not supported"),
    ({"response_format": {"type": "json_schema", "json_schema": {"name": "x", "schema": {"type": "object"}}}},
     400, "response_format", "only this ontology's wire schema"),
    ({"response_format": {"type": "grammar"}}, 400, "response_format", "'grammar' is not supported"),
    ({"messages": [{"role": "system", "content": "hi"}]}, 400, "messages", "no user message"),
    ({"messages": [{"role": "user", "content": [{"type": "image_url", "image_url": {"url": "x"}}]}]}, 400,
     "messages[0].content", "only text parts"),
    ({"messages": [{"role": "user", "content": "   "}]}, 422, "messages", "empty"),
    ({"messages": [{"role": "user", "content": "x" * (MAX_TEXT_CHARS + 1)}]}, 413, "messages", "limit"),
    ({"messages": []}, 422, "messages", "at least 1"),
])
def test_refusals_are_openai_errors_naming_the_param(client, kwargs, status, param, needle):
    req = {"model": "x", "messages": [{"role": "user", "content": "turn left"}], **kwargs}
    with pytest.raises(openai.APIStatusError) as e:
        client.chat.completions.create(**req)
    assert e.value.status_code == status
    err = e.value.body
    assert set(err) == {"message", "type", "param", "code"} and err["param"] == param, err
    assert needle in err["message"] and err["type"] == "invalid_request_error"


def test_malformed_and_oversized_bodies_are_openai_errors(server):
    r = requests.post(server.url + "/v1/chat/completions", data="{nope", headers={"Content-Type": "application/json"})
    assert r.status_code == 400 and "malformed JSON" in r.json()["error"]["message"]
    r = requests.post(server.url + "/v1/chat/completions", data=b"x" * (MAX_BODY_BYTES + 1),
                      headers={"Content-Type": "application/json"})
    assert r.status_code == 413 and r.json()["error"]["code"] == "request_too_large"
    # outside /v1 the shape stays ours
    assert "detail" in requests.post(server.url + "/api/translate", json={}).json()


def test_a_model_that_failed_to_load_is_a_503_openai_error():
    s = LiveServer(create_app(ServerConfig(model="/nonexistent/model.gguf"))).start()
    try:
        c = openai.OpenAI(base_url=s.url + "/v1", api_key="unused", max_retries=0)
        for call in (c.models.list, lambda: ask(c)):
            with pytest.raises(openai.InternalServerError) as e:
                call()
            assert e.value.status_code == 503 and "failed to load" in e.value.body["message"]
    finally:
        s.stop()


@pytest.mark.slow
def test_the_sdk_on_the_real_model_goes_to_the_kitchen(real_server):
    c = openai.OpenAI(base_url=real_server.url + "/v1", api_key="unused", max_retries=0, timeout=60)
    assert json.loads(ask(c, "Go to the kitchen").choices[0].message.content) == KITCHEN
    streamed = "".join(ch.choices[0].delta.content or "" for ch in ask(c, "Go to the kitchen", stream=True) if ch.choices)
    assert json.loads(streamed) == KITCHEN


@pytest.mark.slow
def test_one_real_server_answers_the_three_robots_on_their_own_models(real_server):
    """One server, the three packaged robots (issue 30 item 1): the drone's and the arm's texts,
    named by the SDK's ``model`` and by /api/translate's ``robot``, are answered by their own tuned
    models under their own grammars, loaded at their first request."""
    import requests

    c = openai.OpenAI(base_url=real_server.url + "/v1", api_key="unused", max_retries=0, timeout=120)
    ids = {m.rosgpt_local["robot"]: m.id for m in c.models.list().data}
    assert ids == {"ground_robot": "smollm2-135m-rosgpt", "uav": "smollm2-135m-rosgpt-uav",
                   "robotic_arm": "smollm2-135m-rosgpt-arm"}
    r = c.chat.completions.create(model=ids["uav"], messages=[{"role": "user", "content": "land the drone"}])
    assert r.model == ids["uav"] and [s["action"] for s in json.loads(r.choices[0].message.content)] == ["land"]
    arm = requests.post(real_server.url + "/api/translate", json={"text": "open the gripper", "robot": "robotic_arm"},
                        timeout=120).json()
    assert arm["robot"] == "robotic_arm" and [s["action"] for s in arm["commands"]] == ["release_grip"]
    assert json.loads(ask(c, "Go to the kitchen").choices[0].message.content) == KITCHEN  # its own robot still
    loads = requests.get(real_server.url + "/healthz").json()["robots"]
    assert loads["uav"] > 0 and loads["robotic_arm"] > 0
