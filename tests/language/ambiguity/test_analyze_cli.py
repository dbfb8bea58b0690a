"""`clarinav analyze`: output shapes, stdin, and one-line errors for bad input (small TF-IDF model)."""

from __future__ import annotations

import io
import json

import pytest

from clarinav.cli.main import main
from clarinav.language.ambiguity import AmbiguityDetector
from clarinav.language.ambiguity.data import worlds_dir
from clarinav.language.embedders.tfidf import TfidfEmbedder
from clarinav.world import load_world

OFFICE = str(worlds_dir() / "office.yaml")
ROWS = [("Go to the meeting room.", "ambiguous"), ("Visit the meeting room, then the lab.", "ambiguous"),
        ("Swing by the office.", "ambiguous"), ("Head to the office and come back.", "ambiguous"),
        ("Go to the kitchen.", "clear"), ("Visit the lab and then the library.", "clear"),
        ("Go to Ben's office.", "clear"), ("Go to meeting room B and avoid the lab.", "clear"),
        ("Go to the room I like the most.", "preference"), ("Take me to my favourite room.", "preference"),
        ("Visit the room I prefer.", "preference"), ("Go to my favourite place.", "preference"),
        ("Head to the room I like best.", "preference"), ("Go where I usually relax.", "preference")]


@pytest.fixture(scope="module")
def detector():
    world = load_world(OFFICE)
    return AmbiguityDetector(TfidfEmbedder(), n_estimators=10, inner_folds=2).fit(
        [t for t, _ in ROWS], [world] * len(ROWS), [label for _, label in ROWS], [str(i) for i in range(len(ROWS))])


@pytest.fixture(autouse=True)
def small_model(detector, monkeypatch):
    monkeypatch.setattr(AmbiguityDetector, "load_default", classmethod(lambda cls, **options: detector))


def test_json_output_one_object_per_instruction(capsys):
    assert main(["analyze", "--world", OFFICE, "--json", "Go to the meeting room please", "Go to the library"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2
    first, second = (json.loads(line) for line in lines)
    assert first["ambiguous"] is True and not second["ambiguous"]
    assert set(first["spans"][0]["candidates"]) == {"meeting_room_a", "meeting_room_b"}
    assert set(first) >= {"text", "ambiguous", "ambiguity", "spans", "needs_preference"}


def test_stdin_lines_and_human_output(capsys, monkeypatch):
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(b"Go to the meeting room\n\nGo to my favourite room\n")))
    assert main(["analyze", "--world", OFFICE]) == 0
    out = capsys.readouterr().out
    assert "AMBIGUOUS" in out and "meeting_room_a" in out and "needs preference" in out


@pytest.mark.parametrize("text, message", [("", "empty"), ("x" * 100_000, "limit"), ("去会议室", "English")])
def test_bad_text_is_one_line_error_with_exit_2(capsys, text, message):
    assert main(["analyze", "--world", OFFICE, "--json", text]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err and "Traceback" not in err


def test_control_characters_and_foreign_latin_text_still_get_an_answer(capsys):
    assert main(["analyze", "--world", OFFICE, "--json", "Go to the\x00 kitchen\x1b", "Geh bitte in die Küche"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out.splitlines()[0])["text"] == "Go to the  kitchen "
    assert "English" in captured.err


def test_broken_world_is_one_line_error(capsys, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nregions: [", encoding="utf-8")
    assert main(["analyze", "--world", str(bad), "Go to the kitchen"]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1
    assert main(["analyze", "--world", str(tmp_path / "missing.yaml"), "Go to the kitchen"]) == 2
