"""uvicorn's HTTP/1.1 protocol (h11) with a deadline for request headers, which uvicorn itself lacks.

uvicorn closes idle keep-alive connections, but a connection that sends part of a request's headers (or
nothing at all) is kept open for as long as the client likes, so a few hundred such clients hold every
connection a server can take. Here each request's headers must be complete within the header timeout
($CLARINAV_HEADER_TIMEOUT_S, set by `clarinav serve`), counted from the connection's opening or from the
first byte after the previous response; otherwise the server answers 408 and closes the connection.
Body timeouts are the ASGI middleware's job (`clarinav.server.limits`).
"""

from __future__ import annotations

import asyncio
import json
import os
from typing import Any

import h11
from uvicorn.protocols.http.h11_impl import H11Protocol

HEADER_TIMEOUT_ENV = "CLARINAV_HEADER_TIMEOUT_S"
DEFAULT_HEADER_TIMEOUT_S = 10.0


def _timeout_response() -> bytes:
    body = json.dumps({"error": "timeout", "message": "the request headers did not arrive in time"}).encode()
    head = (f"HTTP/1.1 408 Request Timeout\r\ncontent-type: application/json\r\ncontent-length: {len(body)}\r\n"
            "connection: close\r\nx-content-type-options: nosniff\r\n\r\n")
    return head.encode("ascii") + body


class HeaderTimeoutProtocol(H11Protocol):
    """`H11Protocol` that answers 408 and closes when a request's headers take longer than the timeout."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.header_timeout_s = float(os.environ.get(HEADER_TIMEOUT_ENV) or DEFAULT_HEADER_TIMEOUT_S)
        self._header_timer: asyncio.TimerHandle | None = None

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self._arm()

    def connection_lost(self, exc: Exception | None) -> None:
        self._disarm()
        super().connection_lost(exc)

    def data_received(self, data: bytes) -> None:
        if self.conn.their_state is h11.IDLE and self._header_timer is None:
            self._arm()   # the first byte of a further request on a kept-alive connection
        super().data_received(data)
        if self.conn.their_state is not h11.IDLE:
            self._disarm()

    def _arm(self) -> None:
        self._header_timer = self.loop.call_later(self.header_timeout_s, self._headers_too_slow)

    def _disarm(self) -> None:
        if self._header_timer is not None:
            self._header_timer.cancel()
            self._header_timer = None

    def _headers_too_slow(self) -> None:
        self._header_timer = None
        if self.conn.their_state is h11.IDLE and not self.transport.is_closing():
            self.transport.write(_timeout_response())
            self.transport.close()
