"""Where the store lives: --memory, then CLARINAV_MEMORY, then the user data directory; backend choice."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.errors import InputError
from clarinav.memory import ENV_VAR, StoreError, open_store, resolve_location
from clarinav.memory.postgres_store import redact_password


@pytest.fixture
def data_home(tmp_path, monkeypatch) -> Path:
    monkeypatch.delenv(ENV_VAR, raising=False)
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "xdg"))
    return tmp_path / "xdg"


def test_default_is_the_user_data_directory(data_home):
    expected = data_home / "clarinav" / "memory.sqlite3"
    assert resolve_location() == str(expected)
    with open_store() as store:
        store.set("alice", "favourite room", ["red_room"], "paper")
        assert store.location == str(expected)
    assert expected.is_file()


def test_environment_variable_beats_the_default_and_flag_beats_both(data_home, tmp_path, monkeypatch):
    monkeypatch.setenv(ENV_VAR, str(tmp_path / "env.sqlite3"))
    assert resolve_location() == str(tmp_path / "env.sqlite3")
    assert resolve_location(tmp_path / "flag.sqlite3") == str(tmp_path / "flag.sqlite3")
    monkeypatch.setenv(ENV_VAR, "")
    assert resolve_location() == str(data_home / "clarinav" / "memory.sqlite3")


def test_sqlite_store_uses_wal_and_creates_parent_directories(tmp_path):
    path = tmp_path / "deep" / "er" / "memory.sqlite3"
    with open_store(path) as store:
        assert store.backend == "sqlite" and store.journal_mode == "wal"
    assert path.is_file()


def test_in_memory_store_lasts_until_closed():
    with open_store(":memory:") as store:
        store.set("alice", "favourite room", ["red_room"], "paper")
        assert store.get("alice", "favourite room", "paper") is not None
    with open_store(":memory:") as store:
        assert store.list("alice") == []


def test_postgres_schemes_select_the_postgres_backend(postgres_url):
    for url in (postgres_url, "postgres://" + postgres_url.split("://", 1)[1]):
        with open_store(url) as store:
            assert store.backend == "postgresql"
            store.set("alice", "favourite room", ["red_room"], "paper")


def test_unreachable_postgres_is_a_store_error_without_the_password():
    pytest.importorskip("psycopg", reason="psycopg 3 is not installed: pip install 'psycopg[binary]'")
    with pytest.raises(StoreError) as raised:
        open_store("postgresql://someone:hunter2@127.0.0.1:9/nowhere?connect_timeout=1")
    assert "hunter2" not in str(raised.value) and "127.0.0.1" in str(raised.value)


def test_redact_password():
    assert redact_password("postgresql://u:secret@db.example:5433/x?sslmode=require") == \
        "postgresql://u:***@db.example:5433/x?sslmode=require"
    assert redact_password("postgresql://db/x?password=secret&user=u") == "postgresql://db/x?password=***&user=u"
    assert redact_password("postgresql://u@db/x") == "postgresql://u@db/x"


@pytest.mark.parametrize("location", ["mysql://db/x", "sqlite+pysqlite://x"])
def test_other_url_schemes_are_refused(location):
    with pytest.raises(InputError, match="unsupported memory location"):
        open_store(location)


def test_directory_and_non_database_files_are_input_errors(tmp_path):
    with pytest.raises(InputError, match="is a directory"):
        open_store(tmp_path)
    junk = tmp_path / "junk.sqlite3"
    junk.write_bytes(b"this is not a database, just some text that is long enough" * 20)
    with pytest.raises(InputError, match="not a SQLite database"):
        open_store(junk)
