"""Per-request phase timings: a `Server-Timing` header on every API answer and one log line per request.

The middleware makes a `clarinav.timing.Phases` recorder current for the request; the dialog service, the
dialog (grounding, ambiguity check, translation), the embedder and the planner add their phases to it
(`queue` for the wait for a dialog thread, `turn` and `turn.cpu` for the turn's wall and CPU time on it,
`db.read`, `db.write`, `plan.search`, `plan.smooth`, ...), and `gc` is the time the garbage collector held
the interpreter while the request ran. A turn whose `turn` is far above its `turn.cpu` waited for the GIL or
a core; one whose `total` is far above the sum of its phases waited outside the dialog (auth, threadpool).
The log line (logger `clarinav.server.timing`) is at INFO, and at WARNING when the request took longer
than `slow_ms`, so a server run at the default `--log-level info` logs every request and one at `warning`
only the slow ones.
"""

from __future__ import annotations

import gc
import logging
import threading
import time
from typing import Any

from starlette.datastructures import MutableHeaders
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from clarinav.timing import Phases, recording

log = logging.getLogger("clarinav.server.timing")
SLOW_MS = 200.0
"""Requests slower than this are logged at WARNING (the latency goal of docs/server.md)."""


class GarbageCollectorClock:
    """Total milliseconds the process's garbage collector has run (it holds the GIL, so every thread
    waits); installed once per process through `gc.callbacks`."""

    def __init__(self) -> None:
        self.total_ms = 0.0
        self.collections = 0
        self._began = 0.0

    def __call__(self, phase: str, info: dict[str, Any]) -> None:
        if phase == "start":
            self._began = time.perf_counter()
        else:
            self.total_ms += (time.perf_counter() - self._began) * 1000.0
            self.collections += 1


_CLOCK: list[GarbageCollectorClock] = []
_CLOCK_LOCK = threading.Lock()


def gc_clock() -> GarbageCollectorClock:
    """The process's collector clock, installed on first use."""
    with _CLOCK_LOCK:
        if not _CLOCK:
            _CLOCK.append(GarbageCollectorClock())
            gc.callbacks.append(_CLOCK[0])
        return _CLOCK[0]


def server_timing(phases: list[tuple[str, float]]) -> str:
    """The `Server-Timing` header value: `name;dur=ms` for each phase (names are tokens: letters, dots)."""
    return ", ".join(f"{name};dur={ms:.1f}" for name, ms in phases)


def log_line(method: str, path: str, status: int, phases: list[tuple[str, float]]) -> str:
    return f"{method} {path} {status} " + " ".join(f"{name}={ms:.1f}" for name, ms in phases)


class RequestTiming:
    """ASGI middleware timing every /api request: its phases go to the header and to the log."""

    def __init__(self, app: ASGIApp, slow_ms: float = SLOW_MS) -> None:
        self.app, self.slow_ms = app, slow_ms
        self.clock = gc_clock()

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or not scope.get("path", "").startswith("/api/"):
            await self.app(scope, receive, send)
            return
        phases, began, collected = Phases(), time.perf_counter(), self.clock.total_ms
        status = 0

        def finished() -> list[tuple[str, float]]:
            return [("total", (time.perf_counter() - began) * 1000.0), *phases.items(),
                    ("gc", self.clock.total_ms - collected)]

        async def timed(message: Message) -> None:
            nonlocal status
            if message["type"] == "http.response.start":
                status = message["status"]
                MutableHeaders(scope=message).append("Server-Timing", server_timing(finished()))
            await send(message)

        with recording(phases):
            await self.app(scope, receive, timed)
        measured = finished()
        route = scope.get("route")
        path = getattr(route, "path", None) or scope.get("path", "")
        log.log(logging.WARNING if measured[0][1] > self.slow_ms else logging.INFO,
                "%s", log_line(scope.get("method", ""), path, status, measured))
