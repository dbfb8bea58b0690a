"""Versioned schema migrations: from nothing, idempotent re-open, later steps, failures, newer stores."""

from __future__ import annotations

import pytest

from clarinav.memory import SchemaError, StoreError, migrations, open_store
from clarinav.memory.migrations import Migration

CURRENT = [step.version for step in migrations.MIGRATIONS]
NEXT = CURRENT[-1] + 1
LATER = Migration(
    version=NEXT,
    description="a table added by a later release",
    sqlite=("CREATE TABLE later_things (id TEXT PRIMARY KEY, user_id TEXT NOT NULL)",
            "CREATE INDEX later_things_by_user ON later_things (user_id)"),
    postgresql=("CREATE TABLE later_things (id text PRIMARY KEY, user_id text NOT NULL)",
                "CREATE INDEX later_things_by_user ON later_things (user_id)"),
)


@pytest.fixture
def versions(raw_query):
    return lambda location: [row[0] for row in raw_query(location, "SELECT version FROM schema_version ORDER BY 1")]


@pytest.fixture
def table_exists(raw_query):
    def exists(location: str, name: str) -> bool:
        if location.startswith(("postgresql://", "postgres://")):
            return raw_query(location, "SELECT to_regclass(?) IS NOT NULL", (name,))[0][0]
        return bool(raw_query(location, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?", (name,)))
    return exists


def test_empty_sqlite_file_is_migrated_to_the_latest_version(tmp_path, versions):
    path = tmp_path / "memory.sqlite3"
    path.touch()
    with open_store(path) as store:
        store.set("alice", "favourite room", ["red_room"], "paper")
    assert versions(str(path)) == [step.version for step in migrations.MIGRATIONS]
    assert versions(str(path))[-1] == migrations.latest_version()


def test_new_store_is_migrated_and_reopening_changes_nothing(location, raw_query):
    with open_store(location) as store:
        store.set("alice", "favourite room", ["red_room"], "paper")
    first = raw_query(location, "SELECT version, description, applied_at FROM schema_version ORDER BY version")
    for _ in range(3):
        with open_store(location) as store:
            assert store.get("alice", "favourite room", "paper").regions == ("red_room",)
    assert raw_query(location, "SELECT version, description, applied_at FROM schema_version ORDER BY version") \
        == first
    assert [row[0] for row in first] == CURRENT


def test_a_later_step_upgrades_an_existing_store_and_keeps_its_data(location, monkeypatch, versions, table_exists):
    with open_store(location) as store:
        store.set("alice", "favourite room", ["red_room"], "paper")
    monkeypatch.setattr(migrations, "MIGRATIONS", (*migrations.MIGRATIONS, LATER))
    with open_store(location) as store:
        assert store.get("alice", "favourite room", "paper").regions == ("red_room",)
    assert versions(location) == [*CURRENT, NEXT]
    assert table_exists(location, "later_things")


def test_a_failing_step_rolls_back_completely(location, monkeypatch, versions, table_exists):
    with open_store(location) as store:
        store.set("alice", "favourite room", ["red_room"], "paper")
    broken = Migration(version=NEXT, description="broken", sqlite=(LATER.sqlite[0], "NOT SQL AT ALL"),
                       postgresql=(LATER.postgresql[0], "NOT SQL AT ALL"))
    monkeypatch.setattr(migrations, "MIGRATIONS", (*migrations.MIGRATIONS, broken))
    with pytest.raises(StoreError):
        open_store(location)
    assert versions(location) == CURRENT
    assert not table_exists(location, "later_things")
    monkeypatch.setattr(migrations, "MIGRATIONS", migrations.MIGRATIONS[:-1])
    with open_store(location) as store:
        assert store.get("alice", "favourite room", "paper") is not None


def test_a_store_from_a_newer_clarinav_is_refused_clearly(location, raw_query):
    open_store(location).close()
    raw_query(location, "INSERT INTO schema_version (version, description) VALUES (?, ?)", (99, "from the future"))
    with pytest.raises(SchemaError, match="schema version 99, newer than this clarinav supports"):
        open_store(location)


def test_a_malformed_migration_list_is_refused(location, monkeypatch):
    gap = Migration(version=NEXT + 1, description=f"skips {NEXT}", sqlite=("SELECT 1",), postgresql=("SELECT 1",))
    monkeypatch.setattr(migrations, "MIGRATIONS", (*migrations.MIGRATIONS, gap))
    with pytest.raises(SchemaError, match="malformed"):
        open_store(location)
