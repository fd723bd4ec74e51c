"""ASGI middleware: the body limit (413 before a byte reaches a route) and CORS when asked for."""

from __future__ import annotations

from fastapi import FastAPI
from fastapi.responses import JSONResponse

from .http import error_body

__all__ = ["BodyLimit", "add_middleware"]


class BodyLimit:
    """ASGI middleware: refuse bodies over ``limit`` bytes with 413, by header or while streaming."""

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


def add_middleware(app: FastAPI, limit: int, origins: list[str]) -> None:
    """The body limit, and CORS for ``origins`` (none: no CORS headers at all)."""
    app.add_middleware(BodyLimit, limit=limit)
    if origins:  # added last, so outermost: refusals (413, 415, 503) carry the header too
        from fastapi.middleware.cors import CORSMiddleware

        app.add_middleware(
            CORSMiddleware,
            allow_origins=origins,
            allow_methods=["GET", "POST"],
            allow_headers=["Content-Type"],
            max_age=600,
        )
