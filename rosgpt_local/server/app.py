"""The REST server: ROSGPT's ``POST /rosgpt`` done right, a small JSON API, and the web page.

    app = create_app(ServerConfig(model="smollm2-135m-rosgpt"))   # uvicorn.run(app, ...)

Endpoints (OpenAPI docs at /docs):

    POST /rosgpt          form field (or JSON key) ``text_command``; answers exactly what ROSGPT's
                          server did, {"text": reply, "json": JSON text of ONE object: the
                          command, or {"action": "sequence", "params": [...]}; zero steps is the
                          empty sequence} (wire.py), plus our "commands" (the list), "valid",
                          "status", "error", "latency_ms", "warnings", "dropped" (the parts
                          of the text that became no step, and why; also in "text")
    POST /api/translate   {"text", "mode"?} -> the translation record
    POST /api/execute     {"commands"} or {"text", "mode"?}, "robot"? -> the simulator's report +
                          trajectory (commands run for any packaged robot; a text for the one
                          this server translates for)
    GET  /api/world       ?robot= : that robot's walls, obstacles and places, for drawing, its
                          simulator, and the packaged robots
    GET  /healthz         200 {"status": "ready", ...}; 503 while "loading" or when "failed"
    GET  /                the web page (plain files shipped in the package)

Errors are JSON ``{"detail": message}``, never a stack trace: 400 malformed JSON, 413 body over
MAX_BODY_BYTES or text over MAX_TEXT_CHARS, 415 unsupported content type on /rosgpt, 422 missing,
empty or ill-typed field, 503 model not ready / queue full (with Retry-After) / model failure,
504 a request that got no result within the timeout.
"""

from __future__ import annotations

import json
import logging
import re
from contextlib import asynccontextmanager
from dataclasses import dataclass, fields
from functools import lru_cache
from pathlib import Path
from typing import Any

from fastapi import FastAPI, Query, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse
from fastapi.staticfiles import StaticFiles
from pydantic import BaseModel, ConfigDict, Field
from starlette.exceptions import HTTPException as StarletteHTTPException

from .. import __version__
from ..ontology import load_ontology, packaged_robots
from ..service import ModelWorker, ServiceConfig, make_loader
from ..errors import Busy, Cancelled, ClientGone, InputError, ModelError, NotReady, RosgptLocalError, TimedOut
from ..translator import MAX_TEXT_CHARS, MODES, NONBLANK_PATTERN, check_text
from ..wire import envelope
from .http import HTTPError, error_body, error_responses, status_of
from .openai_api import add_openai_routes

__all__ = ["create_app", "check_origin", "ServerConfig", "MAX_BODY_BYTES", "MAX_PLAN_COMMANDS"]

log = logging.getLogger("rosgpt_local.server")

MAX_BODY_BYTES = 64 * 1024  # a spoken command is ~100 bytes; a plan of 50 commands ~10 KB
MAX_PLAN_COMMANDS = 50
STATIC = Path(__file__).resolve().parent / "static"


@dataclass
class ServerConfig(ServiceConfig):
    """The service's settings and the REST server's own."""

    on_rosgpt: Any = None  # called with each /rosgpt Translation (the ROS node publishes it)
    cors_origins: tuple[str, ...] = ()  # origins whose pages may call the API (ROSGPT's page); none by default

    @classmethod
    def of(cls, service: ServiceConfig, **server) -> ServerConfig:
        """``service``'s settings with the server's own ``server`` ones."""
        return cls(**{f.name: getattr(service, f.name) for f in fields(service)}, **server)


_errors = error_responses  # OpenAPI responses for error statuses, in ErrorBody's shape (http.py)


class Dropped(BaseModel):
    text: str = Field(description="the part of the text, as written")
    reason: str = Field(description="why it became no step: no such action, no such place, ...")


