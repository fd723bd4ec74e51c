"""The routes: ROSGPT's ``POST /rosgpt``, the JSON API, readiness and the web page.

Each route is a plain function; what they share (the model queue, readiness, the robots) comes
from its ``ctx: Ctx`` parameter (context.py). The OpenAI protocol's routes are in openai_api.py.
"""

from __future__ import annotations

import functools
import json
from pathlib import Path

from fastapi import APIRouter, Query, Request
from fastapi.responses import FileResponse, JSONResponse

from ..ontology import packaged_robots
from ..units import LANGUAGES
from ..wire import envelope
from .context import Ctx, check_mode_field, check_text_field, simulate, translate
from .http import HTTPError, error_responses
from .types import MAX_PLAN_COMMANDS, ROSGPT_REQUEST_BODY, ExecuteRequest, RosgptReply, TranslateRequest

__all__ = ["router", "STATIC"]

STATIC = Path(__file__).resolve().parent / "static"
_errors = error_responses  # OpenAPI responses for error statuses, in ErrorBody's shape (http.py)
_FIELDS = ("text", "commands", "valid", "status", "latency_ms", "warnings", "dropped")  # /api/execute's
router = APIRouter()


@router.get("/healthz", summary="readiness: loading, ready or failed")
async def healthz(ctx: Ctx):
    worker = ctx.worker
    body = {
        "status": worker.state,
        "ready": worker.state == "ready",
        "error": worker.error,
        "load_seconds": None if worker.load_seconds is None else round(worker.load_seconds, 2),
        "queued": worker.pending,
        "max_pending": worker.max_pending,
        "timeout_s": worker.timeout_s,
    }
    if worker.state == "ready":
        tr = worker.obj
        body.update(model=tr.backend.spec.name, ontology=tr.ontology.name, mode=ctx.cfg.mode)
        body["languages"] = tr.languages  # what its model was trained to read (the page warns for others)
        # the other robots it translates for: each loads at its first request (load_seconds then)
        body["robots"] = {r: ctx.switch_s.get(r) for r in ctx.robots() if r != tr.ontology.name}
    return JSONResponse(body, status_code=200 if worker.state == "ready" else 503)


async def _rosgpt_fields(request: Request) -> tuple:
    """(``text_command``, ``robot``) from a form (ROSGPT's client) or a JSON object; None where
    missing."""
    ctype = request.headers.get("content-type", "").split(";")[0].strip().lower()
    if ctype in ("application/x-www-form-urlencoded", "multipart/form-data"):
        form = await request.form()
        return form.get("text_command"), form.get("robot")
    if ctype == "application/json":
        try:
            body = json.loads(await request.body())
        except (json.JSONDecodeError, UnicodeDecodeError) as e:
            raise HTTPError(400, f"malformed JSON body: {e}") from None
        except RecursionError:
            raise HTTPError(400, "malformed JSON body: nested too deeply") from None
        if not isinstance(body, dict):
            raise HTTPError(422, f"JSON body must be an object with 'text_command', got {type(body).__name__}")
        return body.get("text_command"), body.get("robot")
    if not ctype and not await request.body():
        return None, None  # an empty POST: the field is simply missing
    raise HTTPError(
        415,
        f"unsupported content type {ctype or '(none)'!r}; send a form field "
        'text_command or a JSON body {"text_command": ...}',
    )


def _robot_name(ctx: Ctx, robot) -> str:
    """The robot a request names (422 for one this server does not know), or the served one."""
    if robot is not None and not isinstance(robot, str):
        raise HTTPError(422, f"field 'robot' must be a robot's name, got {type(robot).__name__}", param="robot")
    return ctx.robot(robot).name


@router.post(
    "/rosgpt",
    summary="ROSGPT-compatible: form field text_command",
    responses={
        200: {"model": RosgptReply, "description": "the translation"},
        **_errors(400, 413, 415, 422, 503, 504),
    },
    openapi_extra=ROSGPT_REQUEST_BODY,
)
async def rosgpt(request: Request, ctx: Ctx):
    text, robot = await _rosgpt_fields(request)
    if text is None:
        raise HTTPError(422, "missing field 'text_command'")
    text = check_text_field(text, "text_command")
    name = _robot_name(ctx, robot)
    t = await ctx.on_model(request, translate, text, ctx.cfg.mode, robot=name)
    if ctx.cfg.on_rosgpt is not None and t.valid:
        ctx.cfg.on_rosgpt(t)
    return {
        **envelope(ctx.loaded(name).ontology, t.commands, t.error, t.dropped),
        **t.reply(("commands", "valid", "status", "error", "latency_ms", "warnings", "dropped")),
    }


