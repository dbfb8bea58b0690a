"""Servers on both stores: a fresh SQLite file, or a fresh PostgreSQL schema (CLARINAV_TEST_DATABASE_URL).

Apps use the real dialog with light models: a small TF-IDF ambiguity detector (seconds to train) and the
embedded translator, so a whole API dialog takes milliseconds.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

WORLDS = Path(__file__).resolve().parents[2] / "worlds"


@pytest.fixture(params=("sqlite", "postgresql"))
def database(request: pytest.FixtureRequest, tmp_path: Path) -> str:
    """Where a test's server keeps its data: a SQLite path or a PostgreSQL URL, one run per backend."""
    if request.param == "sqlite":
        return str(tmp_path / "server.sqlite3")
    return request.getfixturevalue("postgres_url")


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
