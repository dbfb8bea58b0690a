"""The FastAPI application: the HTTP API under /api, /health, and the web page at / (static, no build step).

`create_app(settings)` opens the database (and warms up the language models) in the app's lifespan, so
one app object serves one process; several processes share the database. `app_from_environment` is the
factory uvicorn's worker processes call (`clarinav serve --workers N`).
"""

from __future__ import annotations

from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from importlib import resources
from typing import TYPE_CHECKING, Any

from fastapi import FastAPI
from fastapi.responses import FileResponse, JSONResponse
from fastapi.staticfiles import StaticFiles

from clarinav.memory import StoreError
from clarinav.server.auth import CurrentUser, Found
from clarinav.server.errors import CatchUnexpected, error_body, install_error_handlers
from clarinav.server.headers import SecurityHeaders
from clarinav.server.limits import BodySizeLimit
from clarinav.server.request_timing import RequestTiming
from clarinav.server.routes import plans, preferences, sessions, worlds
from clarinav.server.services import open_services
from clarinav.server.settings import ServerSettings, settings_from_environment
from clarinav.server.throttle import FailedLoginThrottle

if TYPE_CHECKING:
    from clarinav.dialog.understanding import Detector
    from clarinav.language.translate import Translator

STATIC = resources.files("clarinav.server") / "static"
PAGE_HEADERS = {"Content-Security-Policy": "default-src 'self'; img-src 'self' data: blob:; object-src 'none'; "
                                           "frame-ancestors 'none'",
                "X-Content-Type-Options": "nosniff", "Referrer-Policy": "no-referrer"}


def create_app(settings: ServerSettings | None = None, *, detector: Detector | None = None,
               translator: Translator | None = None) -> FastAPI:
    """The app for one server process; `detector`/`translator` replace the default language models."""
    chosen = settings or ServerSettings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        from starlette.concurrency import run_in_threadpool

        app.state.services = await run_in_threadpool(open_services, chosen, detector=detector,
                                                     translator=translator)
        try:
            yield
        finally:
            app.state.services.close()

    app = FastAPI(title="clarinav", version="1", lifespan=lifespan,
                  description="Tell a robot in plain English where to go: it asks what is unclear, remembers "
                              "your preferences, says the task back as LTL and plans a path. Every /api route "
                              "needs `Authorization: Bearer <token>` (`clarinav users add NAME`); too many wrong "
                              "tokens from one address are answered 429 for a while.")
    install_error_handlers(app)
    app.state.throttle = FailedLoginThrottle(chosen.failed_logins, chosen.failed_login_window_s)
    app.add_middleware(BodySizeLimit, max_bytes=chosen.max_body_bytes, timeout_s=chosen.body_timeout_s)
    app.add_middleware(CatchUnexpected)
    app.add_middleware(SecurityHeaders)
    app.add_middleware(RequestTiming)
    for module in (worlds, sessions, plans, preferences):
        app.include_router(module.router)

    @app.get("/health", tags=["health"], summary="Liveness and database reachability (no token needed)")
    def health(found: Found) -> JSONResponse:
        try:
            found.database.ping()
        except StoreError:
            return JSONResponse({**error_body(503, "the database is unavailable"), "status": "unavailable"},
                                status_code=503)
        return JSONResponse({"status": "ok", "database": found.database.backend})

    @app.get("/api/me", tags=["users"], summary="Who the token belongs to")
    def me(user: CurrentUser) -> dict[str, Any]:
        return user.to_json()

    @app.get("/", include_in_schema=False)
    def page() -> FileResponse:
        return FileResponse(str(STATIC / "index.html"), headers=PAGE_HEADERS)

    app.mount("/static", StaticFiles(directory=str(STATIC)), name="static")
    return app


def app_from_environment() -> FastAPI:
    """Factory for uvicorn workers: settings from CLARINAV_DATABASE_URL, CLARINAV_WORLDS, ..."""
    return create_app(settings_from_environment())
