"""`clarinav prefs`: keys the dialog uses, regions the world has, and the web users' preferences."""

from __future__ import annotations

import json

import pytest

from clarinav.cli.main import main
from clarinav.memory import open_store


@pytest.fixture
def memory(tmp_path):
    return str(tmp_path / "memory.sqlite3")


def test_prefs_keys_lists_the_keys_the_dialog_looks_up(capsys):
    assert main(["prefs", "keys", "--json"]) == 0
    keys = {row["key"]: row["example"] for row in json.loads(capsys.readouterr().out)["keys"]}
    assert {"favourite room", "reading room", "usual spot", "least liked room"} <= set(keys)
    assert all(example for example in keys.values())


def test_a_phrase_is_stored_under_the_key_the_dialog_uses(memory, capsys):
    assert main(["prefs", "set", "--user", "bob", "--memory", memory, "--world", "paper",
                 "--key", "where I usually read", "--regions", "red_room", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["key"] == "reading room"
    with open_store(memory) as store:
        assert store.get("bob", "reading room", "paper").regions == ("red_room",)


def test_the_dialog_uses_a_preference_set_on_the_command_line(memory, detector):
    from clarinav.dialog import DialogSession
    from clarinav.resources import find_world
    from clarinav.world import load_world

    assert main(["prefs", "set", "--user", "bob", "--memory", memory, "--key", "my favorite room",
                 "--regions", "green_room"]) == 0
    with open_store(memory) as store:
        session = DialogSession(load_world(find_world("paper")), "bob", store=store, detector=detector,
                                confirm=False)
        session.start("go to my favourite room")
        assert not session.asked.get("preference") and session.plan.regions[-1] == "green_room"


@pytest.mark.parametrize(("flags", "problem"), [
    (["--key", "where I keep stuff", "--regions", "red_room"], "prefs keys"),
    (["--key", "favourite room", "--regions", "purple_room"], "no region 'purple_room'"),
    (["--key", "favourite room", "--regions", "server_room", "--world", "office"], "forbidden"),
    (["--key", "favourite room", "--regions", "red_room", "--world", "atlantis"], "world list"),
])
def test_set_refuses_what_the_dialog_could_never_use(memory, capsys, flags, problem):
    assert main(["prefs", "set", "--user", "bob", "--memory", memory, *flags]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and problem in error
    with open_store(memory) as store:
        assert store.list("bob") == []


def test_web_user_reaches_the_preferences_the_page_shows(memory, capsys):
    from clarinav.server.database import ServerDatabase

    database = ServerDatabase(memory)
    user, _ = database.add_user("carol")
    database.preferences.set(user.id, "favourite room", ["blue_room"], "paper")
    database.close()
    assert main(["prefs", "list", "--web-user", "carol", "--memory", memory, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["regions"] == ["blue_room"]
    assert main(["prefs", "list", "--user", "carol", "--memory", memory]) == 0   # a different, local identity
    assert "no preferences" in capsys.readouterr().out
    assert main(["prefs", "list", "--web-user", "dave", "--memory", memory]) == 2
    assert "users list" in capsys.readouterr().err
