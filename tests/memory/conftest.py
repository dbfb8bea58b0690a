"""Store locations for both backends: a fresh SQLite file, or a fresh PostgreSQL schema per test.

The PostgreSQL variants need CLARINAV_TEST_DATABASE_URL (a scratch database the user may create schemas
in); each test gets its own schema through the URL's search_path, so runs never see each other's rows.
"""

from __future__ import annotations

import sqlite3
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

BACKENDS = ("sqlite", "postgresql")


@pytest.fixture(params=BACKENDS)
def location(request: pytest.FixtureRequest, tmp_path: Path) -> str:
    """Where a test's store lives: a SQLite path or a PostgreSQL URL, one test run per backend."""
    if request.param == "sqlite":
        return str(tmp_path / "memory.sqlite3")
    return request.getfixturevalue("postgres_url")


@pytest.fixture
def raw_query() -> Callable[..., list[tuple[Any, ...]]]:
    """`raw_query(location, sql, parameters)`: SQL run behind the store's back ("?" placeholders)."""
    return _raw_query


def _raw_query(location: str, sql: str, parameters: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    if location.startswith(("postgresql://", "postgres://")):
        import psycopg

        with psycopg.connect(location, autocommit=True) as connection:
            cursor = connection.execute(sql.replace("?", "%s"), parameters)
            return cursor.fetchall() if cursor.description else []
    connection = sqlite3.connect(location, isolation_level=None)
    try:
        cursor = connection.execute(sql, parameters)
        return cursor.fetchall()
    finally:
        connection.close()
