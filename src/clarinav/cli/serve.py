"""`clarinav serve`: the web page and HTTP API (FastAPI on uvicorn), on SQLite or PostgreSQL."""

from __future__ import annotations

import argparse
import os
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
                    "Every API route except /health needs a bearer token from `clarinav users add NAME`. "
                    "Several processes (--workers, or servers on several machines sharing one postgresql:// "
                    "database) share users, sessions, plans and preferences.")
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
    parser.add_argument("--log-level", default="info", choices=("critical", "error", "warning", "info", "debug"))
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    import uvicorn

    from clarinav.errors import InputError
    from clarinav.server.database import ServerDatabase
    from clarinav.server.settings import DATABASE_ENV, DEFAULT_MAX_BODY_BYTES, WORLDS_ENV, ServerSettings

    if not 0 < args.port < 65536:
        raise InputError(f"--port must be 1-65535, got {args.port}")
    if args.workers < 1:
        raise InputError(f"--workers must be at least 1, got {args.workers}")
    if args.worlds is not None and not args.worlds.is_dir():
        raise InputError(f"--worlds {args.worlds} is not a directory")
    max_body = args.max_body_bytes or DEFAULT_MAX_BODY_BYTES
    settings = ServerSettings(database=args.database, worlds=args.worlds, max_body_bytes=max_body)
    ServerDatabase(settings.database_location()).close()   # fail fast (exit 2/3) and migrate once, before workers
    os.environ[DATABASE_ENV] = settings.database_location()
    if args.worlds is not None:
        os.environ[WORLDS_ENV] = str(args.worlds.resolve())
    os.environ["CLARINAV_MAX_BODY_BYTES"] = str(max_body)
    uvicorn.run("clarinav.server.app:app_from_environment", factory=True, host=args.host, port=args.port,
                workers=args.workers, log_level=args.log_level, access_log=args.log_level == "debug",
                timeout_worker_healthcheck=WORKER_HEALTHCHECK_S)
    return EXIT_OK
