"""Stopping work that nobody waits for any more, at safe points.

The server's model thread runs one job at a time (service/worker.py). When a request times out or
its client disconnects, the worker sets that job's event; the job stops at its next safe point:

    with cancel.scope(event):     # the worker, around each job
        ...
        cancel.check()            # the translator between clauses, the executor at every step

``check`` raises ``errors.Cancelled`` when the running job's event is set, and costs a
thread-local lookup otherwise; outside a scope (the CLI, the Python API, the ROS nodes) it does
nothing. A generation in progress finishes its clause first (a few hundred ms at most).
"""

from __future__ import annotations

import threading
from contextlib import contextmanager

from .errors import Cancelled

__all__ = ["scope", "check"]

_local = threading.local()


@contextmanager
def scope(event: threading.Event):
    """Run the body as a job that ``event`` cancels."""
    prev = getattr(_local, "event", None)
    _local.event = event
    try:
        yield
    finally:
        _local.event = prev


def check() -> None:
    """Raise Cancelled if the current thread's job was cancelled; call at safe points."""
    event = getattr(_local, "event", None)
    if event is not None and event.is_set():
        raise Cancelled("stopped: the request timed out or its client went away")
