"""Store locations for both backends: a fresh SQLite file, or a fresh PostgreSQL schema per test.

The PostgreSQL variants need CLARINAV_TEST_DATABASE_URL (a scratch database the user may create schemas
in); each test gets its own schema through the URL's search_path, so runs never see each other's rows.
"""

from __future__ import annotations

import os
import sqlite3
import uuid
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any
from urllib.parse import parse_qsl, urlencode, urlsplit, urlunsplit

import pytest

DATABASE_URL_VAR = "CLARINAV_TEST_DATABASE_URL"
BACKENDS = ("sqlite", "postgresql")


def url_with_search_path(url: str, schema: str) -> str:
    parts = urlsplit(url)
    query = [(name, value) for name, value in parse_qsl(parts.query) if name != "options"]
    query.append(("options", f"-csearch_path={schema}"))
    return urlunsplit(parts._replace(query=urlencode(query)))


@pytest.fixture
def postgres_url() -> Iterator[str]:
    base = os.environ.get(DATABASE_URL_VAR)
    if not base:
        pytest.skip(f"{DATABASE_URL_VAR} is unset: point it at a scratch PostgreSQL database "
                    "(postgresql://user:password@127.0.0.1/db) to run the PostgreSQL variants")
    psycopg = pytest.importorskip("psycopg", reason="psycopg 3 is not installed: pip install 'psycopg[binary]'")
    schema = f"clarinav_test_{uuid.uuid4().hex[:12]}"
    with psycopg.connect(base, autocommit=True) as connection:
        connection.execute(f'CREATE SCHEMA "{schema}"')
    try:
        yield url_with_search_path(base, schema)
    finally:
        with psycopg.connect(base, autocommit=True) as connection:
            connection.execute(f'DROP SCHEMA "{schema}" CASCADE')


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
