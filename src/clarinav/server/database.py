"""The server's own tables (users, uploaded worlds, dialog sessions, plans) on SQLite or PostgreSQL.

The schema is steps 2 and 3 of `clarinav.memory.migrations` (3: the robot's region per session, plans
numbered in session order); opening the preference store first runs every
pending step, so one location holds preferences and server data and migrates once. This class keeps its
own connections, each with a lock: one for transactions (writes, and reads of several rows that must agree)
and one for single-statement reads, which a request makes several of (its user, its session) and which
must not queue behind another request's durable commit: SQLite in WAL mode lets a reader run beside the
writer (each read sees every commit made before it), PostgreSQL in autocommit does too. SQLite has a busy
timeout; PostgreSQL transactions are explicit. Several processes, on one
machine (SQLite) or many (PostgreSQL), share the data; a session is updated with optimistic concurrency
(`revision`), so two processes answering the same session at once cannot both win: the second gets
`ConflictError` and nothing of its turn is written.
"""

from __future__ import annotations

import json
import sqlite3
import threading
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, replace
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from clarinav.errors import ClarinavError, InputError
from clarinav.memory import PreferenceStore, StoreError, open_store, resolve_location
from clarinav.server.tokens import hash_token, new_token, same_hash

SQLITE_BUSY_TIMEOUT_S = 30.0
IN_MEMORY = ":memory:"


class ConflictError(ClarinavError):
    """The request collides with the current data: a name taken, a session changed by another request."""

    exit_code = 2


@dataclass(frozen=True)
class User:
    id: str
    name: str
    created_at: str

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "name": self.name, "created_at": self.created_at}


@dataclass(frozen=True)
class SessionRecord:
    """A stored dialog: `state` is `DialogSession.to_state()`, `transcript` the turns shown so far."""

    id: str
    user_id: str
    world: str
    state: dict[str, Any]
    transcript: list[dict[str, Any]]
    finished: bool
    revision: int
    created_at: str
    updated_at: str

    @property
    def position(self) -> dict[str, Any] | None:
        """Where the robot is in this conversation ({"region", "point"}), from the stored dialog state."""
        trail = self.state.get("trail") or []
        return trail[-1] if trail else None

    def summary(self) -> dict[str, Any]:
        return {"id": self.id, "world": self.world, "state": self.state.get("state"), "finished": self.finished,
                "position": self.position, "errands": len(self.state.get("errands") or []),
                "created_at": self.created_at, "updated_at": self.updated_at}


@dataclass(frozen=True)
class PlanRecord:
    """A plan of a session; `errand` numbers a session's plans in the order they were made (1, 2, ...)."""

    id: str
    user_id: str
    session_id: str
    world: str
    plan: dict[str, Any]
    created_at: str
    errand: int = 1


@dataclass(frozen=True)
class WorldRecord:
    name: str
    yaml: str
    uploaded_by: str | None
    created_at: str
    content_hash: str = ""


@dataclass(frozen=True)
class WorldSummary:
    """What a list of uploaded worlds shows, read without the YAML."""

    name: str
    description: str
    uploaded_by: str | None
    region_count: int
    size_bytes: int
    created_at: str


class QuotaError(ClarinavError):
    """The user has uploaded as many worlds (or bytes) as one user may (the API answers 403)."""

    exit_code = 2


