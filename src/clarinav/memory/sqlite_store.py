"""SQLite backend: one file shared safely by every process on one machine.

WAL journal (readers never block the writer; a commit is in the WAL before `set` returns, so killing
the process cannot lose it), `synchronous=FULL` when durable (the WAL is flushed to disk at every commit,
so power loss cannot lose it either) or `NORMAL` when not (flushed at checkpoints), a busy timeout instead of failing when another
process holds the write lock, and every write is one `BEGIN IMMEDIATE` transaction, which takes the write
lock up front so two writers never deadlock upgrading read locks.
"""

from __future__ import annotations

import builtins
import json
import sqlite3
import time
from collections.abc import Iterator
from contextlib import contextmanager
from datetime import UTC, datetime
from pathlib import Path

from clarinav.errors import InputError
from clarinav.memory import migrations
from clarinav.memory.errors import StoreError
from clarinav.memory.model import Preference
from clarinav.memory.store import PreferenceStore

IN_MEMORY = ":memory:"
_COLUMNS = "user_id, key, regions, world, utterance, updated_at"


class SQLitePreferenceStore(PreferenceStore):
    """Preferences in a SQLite file (or in memory for ":memory:", gone when closed)."""

    backend = "sqlite"

    def __init__(self, path: str | Path, durable: bool = True, busy_timeout: float = 30.0) -> None:
        location = str(path)
        super().__init__(location, (sqlite3.Error,))
        if location != IN_MEMORY:
            _prepare_directory(Path(location))
        try:
            self._connection = sqlite3.connect(location, timeout=busy_timeout, isolation_level=None,
                                               check_same_thread=False)
        except sqlite3.Error as exc:
            raise InputError(f"cannot open memory store {location}: {exc}") from None
        try:
            self._configure(durable)
            self._migrate()
        except sqlite3.DatabaseError as exc:
            self._connection.close()
            if "not a database" in str(exc):
                raise InputError(f"memory store {location} is not a SQLite database") from None
            raise StoreError(f"cannot open memory store {location}: {exc}") from None
        except BaseException:
            self._connection.close()
            raise

    @property
    def journal_mode(self) -> str:
        """"wal" for files on local disks; "memory" for ":memory:"."""
        return str(self._connection.execute("PRAGMA journal_mode").fetchone()[0])

    def _configure(self, durable: bool) -> None:
        self._switch_to_wal()
        self._connection.execute(f"PRAGMA synchronous = {'FULL' if durable else 'NORMAL'}")
        self._connection.execute("PRAGMA foreign_keys = ON")

    def _switch_to_wal(self, attempts: int = 100) -> None:
        """Switching a new file to WAL takes an exclusive lock that the busy timeout does not wait for, so
        processes opening a fresh store at the same moment retry it (seen with 8 writers starting together)."""
        for attempt in range(1, attempts):
            try:
                self._connection.execute("PRAGMA journal_mode = WAL")
                return
            except sqlite3.OperationalError as exc:
                if "locked" not in str(exc):
                    raise
                time.sleep(min(0.01 * attempt, 0.2))
        self._connection.execute("PRAGMA journal_mode = WAL")

    def _migrate(self) -> None:
        if not migrations.pending(self._schema_version(), self.location):
            return
        with self._write() as connection:
            connection.execute(migrations.SCHEMA_VERSION_TABLE["sqlite"])
            for step in migrations.pending(self._schema_version(), self.location):
                for statement in step.sqlite:
                    connection.execute(statement)
                connection.execute("INSERT INTO schema_version (version, description) VALUES (?, ?)",
                                   (step.version, step.description))

    def _schema_version(self) -> int:
        exists = self._connection.execute(
            "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'schema_version'").fetchone()
        if exists is None:
            return 0
        return int(self._connection.execute("SELECT COALESCE(MAX(version), 0) FROM schema_version").fetchone()[0])

    @contextmanager
    def _write(self) -> Iterator[sqlite3.Connection]:
        connection = self._connection
        connection.execute("BEGIN IMMEDIATE")
        try:
            yield connection
            connection.execute("COMMIT")
        except BaseException:
            if connection.in_transaction:
                connection.execute("ROLLBACK")
            raise

    def _fetch(self, user: str, world: str, key: str) -> Preference | None:
        row = self._connection.execute(
            f"SELECT {_COLUMNS} FROM preferences WHERE user_id = ? AND world = ? AND key = ?",
            (user, world, key)).fetchone()
        return None if row is None else _preference(row)

    def _upsert(self, user: str, world: str, key: str, regions: tuple[str, ...], utterance: str) -> Preference:
        updated_at = datetime.now(UTC)
        with self._write() as connection:
            connection.execute(
                "INSERT INTO preferences (user_id, world, key, regions, utterance, updated_at) "
                "VALUES (?, ?, ?, ?, ?, ?) ON CONFLICT (user_id, world, key) DO UPDATE SET "
                "regions = excluded.regions, utterance = excluded.utterance, updated_at = excluded.updated_at",
                (user, world, key, json.dumps(list(regions)), utterance, updated_at.isoformat()))
        return Preference(user=user, key=key, regions=regions, world=world, utterance=utterance,
                          updated_at=updated_at)

    def _delete(self, user: str, world: str | None, key: str | None) -> int:
        with self._write() as connection:
            cursor = connection.execute(
                "DELETE FROM preferences WHERE user_id = ? AND (? IS NULL OR world = ?) AND (? IS NULL OR key = ?)",
                (user, world, world, key, key))
            return cursor.rowcount

    def _select(self, user: str, world: str | None) -> builtins.list[Preference]:
        rows = self._connection.execute(
            f"SELECT {_COLUMNS} FROM preferences WHERE user_id = ? AND (? IS NULL OR world = ?) "
            "ORDER BY world, key", (user, world, world)).fetchall()
        return [_preference(row) for row in rows]

    def _disconnect(self) -> None:
        self._connection.close()


def _prepare_directory(path: Path) -> None:
    if path.is_dir():
        raise InputError(f"memory store {path} is a directory; give a file path such as {path / 'memory.sqlite3'}")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot create the directory of memory store {path}: {exc.strerror}") from None


def _preference(row: tuple[str, str, str, str, str, str]) -> Preference:
    user, key, regions, world, utterance, updated_at = row
    return Preference(user=user, key=key, regions=tuple(json.loads(regions)), world=world, utterance=utterance,
                      updated_at=datetime.fromisoformat(updated_at))
