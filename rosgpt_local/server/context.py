"""What every route shares: the settings, the model worker, and how work on the model becomes HTTP.

One ``Served`` per app (``app.state.served``); a route asks for it with ``ctx: Ctx``, so the
routers (routes.py, openai_api.py) are plain module-level functions (``ctx: Ctx``) and queue, time out and
refuse in one way.
"""

from __future__ import annotations

import dataclasses
import functools
import logging
import threading
import time
from functools import lru_cache
from typing import Annotated, Any

from fastapi import Depends, Request

from ..errors import Busy, Cancelled, ClientGone, InputError, ModelError, NotReady, RosgptLocalError, TimedOut
from ..ontology import load_ontology
from ..service import ModelWorker, make_loader
from ..translator import MODES, check_text
from .http import HTTPError, status_of
from .settings import ServerConfig, robot_sources

__all__ = ["Served", "Ctx", "served", "check_text_field", "check_mode_field", "translate", "simulate"]

log = logging.getLogger("rosgpt_local.server")


def check_text_field(text: Any, field: str) -> str:
    """translator.check_text's rules, as HTTP (TextTooLong is 413, the rest 422: STATUS_OF)."""
    try:
        return check_text(text)
    except InputError as e:
        raise HTTPError(status_of(e), f"field {field!r}: {e}", param=field) from None


def check_mode_field(mode: Any, default: str) -> str:
    """A request's ``mode``: ``default`` when none is given, 422 when it is not one of MODES."""
    if mode is None:
        return default
    if mode not in MODES:
        raise HTTPError(422, f"unknown mode {mode!r}; allowed: {', '.join(MODES)}")
    return mode


@lru_cache(maxsize=16)
def _ontology(source: str):
    """A robot's ontology (a packaged name or a file), loaded once."""
    return load_ontology(source)


class Served:
    """The app's settings and model worker, and the three things routes do with them.

    The server translates for its own robot (the worker's Translator, loaded at start), for
    every other packaged robot and for each ontology of ``cfg.ontologies`` (``robots``): a
    robot's Translator, on its own tuned model, is built in the model thread at its first
    request (``on_model(..., robot=NAME)``) and kept."""

    def __init__(self, cfg: ServerConfig, worker: ModelWorker):
        self.cfg, self.worker = cfg, worker
        self.sources = robot_sources(cfg)  # robot name -> its ontology (packaged name or file)
        self.started = int(time.time())  # /v1/models' "created"
        self._robots: dict[str, Any] = {}  # robot name -> its Translator, the served one's excepted
        self.switch_s: dict[str, float] = {}  # robot name -> seconds its Translator took to build

    async def on_model(self, request: Request, fn, *args, robot: str | None = None):
        """Run ``fn(translator, *args)`` in the model thread for ``request``, on ``robot``'s
        Translator (None: the served robot's): the job stops if the request times out or the
        client disconnects (worker.py, cancel.py)."""
        job = fn if robot is None else functools.partial(self._on_robot, robot, fn)
        try:
            return await self.worker.run(job, *args, disconnected=request.is_disconnected)
        except HTTPError:
            raise
        except RosgptLocalError as e:
            raise self._as_http(request, e) from None

    def _as_http(self, request: Request, e: RosgptLocalError) -> HTTPError:
        """The HTTPError for an exception of the work: its status from STATUS_OF, a message and
        Retry-After that say what to do."""
        detail, headers = str(e), {}
        if isinstance(e, NotReady):
            detail = self._not_ready()
            headers = {"Retry-After": "5"}
        elif isinstance(e, Busy):
            detail, headers = f"busy: {e}; retry later", {"Retry-After": str(self.worker.retry_after())}
        elif isinstance(e, TimedOut):
            detail = f"timed out: {e}; the work was stopped"
        elif isinstance(e, ClientGone):
            log.info("client left %s before its result; the work was stopped", request.url.path)
            detail = "client closed the request"
        elif isinstance(e, ModelError):
            detail, headers = f"the model failed on this request: {e}", {"Retry-After": "1"}
        return HTTPError(status_of(e), detail, headers)

    def _not_ready(self) -> str:
        w = self.worker
        return f"the model failed to load: {w.error}" if w.state == "failed" else "the model is still loading"

    def ready(self):
        """The Translator, or 503 while the model loads (or after it failed to)."""
        if self.worker.state != "ready":
            raise HTTPError(503, self._not_ready(), {"Retry-After": "5"})
        return self.worker.obj

    def _on_robot(self, name: str, fn, served, *args):
        return fn(self._translator(served, name), *args)

    def _translator(self, served, name: str):
        """``name``'s Translator, built here at its first use (in the model thread: one load at a
        time, queued fairly with the translations)."""
        if name == served.ontology.name:
            return served
        tr = self._robots.get(name)
        if tr is None:
            if self.cfg.backend != "local":
                raise InputError(
                    f"this server's remote backend translates for {served.ontology.name!r} only; "
                    f"start one with --robot {name} for {name!r}"
                )
            t0 = time.perf_counter()
            if self.cfg.robot_factory is not None:
                tr = self.cfg.robot_factory(self.sources[name])
            else:  # the robot's own tuned model, and its own world: --model and --world are the served robot's
                # its adapter over the served robot's weights, not a copy of its own (~420 MB each)
                share = getattr(served, "backend", None) if self.cfg.share_weights else None
                cfg = dataclasses.replace(
                    self.cfg, ontology=self.sources[name], model=None, world=None, translator_factory=None, share=share
                )
                tr = make_loader(cfg)()
            self.switch_s[name] = round(time.perf_counter() - t0, 2)
            log.info("robot %s loaded in %.1f s", name, self.switch_s[name])
            self._robots[name] = tr
        return tr

    def loaded(self, name: str):
        """``name``'s Translator if it is built (read from any thread), else None."""
        served = self.worker.obj if self.worker.state == "ready" else None
        return served if served is not None and served.ontology.name == name else self._robots.get(name)

    def robots(self) -> list[str]:
        """The robots this server translates for, its own first, then the packaged ones and the
        ontologies it was given (``robot_sources``)."""
        return list(self.sources)

    def robot(self, name: str | None):
        """A robot's ontology by name (default: the one this server translates for)."""
        served = self.ready().ontology
        if name is None or name == served.name:
            return served
        if name not in self.sources:
            raise HTTPError(422, f"unknown robot {name!r}; this server's: {', '.join(self.sources)}", param="robot")
        return _ontology(self.sources[name])


async def served(request: Request) -> Served:
    """The app's ``Served`` (a FastAPI dependency; async, so it needs no worker thread: /healthz
    must answer while the model loads and holds the interpreter)."""
    return request.app.state.served


# A route's parameter ``ctx: Ctx`` is the app's Served.
Ctx = Annotated[Served, Depends(served)]


def translate(tr, text: str, mode: str):
    """A translation, in the model thread."""
    return tr.translate(text, mode=mode)


def simulate(tr, commands: list, onto, live=None) -> dict:
    """A simulation, in the model thread (CPU work too: it queues fairly with translations); with
    ``live`` (a sim.live.LiveView), the run then plays on it in a thread of its own."""
    from ..sim.simulate import simulate as run

    try:
        report = run(commands, onto)
    except Cancelled:
        raise
    except RosgptLocalError as e:
        raise InputError(str(e)) from e
    if live is not None:  # at the simulator's pace: the reply does not wait for it
        threading.Thread(target=live.play, args=(onto.world, report, commands), daemon=True).start()
    return report.to_dict()
