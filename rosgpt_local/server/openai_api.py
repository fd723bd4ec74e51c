"""The OpenAI chat-completions protocol over the same translator: ``GET /v1/models`` and
``POST /v1/chat/completions``, so that the ``openai`` SDK, LangChain, ROSA or ROSGPT's own server
can use rosgpt-local as their model.

    from openai import OpenAI
    client = OpenAI(base_url="http://127.0.0.1:5000/v1", api_key="unused")
    r = client.chat.completions.create(model="smollm2-135m-rosgpt",
                                       messages=[{"role": "user", "content": "Go to the kitchen"}])
    r.choices[0].message.content   # '[{"action": "go_to_goal", "params": {...}}]'

The last user message is the command text; the assistant's content is the JSON text of the
command list (the ontology's wire schema). One exception, so that ROSGPT's own server can sit in
front of us unchanged: its request is its whole prompt (ontology, examples, then ``prompt: TEXT``
on the last line); we translate TEXT and answer in the form that prompt teaches, ROSGPT's one
object (wire.py). System messages are ignored: the ontology is the prompt.

Decoding is greedy and constrained, so ``temperature``, ``top_p``, ``seed``, ``max_tokens`` and
``stop`` change nothing and are accepted. ``model`` picks the robot: ``GET /v1/models`` lists one
model per robot (its tuned model's name; a robot's name is accepted too); any other name is the
server's own robot, as clients send whatever model they were configured with.
What we cannot honour is refused with 400: ``n`` > 1, tools or functions, logprobs, non-text
content parts, and a ``response_format`` other than text, json_object (an object, as OpenAI's
contract says: ROSGPT's one object, the step or ``{"action": "sequence", "params": [...]}``), or
json_schema with our wire schema (``GET /v1/models`` lists it under ``rosgpt_local.wire_schema``;
the content is then the command list) or our decode schema (the content is then the steps as the model decoded them,
grounded: what another rosgpt-local's remote backend, backends/openai_backend.py, asks for). Errors use OpenAI's
shape, ``{"error": {"message", "type", "param", "code"}}`` (http.py writes them for every /v1 path).
With ``"stream": true`` the reply is server-sent events as the SDK reads them: a role chunk, the
content, a finish chunk, a usage chunk when ``stream_options.include_usage``, then ``[DONE]``; the
content comes whole, once the translation is done (a few hundred ms).
"""

from __future__ import annotations

import json
import re
import time
import uuid
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from fastapi import APIRouter, Request
from fastapi.responses import StreamingResponse
from pydantic import BaseModel, ConfigDict, Field

from ..compiler import compile_ontology
from ..ontology import load_ontology
from ..prompt import render_steps
from ..registry import PORTABLE_KEYS, default_model, resolve_model
from ..translator import reader_of, translator_settings
from ..wire import rosgpt_json
from .context import Ctx, check_text_field
from .http import HTTPError, OpenAIErrorBody, error_responses


def _errors(*codes: int) -> dict:
    """OpenAPI responses for error statuses, in OpenAI's error shape."""
    return error_responses(*codes, model=OpenAIErrorBody)


__all__ = ["router", "command_text"]

# ROSGPT's server sends its whole prompt; the command is on the last "prompt:" line, after which
# no "returns:" example follows.
_PROMPT_LINE = re.compile(r"^[ \t]*prompt:[ \t]*(.*?)[ \t]*$", re.MULTILINE)


class ChatMessage(BaseModel):
    model_config = ConfigDict(extra="allow")
    role: str
    content: str | list | None = None


def _request_schema(s: dict) -> None:
    """Say in the document what is refused (400): n other than 1, tools, functions, logprobs, and a
    request without a user message. What JSON Schema cannot say (that the *last* user message is the
    command, and which json_schema can be honoured) is in the descriptions."""
    p = s["properties"]
    p["n"] = {"anyOf": [{"const": 1}, {"type": "null"}], "description": "1 (greedy decoding: one answer)"}
    for name in ("tools", "functions"):
        p[name] = {"anyOf": [{"type": "array", "maxItems": 0}, {"type": "null"}], "description": "not supported"}
    p["logprobs"] = {"anyOf": [{"const": False}, {"type": "null"}], "description": "not supported"}
    p["messages"]["contains"] = {
        "type": "object",
        "required": ["role", "content"],
        "properties": {"role": {"const": "user"}},
    }


class ChatRequest(BaseModel):
    """OpenAI's request; fields that change nothing here are accepted and ignored."""

    model_config = ConfigDict(extra="allow", json_schema_extra=_request_schema)
    model: str | None = Field(None, description="any name; the reply names the served model")
    messages: list[ChatMessage] = Field(min_length=1, description="the last user message is the command")
    stream: bool = False
    stream_options: dict | None = None
    response_format: dict | None = None
    n: int | None = None
    tools: list | None = None
    functions: list | None = None
    logprobs: bool | None = None


