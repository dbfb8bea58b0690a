"""Where one request's time goes: named phases summed per request, for a server's log and Server-Timing header.

A `Phases` recorder is made current for the code that serves one request (a context variable, so two requests
never mix, and a thread started with a copy of the context, such as a dialog thread, adds to the same one);
`phase(name)` adds the wall time of its block to the current recorder and does nothing when there is none, so
the CLI and tests pay one context-variable lookup per block. Written by hand because it is a dozen lines: a
tracing library (OpenTelemetry) would add a dependency and an exporter for what one log line says.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar


class Phases:
    """Milliseconds per phase name, in the order the phases first ran; safe to add to from several threads."""

    def __init__(self) -> None:
        self.ms: dict[str, float] = {}
        self._lock = threading.Lock()

    def add(self, name: str, ms: float) -> None:
        with self._lock:
            self.ms[name] = self.ms.get(name, 0.0) + ms

    def items(self) -> list[tuple[str, float]]:
        with self._lock:
            return list(self.ms.items())


_CURRENT: ContextVar[Phases | None] = ContextVar("clarinav_phases", default=None)


@contextmanager
def recording(phases: Phases) -> Iterator[Phases]:
    """Make `phases` the current recorder for the block (and for threads started with a copy of its context)."""
    token = _CURRENT.set(phases)
    try:
        yield phases
    finally:
        _CURRENT.reset(token)


def current() -> Phases | None:
    return _CURRENT.get()


def add_time(name: str, ms: float) -> None:
    """Add `ms` to phase `name` of the current recorder, if any."""
    phases = _CURRENT.get()
    if phases is not None:
        phases.add(name, ms)


@contextmanager
def phase(name: str) -> Iterator[None]:
    """Add the block's wall time to phase `name` of the current recorder (no recorder: nothing is timed)."""
    phases = _CURRENT.get()
    if phases is None:
        yield
        return
    began = time.perf_counter()
    try:
        yield
    finally:
        phases.add(name, (time.perf_counter() - began) * 1000.0)
