"""Servers on both stores: a fresh SQLite file, or a fresh PostgreSQL schema (CLARINAV_TEST_DATABASE_URL).

Apps use the real dialog with light models: a small TF-IDF ambiguity detector (seconds to train) and the
embedded translator, so a whole API dialog takes milliseconds.
"""

from __future__ import annotations

import os
import random
import uuid
from collections.abc import Callable, Iterator
from pathlib import Path
from urllib.parse import parse_qsl, urlencode, urlsplit, urlunsplit

import pytest

DATABASE_URL_VAR = "CLARINAV_TEST_DATABASE_URL"
WORLDS = Path(__file__).resolve().parents[2] / "worlds"


def url_with_search_path(url: str, schema: str) -> str:
    parts = urlsplit(url)
    query = [(name, value) for name, value in parse_qsl(parts.query) if name != "options"]
    query.append(("options", f"-csearch_path={schema}"))
    return urlunsplit(parts._replace(query=urlencode(query)))


@pytest.fixture
def postgres_url() -> Iterator[str]:
    base = os.environ.get(DATABASE_URL_VAR)
    if not base:
        pytest.skip(f"{DATABASE_URL_VAR} is unset: point it at a scratch PostgreSQL database to run the "
                    "PostgreSQL variants")
    psycopg = pytest.importorskip("psycopg", reason="psycopg 3 is not installed: pip install 'psycopg[binary]'")
    schema = f"clarinav_server_{uuid.uuid4().hex[:12]}"
    with psycopg.connect(base, autocommit=True) as connection:
        connection.execute(f'CREATE SCHEMA "{schema}"')
    try:
        yield url_with_search_path(base, schema)
    finally:
        with psycopg.connect(base, autocommit=True) as connection:
            connection.execute(f'DROP SCHEMA "{schema}" CASCADE')


@pytest.fixture(params=("sqlite", "postgresql"))
def database(request: pytest.FixtureRequest, tmp_path: Path) -> str:
    """Where a test's server keeps its data: a SQLite path or a PostgreSQL URL, one run per backend."""
    if request.param == "sqlite":
        return str(tmp_path / "server.sqlite3")
    return request.getfixturevalue("postgres_url")


@pytest.fixture(scope="session")
def detector():
    from clarinav.language.ambiguity.data import load_examples, world_named
    from clarinav.language.ambiguity.detector import AmbiguityDetector
    from clarinav.language.embedders import get_embedder

    examples = random.Random(0).sample(load_examples(), 600)
    return AmbiguityDetector(get_embedder("tfidf"), n_estimators=20, random_state=0).fit(
        [e.text for e in examples], [world_named(e.world) for e in examples], [e.label for e in examples],
        [e.group for e in examples])


@pytest.fixture(scope="session")
def translator():
    from clarinav.language.translate import EmbeddedTranslator

    return EmbeddedTranslator()


@pytest.fixture
def make_app(database, detector, translator) -> Callable:
    """`make_app(**settings)`: an app on this test's database (several apps = several server processes)."""
    from clarinav.server import ServerSettings, create_app

    def make(**overrides):
        settings = ServerSettings(**{"database": database, "worlds": WORLDS, "warm_up": False, "durable": False,
                                     **overrides})
        return create_app(settings, detector=detector, translator=translator)

    return make


class Api:
    """A TestClient plus helpers: `api.user("alice")` makes a user and returns its auth headers."""

    def __init__(self, client) -> None:
        self.client = client

    def user(self, name: str) -> dict[str, str]:
        _, token = self.client.app.state.services.database.add_user(name)
        return {"Authorization": f"Bearer {token}"}

    def __getattr__(self, name):
        return getattr(self.client, name)


@pytest.fixture
def api(make_app) -> Iterator[Api]:
    from fastapi.testclient import TestClient

    with TestClient(make_app(), raise_server_exceptions=False) as client:
        yield Api(client)
