"""PostgreSQL backend (psycopg 3): one database shared by server processes on many machines.

One connection per store in autocommit mode, so each write is one statement and one transaction; the
upsert is `INSERT ... ON CONFLICT DO UPDATE`, which is atomic under concurrent writers without retries.
Migrations run in one transaction holding a transaction-scoped advisory lock, so servers that start at
the same time migrate once. Not durable means `synchronous_commit = off` for this connection: a
commit is acknowledged before the server flushes it, so only a server crash can lose it. Tables go in the connection's `search_path` (a URL may choose a schema with
`?options=-csearch_path%3Dmyschema`).
"""

from __future__ import annotations

import builtins
from datetime import UTC
from typing import Any
from urllib.parse import parse_qsl, urlencode, urlsplit, urlunsplit

from clarinav.memory import migrations
from clarinav.memory.errors import StoreError
from clarinav.memory.model import Preference
from clarinav.memory.store import PreferenceStore

MIGRATION_LOCK_ID = 0x636C6172696E6176  # "clarinav" in ASCII: the advisory lock taken while migrating
_COLUMNS = "user_id, key, regions, world, utterance, updated_at"
INSTALL_HINT = "pip install 'psycopg[binary]>=3.1,<4'"


class PostgresPreferenceStore(PreferenceStore):
    """Preferences in a PostgreSQL database named by a postgresql:// (or postgres://) URL."""

    backend = "postgresql"

    def __init__(self, url: str, durable: bool = True, connect_timeout: float = 10.0) -> None:
        try:
            import psycopg
        except ImportError:
            raise StoreError(f"the PostgreSQL memory store needs psycopg 3: {INSTALL_HINT}") from None
        super().__init__(redact_password(url), (psycopg.Error,))
        try:
            self._connection = psycopg.connect(url, autocommit=True, connect_timeout=max(1, round(connect_timeout)))
        except psycopg.Error as exc:
            raise StoreError(f"cannot connect to memory store {self.location}: {' '.join(str(exc).split())}") \
                from None
        try:
            if not durable:
                self._connection.execute("SET synchronous_commit = off")
            self._migrate()
        except psycopg.Error as exc:
            self._connection.close()
            raise StoreError(f"cannot migrate memory store {self.location}: {' '.join(str(exc).split())}") \
                from None
        except BaseException:
            self._connection.close()
            raise

    def _migrate(self) -> None:
        if not migrations.pending(self._schema_version(), self.location):
            return
        with self._connection.transaction():
            self._connection.execute("SELECT pg_advisory_xact_lock(%s)", (MIGRATION_LOCK_ID,))
            self._connection.execute(migrations.SCHEMA_VERSION_TABLE["postgresql"])
            for step in migrations.pending(self._schema_version(), self.location):
                for statement in step.postgresql:
                    self._connection.execute(statement)
                self._connection.execute("INSERT INTO schema_version (version, description) VALUES (%s, %s)",
                                         (step.version, step.description))

    def _schema_version(self) -> int:
        row = self._connection.execute("SELECT to_regclass('schema_version') IS NOT NULL").fetchone()
        if row is None or not row[0]:
            return 0
        row = self._connection.execute("SELECT COALESCE(MAX(version), 0) FROM schema_version").fetchone()
        return int(row[0]) if row else 0

    def _fetch(self, user: str, world: str, key: str) -> Preference | None:
        row = self._connection.execute(
            f"SELECT {_COLUMNS} FROM preferences WHERE user_id = %s AND world = %s AND key = %s",
            (user, world, key)).fetchone()
        return None if row is None else _preference(row)

    def _upsert(self, user: str, world: str, key: str, regions: tuple[str, ...], utterance: str) -> Preference:
        row = self._connection.execute(
            "INSERT INTO preferences (user_id, world, key, regions, utterance) VALUES (%s, %s, %s, %s, %s) "
            "ON CONFLICT (user_id, world, key) DO UPDATE SET regions = EXCLUDED.regions, "
            f"utterance = EXCLUDED.utterance, updated_at = now() RETURNING {_COLUMNS}",
            (user, world, key, list(regions), utterance)).fetchone()
        if row is None:
            raise StoreError(f"memory store {self.location} returned nothing for an upsert")
        return _preference(row)

    def _delete(self, user: str, world: str | None, key: str | None) -> int:
        cursor = self._connection.execute(
            "DELETE FROM preferences WHERE user_id = %s AND (%s::text IS NULL OR world = %s) "
            "AND (%s::text IS NULL OR key = %s)", (user, world, world, key, key))
        return cursor.rowcount

    def _select(self, user: str, world: str | None) -> builtins.list[Preference]:
        rows = self._connection.execute(
            f"SELECT {_COLUMNS} FROM preferences WHERE user_id = %s AND (%s::text IS NULL OR world = %s) "
            "ORDER BY world COLLATE \"C\", key COLLATE \"C\"", (user, world, world)).fetchall()
        return [_preference(row) for row in rows]

    def _disconnect(self) -> None:
        self._connection.close()


def redact_password(url: str) -> str:
    """The URL with its password replaced by '***', fit for messages and logs."""
    parts = urlsplit(url)
    netloc = parts.netloc
    if parts.password is not None:
        credentials, _, address = netloc.rpartition("@")
        netloc = f"{credentials.partition(':')[0]}:***@{address}"
    fields = parse_qsl(parts.query, keep_blank_values=True)
    query = parts.query
    if any(name == "password" for name, _ in fields):
        query = urlencode([(name, "***" if name == "password" else value) for name, value in fields], safe="*")
    return urlunsplit(parts._replace(netloc=netloc, query=query))


def _preference(row: tuple[Any, ...]) -> Preference:
    user, key, regions, world, utterance, updated_at = row
    return Preference(user=user, key=key, regions=tuple(regions), world=world, utterance=utterance,
                      updated_at=updated_at.astimezone(UTC))
