"""Every schema change of the memory store, in order, for both backends side by side.

Opening a store applies the steps it has not run yet in one transaction, together with the rows that
record them in `schema_version`, so a crash mid-migration leaves the previous version intact; a lock
(SQLite's write lock, a PostgreSQL advisory lock) keeps processes that open a store at once from
migrating it twice. To add
tables (users, sessions, ...), append a `Migration` with the next version number and the SQL for both
dialects; never edit a step that has been released, since stores in the field have already run it.
The runner lives in each backend (it needs that backend's locking); this module only says what to run.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from clarinav.memory.errors import SchemaError


@dataclass(frozen=True)
class Migration:
    """One schema version: the statements that take a store from `version - 1` to `version`."""

    version: int
    description: str
    sqlite: tuple[str, ...]
    postgresql: tuple[str, ...]


MIGRATIONS: tuple[Migration, ...] = (
    Migration(
        version=1,
        description="preferences: one row per (user, world, key)",
        sqlite=(
            """
            CREATE TABLE preferences (
                user_id    TEXT NOT NULL,
                world      TEXT NOT NULL,
                key        TEXT NOT NULL,
                regions    TEXT NOT NULL CHECK (json_valid(regions) AND json_type(regions) = 'array'),
                utterance  TEXT NOT NULL DEFAULT '',
                updated_at TEXT NOT NULL,
                PRIMARY KEY (user_id, world, key)
            )
            """,
        ),
        postgresql=(
            """
            CREATE TABLE preferences (
                user_id    text        NOT NULL,
                world      text        NOT NULL,
                key        text        NOT NULL,
                regions    text[]      NOT NULL CHECK (cardinality(regions) > 0),
                utterance  text        NOT NULL DEFAULT '',
                updated_at timestamptz NOT NULL DEFAULT now(),
                PRIMARY KEY (user_id, world, key)
            )
            """,
        ),
    ),
    Migration(
        version=2,
        description="server: users with token hashes, uploaded worlds, dialog sessions, plans",
        sqlite=(
            """
            CREATE TABLE users (
                id         TEXT PRIMARY KEY,
                name       TEXT NOT NULL UNIQUE,
                token_hash TEXT NOT NULL UNIQUE,
                created_at TEXT NOT NULL
            )
            """,
            """
            CREATE TABLE worlds (
                name        TEXT PRIMARY KEY,
                yaml        TEXT NOT NULL,
                uploaded_by TEXT REFERENCES users (id) ON DELETE SET NULL,
                created_at  TEXT NOT NULL
            )
            """,
            """
            CREATE TABLE dialog_sessions (
                id         TEXT PRIMARY KEY,
                user_id    TEXT NOT NULL REFERENCES users (id) ON DELETE CASCADE,
                world      TEXT NOT NULL,
                state      TEXT NOT NULL CHECK (json_valid(state)),
                transcript TEXT NOT NULL CHECK (json_valid(transcript) AND json_type(transcript) = 'array'),
                finished   INTEGER NOT NULL DEFAULT 0,
                revision   INTEGER NOT NULL DEFAULT 0,
                created_at TEXT NOT NULL,
                updated_at TEXT NOT NULL
            )
            """,
            "CREATE INDEX dialog_sessions_by_user ON dialog_sessions (user_id, created_at)",
            """
            CREATE TABLE plans (
                id         TEXT PRIMARY KEY,
                user_id    TEXT NOT NULL REFERENCES users (id) ON DELETE CASCADE,
                session_id TEXT NOT NULL REFERENCES dialog_sessions (id) ON DELETE CASCADE,
                world      TEXT NOT NULL,
                plan       TEXT NOT NULL CHECK (json_valid(plan)),
                created_at TEXT NOT NULL
            )
            """,
            "CREATE INDEX plans_by_session ON plans (session_id)",
        ),
        postgresql=(
            """
            CREATE TABLE users (
                id         text        PRIMARY KEY,
                name       text        NOT NULL UNIQUE,
                token_hash text        NOT NULL UNIQUE,
                created_at timestamptz NOT NULL
            )
            """,
            """
            CREATE TABLE worlds (
                name        text        PRIMARY KEY,
                yaml        text        NOT NULL,
                uploaded_by text        REFERENCES users (id) ON DELETE SET NULL,
                created_at  timestamptz NOT NULL
            )
            """,
            """
            CREATE TABLE dialog_sessions (
                id         text        PRIMARY KEY,
                user_id    text        NOT NULL REFERENCES users (id) ON DELETE CASCADE,
                world      text        NOT NULL,
                state      jsonb       NOT NULL,
                transcript jsonb       NOT NULL CHECK (jsonb_typeof(transcript) = 'array'),
                finished   boolean     NOT NULL DEFAULT false,
                revision   integer     NOT NULL DEFAULT 0,
                created_at timestamptz NOT NULL,
                updated_at timestamptz NOT NULL
            )
            """,
            "CREATE INDEX dialog_sessions_by_user ON dialog_sessions (user_id, created_at)",
            """
            CREATE TABLE plans (
                id         text        PRIMARY KEY,
                user_id    text        NOT NULL REFERENCES users (id) ON DELETE CASCADE,
                session_id text        NOT NULL REFERENCES dialog_sessions (id) ON DELETE CASCADE,
                world      text        NOT NULL,
                plan       jsonb       NOT NULL,
                created_at timestamptz NOT NULL
            )
            """,
            "CREATE INDEX plans_by_session ON plans (session_id)",
        ),
    ),
    Migration(
        version=3,
        description="conversations: the robot's region per session, plans numbered in session order",
        sqlite=(
            "ALTER TABLE dialog_sessions ADD COLUMN position TEXT",
            "ALTER TABLE plans ADD COLUMN errand INTEGER NOT NULL DEFAULT 1",
            "CREATE INDEX plans_by_session_errand ON plans (session_id, errand)",
        ),
        postgresql=(
            "ALTER TABLE dialog_sessions ADD COLUMN position text",
            "ALTER TABLE plans ADD COLUMN errand integer NOT NULL DEFAULT 1",
            "CREATE INDEX plans_by_session_errand ON plans (session_id, errand)",
        ),
    ),
    Migration(
        version=4,
        description="server: uploaded worlds keep their description, size and content hash (lists read no "
                    "YAML), deletion marks, and an index by uploader for quotas",
        sqlite=(
            "ALTER TABLE worlds ADD COLUMN description TEXT NOT NULL DEFAULT ''",
            "ALTER TABLE worlds ADD COLUMN region_count INTEGER NOT NULL DEFAULT 0",
            "ALTER TABLE worlds ADD COLUMN size_bytes INTEGER NOT NULL DEFAULT 0",
            "ALTER TABLE worlds ADD COLUMN content_hash TEXT NOT NULL DEFAULT ''",
            "ALTER TABLE worlds ADD COLUMN deleted_at TEXT",
            "UPDATE worlds SET size_bytes = length(CAST(yaml AS BLOB))",
            "CREATE INDEX worlds_by_uploader ON worlds (uploaded_by)",
        ),
        postgresql=(
            "ALTER TABLE worlds ADD COLUMN description text NOT NULL DEFAULT ''",
            "ALTER TABLE worlds ADD COLUMN region_count integer NOT NULL DEFAULT 0",
            "ALTER TABLE worlds ADD COLUMN size_bytes integer NOT NULL DEFAULT 0",
            "ALTER TABLE worlds ADD COLUMN content_hash text NOT NULL DEFAULT ''",
            "ALTER TABLE worlds ADD COLUMN deleted_at timestamptz",
            "UPDATE worlds SET size_bytes = octet_length(yaml)",
            "CREATE INDEX worlds_by_uploader ON worlds (uploaded_by)",
        ),
    ),
)

SCHEMA_VERSION_TABLE = {
    "sqlite": """
        CREATE TABLE IF NOT EXISTS schema_version (
            version     INTEGER PRIMARY KEY,
            description TEXT NOT NULL,
            applied_at  TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
        )
    """,
    "postgresql": """
        CREATE TABLE IF NOT EXISTS schema_version (
            version     integer     PRIMARY KEY,
            description text        NOT NULL,
            applied_at  timestamptz NOT NULL DEFAULT now()
        )
    """,
}


def latest_version(migrations: Sequence[Migration] | None = None) -> int:
    """The schema version this clarinav writes."""
    steps = MIGRATIONS if migrations is None else migrations
    return steps[-1].version if steps else 0


def pending(current: int, location: str, migrations: Sequence[Migration] | None = None) -> tuple[Migration, ...]:
    """The steps a store at version `current` still needs; SchemaError if it is newer than this code."""
    steps = tuple(MIGRATIONS if migrations is None else migrations)
    for expected, step in enumerate(steps, start=1):
        if step.version != expected or not step.sqlite or not step.postgresql:
            raise SchemaError(f"migration list is malformed at step {expected}: versions must run 1, 2, 3, ... "
                              "and every step needs SQL for both backends")
    latest = latest_version(steps)
    if current > latest:
        raise SchemaError(f"memory store {location} has schema version {current}, newer than this clarinav "
                          f"supports ({latest}); upgrade clarinav or use another --memory location")
    return steps[current:]
