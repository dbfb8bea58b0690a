"""The server's world directory is scanned at most every `RESCAN_S` seconds, so a file added there is served
after that delay, not on the request right after; and single-row reads use their own connection."""

from __future__ import annotations

from pathlib import Path

import pytest

import clarinav.server.worlds as worlds_module
from clarinav.server.database import ServerDatabase
from clarinav.server.worlds import UnknownWorldError, WorldCatalogue

TINY = "name: {name}\nregions:\n  - id: a\n    shape: {{box: [[0, 0], [1, 1]]}}\n"


@pytest.fixture
def database(tmp_path: Path):
    database = ServerDatabase(tmp_path / "server.sqlite3")
    yield database
    database.close()


def test_a_new_world_file_is_served_once_the_directory_is_scanned_again(tmp_path: Path, database,
                                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    directory = tmp_path / "worlds"
    directory.mkdir()
    (directory / "one.yaml").write_text(TINY.format(name="one"), encoding="utf-8")
    catalogue = WorldCatalogue(directory, database)
    monkeypatch.setattr(worlds_module, "RESCAN_S", 3600.0)
    assert catalogue.file_names() == ["one"]
    (directory / "two.yaml").write_text(TINY.format(name="two"), encoding="utf-8")
    with pytest.raises(UnknownWorldError):
        catalogue.get("two")     # scanned a moment ago: not yet
    monkeypatch.setattr(worlds_module, "RESCAN_S", 0.0)
    assert catalogue.get("two").name == "two" and catalogue.file_names() == ["one", "two"]


def test_reads_see_the_writes_made_before_them_and_work_after_reopening(tmp_path: Path, database) -> None:
    user, token = database.add_user("alice")
    assert database.user_for_token(token) == user
    record = database.create_session(user.id, "paper", {"k": 1}, [], False)
    assert database.session(user.id, record.id).state == {"k": 1}
    database.save_turn(record, {"k": 2}, [{"role": "user", "text": "hi"}], False)
    assert database.session(user.id, record.id).state == {"k": 2}
    database.close()
    again = ServerDatabase(tmp_path / "server.sqlite3")
    try:
        assert again.session(user.id, record.id).revision == 1
    finally:
        again.close()
