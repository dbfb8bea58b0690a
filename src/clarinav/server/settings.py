"""How a server is configured: where its data and maps are, and how large a request may be."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

DATABASE_ENV = "CLARINAV_DATABASE_URL"
WORLDS_ENV = "CLARINAV_WORLDS"
DEFAULT_MAX_BODY_BYTES = 1_048_576
MAX_MESSAGE_CHARS = 2_000


@dataclass(frozen=True)
class ServerSettings:
    """`database`: SQLite path or postgresql:// URL (None: $CLARINAV_DATABASE_URL, else the preference
    memory's default location); `worlds`: directory of world YAML files offered to every user;
    `warm_up`: load the ambiguity detector and translator at start-up, not on the first message."""

    database: str | None = None
    worlds: Path | None = None
    max_body_bytes: int = DEFAULT_MAX_BODY_BYTES
    warm_up: bool = True
    durable: bool = True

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


def settings_from_environment() -> ServerSettings:
    """Settings for worker processes started by uvicorn (`clarinav serve --workers N`), which get no arguments."""
    return ServerSettings(max_body_bytes=int(os.environ.get("CLARINAV_MAX_BODY_BYTES", DEFAULT_MAX_BODY_BYTES)))
