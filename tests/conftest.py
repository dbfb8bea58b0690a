"""Fixtures shared by several test packages: a fresh PostgreSQL schema per test, and a light detector; and
hypothesis derandomised, so that every run of the suite draws the same examples.

The PostgreSQL variants need CLARINAV_TEST_DATABASE_URL (a scratch database the user may create schemas
in; CI starts one); each test gets its own schema through the URL's search_path, so runs never see each
other's rows. Without the variable those variants skip, and the SQLite ones still run.
"""

from __future__ import annotations

import os
import random
import uuid
from collections.abc import Iterator
from urllib.parse import parse_qsl, urlencode, urlsplit, urlunsplit

import pytest
from hypothesis import settings

settings.register_profile("clarinav", derandomize=True, database=None)
settings.load_profile("clarinav")

DATABASE_URL_VAR = "CLARINAV_TEST_DATABASE_URL"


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


@pytest.fixture(scope="session")
def detector():
    """A small TF-IDF ambiguity detector (seconds to train) for tests that run whole dialogs."""
    from clarinav.language.ambiguity.data import load_examples, world_named
    from clarinav.language.ambiguity.detector import AmbiguityDetector
    from clarinav.language.embedders import get_embedder

    examples = random.Random(0).sample(load_examples(), 600)
    return AmbiguityDetector(get_embedder("tfidf"), n_estimators=20, random_state=0).fit(
        [e.text for e in examples], [world_named(e.world) for e in examples], [e.label for e in examples],
        [e.group for e in examples])
