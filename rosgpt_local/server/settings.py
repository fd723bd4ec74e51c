"""The REST server's settings: the service's (model, ontology, queue) plus its own, checked once."""

from __future__ import annotations

import re
from dataclasses import dataclass, fields
from typing import Any

from ..errors import InputError
from ..service import ServiceConfig
from ..translator import check_mode

__all__ = ["ServerConfig", "check_origin", "checked_origins", "robot_sources"]


@dataclass
class ServerConfig(ServiceConfig):
    """The service's settings and the REST server's own."""

    on_rosgpt: Any = None  # called with each /rosgpt Translation (the ROS node publishes it)
    cors_origins: tuple[str, ...] = ()  # origins whose pages may call the API (ROSGPT's page); none by default
    live: Any = None  # a sim.live.LiveView (serve --foxglove): each /api/execute run is played on it
    ontologies: tuple[str, ...] = ()  # more robots (serve --ontology, repeated): files or packaged names

    @classmethod
    def of(cls, service: ServiceConfig, **server) -> ServerConfig:
        """``service``'s settings with the server's own ``server`` ones."""
        return cls(**{f.name: getattr(service, f.name) for f in fields(service)}, **server)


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


def robot_sources(cfg: ServerConfig) -> dict[str, str]:
    """Every robot the server translates for, by name: the ontology it is loaded from (a
    packaged name or a file). The served robot first, then the packaged ones, then each of
    ``cfg.ontologies`` (each loaded here, so a bad file is an OntologyError naming it before
    anything loads). A name given twice by different ontologies is an InputError: a request
    could not say which it means."""
    from ..ontology import default_ontology, load_ontology, ontology_path, packaged_robots

    served = load_ontology(cfg.ontology) if cfg.ontology else default_ontology()
    out = {served.name: cfg.ontology or served.name}
    for name in packaged_robots():
        out.setdefault(name, name)
    for source in cfg.ontologies:
        name = load_ontology(source).name
        known = out.get(name)
        if known is not None and ontology_path(known).resolve() != ontology_path(source).resolve():
            raise InputError(
                f"ontology {source} names its robot {name!r}, as {known} does: give it another name "
                "(its name: field), so that a request's robot says which one it means"
            )
        out[name] = source
    return out


def checked_origins(cfg: ServerConfig) -> list[str]:
    """Refuse settings the server cannot run with (before anything loads); its CORS origins."""
    check_mode(cfg.mode)
    if cfg.backend not in ("local", "openai"):
        raise InputError(f"unknown backend {cfg.backend!r}; allowed: local, openai")
    if cfg.backend == "openai" and not cfg.base_url:
        raise InputError("backend 'openai' needs base_url, the server's /v1 URL")
    if cfg.ontologies and cfg.backend != "local":
        raise InputError("more robots (--ontology, repeated) need the local backend: a remote one translates for one")
    return [check_origin(o) for o in cfg.cors_origins]