def _refuse(message: str, param: str | None = None) -> HTTPError:
    """A request this server cannot honour: 400, naming the request field."""
    return HTTPError(400, message, param=param)


def _text_of(content: Any, i: int) -> str:
    if isinstance(content, str):
        return content
    if isinstance(content, list):
        parts = []
        for j, part in enumerate(content):
            if not (isinstance(part, dict) and part.get("type") == "text" and isinstance(part.get("text"), str)):
                kind = part.get("type") if isinstance(part, dict) else type(part).__name__
                raise _refuse(
                    f"messages[{i}].content[{j}]: only text parts are understood, got {kind!r}",
                    f"messages[{i}].content",
                )
            parts.append(part["text"])
        return "\n".join(parts)
    raise _refuse(f"messages[{i}].content: expected a string or text parts", f"messages[{i}].content")


def command_text(messages: list[ChatMessage]) -> tuple[str, bool]:
    """(the command, whether the request is ROSGPT's prompt) from the last user message."""
    for i in range(len(messages) - 1, -1, -1):
        if messages[i].role == "user":
            text = _text_of(messages[i].content, i)
            lines = _PROMPT_LINE.findall(text)
            if lines and "returns:" not in text[text.rfind("prompt:") :]:
                return lines[-1].strip().strip('"'), True
            return text, False
    raise _refuse("no user message: the last user message is the command to translate", "messages")


def _check_honourable(req: ChatRequest, compiled) -> str:
    """Refuse what cannot be honoured; else the reply's form: "wire" (the command list),
    "object" (``json_object``: ROSGPT's one object, ``wire.rosgpt_object``) or "decode" (the
    steps as the model decoded them, for a client that asks for the decode schema: another
    rosgpt-local using this server as its remote backend)."""
    if req.n not in (None, 1):
        raise _refuse(f"n={req.n}: decoding is greedy, so there is one answer; use n=1", "n")
    for name in ("tools", "functions"):
        if getattr(req, name):
            raise _refuse(f"{name} are not supported: the reply is always the robot's command list", name)
    if req.logprobs:
        raise _refuse("logprobs are not supported", "logprobs")
    rf = req.response_format
    if rf is None or rf.get("type") == "text":
        return "wire"
    if rf.get("type") == "json_object" and "schema" not in rf:
        return "object"  # OpenAI's contract is an object: ROSGPT's one (the step, or the sequence)
    if rf.get("type") in ("json_schema", "json_object"):  # json_object + schema: llama.cpp's server's form
        schema = (rf.get("json_schema") or {}).get("schema") if rf.get("type") == "json_schema" else rf["schema"]
        if isinstance(schema, dict) and _same_schema(schema, compiled.wire_schema()):
            return "wire"
        if isinstance(schema, dict) and _same_schema(schema, compiled.decode_schema()):
            return "decode"
        raise _refuse(
            "response_format json_schema: only this ontology's wire schema (GET /v1/models lists it "
            "under rosgpt_local.wire_schema) or its decode schema can be produced",
            "response_format",
        )
    raise _refuse(
        f"response_format type {rf.get('type')!r} is not supported; use text, json_object or "
        "json_schema with the wire schema",
        "response_format",
    )


def _same_schema(a: dict, b: dict) -> bool:
    def canon(s: dict) -> str:
        return json.dumps({k: v for k, v in s.items() if k not in ("title", "description")}, sort_keys=True)

    return canon(a) == canon(b)


router = APIRouter()


@dataclass(frozen=True)
class _RobotModel:
    """What /v1/models lists for one robot: its model's id (the name a client's ``model`` gives)."""

    id: str
    robot: str
    loaded: Any  # its Translator where built, else None


def _robot_models(ctx) -> list[_RobotModel]:
    """One entry per robot the server translates for, its own first: a robot's tuned model's
    registry name, or ``NAME@ROBOT`` where two robots would share a name (two on the base model)."""
    served = ctx.ready()
    out = [_RobotModel(served.backend.spec.name, served.ontology.name, served)]
    others = [r for r in ctx.robots() if r != served.ontology.name] if ctx.cfg.backend == "local" else []
    for r in others:
        tr = ctx.loaded(r)
        name = tr.backend.spec.name if tr is not None else default_model(r)
        out.append(_RobotModel(name if name not in {m.id for m in out} else f"{name}@{r}", r, tr))
    return out


def _pick(ctx, model: str | None) -> _RobotModel:
    """The robot a request's ``model`` names (a listed id, or a robot's name); the server's own
    robot for any other name, as OpenAI clients send whatever model they were configured with."""
    listed = _robot_models(ctx)
    return next((m for m in listed if model in (m.id, m.robot)), listed[0])


