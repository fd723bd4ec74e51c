"""The model service every surface shares: settings (``ServiceConfig``), the loader that builds
and warms the Translator (``make_loader``), and the one worker thread that owns it
(``worker.ModelWorker``). The REST server (``server/``) and the ROS translator node (``ros/``) both
run one, so a node that serves both its topic and the REST API has one model and one queue.

    >>> w = ModelWorker(make_loader(ServiceConfig(model="smollm2-135m-rosgpt")))   # doctest: +SKIP
    >>> w.start().result()                                # loads in the worker's thread  # doctest: +SKIP
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .worker import ModelWorker

__all__ = ["ModelWorker", "SHUTDOWN_S", "ServiceConfig", "build_translator", "make_loader"]

# Seconds a SIGTERM waits for open connections (the REST server's, the ROS node's): a client that
# kept sending a slow body once held the shutdown as long as it pleased (26 s measured); after
# this its task is cancelled.
SHUTDOWN_S = 10


@dataclass
class ServiceConfig:
    """What the model service loads and how it queues: the surfaces' shared settings."""

    model: str | None = None  # registry name, directory, .gguf or hub id (None: default)
    ontology: str | None = None
    mode: str = "constrained"
    threads: int | None = None
    engine: str | None = None  # backends.ENGINES (None: the default, "fast")
    backend: str = "local"  # or "openai": a remote server decodes (backends/openai_backend.py)
    base_url: str | None = None  # with backend "openai": the server's /v1 URL
    api_model: str | None = None
    api_key: str | None = None
    wire: str = "full"  # wire.WIRE_FORMS: the ontology's schema, or "rosgpt" for ROSGPT's own parsers
    world: str | None = None  # a world file or packaged name in place of the ontology's own
    place_ids: bool = False  # place ids on the wire (living_room), as ROSGPT's TurtleBot3 parser reads
    max_pending: int = 8  # requests queued for the model before 503
    timeout_s: float = 60.0  # per request, queueing included
    translator_factory: Any = None  # tests inject a Translator built on a tiny model
    robot_factory: Any = None  # tests: a robot's name -> its Translator (a server's other robots)
    share: Any = None  # a loaded backend whose weights the Translator's model uses (Translator's share)
    share_weights: bool = True  # a server's other robots share its robot's weights (serve --separate-models)


def build_translator(cfg: ServiceConfig):
    """The Translator ``cfg`` describes: on a remote server's model where ``cfg.backend`` is
    "openai", else on a local one (the CLI builds its Translator here too: one mapping of settings)."""
    if cfg.translator_factory is not None:
        return cfg.translator_factory()
    from ..translator import Translator

    local = cfg.backend != "openai"
    backend = None
    if not local:
        from ..backends.openai_backend import OpenAIBackend

        backend = OpenAIBackend(cfg.base_url or "", cfg.api_model, api_key=cfg.api_key)
    return Translator(
        cfg.ontology,
        cfg.model if local else None,
        mode=cfg.mode,
        threads=cfg.threads if local else None,
        engine=cfg.engine if local else None,
        backend=backend,
        wire=cfg.wire,
        world=cfg.world,
        place_ids=cfg.place_ids,
        share=cfg.share if local else None,
    )


def make_loader(cfg: ServiceConfig):
    """The function the model thread runs once: build the Translator, compile, warm up."""

    def load():
        tr = build_translator(cfg)
        tr.constraint  # noqa: B018 - compile (or load) the grammar now, not on the first request
        # Two warm-up commands: the first fills the prompt cache, the second lets an engine build
        # what it builds only once a process translates more than once (the fast engine's int8
        # drafter), so that no client request pays for either.
        tr.translate("move forward 1 meter")
        tr.translate("turn left")
        return tr

    return load
