"""HTTP errors as this server answers them: one class to raise, one function that writes the body.

Every route answers ``{"detail": message}``; the OpenAI-compatible routes under ``/v1/`` answer
OpenAI's shape instead, ``{"error": {"message", "type", "param", "code"}}``, because that is what
the ``openai`` SDK and its users parse. The status is the same either way.
"""

from __future__ import annotations

import logging

from fastapi import FastAPI
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from pydantic import BaseModel, Field
from starlette.exceptions import HTTPException as StarletteHTTPException

from ..errors import (
    Busy,
    Cancelled,
    ClientGone,
    InputError,
    ModelError,
    NotReady,
    PlanError,
    RosgptLocalError,
    TextTooLong,
    TimedOut,
)

__all__ = [
    "HTTPError",
    "ErrorBody",
    "OpenAIErrorBody",
    "error_body",
    "OPENAI_PREFIX",
    "STATUS_OF",
    "status_of",
    "ERROR_TEXTS",
    "error_responses",
    "install_error_handlers",
]

log = logging.getLogger("rosgpt_local.server")

OPENAI_PREFIX = "/v1/"

# The package's own exceptions as HTTP statuses: one table for every route, most specific first.
STATUS_OF: tuple[tuple[type[RosgptLocalError], int], ...] = (
    (TextTooLong, 413),
    (InputError, 422),
    (PlanError, 422),
    (NotReady, 503),
    (Busy, 503),
    (TimedOut, 504),
    (Cancelled, 504),  # stopped because its request timed out (or its client left: 499 first)
    (ClientGone, 499),  # nginx's "client closed request": logged, nobody reads the body
    (ModelError, 503),
)


def status_of(e: RosgptLocalError) -> int:
    """The HTTP status of one of the package's exceptions (500 for one the table lacks: a bug)."""
    return next((status for cls, status in STATUS_OF if isinstance(e, cls)), 500)


# What each error status means, in the OpenAPI document of every route (ours and /v1).
ERROR_TEXTS = {
    400: "malformed or too deeply nested JSON, or a request this server cannot honour (the message names the field)",
    409: "the request conflicts with how this server is set up (a text for a robot it does not translate for)",
    413: "body or text over its limit",
    415: "unsupported content type",
    422: "a field is missing or unusable (the message names it)",
    503: "the model is loading or failed, or the queue is full or too slow (see Retry-After)",
    504: "the request took longer than the server's timeout",
}


def error_responses(*codes: int, model: type[BaseModel] | None = None) -> dict:
    """OpenAPI ``responses`` for these error statuses, with ``model`` (default ErrorBody) as body."""
    return {c: {"model": model or ErrorBody, "description": ERROR_TEXTS[c]} for c in codes}


class HTTPError(RosgptLocalError):
    """Answer ``status`` with ``detail``; ``param`` names the request field (OpenAI's ``param``)."""

    def __init__(self, status: int, detail: str, headers: dict | None = None, param: str | None = None):
        super().__init__(detail)
        self.status, self.detail, self.headers, self.param = status, detail, headers or {}, param


class ErrorBody(BaseModel):
    """Every error this server answers outside /v1: one message, never a list (FastAPI's default
    schema says a list of validation errors; ours are rewritten into one sentence naming the field)."""

    detail: str = Field(description="what was wrong, naming the field or limit")


class OpenAIError(BaseModel):
    message: str
    type: str = Field(description="invalid_request_error (4xx) or server_error (5xx)")
    param: str | None = Field(None, description="the request field at fault, when one is")
    code: str | None = None


class OpenAIErrorBody(BaseModel):
    """Every error under /v1: OpenAI's shape."""

    error: OpenAIError


def error_body(path: str, status: int, message: str, param: str | None = None) -> dict:
    """The JSON error body for ``path``: ``{detail}``, or OpenAI's shape under /v1/."""
    if not path.startswith(OPENAI_PREFIX):
        return {"detail": message}
    kind = "invalid_request_error" if status < 500 else "server_error"
    code = {
        404: "not_found",
        413: "request_too_large",
        415: "unsupported_media_type",
        503: "overloaded",
        504: "timeout",
    }.get(status)
    return {"error": {"message": message, "type": kind, "param": param, "code": code}}


def install_error_handlers(app: FastAPI) -> None:
    """Every error as JSON with a message (``error_body``), never a traceback."""
    app.add_exception_handler(HTTPError, _http_error)  # type: ignore[arg-type]
    app.add_exception_handler(StarletteHTTPException, _framework_error)  # type: ignore[arg-type]
    app.add_exception_handler(RequestValidationError, _validation)  # type: ignore[arg-type]
    app.add_exception_handler(Exception, _unexpected)


async def _http_error(request, exc: HTTPError):
    return JSONResponse(
        error_body(request.url.path, exc.status, exc.detail, exc.param), status_code=exc.status, headers=exc.headers
    )


async def _framework_error(request, exc: StarletteHTTPException):  # 404, 405, an unparsable body
    detail = exc.detail if isinstance(exc.detail, str) else str(exc.detail)
    if exc.status_code == 400 and "parsing the body" in detail:
        detail = "malformed body: not valid JSON (or form data), or nested too deeply"
    return JSONResponse(
        error_body(request.url.path, exc.status_code, detail),
        status_code=exc.status_code,
        headers=getattr(exc, "headers", None),
    )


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


async def _unexpected(request, exc: Exception):
    log.exception("unexpected error on %s", request.url.path)
    msg = f"internal error ({type(exc).__name__}); see the server log"
    return JSONResponse(error_body(request.url.path, 500, msg), status_code=500)