class RosgptReply(BaseModel):
    text: str = Field(
        description="the returned commands as a person reads them, one numbered line each, then a "
        "'Not done:' line per part of the text that became no step; never a step that is not in json"
    )
    json_: str = Field(
        alias="json",
        description="ROSGPT's field: the JSON text of one object, the command "
        'itself for one step, {"action": "sequence", "params": '
        "[...]} for several, the empty sequence for none or a failure",
    )
    commands: list | None = Field(None, description="the command list (null when the translation failed)")
    valid: bool
    status: str
    error: str | None = None
    latency_ms: float
    warnings: list[str] = []
    dropped: list[Dropped] = Field([], description="the parts of the text that became no step, and why")


# What translator.check_text accepts, said in the schema (documented, not enforced by pydantic:
# check_text enforces it, so that a text over the limit is 413 and the message is ours).
_TEXT_SCHEMA = {"type": "string", "minLength": 1, "maxLength": MAX_TEXT_CHARS, "pattern": NONBLANK_PATTERN}
_MODE_SCHEMA = {
    "anyOf": [{"type": "string", "enum": list(MODES)}, {"type": "null"}],
    "description": "constrained (default) or free; null means the server's default",
}


def _schema(**props):
    """Replace pydantic's property schemas with these: the constraints the server applies."""

    def fix(s: dict) -> None:
        for name, sch in props.items():
            desc = s["properties"][name].get("description") or sch.get("description", "")
            s["properties"][name] = {**sch, "description": desc}

    return fix


class TranslateRequest(BaseModel):
    model_config = ConfigDict(json_schema_extra=_schema(text=_TEXT_SCHEMA, mode=_MODE_SCHEMA))
    text: str = Field(description=f"the command: at least one non-space character, at most {MAX_TEXT_CHARS}")
    mode: str | None = None


def _execute_schema(s: dict) -> None:
    _schema(commands={"type": "array", "maxItems": MAX_PLAN_COMMANDS}, text=_TEXT_SCHEMA, mode=_MODE_SCHEMA)(s)
    s.update(oneOf=[{"required": ["commands"]}, {"required": ["text"]}])


@lru_cache(maxsize=8)
def _packaged(name: str):
    """A packaged robot's ontology, loaded once."""
    return load_ontology(name)


class ExecuteRequest(BaseModel):
    """Exactly one of ``commands`` and ``text``."""

    model_config = ConfigDict(json_schema_extra=lambda s: _execute_schema(s))
    commands: list | None = Field(None, description=f"ROSGPT command list to run, at most {MAX_PLAN_COMMANDS}")
    text: str | None = Field(None, description="or a text to translate first")
    mode: str | None = None
    robot: str | None = Field(
        None,
        description="a packaged robot whose simulator runs the commands (GET /api/world lists them); "
        "default and for a text: the robot this server translates for",
        json_schema_extra={"enum": [*packaged_robots(), None]},  # as the server checks it (_robot)
    )


def _check_text(text: Any, field: str) -> str:
    """translator.check_text's rules, as HTTP (TextTooLong is 413, the rest 422: STATUS_OF)."""
    try:
        return check_text(text)
    except InputError as e:
        raise HTTPError(status_of(e), f"field {field!r}: {e}", param=field) from None


def _check_mode(mode: Any, default: str) -> str:
    if mode is None:
        return default
    if mode not in MODES:
        raise HTTPError(422, f"unknown mode {mode!r}; allowed: {', '.join(MODES)}")
    return mode


class _BodyLimit:
    """ASGI middleware: refuse bodies over MAX_BODY_BYTES with 413, by header or while streaming."""

    def __init__(self, app, limit: int):
        self.app, self.limit = app, limit

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        headers = dict(scope.get("headers") or [])
        length = headers.get(b"content-length")
        too_big = JSONResponse(
            error_body(scope.get("path", ""), 413, f"request body over the {self.limit}-byte limit"), status_code=413
        )
        if length is not None and length.isdigit() and int(length) > self.limit:
            return await too_big(scope, receive, send)
        if length is not None:
            return await self.app(scope, receive, send)
        # No length given (chunked): read the body up to the limit, then hand it on in one piece.
        body, more = b"", True
        while more:
            msg = await receive()
            if msg["type"] != "http.request":
                return await self.app(scope, receive, send)
            body += msg.get("body", b"")
            more = msg.get("more_body", False)
            if len(body) > self.limit:
                return await too_big(scope, receive, send)
        sent = False

        async def replay():
            nonlocal sent
            if not sent:
                sent = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        await self.app(scope, replay, send)