@lru_cache(maxsize=16)
def _compiled(source: str, place_ids: bool):
    """A robot's compiled ontology (``source``: a packaged name or a file) as its Translator will
    have it (its own world), before it is built."""
    return compile_ontology(load_ontology(source).with_world(None, place_ids))


def _compiled_of(ctx, m: _RobotModel):
    return m.loaded.compiled if m.loaded is not None else _compiled(ctx.sources[m.robot], ctx.cfg.place_ids)


def _settings_of(m: _RobotModel) -> dict:
    if m.loaded is not None:
        return {k: getattr(m.loaded, k) for k in sorted(PORTABLE_KEYS)}  # languages: its reader's too
    spec = resolve_model(m.id.split("@")[0])
    settings = translator_settings(spec.translator)
    settings["languages"] += reader_of(spec.translator, spec.name)[1]  # as the loaded one says
    return settings


@router.get("/v1/models", summary="OpenAI-compatible: one model per robot", responses=_errors(503))
async def models(ctx: Ctx):
    data = []
    for m in _robot_models(ctx):
        extra = {
            "robot": m.robot,
            "loaded": m.loaded is not None,  # a robot's first request loads its model (seconds)
            "wire_schema": _compiled_of(ctx, m).wire_schema(),
            "translator": _settings_of(m),  # so a remote client prompts alike
        }
        data.append(
            {"id": m.id, "object": "model", "created": ctx.started, "owned_by": "rosgpt_local", "rosgpt_local": extra}
        )
    return {"object": "list", "data": data}


_CHAT_REPLY = {
    "description": 'a chat.completion object; with "stream": true, server-sent events of '
    "chat.completion.chunk objects ending with data: [DONE]",
    # one server-sent event, as SSE readers (and schemathesis) parse it
    "content": {
        "text/event-stream": {
            "schema": {
                "type": "object",
                "required": ["data"],
                "properties": {
                    "data": {"type": "string", "description": "a chat.completion.chunk as JSON, or [DONE]"},
                    "event": {"type": "string"},
                },
            }
        }
    },
}


@router.post(
    "/v1/chat/completions",
    summary="OpenAI-compatible: the last user message -> the command JSON",
    responses={200: _CHAT_REPLY, **_errors(400, 413, 422, 503, 504)},
)
async def chat_completions(req: ChatRequest, request: Request, ctx: Ctx):
    text, rosgpt_prompt = command_text(req.messages)
    m = _pick(ctx, req.model)
    form = _check_honourable(req, _compiled_of(ctx, m))
    text = check_text_field(text, "messages")
    t = await ctx.on_model(request, lambda tr, s: tr.translate(s), text, robot=m.robot)
    if not t.valid:
        raise HTTPError(422, f"the model's reply is not a valid command list: {t.error}", param="messages")
    if form == "decode":
        content = render_steps(t.decoded or [])
    elif rosgpt_prompt or form == "object":
        content = rosgpt_json(t.commands)
    else:
        content = json.dumps(t.commands, allow_nan=False)
    usage = {
        "prompt_tokens": t.prompt_tokens,
        "completion_tokens": t.output_tokens,
        "total_tokens": t.prompt_tokens + t.output_tokens,
    }
    head = {"id": f"chatcmpl-{uuid.uuid4().hex}", "created": int(time.time()), "model": m.id}
    extra = {"rosgpt_local": t.reply(("warnings", "dropped", "latency_ms"))}
    if not req.stream:
        return {
            **head,
            "object": "chat.completion",
            "choices": [
                {
                    "index": 0,
                    "message": {"role": "assistant", "content": content, "refusal": None},
                    "finish_reason": "stop",
                    "logprobs": None,
                }
            ],
            "usage": usage,
            **extra,
        }
    include_usage = bool((req.stream_options or {}).get("include_usage"))
    events = _events(head, content, extra, usage if include_usage else None)
    return StreamingResponse(events, media_type="text/event-stream", headers={"Cache-Control": "no-cache"})


def _events(head: dict, content: str, extra: dict, usage: dict | None):
    """The streamed reply as the SDK reads it: a role chunk, the content, a finish chunk, the
    usage chunk when asked for, then [DONE]."""

    def chunk(choices, **more) -> str:
        body = {**head, "object": "chat.completion.chunk", "choices": choices, **more}
        return f"data: {json.dumps(body, allow_nan=False)}\n\n"

    yield chunk([{"index": 0, "delta": {"role": "assistant", "content": ""}, "finish_reason": None}])
    yield chunk([{"index": 0, "delta": {"content": content}, "finish_reason": None}])
    yield chunk([{"index": 0, "delta": {}, "finish_reason": "stop"}], **extra)
    if usage is not None:
        yield chunk([], usage=usage)
    yield "data: [DONE]\n\n"
