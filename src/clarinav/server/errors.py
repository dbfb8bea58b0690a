"""Every error reaches the client as `{"error": code, "message": text}` with a fitting status, never a trace.

Known errors map to statuses (bad input 422, unknown world 404, not the caller's world or over the quota
403, conflicts 409, database down 503); any other exception is logged here with its traceback and
answered with a generic 500 body, so clients learn nothing about the code. Request validation errors
name each bad field without echoing its value.
"""

from __future__ import annotations

import json
import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from clarinav.errors import InfeasibleError, InputError
from clarinav.memory import StoreError
from clarinav.server.database import ConflictError, QuotaError
from clarinav.server.worlds import NotYourWorldError, UnknownWorldError

log = logging.getLogger("clarinav.server")

HTTP_CODES = {400: "bad_request", 401: "unauthorized", 403: "forbidden", 404: "not_found",
              405: "method_not_allowed", 408: "timeout", 409: "conflict", 413: "too_large",
              415: "unsupported_media_type", 422: "invalid", 429: "too_many_requests", 500: "internal",
              503: "unavailable"}
INTERNAL_ERROR = {"error": "internal", "message": "internal server error"}


def error_body(status: int, message: str) -> dict[str, str]:
    return {"error": HTTP_CODES.get(status, "error"), "message": message}


def install_error_handlers(app: FastAPI) -> None:
    """Register the handlers of the module docstring on `app`."""

    @app.exception_handler(HTTPException)
    async def http_error(_: Request, exc: HTTPException) -> JSONResponse:
        return JSONResponse(error_body(exc.status_code, str(exc.detail)), status_code=exc.status_code,
                            headers=getattr(exc, "headers", None))

    @app.exception_handler(RequestValidationError)
    async def validation_error(_: Request, exc: RequestValidationError) -> JSONResponse:
        problems = [{"field": ".".join(str(part) for part in error.get("loc", ())), "message": error.get("msg", "")}
                    for error in exc.errors()]
        message = "; ".join(f"{p['field']}: {p['message']}" for p in problems) or "invalid request"
        return JSONResponse({**error_body(422, message), "problems": problems}, status_code=422)

    for error_type, status in ((UnknownWorldError, 404), (NotYourWorldError, 403), (InputError, 422),
                               (InfeasibleError, 422), (ConflictError, 409), (QuotaError, 403)):
        app.add_exception_handler(error_type, _answer_with(status))

    @app.exception_handler(StoreError)
    async def store_error(request: Request, exc: StoreError) -> JSONResponse:
        log.error("database error on %s %s: %s", request.method, request.url.path, exc)
        return JSONResponse(error_body(503, "the database is unavailable; try again later"), status_code=503)


def _answer_with(status: int):
    """A handler answering `status` with the error's own one-line message."""
    async def handler(_: Request, exc: Exception) -> JSONResponse:
        return JSONResponse(error_body(status, str(exc)), status_code=status)

    return handler


class CatchUnexpected:
    """ASGI middleware: log any exception that escaped the handlers and answer a generic 500."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = False

        async def tracking_send(message: Message) -> None:
            nonlocal started
            started = started or message["type"] == "http.response.start"
            await send(message)

        try:
            await self.app(scope, receive, tracking_send)
        except Exception:
            log.exception("unhandled error on %s %s", scope.get("method"), scope.get("path"))
            if not started:
                await send_json(send, 500, INTERNAL_ERROR)


async def send_json(send: Send, status: int, body: dict[str, Any], headers: list[tuple[bytes, bytes]] = ()) -> None:
    """A whole JSON response sent straight through ASGI (for middleware, which runs outside FastAPI)."""
    payload = json.dumps(body).encode()
    await send({"type": "http.response.start", "status": status,
                "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(payload)).encode()),
                            *headers]})
    await send({"type": "http.response.body", "body": payload})
