"""`clarinav chat` in non-TTY mode (plain and --json), `clarinav demo`, and the eval commands' inputs."""

from __future__ import annotations

import io
import json

import pytest

from clarinav.cli.main import main


def chat(monkeypatch, capsys, tmp_path, lines, *extra, world="paper"):
    monkeypatch.setattr("sys.stdin", io.StringIO("".join(f"{line}\n" for line in lines)))
    code = main(["chat", "--world", f"worlds/{world}.yaml", "--user", "alice", "--memory",
                 str(tmp_path / "memory.sqlite3"), "--llm", "none", *extra])
    return code, capsys.readouterr()


def test_chat_takes_errand_after_errand_from_where_the_robot_is(use_test_models, monkeypatch, capsys, tmp_path):
    code, out = chat(monkeypatch, capsys, tmp_path, ["Go to the kitchen.", "Go to the lab.", "where are you?",
                                                     "Go to the meeting room", "the big one", "now the other one",
                                                     "go back to where you started"], "--yes", "--json",
                     world="office")
    events = [json.loads(line) for line in out.out.splitlines()]
    plans = [e for e in events if e["type"] == "plan"]
    assert code == 0 and len(plans) == 5
    for before, after in zip(plans, plans[1:]):
        assert after["regions"][0] == before["regions"][-1]
    assert [p["ltl"] for p in plans] == ["F kitchen", "F lab", "F meeting_room_a", "F meeting_room_b", "F lobby"]
    assert [e["kind"] for e in events if e["type"] == "question"] == ["clarify"]
    assert [e["details"]["region"] for e in events if e["type"] == "info"] == ["lab"]


def test_chat_ends_on_exit_and_starts_where_told(use_test_models, monkeypatch, capsys, tmp_path):
    code, out = chat(monkeypatch, capsys, tmp_path, ["Go to the kitchen", "exit", "Go to the lab"], "--yes",
                     "--json", "--at", "library", world="office")
    events = [json.loads(line) for line in out.out.splitlines()]
    assert code == 0 and [e["type"] for e in events] == ["spec", "plan", "info"]
    assert events[1]["regions"][0] == "library" and events[2]["kind"] == "ended"
    code, out = chat(monkeypatch, capsys, tmp_path, ["Go to the kitchen", "cancel"], "--at", "attic",
                     world="office")
    assert code == 2 and "attic" in out.err


def test_chat_json_prints_one_event_per_line(use_test_models, monkeypatch, capsys, tmp_path):
    code, out = chat(monkeypatch, capsys, tmp_path, ["Go to the room, then my favourite room, and avoid the blue room",
                                                     "the green one", "the red room", "yes"], "--json")
    events = [json.loads(line) for line in out.out.splitlines()]
    assert code == 0
    assert [e["type"] for e in events] == ["question", "question", "spec", "question", "plan"]
    assert [e["kind"] for e in events if e["type"] == "question"] == ["clarify", "preference", "confirm"]
    assert events[2]["ltl"] == "F(green_room & F red_room) & G !blue_room"
    assert events[-1]["regions"][-1] == "red_room"


def test_chat_remembers_across_runs_and_plots(use_test_models, monkeypatch, capsys, tmp_path):
    chat(monkeypatch, capsys, tmp_path, ["Go to my favourite room", "blue"], "--yes")
    plot = tmp_path / "plan.png"
    code, out = chat(monkeypatch, capsys, tmp_path, ["Go to my favourite room"], "--yes", "--plot", str(plot))
    assert code == 0 and "robot> " in out.out and "?" not in out.out
    assert plot.stat().st_size > 0


def test_chat_exit_codes(use_test_models, monkeypatch, capsys, tmp_path):
    code, out = chat(monkeypatch, capsys, tmp_path, ["Go to the room", "dunno", "no idea", "pass"], "--yes")
    assert code == 3 and "I cannot do this" in out.out
    code, out = chat(monkeypatch, capsys, tmp_path, ["Go to the room"], "--yes")
    assert code == 2 and "input ended" in out.err
    code, out = chat(monkeypatch, capsys, tmp_path, ["Go to the red room"], "--yes", "--plot", "plan.gif")
    assert code == 2 and "--plot" in out.err


def test_demo_plays_the_paper_dialog(use_test_models, capsys, tmp_path):
    code = main(["demo", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert code == 0
    assert "Which room do you mean: the red room or the green room?" in out
    assert "Which room is your favourite" in out
    second = out.split("--- session 2")[1]
    assert "favourite" not in second.split("remembered")[0].replace("my favourite room", "")
    assert (tmp_path / "plan.png").stat().st_size > 0


def test_eval_disambiguation_rejects_bad_flags(capsys):
    assert main(["eval", "disambiguation", "--folds", "1"]) == 2
    assert main(["eval", "disambiguation", "--limit", "0"]) == 2


@pytest.mark.parametrize("command", ["chat", "demo", "eval dialogs", "eval disambiguation"])
def test_help(command, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main([*command.split(), "--help"])
    assert exit_info.value.code == 0
