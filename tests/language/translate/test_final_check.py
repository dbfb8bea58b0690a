"""The final check every answer passes (validation.py), and batch translation from stdin."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from clarinav.cli.main import main
from clarinav.language.translate import EmbeddedTranslator, TranslationError, translate
from clarinav.language.translate.lifting import lift_instruction
from clarinav.language.translate.validation import problem
from clarinav.ltl import parse
from clarinav.world import load_world

ROOT = Path(__file__).resolve().parents[3]
HOUSE = load_world(ROOT / "worlds" / "house.yaml")


def test_a_reading_that_drops_a_place_is_rejected() -> None:
    lifted = lift_instruction("find the kitchen, the garden, the garage, the entrance and the hallway", HOUSE)
    assert "leaves out" in problem(parse("F kitchen & F garden & F garage & F entrance"), lifted, HOUSE)
    assert problem(parse("F kitchen & F garden & F garage & F entrance & F hallway"), lifted, HOUSE) is None


def test_a_reading_that_visits_a_negated_place_is_rejected() -> None:
    lifted = lift_instruction("the kitchen, the garden and the garage should never be visited", HOUSE)
    assert "keep out of" in problem(parse("F(kitchen & F(garden & F garage))"), lifted, HOUSE)
    assert problem(parse("G !kitchen & G !garden & G !garage"), lifted, HOUSE) is None


def test_never_stop_visiting_negates_no_place() -> None:
    lifted = lift_instruction("never stop visiting the kitchen and the garden", HOUSE)
    assert problem(parse("G F kitchen & G F garden"), lifted, HOUSE) is None


class _WrongModel:
    """A model that always answers a reading dropping the second place, with a large margin."""

    conventions = None

    def predict(self, lifted, slots, avoided=frozenset()):
        from clarinav.language.translate.model import Prediction
        from clarinav.ltl import parse

        return Prediction(parse("F p0"), 10.0)


def test_the_translator_refuses_rather_than_return_a_rejected_reading() -> None:
    translator = EmbeddedTranslator(model=_WrongModel())
    with pytest.raises(TranslationError, match="leaves out"):
        translator.translate("go to the kitchen and do a little dance beside the garden", HOUSE)


def test_batch_translation_goes_on_after_a_failing_line(monkeypatch, capsys) -> None:
    lines = "keep visiting the kitchen\ngo to the moon\n\nvisit the garage at most twice\n"
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(lines.encode())))
    code = main(["translate", "--world", str(ROOT / "worlds" / "house.yaml"), "--json"])
    rows = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert code == 3
    assert [row["text"] for row in rows] == ["keep visiting the kitchen", "go to the moon",
                                            "visit the garage at most twice"]
    assert rows[0]["ltl"] == "G F kitchen" and rows[1]["exit"] == 3 and "moon" in rows[1]["error"]
    assert "at most twice" in rows[2]["english"]


def test_batch_translation_of_an_empty_stdin_is_bad_input(monkeypatch, capsys) -> None:
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(b"\n")))
    assert main(["translate", "--world", str(ROOT / "worlds" / "house.yaml"), "--json"]) == 2
    assert capsys.readouterr().err.count("\n") == 1


def test_translate_keeps_refusing_unknown_places() -> None:
    with pytest.raises(TranslationError):
        translate("keep visiting the moon", HOUSE)
