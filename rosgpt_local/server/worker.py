"""One model, many requests: a single worker thread with a bounded queue and per-request timeouts.

Why one thread: a loaded model is ~0.5 GB and torch already uses every core for one generation,
so running two at once only makes both slower; requests are served in arrival order instead. The
queue is bounded so that a burst is refused at once (503 + Retry-After) rather than left waiting
for minutes, and each request has a timeout. The model loads in that same thread at startup, so
the server answers /healthz (state ``loading``) while it loads.
"""

from __future__ import annotations

import asyncio
import threading
import time
from concurrent.futures import Future, ThreadPoolExecutor
from typing import Callable

__all__ = ["ModelWorker", "NotReady", "Busy", "TimedOut", "STATES"]

STATES = ("loading", "ready", "failed")


class NotReady(Exception):
    """The model is still loading, or failed to load."""


class Busy(Exception):
    """The queue is full."""


class TimedOut(Exception):
    """The request waited or ran longer than the timeout."""


class ModelWorker:
    def __init__(self, load: Callable[[], object], *, max_pending: int = 8, timeout_s: float = 60.0):
        if max_pending < 1:
            raise ValueError(f"max_pending must be >= 1, got {max_pending}")
        if timeout_s <= 0:
            raise ValueError(f"timeout_s must be > 0, got {timeout_s}")
        self.max_pending, self.timeout_s = max_pending, timeout_s
        self.state = "loading"
        self.error: str | None = None
        self.load_seconds: float | None = None
        self.obj = None
        self._load = load
        self._pending = 0
        self._lock = threading.Lock()
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="rosgpt-model")
        self._started = time.perf_counter()

    def start(self) -> Future:
        """Begin loading in the worker thread; returns the load's future."""
        self._started = time.perf_counter()
        return self._pool.submit(self._do_load)

    def _do_load(self) -> None:
        try:
            self.obj = self._load()
            self.state = "ready"
        except BaseException as e:  # noqa: BLE001 - reported on /healthz, never raised into the pool
            self.error = f"{type(e).__name__}: {e}"
            self.state = "failed"
        finally:
            self.load_seconds = time.perf_counter() - self._started

    @property
    def pending(self) -> int:
        return self._pending

    def _release(self, _fut) -> None:
        with self._lock:
            self._pending -= 1

    def submit(self, fn: Callable, *args) -> Future:
        """Queue ``fn(obj, *args)`` for the model thread. Raises NotReady or Busy at once."""
        if self.state != "ready":
            raise NotReady(self.error or "the model is still loading")
        with self._lock:
            if self._pending >= self.max_pending:
                raise Busy(f"{self._pending} requests are queued (the limit is {self.max_pending})")
            self._pending += 1
        fut = self._pool.submit(fn, self.obj, *args)
        # Released when the work really ends (or is cancelled while still queued), not when the
        # client stops waiting: the bound counts what the model thread still has to do.
        fut.add_done_callback(self._release)
        return fut

    def run_sync(self, fn: Callable, *args):
        """``run`` for threads that are not an event loop (ROS callbacks); same queue and bound."""
        from concurrent.futures import TimeoutError as FutureTimeout

        fut = self.submit(fn, *args)
        try:
            return fut.result(timeout=self.timeout_s)
        except FutureTimeout:
            fut.cancel()
            raise TimedOut(f"no result within {self.timeout_s:g} s") from None

    async def run(self, fn: Callable, *args):
        """Run ``fn(obj, *args)`` in the model thread. Raises NotReady, Busy or TimedOut."""
        fut = self.submit(fn, *args)
        try:
            return await asyncio.wait_for(asyncio.wrap_future(fut), self.timeout_s)
        except asyncio.TimeoutError:
            raise TimedOut(f"no result within {self.timeout_s:g} s") from None

    def shutdown(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)
