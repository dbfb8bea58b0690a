"""Request limits for every route: body size (413) and body time (408), checked as the bytes arrive.

A declared Content-Length over the limit is refused before the body is read; a chunked body is counted
as it streams in and refused once it passes the limit, so no request makes the server hold more than the
limit in memory. A body must also arrive within `timeout_s` of the request (408, connection closed), so
a client trickling bytes cannot hold a request open; the wait applies only while the body is incomplete,
never to the disconnect watch of a response being streamed. (Slow headers are cut by the HTTP protocol,
`clarinav.server.protocol`, since no ASGI middleware sees a request before its headers are complete.)
"""

from __future__ import annotations

import asyncio
import time

from starlette.exceptions import HTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from clarinav.server.errors import error_body, send_json

CLOSE = {"Connection": "close"}


class BodyTooLarge(HTTPException):
    def __init__(self, limit: int) -> None:
        super().__init__(413, f"request body is larger than {limit} bytes", headers=CLOSE)


class BodyTooSlow(HTTPException):
    def __init__(self, timeout_s: float) -> None:
        super().__init__(408, f"the request body did not arrive within {timeout_s:g} s", headers=CLOSE)


class BodySizeLimit:
    """ASGI middleware refusing request bodies over `max_bytes` with 413, and slower than `timeout_s` with 408."""

    def __init__(self, app: ASGIApp, max_bytes: int, timeout_s: float | None = None) -> None:
        self.app, self.max_bytes, self.timeout_s = app, max_bytes, timeout_s

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = dict(scope.get("headers", ())).get(b"content-length")
        if declared is not None and (not declared.isdigit() or int(declared) > self.max_bytes):
            status = 413 if declared.isdigit() else 400
            message = f"request body is larger than {self.max_bytes} bytes" if status == 413 \
                else "invalid Content-Length header"
            await send_json(send, status, error_body(status, message), [(b"connection", b"close")])
            return
        received = 0
        complete = False
        deadline = None if self.timeout_s is None else time.monotonic() + self.timeout_s

        async def limited_receive() -> Message:
            nonlocal received, complete
            if complete or deadline is None:
                message = await receive()
            else:
                try:
                    message = await asyncio.wait_for(receive(), max(0.0, deadline - time.monotonic()))
                except TimeoutError:
                    raise BodyTooSlow(self.timeout_s or 0.0) from None
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                complete = not message.get("more_body", False)
                if received > self.max_bytes:
                    raise BodyTooLarge(self.max_bytes)
            return message

        await self.app(scope, limited_receive, send)
