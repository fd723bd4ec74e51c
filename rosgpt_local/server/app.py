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

Laid out by concern (as llama-cpp-python's server is): settings.py (ServerConfig), types.py (the
request and reply schemas, the limits), http.py (errors and their handlers), middleware.py (body
limit, CORS), context.py (what routes share: the model queue, readiness), routes.py and
openai_api.py (the routes). This module only puts them together.
"""

from __future__ import annotations

import logging
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.staticfiles import StaticFiles

from .. import __version__
from ..ontology import packaged_robots
from ..service import SHUTDOWN_S, ModelWorker, make_loader
from . import openai_api, routes
from .context import Served
from .http import install_error_handlers
from .middleware import add_middleware
from .settings import ServerConfig, check_origin, checked_origins
from .types import MAX_BODY_BYTES, MAX_PLAN_COMMANDS

__all__ = ["create_app", "check_origin", "ServerConfig", "MAX_BODY_BYTES", "MAX_PLAN_COMMANDS", "SHUTDOWN_S"]

log = logging.getLogger("rosgpt_local.server")


def create_app(config: ServerConfig | None = None, worker: ModelWorker | None = None) -> FastAPI:
    """The app. ``worker``: share a ModelWorker that the caller starts and stops (the ROS
    translator node does, so its topic and the REST API use one model and one queue)."""
    cfg = config or ServerConfig()
    origins = checked_origins(cfg)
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
    app.state.served = Served(cfg, worker)
    install_error_handlers(app)
    app.include_router(routes.router)
    app.include_router(openai_api.router)
    app.mount("/static", StaticFiles(directory=routes.STATIC), name="static")
    add_middleware(app, MAX_BODY_BYTES, origins)
    robots = app.state.served.robots()
    if sorted(robots) != sorted(packaged_robots()):  # a robot of one's own: served, or given with --ontology
        _robots_in_schema(app, robots)
    return app


def _robots_in_schema(app: FastAPI, robots: list[str]) -> None:
    """The OpenAPI schema with this server's robots wherever it lists the packaged ones (the
    ``robot`` fields and parameters state them as an enum), so that a client or a fuzzer reading
    it may send a robot given with ``--ontology``."""
    packaged, build = sorted(packaged_robots()), app.openapi

    def fix(node) -> None:
        if isinstance(node, dict):
            enum = node.get("enum")
            if isinstance(enum, list) and sorted(e for e in enum if e is not None) == packaged:
                node["enum"] = robots + ([None] if None in enum else [])
            for v in node.values():
                fix(v)
        elif isinstance(node, list):
            for v in node:
                fix(v)

    def openapi():
        if app.openapi_schema is None:
            fix(build())  # build() caches the schema it returns in app.openapi_schema
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