class ServerDatabase:
    """Users, uploaded worlds, sessions and plans at `location` (SQLite path or postgresql:// URL)."""

    def __init__(self, location: str | Path | None = None, *, durable: bool = True) -> None:
        target = resolve_location(location)
        if target == IN_MEMORY:
            raise InputError("the server database must be a file or a postgresql:// URL, not :memory: (each "
                             "connection would see its own empty database)")
        self.preferences: PreferenceStore = open_store(target, durable=durable)
        self.backend = self.preferences.backend
        self.location = self.preferences.location
        """Where the data lives, password redacted: fit for logs and messages."""
        self._lock = threading.Lock()
        self._target = target if self.backend == "postgresql" else self.location
        self._durable = durable
        self._connection: Any = None
        self._reader: Any = None
        self._read_lock = threading.Lock()
        try:
            self._connection = self._connect()
        except BaseException:
            self.preferences.close()
            raise
        self._driver_errors: tuple[type[Exception], ...] = (
            (sqlite3.Error,) if self.backend == "sqlite" else (_psycopg().Error,))

    # ---- connection --------------------------------------------------------------------------------
    def _connect(self) -> Any:
        if self.backend == "sqlite":
            connection = sqlite3.connect(self._target, timeout=SQLITE_BUSY_TIMEOUT_S, isolation_level=None,
                                         check_same_thread=False)
            connection.execute("PRAGMA journal_mode = WAL")
            connection.execute(f"PRAGMA synchronous = {'FULL' if self._durable else 'NORMAL'}")
            connection.execute("PRAGMA foreign_keys = ON")
            return connection
        psycopg = _psycopg()
        try:
            connection = psycopg.connect(self._target, autocommit=True, connect_timeout=10)
        except psycopg.Error as exc:
            raise StoreError(f"cannot connect to {self.location}: {' '.join(str(exc).split())}") from None
        if not self._durable:
            connection.execute("SET synchronous_commit = off")
        return connection

    def close(self) -> None:
        with self._lock:
            if self._connection is not None:
                self._connection.close()
                self._connection = None
        with self._read_lock:
            if self._reader is not None:
                self._reader.close()
                self._reader = None
        self.preferences.close()

    @contextmanager
    def _transaction(self) -> Iterator[Any]:
        """One transaction on this process's connection; driver errors become StoreError."""
        with self._lock:
            if self._connection is None:
                raise StoreError(f"server database {self.location} is closed")
            if self.backend == "postgresql" and self._connection.closed:
                self._connection = self._connect()   # the server dropped us: one fresh connection
            try:
                if self.backend == "sqlite":
                    self._connection.execute("BEGIN IMMEDIATE")
                    try:
                        yield _Cursor(self._connection, "sqlite")
                        self._connection.execute("COMMIT")
                    except BaseException:
                        if self._connection.in_transaction:
                            self._connection.execute("ROLLBACK")
                        raise
                else:
                    with self._connection.transaction():
                        yield _Cursor(self._connection, "postgresql")
            except self._driver_errors as exc:
                if _is_unique_violation(exc):
                    raise ConflictError(" ".join(str(exc).split())) from exc
                raise StoreError(f"server database {self.location}: {' '.join(str(exc).split())}") from exc

    @contextmanager
    def _read(self) -> Iterator[Any]:
        """One single-statement read on the reading connection (opened on first use; no transaction, so no
        lock on the database and no wait for a writer); driver errors become StoreError."""
        with self._read_lock:
            if self._connection is None:
                raise StoreError(f"server database {self.location} is closed")
            try:
                if self._reader is None or (self.backend == "postgresql" and self._reader.closed):
                    self._reader = self._connect()
                yield _Cursor(self._reader, self.backend)
            except self._driver_errors as exc:
                raise StoreError(f"server database {self.location}: {' '.join(str(exc).split())}") from exc

    def ping(self) -> None:
        """Raise StoreError unless the database answers."""
        with self._transaction() as cursor:
            cursor.one("SELECT 1")

    # ---- users ---------------------------------------------------------------------------------------
    def add_user(self, name: str) -> tuple[User, str]:
        """Create a user; returns it with its bearer token, which is shown once and never stored."""
        name = check_user_name(name)
        token = new_token()
        user = User(id=uuid.uuid4().hex, name=name, created_at=_now())
        try:
            with self._transaction() as cursor:
                cursor.run("INSERT INTO users (id, name, token_hash, created_at) VALUES (?, ?, ?, ?)",
                           (user.id, user.name, hash_token(token), _timestamp(user.created_at, self.backend)))
        except ConflictError:
            raise InputError(f"user '{name}' already exists; remove it first to issue a new token") from None
        return user, token

    def users(self) -> list[User]:
        with self._transaction() as cursor:
            rows = cursor.all("SELECT id, name, created_at FROM users ORDER BY name")
        return [User(row[0], row[1], _text_time(row[2])) for row in rows]

    def remove_user(self, name: str) -> bool:
        """Delete the user, their sessions, plans and preferences; False when there is no such user."""
        with self._transaction() as cursor:
            row = cursor.one("SELECT id FROM users WHERE name = ?", (name,))
            if row is None:
                return False
            cursor.run("DELETE FROM users WHERE id = ?", (row[0],))
        self.preferences.forget(row[0])
        return True

    def user_for_token(self, token: str) -> User | None:
        """The user this bearer token belongs to, or None."""
        presented = hash_token(token)
        with self._read() as cursor:
            row = cursor.one("SELECT id, name, created_at, token_hash FROM users WHERE token_hash = ?", (presented,))
        if row is None or not same_hash(presented, row[3]):
            return None
        return User(row[0], row[1], _text_time(row[2]))

    # ---- worlds ------------------------------------------------------------------------------------------
    def add_world(self, name: str, yaml_text: str, user_id: str, *, description: str, region_count: int,
                  content_hash: str, max_worlds: int, max_bytes: int) -> WorldRecord:
        """Store an upload unless the name was ever taken (ConflictError) or the user's quota of live
        uploads would be passed (QuotaError); checked and written in one transaction."""
        record = WorldRecord(name=name, yaml=yaml_text, uploaded_by=user_id, created_at=_now(),
                             content_hash=content_hash)
        size = len(yaml_text.encode("utf-8"))
        with self._transaction() as cursor:
            if self.backend == "postgresql":
                cursor.run("SELECT id FROM users WHERE id = ? FOR UPDATE", (user_id,))   # one upload at a time
            count, used = self._usage(cursor, user_id)
            check_quota(count + 1, used + size, max_worlds, max_bytes)
            cursor.run("INSERT INTO worlds (name, yaml, uploaded_by, created_at, description, region_count, "
                       "size_bytes, content_hash) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                       (name, yaml_text, user_id, _timestamp(record.created_at, self.backend), description,
                        region_count, size, content_hash))
        return record

    def world_usage(self, user_id: str) -> tuple[int, int]:
        """(live uploads, their bytes) of `user_id`."""
        with self._transaction() as cursor:
            return self._usage(cursor, user_id)

    @staticmethod
    def _usage(cursor: _Cursor, user_id: str) -> tuple[int, int]:
        row = cursor.one("SELECT COUNT(*), COALESCE(SUM(size_bytes), 0) FROM worlds "
                         "WHERE uploaded_by = ? AND deleted_at IS NULL", (user_id,))
        return (int(row[0]), int(row[1])) if row else (0, 0)

    def world(self, name: str) -> WorldRecord | None:
        """The live upload called `name` (never a deleted one)."""
        with self._read() as cursor:
            row = cursor.one("SELECT name, yaml, uploaded_by, created_at, content_hash FROM worlds "
                             "WHERE name = ? AND deleted_at IS NULL", (name,))
        return None if row is None else WorldRecord(row[0], row[1], row[2], _text_time(row[3]), row[4])

    def world_hash(self, name: str) -> str | None:
        """The content hash of the live upload `name` (a one-row read without the YAML), or None."""
        with self._read() as cursor:
            row = cursor.one("SELECT content_hash FROM worlds WHERE name = ? AND deleted_at IS NULL", (name,))
        return None if row is None else str(row[0])

    def world_name_taken(self, name: str) -> bool:
        """True when an upload ever used `name` (deleted names stay taken, so a session's world never changes)."""
        with self._transaction() as cursor:
            return cursor.one("SELECT 1 FROM worlds WHERE name = ?", (name,)) is not None

    def world_summaries(self, offset: int, limit: int, exclude: tuple[str, ...] = ()) -> tuple[list[WorldSummary], int]:
        """One page of live uploads by name, and how many there are, leaving out the names in `exclude`."""
        holes = ", ".join("?" * len(exclude))
        where = "deleted_at IS NULL" + (f" AND name NOT IN ({holes})" if exclude else "")
        with self._transaction() as cursor:
            total = cursor.one(f"SELECT COUNT(*) FROM worlds WHERE {where}", exclude)
            rows = cursor.all(f"SELECT name, description, uploaded_by, region_count, size_bytes, created_at "
                              f"FROM worlds WHERE {where} ORDER BY name LIMIT ? OFFSET ?", (*exclude, limit, offset))
        return ([WorldSummary(row[0], row[1], row[2], int(row[3]), int(row[4]), _text_time(row[5])) for row in rows],
                int(total[0]) if total else 0)

    def unindexed_worlds(self) -> list[WorldRecord]:
        """Live uploads stored before their summary was (schema version 4): indexed once by the catalogue."""
        with self._transaction() as cursor:
            rows = cursor.all("SELECT name, yaml, uploaded_by, created_at, content_hash FROM worlds "
                              "WHERE content_hash = '' AND deleted_at IS NULL")
        return [WorldRecord(row[0], row[1], row[2], _text_time(row[3]), row[4]) for row in rows]

    def index_world(self, name: str, description: str, region_count: int, content_hash: str) -> None:
        with self._transaction() as cursor:
            cursor.run("UPDATE worlds SET description = ?, region_count = ?, content_hash = ? WHERE name = ?",
                       (description, region_count, content_hash, name))

    def delete_world(self, name: str, user_id: str) -> str:
        """Delete the upload `name` if `user_id` uploaded it: "deleted", "missing" or "not_owner". Its YAML
        is removed; the name stays taken."""
        with self._transaction() as cursor:
            row = cursor.one("SELECT uploaded_by FROM worlds WHERE name = ? AND deleted_at IS NULL", (name,))
            if row is None:
                return "missing"
            if row[0] != user_id:
                return "not_owner"
            cursor.run("UPDATE worlds SET yaml = '', description = '', deleted_at = ? WHERE name = ?",
                       (_timestamp(_now(), self.backend), name))
        return "deleted"

    # ---- sessions and plans ----------------------------------------------------------------------------
    def create_session(self, user_id: str, world: str, state: dict[str, Any], transcript: list[dict[str, Any]],
                       finished: bool, plan: tuple[str, dict[str, Any]] | None = None) -> SessionRecord:
        """Store a new session, and the (id, plan) its first turn produced if any."""
        now = _now()
        record = SessionRecord(id=uuid.uuid4().hex, user_id=user_id, world=world, state=state,
                               transcript=transcript, finished=finished, revision=0, created_at=now, updated_at=now)
        with self._transaction() as cursor:
            cursor.run("INSERT INTO dialog_sessions (id, user_id, world, state, transcript, finished, revision, "
                       "position, created_at, updated_at) VALUES (?, ?, ?, ?, ?, ?, 0, ?, ?, ?)",
                       (record.id, user_id, world, cursor.json(state), cursor.json(transcript),
                        cursor.flag(finished), _region(record), _timestamp(now, self.backend),
                        _timestamp(now, self.backend)))
            self._insert_plan(cursor, record, plan)
        return record

    def session(self, user_id: str, session_id: str) -> SessionRecord | None:
        """The session if it exists and belongs to `user_id`; None otherwise (never another user's)."""
        with self._read() as cursor:
            row = cursor.one(f"SELECT {_SESSION_COLUMNS} FROM dialog_sessions WHERE id = ? AND user_id = ?",
                             (session_id, user_id))
        return None if row is None else _session(row)

    def sessions(self, user_id: str, limit: int = 100) -> list[SessionRecord]:
        with self._transaction() as cursor:
            rows = cursor.all(f"SELECT {_SESSION_COLUMNS} FROM dialog_sessions WHERE user_id = ? "
                              "ORDER BY created_at DESC, id LIMIT ?", (user_id, limit))
        return [_session(row) for row in rows]

    def save_turn(self, record: SessionRecord, state: dict[str, Any], transcript: list[dict[str, Any]],
                  finished: bool, plan: tuple[str, dict[str, Any]] | None = None) -> SessionRecord:
        """Write a turn if nobody else wrote this session since `record` was read; else ConflictError."""
        now = _now()
        with self._transaction() as cursor:
            changed = cursor.run(
                "UPDATE dialog_sessions SET state = ?, transcript = ?, finished = ?, revision = revision + 1, "
                "position = ?, updated_at = ? WHERE id = ? AND user_id = ? AND revision = ?",
                (cursor.json(state), cursor.json(transcript), cursor.flag(finished),
                 _region(replace(record, state=state)), _timestamp(now, self.backend), record.id, record.user_id,
                 record.revision))
            if changed != 1:
                raise ConflictError(f"session {record.id} was changed by another request; send the message again")
            updated = SessionRecord(id=record.id, user_id=record.user_id, world=record.world, state=state,
                                    transcript=transcript, finished=finished, revision=record.revision + 1,
                                    created_at=record.created_at, updated_at=now)
            self._insert_plan(cursor, updated, plan)
        return updated

    def _insert_plan(self, cursor: _Cursor, record: SessionRecord, plan: tuple[str, dict[str, Any]] | None) -> None:
        if plan is not None:
            row = cursor.one("SELECT COALESCE(MAX(errand), 0) FROM plans WHERE session_id = ?", (record.id,))
            cursor.run("INSERT INTO plans (id, user_id, session_id, world, plan, created_at, errand) "
                       "VALUES (?, ?, ?, ?, ?, ?, ?)", (plan[0], record.user_id, record.id, record.world,
                                                        cursor.json(plan[1]), _timestamp(_now(), self.backend),
                                                        int(row[0] if row else 0) + 1))

    def plan(self, user_id: str, plan_id: str) -> PlanRecord | None:
        """The plan if it belongs to `user_id`; None otherwise."""
        with self._read() as cursor:
            row = cursor.one(f"SELECT {_PLAN_COLUMNS} FROM plans WHERE id = ? AND user_id = ?", (plan_id, user_id))
        return None if row is None else _plan(row)

    def session_plans(self, user_id: str, session_id: str) -> list[PlanRecord]:
        """The plans of the user's session in the order they were made."""
        with self._read() as cursor:
            rows = cursor.all(f"SELECT {_PLAN_COLUMNS} FROM plans WHERE session_id = ? AND user_id = ? "
                              "ORDER BY errand, created_at", (session_id, user_id))
        return [_plan(row) for row in rows]


