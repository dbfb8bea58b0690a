"""`clarinav serve`: the web page and HTTP API (FastAPI on uvicorn), on SQLite or PostgreSQL."""

from __future__ import annotations

import argparse
import os
from dataclasses import replace
from pathlib import Path

from clarinav.cli.common import EXIT_OK

WORKER_HEALTHCHECK_S = 60
"""How long uvicorn's supervisor waits for a worker's ping answer before killing it (uvicorn's default is
5 s). A worker busy planning on a loaded machine can miss 5 s; being killed drops its requests in flight
and the replacement spends its start-up loading the models again."""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "serve", help="run the web app and HTTP API",
        description="Serve the web page at / and the API under /api (OpenAPI at /docs and /openapi.json). "
                    "Every /api route needs a bearer token from `clarinav users add NAME` (/health and the page "
                    "do not). For the open internet put a TLS reverse proxy in front (docs/server.md). Several "
                    "processes "
                    "(--workers, or servers on several machines sharing one postgresql:// database) share "
                    "users, sessions, plans and preferences.")
    parser.add_argument("--host", default="127.0.0.1", help="address to listen on (default: 127.0.0.1)")
    parser.add_argument("--port", type=int, default=8000, help="port (default: 8000)")
    parser.add_argument("--database", metavar="URL", default=None,
                        help="SQLite file or postgresql:// URL (default $CLARINAV_DATABASE_URL, else the "
                             "preference memory's location)")
    parser.add_argument("--worlds", metavar="DIR", type=Path, default=None,
                        help="directory of world YAML files to offer (default $CLARINAV_WORLDS, else ./worlds, else "
                             "the example worlds installed with clarinav)")
    parser.add_argument("--workers", type=int, default=1, metavar="N", help="server processes (default: 1)")
    parser.add_argument("--max-body-bytes", type=int, default=None, metavar="N",
                        help="largest request body accepted; larger ones get 413 (default: 1 MiB)")
    parser.add_argument("--header-timeout", type=float, default=None, metavar="S",
                        help="seconds a request's headers may take to arrive, else 408 (default: 10)")
    parser.add_argument("--body-timeout", type=float, default=None, metavar="S",
                        help="seconds a request's body may take to arrive, else 408 (default: 30)")
    parser.add_argument("--upload-quota", type=int, default=None, metavar="N",
                        help="uploaded worlds one user may keep (default: 20)")
    parser.add_argument("--forwarded-allow-ips", default=None, metavar="IPS",
                        help="addresses of trusted proxies whose X-Forwarded-For names the client (for "
                             "throttling failed logins per client; default: none)")
    parser.add_argument("--log-level", default="info", choices=("critical", "error", "warning", "info", "debug"))
    parser.set_defaults(handler=run)


def log_config(level: str) -> dict:
    """uvicorn's logging set-up plus clarinav's own loggers (the server's errors and its per-request
    timings, `clarinav.server.timing`) at `level`, time-stamped, on stderr."""
    from copy import deepcopy

    from uvicorn.config import LOGGING_CONFIG

    config = deepcopy(LOGGING_CONFIG)
    config["formatters"]["clarinav"] = {"()": "uvicorn.logging.DefaultFormatter",
                                        "fmt": "%(asctime)s %(levelprefix)s %(name)s: %(message)s", "use_colors": None}
    config["handlers"]["clarinav"] = {"formatter": "clarinav", "class": "logging.StreamHandler",
                                      "stream": "ext://sys.stderr"}
    config["loggers"]["clarinav"] = {"handlers": ["clarinav"], "level": level.upper(), "propagate": False}
    return config


def run(args: argparse.Namespace) -> int:
    import uvicorn

    from clarinav.errors import InputError
    from clarinav.server.database import ServerDatabase
    from clarinav.server.settings import DATABASE_ENV, WORLDS_ENV, settings_from_environment

    if not 0 < args.port < 65536:
        raise InputError(f"--port must be 1-65535, got {args.port}")
    if args.workers < 1:
        raise InputError(f"--workers must be at least 1, got {args.workers}")
    if args.worlds is not None and not args.worlds.is_dir():
        raise InputError(f"--worlds {args.worlds} is not a directory")
    for flag, value in (("--max-body-bytes", args.max_body_bytes), ("--header-timeout", args.header_timeout),
                        ("--body-timeout", args.body_timeout), ("--upload-quota", args.upload_quota)):
        if value is not None and not value > 0:
            raise InputError(f"{flag} must be positive, got {value}")
    chosen = {name: value for name, value in (("max_body_bytes", args.max_body_bytes),
                                              ("header_timeout_s", args.header_timeout),
                                              ("body_timeout_s", args.body_timeout),
                                              ("upload_worlds", args.upload_quota)) if value is not None}
    settings = replace(settings_from_environment(), database=args.database, worlds=args.worlds, **chosen)
    ServerDatabase(settings.database_location()).close()   # fail fast (exit 2/3) and migrate once, before workers
    os.environ[DATABASE_ENV] = settings.database_location()
    if args.worlds is not None:
        os.environ[WORLDS_ENV] = str(args.worlds.resolve())
    os.environ.update(settings.to_environment())
    uvicorn.run("clarinav.server.app:app_from_environment", factory=True, host=args.host, port=args.port,
                workers=args.workers, log_level=args.log_level, log_config=log_config(args.log_level),
                access_log=args.log_level == "debug",
                timeout_worker_healthcheck=WORKER_HEALTHCHECK_S, http="clarinav.server.protocol:HeaderTimeoutProtocol",
                forwarded_allow_ips=args.forwarded_allow_ips or "", proxy_headers=args.forwarded_allow_ips is not None)
    return EXIT_OK