@router.post(
    "/api/translate", summary="text -> command list, validity, latency", responses=_errors(400, 413, 422, 503, 504)
)
async def api_translate(req: TranslateRequest, request: Request, ctx: Ctx):
    text = check_text_field(req.text, "text")
    mode = check_mode_field(req.mode, ctx.cfg.mode)
    name = _robot_name(ctx, req.robot)
    t = await ctx.on_model(request, translate, text, mode, robot=name)
    return {**t.reply(), "robot": name}


@router.post(
    "/api/execute",
    summary="run commands (or a text, translated first) on the simulated robot",
    responses=_errors(400, 413, 422, 503, 504),
)
async def api_execute(req: ExecuteRequest, request: Request, ctx: Ctx):
    for name in ("commands", "text"):
        if name in req.model_fields_set and getattr(req, name) is None:
            raise HTTPError(
                422,
                f"field {name!r} is null; give a {'list' if name == 'commands' else 'string'} or leave it out",
                param=name,
            )
    if (req.commands is None) == (req.text is None):
        raise HTTPError(422, "give exactly one of 'commands' (a ROSGPT command list) or 'text'")
    mode = check_mode_field(req.mode, ctx.cfg.mode)  # checked even when unused: the schema says which modes exist
    onto = ctx.robot(req.robot)
    translation = None
    commands = req.commands
    if req.text is not None:
        text = check_text_field(req.text, "text")
        t = await ctx.on_model(request, translate, text, mode, robot=onto.name)
        translation = t.reply(_FIELDS)
        if not t.valid:
            return {"translation": translation, "report": None}
        commands = t.commands
    assert commands is not None  # exactly one of commands/text, and a valid translation has a list
    if len(commands) > MAX_PLAN_COMMANDS:
        raise HTTPError(413, f"{len(commands)} commands; the limit is {MAX_PLAN_COMMANDS}")
    # The simulation is CPU work too: it runs in the model thread, so it queues fairly with
    # translations and is bounded by the same limits.
    report = await ctx.on_model(request, simulate, commands, onto, ctx.cfg.live)
    return {"translation": translation, "report": report}


@router.get(
    "/api/world",
    summary="walls, obstacles and places of a robot's world, which robot and simulator it is, and the robots",
    responses=_errors(422, 503),
)
async def api_world(
    ctx: Ctx,
    robot: str | None = Query(
        None,
        description="a robot (default: this server's): a packaged one, or one given with --ontology",
        json_schema_extra={"enum": packaged_robots()},  # the server's own robots: app.py, _robots_in_schema
    ),
):
    served_onto = ctx.ready().ontology
    onto = ctx.robot(robot)
    return {
        **onto.world.to_dict(),
        "robot": onto.name,
        "simulator": onto.simulator,
        "translates": onto is served_onto or ctx.cfg.backend == "local",  # a text can be sent for this robot
        "robots": ctx.robots(),
    }


@functools.cache
def page_languages() -> list[dict]:
    """The web page's languages: every language the project reads (``units.LANGUAGES``, one file
    each in rosgpt_local/languages/), each with its name, the tag its speech recognition listens
    for (Web Speech ``lang``) and the page's messages from ``static/i18n/<code>.json``. A language
    with no page file yet is still offered, with English messages (a fourth language needs no
    code); one whose file lacks a message gets the English one for it."""
    english = json.loads((STATIC / "i18n" / "en.json").read_text(encoding="utf-8"))
    out = []
    for code in LANGUAGES:
        path = STATIC / "i18n" / f"{code}.json"
        own = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}
        out.append(
            {
                "code": code,
                "name": own.get("name", code),
                "speech": own.get("speech", code),
                "messages": english["messages"] | own.get("messages", {}),
            }
        )
    return out


@router.get("/api/languages", summary="the web page's languages: name, speech recognition tag and messages")
async def api_languages():
    return page_languages()


@router.get("/", include_in_schema=False)
async def index():
    return FileResponse(STATIC / "index.html", media_type="text/html")
