"""`clarinav prefs list|set|forget`, on both backends through --memory."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from clarinav.cli.main import main
from clarinav.memory import ENV_VAR

PAPER = Path(__file__).resolve().parents[2] / "worlds" / "paper.yaml"


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def json_lines(text: str) -> list[dict]:
    return [json.loads(line) for line in text.splitlines()]


def test_set_list_forget_round_trip(capsys, location):
    code, out, _ = run(capsys, "prefs", "set", "--user", "alice", "--key", "My Favorite room", "--regions",
                       "red_room", "--world", str(PAPER), "--utterance", "the red one", "--memory", location)
    assert code == 0 and "favourite room -> red_room" in out
    run(capsys, "prefs", "set", "--user", "alice", "--key", "reading room", "--regions", "blue_room,green_room",
        "--world", "paper", "--memory", location)
    run(capsys, "prefs", "set", "--user", "bob", "--key", "favourite room", "--regions", "hall", "--memory", location)

    code, out, _ = run(capsys, "prefs", "list", "--user", "alice", "--memory", location, "--json")
    assert code == 0
    rows = json_lines(out)
    assert [(r["key"], r["regions"], r["world"], r["utterance"]) for r in rows] == [
        ("favourite room", ["red_room"], "paper", "the red one"),
        ("reading room", ["blue_room", "green_room"], "paper", "")]

    code, out, _ = run(capsys, "prefs", "list", "--user", "alice", "--memory", location)
    lines = out.splitlines()
    assert code == 0 and lines[0].split()[:3] == ["KEY", "WORLD", "REGIONS"] and len(lines) == 3
    assert "blue_room,green_room" in lines[2]

    code, out, _ = run(capsys, "prefs", "forget", "--user", "alice", "--key", "favourite room", "--memory", location,
                       "--json")
    assert code == 0 and json_lines(out) == [{"user": "alice", "removed": 1}]
    code, out, _ = run(capsys, "prefs", "forget", "--user", "alice", "--memory", location)
    assert code == 0 and out.strip() == "forgot 1 preference of alice"
    code, out, _ = run(capsys, "prefs", "list", "--user", "alice", "--memory", location, "--json")
    assert code == 0 and out == ""
    code, out, _ = run(capsys, "prefs", "list", "--user", "bob", "--memory", location, "--json")
    assert [r["regions"] for r in json_lines(out)] == [["hall"]]


def test_world_file_filters_by_its_name(capsys, tmp_path):
    memory = str(tmp_path / "m.sqlite3")
    run(capsys, "prefs", "set", "--user", "alice", "--key", "favourite room", "--regions", "kitchen", "--world",
        "house", "--memory", memory)
    run(capsys, "prefs", "set", "--user", "alice", "--key", "favourite room", "--regions", "red_room", "--world",
        "paper", "--memory", memory)
    code, out, _ = run(capsys, "prefs", "list", "--user", "alice", "--world", str(PAPER), "--memory", memory, "--json")
    assert code == 0 and [r["world"] for r in json_lines(out)] == ["paper"]
    code, out, _ = run(capsys, "prefs", "forget", "--user", "alice", "--world", "house", "--memory", memory, "--json")
    assert json_lines(out) == [{"user": "alice", "removed": 1}]


def test_memory_location_comes_from_the_environment(capsys, tmp_path, monkeypatch):
    monkeypatch.setenv(ENV_VAR, str(tmp_path / "env.sqlite3"))
    assert run(capsys, "prefs", "set", "--user", "alice", "--key", "usual spot", "--regions", "hall")[0] == 0
    assert (tmp_path / "env.sqlite3").is_file()
    code, out, _ = run(capsys, "prefs", "list", "--user", "alice", "--json")
    assert code == 0 and [r["key"] for r in json_lines(out)] == ["usual spot"]


@pytest.mark.parametrize(("argv", "message"), [
    (["set", "--user", "alice", "--key", "favourite room", "--regions", "purple_room", "--world", str(PAPER)],
     "has no region 'purple_room'"),
    (["set", "--user", "alice", "--key", "favourite room", "--regions", "Red Room"], "has no region 'Red'"),
    (["set", "--user", "alice", "--key", "the", "--regions", "red_room"], "no words left"),
    (["set", "--user", "", "--key", "favourite room", "--regions", "red_room"], "user id"),
    (["set", "--user", "alice", "--key", "usual spot", "--regions", "hall", "--world", "missing.yaml"], "not found"),
    (["list", "--user", "alice", "--memory", "mysql://db/x"], "unsupported memory location"),
])
def test_bad_input_exits_2_with_one_line(capsys, tmp_path, argv, message):
    if "--memory" not in argv:
        argv = [*argv, "--memory", str(tmp_path / "m.sqlite3")]
    code, out, err = run(capsys, "prefs", *argv)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and message in err


def test_missing_required_flag_exits_2(capsys):
    with pytest.raises(SystemExit) as raised:
        main(["prefs", "set", "--user", "alice", "--regions", "red_room"])
    assert raised.value.code == 2


def test_installed_command_prints_one_line_errors(tmp_path):
    junk = tmp_path / "junk.sqlite3"
    junk.write_text("not a database " * 100)
    result = subprocess.run([sys.executable, "-m", "clarinav.cli.main", "prefs", "list", "--user", "alice",
                             "--memory", str(junk)], capture_output=True, text=True, timeout=60, check=False)
    assert result.returncode == 2
    assert result.stderr.strip() == f"clarinav: error: memory store {junk} is not a SQLite database"
