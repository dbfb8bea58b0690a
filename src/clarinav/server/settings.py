"""How a server is configured: where its data and maps are, how large and how slow a request may be, and
how much a user may upload or get wrong."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

DATABASE_ENV = "CLARINAV_DATABASE_URL"
WORLDS_ENV = "CLARINAV_WORLDS"
DEFAULT_MAX_BODY_BYTES = 1_048_576
MAX_MESSAGE_CHARS = 2_000
NUMERIC_ENV = {"max_body_bytes": "CLARINAV_MAX_BODY_BYTES", "header_timeout_s": "CLARINAV_HEADER_TIMEOUT_S",
               "body_timeout_s": "CLARINAV_BODY_TIMEOUT_S", "failed_logins": "CLARINAV_FAILED_LOGINS",
               "failed_login_window_s": "CLARINAV_FAILED_LOGIN_WINDOW_S",
               "upload_worlds": "CLARINAV_UPLOAD_WORLDS", "upload_bytes": "CLARINAV_UPLOAD_BYTES"}
"""The environment variables that carry the numeric settings to uvicorn's worker processes."""


@dataclass(frozen=True)
class ServerSettings:
    """`database`: SQLite path or postgresql:// URL (None: $CLARINAV_DATABASE_URL, else the preference
    memory's default location); `worlds`: directory of world YAML files offered to every user;
    `warm_up`: load the ambiguity detector and translator at start-up, not on the first message, and settle
    the process for serving (one BLAS thread, the start-up heap frozen out of the garbage collector's reach).

    Abuse limits: a request's headers must arrive within `header_timeout_s` of its first byte (enforced
    by the HTTP protocol `clarinav serve` runs) and its body within `body_timeout_s` (else 408);
    `failed_logins` wrong tokens from one address within `failed_login_window_s` make that address wait
    (429); each user keeps at most `upload_worlds` uploaded worlds of `upload_bytes` in all."""

    database: str | None = None
    worlds: Path | None = None
    max_body_bytes: int = DEFAULT_MAX_BODY_BYTES
    warm_up: bool = True
    durable: bool = True
    header_timeout_s: float = 10.0
    body_timeout_s: float = 30.0
    failed_logins: int = 20
    failed_login_window_s: float = 60.0
    upload_worlds: int = 20
    upload_bytes: int = 8 * 1024 * 1024

    def database_location(self) -> str:
        from clarinav.memory import resolve_location

        return resolve_location(self.database or os.environ.get(DATABASE_ENV) or None)

    def worlds_directory(self) -> Path | None:
        """`worlds`, else $CLARINAV_WORLDS, else ./worlds, else the example worlds installed with clarinav."""
        from clarinav.resources import worlds_dir

        chosen = self.worlds or (Path(os.environ[WORLDS_ENV]) if os.environ.get(WORLDS_ENV) else None)
        if chosen is None:
            chosen = Path("worlds") if Path("worlds").is_dir() else worlds_dir()
        return chosen if chosen.is_dir() else None

    def to_environment(self) -> dict[str, str]:
        """The numeric settings as environment variables, for `settings_from_environment` in workers."""
        return {variable: str(getattr(self, name)) for name, variable in NUMERIC_ENV.items()}


def settings_from_environment() -> ServerSettings:
    """Settings for worker processes started by uvicorn (`clarinav serve --workers N`), which get no arguments."""
    defaults = ServerSettings()
    values = {name: type(getattr(defaults, name))(os.environ[variable])
              for name, variable in NUMERIC_ENV.items() if os.environ.get(variable)}
    return ServerSettings(**values)