def check_origin(origin: str) -> str:
    """An origin as browsers send it: ``scheme://host[:port]``, no path, or ``*`` (any page)."""
    if origin == "*" or re.fullmatch(
        r"https?://[A-Za-z0-9.\-]+(:[0-9]{1,5})?|https?://\[[0-9A-Fa-f:.]+\](:[0-9]{1,5})?", origin or ""
    ):
        return origin
    raise InputError(
        f"CORS origin {origin!r} is not scheme://host[:port] (no path, no trailing slash) or '*'; "
        "e.g. http://localhost:8080"
    )


def create_app(config: ServerConfig | None = None, worker: ModelWorker | None = None) -> FastAPI:
    """The app. ``worker``: share a ModelWorker that the caller starts and stops (the ROS
    translator node does, so its topic and the REST API use one model and one queue)."""
    cfg = config or ServerConfig()
    _check_mode(cfg.mode, "constrained")
    if cfg.backend not in ("local", "openai"):
        raise InputError(f"unknown backend {cfg.backend!r}; allowed: local, openai")
    if cfg.backend == "openai" and not cfg.base_url:
        raise InputError("backend 'openai' needs base_url, the server's /v1 URL")
    origins = [check_origin(o) for o in cfg.cors_origins]
    own_worker = worker is None
    if worker is None:
        worker = ModelWorker(make_loader(cfg), max_pending=cfg.max_pending, timeout_s=cfg.timeout_s)

    @asynccontextmanager
    async def lifespan(app):
        if own_worker:
            worker.start()
            log.info("loading the model in the background; /healthz says when it is ready")
        yield
        if own_worker:
            worker.shutdown()

    app = FastAPI(
        title="rosgpt_local",
        version=__version__,
        lifespan=lifespan,
        description="Offline, ontology-constrained natural language -> ROSGPT robot commands. "
        "ROSGPT-compatible POST /rosgpt plus a JSON API and a web page.",
    )
    app.state.worker = worker
    app.state.config = cfg

    # -- errors: always JSON with a message, never a traceback --------------------------------
    @app.exception_handler(HTTPError)
    async def _http_error(request, exc: HTTPError):
        return JSONResponse(
            error_body(request.url.path, exc.status, exc.detail, exc.param), status_code=exc.status, headers=exc.headers
        )

    @app.exception_handler(StarletteHTTPException)
    async def _framework_error(request, exc: StarletteHTTPException):  # 404, 405, an unparsable body
        detail = exc.detail if isinstance(exc.detail, str) else str(exc.detail)
        if exc.status_code == 400 and "parsing the body" in detail:
            detail = "malformed body: not valid JSON (or form data), or nested too deeply"
        return JSONResponse(
            error_body(request.url.path, exc.status_code, detail),
            status_code=exc.status_code,
            headers=getattr(exc, "headers", None),
        )

    @app.exception_handler(RequestValidationError)
    async def _validation(request, exc: RequestValidationError):
        errs = exc.errors()
        path = request.url.path
        if any(e.get("type") == "json_invalid" for e in errs):
            msg = "malformed JSON body: " + "; ".join(str(e.get("ctx", {}).get("error", e.get("msg"))) for e in errs)
            return JSONResponse(error_body(path, 400, msg), status_code=400)
        parts, locs = [], []
        for e in errs:
            loc = ".".join(str(x) for x in e.get("loc", ()) if x != "body") or "body"
            parts.append(f"{loc}: {e.get('msg')}")
            locs.append(loc)
        return JSONResponse(error_body(path, 422, "; ".join(parts), locs[0] if locs else None), status_code=422)

    @app.exception_handler(Exception)
    async def _unexpected(request, exc: Exception):
        log.exception("unexpected error on %s", request.url.path)
        msg = f"internal error ({type(exc).__name__}); see the server log"
        return JSONResponse(error_body(request.url.path, 500, msg), status_code=500)

    async def on_model(request: Request, fn, *args):
        """Run ``fn(translator, *args)`` in the model thread for ``request``: the job stops if the
        request times out or the client disconnects (worker.py, cancel.py)."""
        try:
            return await worker.run(fn, *args, disconnected=request.is_disconnected)
        except HTTPError:
            raise
        except RosgptLocalError as e:
            raise _as_http(request, e) from None

    def _as_http(request: Request, e: RosgptLocalError) -> HTTPError:
        """The HTTPError for an exception of the work: its status from STATUS_OF, a message and
        Retry-After that say what to do."""
        detail, headers = str(e), {}
        if isinstance(e, NotReady):
            detail = f"the model failed to load: {e}" if worker.state == "failed" else "the model is still loading"
            headers = {"Retry-After": "5"}
        elif isinstance(e, Busy):
            detail, headers = f"busy: {e}; retry later", {"Retry-After": str(worker.retry_after())}
        elif isinstance(e, TimedOut):
            detail = f"timed out: {e}; the work was stopped"
        elif isinstance(e, ClientGone):
            log.info("client left %s before its result; the work was stopped", request.url.path)
            detail = "client closed the request"
        elif isinstance(e, ModelError):
            detail, headers = f"the model failed on this request: {e}", {"Retry-After": "1"}
        return HTTPError(status_of(e), detail, headers)

    def _translate(tr, text, mode):
        return tr.translate(text, mode=mode)

    # -- endpoints ----------------------------------------------------------------------------
    @app.get("/healthz", summary="readiness: loading, ready or failed")
    async def healthz():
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
            body.update(model=tr.backend.spec.name, ontology=tr.ontology.name, mode=cfg.mode)
        return JSONResponse(body, status_code=200 if worker.state == "ready" else 503)

    @app.post(
        "/rosgpt",
        summary="ROSGPT-compatible: form field text_command",
        responses={
            200: {"model": RosgptReply, "description": "the translation"},
            **_errors(400, 413, 415, 422, 503, 504),
        },
        openapi_extra={
            "requestBody": {
                "required": True,
                "content": {
                    "application/x-www-form-urlencoded": {
                        "schema": {
                            "type": "object",
                            "required": ["text_command"],
                            "properties": {"text_command": _TEXT_SCHEMA},
                        }
                    },
                    "application/json": {
                        "schema": {
                            "type": "object",
                            "required": ["text_command"],
                            "properties": {"text_command": _TEXT_SCHEMA},
                        }
                    },
                },
            }
        },
    )
    async def rosgpt(request: Request):
        ctype = request.headers.get("content-type", "").split(";")[0].strip().lower()
        if ctype in ("application/x-www-form-urlencoded", "multipart/form-data"):
            form = await request.form()
            text = form.get("text_command")
        elif ctype == "application/json":
            try:
                body = json.loads(await request.body())
            except (json.JSONDecodeError, UnicodeDecodeError) as e:
                raise HTTPError(400, f"malformed JSON body: {e}") from None
            except RecursionError:
                raise HTTPError(400, "malformed JSON body: nested too deeply") from None
            if not isinstance(body, dict):
                raise HTTPError(422, f"JSON body must be an object with 'text_command', got {type(body).__name__}")
            text = body.get("text_command")
        elif not ctype and not await request.body():
            text = None  # an empty POST: the field is simply missing
        else:
            raise HTTPError(
                415,
                f"unsupported content type {ctype or '(none)'!r}; send a form field "
                'text_command or a JSON body {"text_command": ...}',
            )
        if text is None:
            raise HTTPError(422, "missing field 'text_command'")
        text = _check_text(text, "text_command")
        t = await on_model(request, _translate, text, cfg.mode)
        if cfg.on_rosgpt is not None and t.valid:
            cfg.on_rosgpt(t)
        return {
            **envelope(worker.obj.ontology, t.commands, t.error, t.dropped),
            **t.reply(("commands", "valid", "status", "error", "latency_ms", "warnings", "dropped")),
        }

    @app.post(
        "/api/translate", summary="text -> command list, validity, latency", responses=_errors(400, 413, 422, 503, 504)
    )
    async def api_translate(req: TranslateRequest, request: Request):
        text = _check_text(req.text, "text")
        mode = _check_mode(req.mode, cfg.mode)
        t = await on_model(request, _translate, text, mode)
        return t.reply()

    @app.post(
        "/api/execute",
        summary="run commands (or a text, translated first) on the simulated robot",
        responses=_errors(400, 409, 413, 422, 503, 504),
    )
    async def api_execute(req: ExecuteRequest, request: Request):
        for name in ("commands", "text"):
            if name in req.model_fields_set and getattr(req, name) is None:
                raise HTTPError(
                    422,
                    f"field {name!r} is null; give a {'list' if name == 'commands' else 'string'} or leave it out",
                    param=name,
                )
        if (req.commands is None) == (req.text is None):
            raise HTTPError(422, "give exactly one of 'commands' (a ROSGPT command list) or 'text'")
        mode = _check_mode(req.mode, cfg.mode)  # checked even when unused: the schema says which modes exist
        onto = _robot(req.robot)
        translation = None
        commands = req.commands
        if req.text is not None:
            if onto is not ready().ontology:
                raise HTTPError(
                    409,
                    f"this server translates for {ready().ontology.name!r}; start one with --robot "
                    f"{onto.name} to translate for {onto.name!r} (commands run for any packaged robot)",
                    param="robot",
                )
            text = _check_text(req.text, "text")
            t = await on_model(request, _translate, text, mode)
            translation = t.reply(("text", "commands", "valid", "status", "latency_ms", "warnings", "dropped"))
            if not t.valid:
                return {"translation": translation, "report": None}
            commands = t.commands
        assert commands is not None  # exactly one of commands/text, and a valid translation has a list
        if len(commands) > MAX_PLAN_COMMANDS:
            raise HTTPError(413, f"{len(commands)} commands; the limit is {MAX_PLAN_COMMANDS}")
        # The simulation is CPU work too: it runs in the model thread, so it queues fairly with
        # translations and is bounded by the same limits.
        report = await on_model(request, _simulate, commands, onto)
        return {"translation": translation, "report": report}

    def _robot(name):
        """The ontology of robot ``name`` (None: the one this server translates for); 422 if unknown."""
        served = ready().ontology
        if name is None or name == served.name:
            return served
        if name not in packaged_robots():
            raise HTTPError(422, f"unknown robot {name!r}; packaged: {', '.join(packaged_robots())}", param="robot")
        return _packaged(name)

    def _simulate(tr, commands, onto):
        from ..sim.simulate import simulate

        try:
            return simulate(commands, onto).to_dict()
        except Cancelled:
            raise
        except RosgptLocalError as e:
            raise InputError(str(e)) from e

    def ready():
        """The Translator, or 503 while the model loads (or after it failed to)."""
        if worker.state != "ready":
            detail = (
                f"the model failed to load: {worker.error}"
                if worker.state == "failed"
                else "the model is still loading"
            )
            raise HTTPError(503, detail, {"Retry-After": "5"})
        return worker.obj

    @app.get(
        "/api/world",
        summary="walls, obstacles and places of a robot's world, which robot and simulator it is, and the robots",
        responses=_errors(422, 503),
    )
    async def api_world(
        robot: str | None = Query(
            None, description="a packaged robot (default: this server's)", json_schema_extra={"enum": packaged_robots()}
        ),
    ):
        served = ready().ontology
        onto = _robot(robot)
        return {
            **onto.world.to_dict(),
            "robot": onto.name,
            "simulator": onto.simulator,
            "translates": onto is served,  # a text can be sent for this robot
            "robots": packaged_robots(),
        }

    add_openai_routes(app, ready, on_model, _check_text)

    @app.get("/", include_in_schema=False)
    async def index():
        return FileResponse(STATIC / "index.html", media_type="text/html")

    app.mount("/static", StaticFiles(directory=STATIC), name="static")
    app.add_middleware(_BodyLimit, limit=MAX_BODY_BYTES)
    if origins:  # added last, so outermost: refusals (413, 415, 503) carry the header too
        from fastapi.middleware.cors import CORSMiddleware

        app.add_middleware(
            CORSMiddleware,
            allow_origins=origins,
            allow_methods=["GET", "POST"],
            allow_headers=["Content-Type"],
            max_age=600,
        )
    return app
