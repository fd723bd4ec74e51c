"""One model, many requests: a single worker thread with a bounded queue and per-request timeouts.

Why one thread: a loaded model is ~0.5 GB and torch already uses every core for one generation,
so running two at once only makes both slower; requests are served in arrival order instead. The
queue is bounded so that a burst is refused at once (503 + Retry-After) rather than left waiting
for minutes, and each request has a timeout. The model loads in that same thread at startup, so
the server answers /healthz (state ``loading``) while it loads.

Admission matches capacity: the worker measures how long a job takes (a moving average), and a
request whose expected wait (the jobs before it and its own) is over half the timeout is refused
at once with Busy, not accepted to time out later. Half, because the estimate comes from jobs run
before the burst that it is applied to: on two cores the burst's own HTTP handling (and, in a
test, its client threads) competes with the model thread for the CPU and the GIL, and the full
suite measured burst jobs up to ~2x the idle ones; a queue admitted to exactly the timeout turned
that into 504s. A job that has run longer than the average so far counts at its own elapsed time,
so the estimate rises during a burst instead of after it. A job whose request timed out, or whose client
went away, is told to stop (cancel.py): it ends at its next clause or simulation step, so the
model thread is free for the next request instead of finishing work nobody waits for.
"""

from __future__ import annotations

import asyncio
import math
import threading
import time
from collections.abc import Awaitable, Callable
from concurrent.futures import Future, ThreadPoolExecutor
from typing import Any

from .. import cancel
from ..errors import Busy, Cancelled, ClientGone, NotReady, TimedOut

__all__ = ["ModelWorker"]

#: The share of the timeout an admitted request's expected wait may fill (the reason is above).
ADMIT_SHARE = 0.5


class ModelWorker:
    """One model, one thread: loads in the background, queues requests, bounds and cancels them."""

    def __init__(self, load: Callable[[], object], *, max_pending: int = 8, timeout_s: float = 60.0):
        if max_pending < 1:
            raise ValueError(f"max_pending must be >= 1, got {max_pending}")
        if timeout_s <= 0:
            raise ValueError(f"timeout_s must be > 0, got {timeout_s}")
        self.max_pending, self.timeout_s = max_pending, timeout_s
        self.state = "loading"
        self.error: str | None = None
        self.load_seconds: float | None = None
        self.obj: Any = None  # what load() returned (the Translator), once ready
        self._load = load
        self._pending = 0
        self._lock = threading.Lock()
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="rosgpt-model")
        self._started = time.perf_counter()
        self.service_s: float | None = None  # moving average of a job's run time (admission control)
        self._running_since: float | None = None  # perf_counter() when the running job began
        self.cancelled = 0  # jobs told to stop because nobody waited any more
        self.stopped = 0  # of those, jobs that were running and stopped at a safe point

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

    def expected_wait(self, pending: int | None = None) -> float:
        """Seconds a new request would take, queue included, by the measured service time (or the
        running job's elapsed time, where that is longer: the machine is slower than measured)."""
        n = self._pending if pending is None else pending
        if self.service_s is None:
            return 0.0
        per_job = self.service_s
        since = self._running_since
        if since is not None:
            per_job = max(per_job, time.perf_counter() - since)
        return (n + 1) * per_job

    def submit(self, fn: Callable, *args, cancel_event: threading.Event | None = None) -> Future:
        """Queue ``fn(obj, *args)`` for the model thread. Raises NotReady or Busy at once."""
        if self.state != "ready":
            raise NotReady(self.error or "the model is still loading")
        with self._lock:
            if self._pending >= self.max_pending:
                raise Busy(f"{self._pending} requests are queued (the limit is {self.max_pending})")
            wait = self.expected_wait()
            if wait > ADMIT_SHARE * self.timeout_s and self._pending:
                raise Busy(
                    f"{self._pending} requests are queued; at ~{wait / (self._pending + 1):.2f} s each this "
                    f"one would wait ~{wait:.1f} s, over half the {self.timeout_s:g} s timeout"
                )
            self._pending += 1
        event = cancel_event or threading.Event()

        def job(obj):
            if event.is_set():  # nobody waits for it any more: do not start it
                raise TimedOut("cancelled before it started")
            t0 = self._running_since = time.perf_counter()
            try:
                with cancel.scope(event):
                    return fn(obj, *args)
            except Cancelled:
                self.stopped += 1
                raise
            finally:
                self._running_since = None
                dt = time.perf_counter() - t0
                self.service_s = dt if self.service_s is None else 0.8 * self.service_s + 0.2 * dt

        fut = self._pool.submit(job, self.obj)
        # Released when the work really ends (or is cancelled while still queued), not when the
        # client stops waiting: the bound counts what the model thread still has to do.
        fut.add_done_callback(self._release)
        return fut

    def retry_after(self) -> int:
        """Seconds a refused client should wait: the queue's expected drain time, at least 1."""
        return max(1, math.ceil(self.expected_wait(self._pending - 1)))

    def _abandon(self, fut: Future, event: threading.Event) -> None:
        if not fut.done():
            self.cancelled += 1
        event.set()
        fut.cancel()

    def run_sync(self, fn: Callable, *args):
        """``run`` for threads that are not an event loop (ROS callbacks); same queue and bound."""
        from concurrent.futures import TimeoutError as FutureTimeout

        event = threading.Event()
        fut = self.submit(fn, *args, cancel_event=event)
        try:
            return fut.result(timeout=self.timeout_s)
        except FutureTimeout:
            self._abandon(fut, event)
            raise TimedOut(f"no result within {self.timeout_s:g} s") from None

    async def run(self, fn: Callable, *args, disconnected: Callable[[], Awaitable[bool]] | None = None):
        """Run ``fn(obj, *args)`` in the model thread. Raises NotReady, Busy, TimedOut, or
        ClientGone when ``disconnected()`` (polled every 0.25 s) says the client left; in the last
        two cases the job is told to stop."""
        event = threading.Event()
        fut = self.submit(fn, *args, cancel_event=event)
        waiter = asyncio.wrap_future(fut)
        loop = asyncio.get_running_loop()
        deadline = loop.time() + self.timeout_s
        try:
            while True:
                left = deadline - loop.time()
                if left <= 0:
                    raise TimedOut(f"no result within {self.timeout_s:g} s")
                done, _ = await asyncio.wait({waiter}, timeout=min(left, 0.25) if disconnected else left)
                if done:
                    return waiter.result()
                if disconnected is not None and await disconnected():
                    raise ClientGone("the client disconnected")
        except BaseException:  # TimedOut, ClientGone, or the handler itself cancelled
            self._abandon(fut, event)
            raise

    def shutdown(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)