class _Cursor:
    """SQL with '?' placeholders on either driver, and the two dialects' JSON and boolean values."""

    def __init__(self, connection: Any, backend: str) -> None:
        self._connection, self._backend = connection, backend

    def _sql(self, sql: str) -> str:
        return sql if self._backend == "sqlite" else sql.replace("?", "%s")

    def run(self, sql: str, parameters: tuple[Any, ...] = ()) -> int:
        return self._connection.execute(self._sql(sql), parameters).rowcount

    def one(self, sql: str, parameters: tuple[Any, ...] = ()) -> tuple[Any, ...] | None:
        return self._connection.execute(self._sql(sql), parameters).fetchone()

    def all(self, sql: str, parameters: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
        return self._connection.execute(self._sql(sql), parameters).fetchall()

    def json(self, value: Any) -> Any:
        if self._backend == "sqlite":
            return json.dumps(value, ensure_ascii=False, separators=(",", ":"))
        from psycopg.types.json import Jsonb

        return Jsonb(value)

    def flag(self, value: bool) -> Any:
        return int(value) if self._backend == "sqlite" else bool(value)


MAX_USER_NAME = 64
_SESSION_COLUMNS = "id, user_id, world, state, transcript, finished, revision, created_at, updated_at"
_PLAN_COLUMNS = "id, user_id, session_id, world, plan, created_at, errand"


def check_user_name(name: str) -> str:
    """User names are what an administrator types: 1-64 letters, digits, '.', '_', '-', '@'."""
    if not (isinstance(name, str) and 0 < len(name) <= MAX_USER_NAME
            and all(c.isalnum() or c in "._-@" for c in name)):
        raise InputError(f"invalid user name {name!r}: use 1-{MAX_USER_NAME} letters, digits, '.', '_', '-' or '@'")
    return name


def check_quota(count: int, size: int, max_worlds: int, max_bytes: int) -> None:
    """QuotaError when a user would keep `count` uploads of `size` bytes in all, over either limit."""
    if count > max_worlds:
        raise QuotaError(f"you may keep at most {max_worlds} uploaded worlds; delete one first "
                         "(DELETE /api/worlds/NAME)")
    if size > max_bytes:
        raise QuotaError(f"your uploaded worlds may hold at most {max_bytes} bytes together; delete one first "
                         "(DELETE /api/worlds/NAME)")


def _psycopg() -> Any:
    try:
        import psycopg
    except ImportError:
        raise StoreError("PostgreSQL needs psycopg 3: pip install 'psycopg[binary]>=3.1,<4'") from None
    return psycopg


def _is_unique_violation(exc: Exception) -> bool:
    if isinstance(exc, sqlite3.IntegrityError):
        return "UNIQUE" in str(exc) or "PRIMARY KEY" in str(exc)
    return getattr(exc, "sqlstate", None) == "23505"


def _now() -> str:
    return datetime.now(UTC).isoformat()


def _timestamp(iso: str, backend: str) -> Any:
    return iso if backend == "sqlite" else datetime.fromisoformat(iso)


def _text_time(value: Any) -> str:
    return value.astimezone(UTC).isoformat() if isinstance(value, datetime) else str(value)


def _json(value: Any) -> Any:
    return json.loads(value) if isinstance(value, str) else value


def _region(record: SessionRecord) -> str | None:
    position = record.position
    return None if position is None else str(position["region"])


def _plan(row: tuple[Any, ...]) -> PlanRecord:
    return PlanRecord(row[0], row[1], row[2], row[3], _json(row[4]), _text_time(row[5]), int(row[6]))


def _session(row: tuple[Any, ...]) -> SessionRecord:
    return SessionRecord(id=row[0], user_id=row[1], world=row[2], state=_json(row[3]), transcript=_json(row[4]),
                         finished=bool(row[5]), revision=int(row[6]), created_at=_text_time(row[7]),
                         updated_at=_text_time(row[8]))
