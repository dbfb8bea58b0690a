"""Where the memory lives, and `open_store`, which picks the backend from that location.

Order: the explicit location (the `--memory` flag), else the CLARINAV_MEMORY environment variable, else
`memory.sqlite3` in the per-user data directory (`platformdirs.user_data_dir("clarinav")`, i.e.
$XDG_DATA_HOME/clarinav or ~/.local/share/clarinav on Linux). A postgresql:// or postgres:// URL selects
PostgreSQL; any other text is a SQLite file path (":memory:" is a store that lives only until closed).
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from clarinav.errors import InputError
from clarinav.memory.store import PreferenceStore

ENV_VAR = "CLARINAV_MEMORY"
DEFAULT_FILE_NAME = "memory.sqlite3"
POSTGRES_SCHEMES = ("postgresql://", "postgres://")
_URL_SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*://")


def resolve_location(location: str | Path | None = None) -> str:
    """The location `open_store` would use: a PostgreSQL URL or an absolute-or-relative SQLite path."""
    if location is not None and str(location):
        return str(location)
    from_env = os.environ.get(ENV_VAR, "")
    if from_env:
        return from_env
    import platformdirs

    return str(Path(platformdirs.user_data_dir("clarinav")) / DEFAULT_FILE_NAME)


def is_postgres_url(location: str) -> bool:
    return location.lower().startswith(POSTGRES_SCHEMES)


def open_store(location: str | Path | None = None, *, durable: bool = True) -> PreferenceStore:
    """Open (creating and migrating as needed) the preference store at `location` (see module docstring).

    Every acknowledged write survives the writing process being killed, either way. `durable=True` also
    makes it survive power loss and operating-system or database-server crashes, at the price of one
    disk flush per write (about 1 ms on an idle disk, 8 ms on a busy one); `durable=False` may lose the
    last writes in such a crash, never corrupting the store, and suits bulk imports and tests.
    """
    target = resolve_location(location)
    if is_postgres_url(target):
        from clarinav.memory.postgres_store import PostgresPreferenceStore

        return PostgresPreferenceStore(target, durable=durable)
    if _URL_SCHEME.match(target):
        raise InputError(f"unsupported memory location {target.split('://')[0]}://...: use a file path or a "
                         "postgresql:// URL")
    from clarinav.memory.sqlite_store import IN_MEMORY, SQLitePreferenceStore

    return SQLitePreferenceStore(target if target == IN_MEMORY else Path(target).expanduser(), durable=durable)
