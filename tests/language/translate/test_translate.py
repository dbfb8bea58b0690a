"""The embedded translator on the paper and office maps: constructions, grounding failures, equivalence."""

from __future__ import annotations

import pytest

from clarinav.language.translate import EmbeddedTranslator, TranslationError, translate
from clarinav.language.translate.evaluation import DatasetTranslator
from clarinav.language.translate.lifting import Slot, fill
from clarinav.language.translate.model import TemplateModel
from clarinav.language.translate.parser import parse_lifted
from clarinav.ltl import equivalent, parse
from clarinav.world import load_world

LIFTED = [
    ("go to ph0", "F p0"),
    ("go to ph0, then ph1", "F(p0 & F p1)"),
    ("visit ph0 before ph1", "F(p0 & F p1)"),
    ("go to ph0 after visiting ph1", "F(p1 & F p0)"),
    ("first go to ph0, then ph1 and finally ph2", "F(p0 & F(p1 & F p2))"),
    ("go to ph0 and come back to ph1", "F(p0 & F p1)"),
    ("visit ph0, ph1 and ph2 in any order", "F p0 & F p1 & F p2"),
    ("go to either ph0 or ph1", "F(p0 | p1)"),
    ("never enter ph0", "G !p0"),
    ("stay out of ph0 and go to ph1", "F p1 & G !p0"),
    ("go to ph0 while avoiding ph1", "F p0 & G !p1"),
    ("do not enter ph0 until you reach ph1", "!p0 U p1"),
    ("reach ph0 without passing through ph1", "!p1 U p0"),
    ("stay within ph0", "G p0"),
    ("go to ph0 through ph1", "F(p1 & F p0)"),
    ("move to ph0, travelling through ph1", "F(p1 & F p0)"),
    ("go to ph0, but go through ph1 first", "F(p1 & F p0)"),
    ("go to ph0 but first visit ph1", "F(p1 & F p0)"),
    ("go through ph0 until you get to ph1", "F(p0 & F p1)"),
    ("to reach ph0 go through ph1", "F(p1 & F p0)"),
    ("go from ph0 to ph1", "F(p0 & F p1)"),
    ("go to or through ph0", "F p0"),
    ("avoid going through ph0 until you go through ph1", "!p0 U p1"),
    ("avoid ph0 on your way to ph1", "!p0 U p1"),
    ("to reach ph0 do not go through ph1", "!p1 U p0"),
    ("go to ph0 but do not enter ph1 first", "!p1 U p0"),
    ("go to ph0 but do not first pass through ph1", "!p1 U p0"),
    ("go to ph0 avoiding ph1. if you reached ph0 then you can go to ph1, or be done", "!p1 U p0"),
    ("avoid ph1 while traveling to ph0. once there, you may travel to ph1", "!p1 U p0"),
    ("go to ph0 by avoiding ph1 and then stay there or continue to ph1", "!p1 U p0"),
    ("go to ph0 avoiding ph1. then go to ph1 or stay in ph0", "!p1 U p0"),
    ("go to ph0 without ever leaving ph1", "F p0 & G p1"),
    ("while remaining within ph1, go to ph0", "F p0 & G p1"),
    ("proceed to ph0, but never move outside of ph1", "F p0 & G p1"),
    ("go directly to ph0 by only moving in ph1", "F p0 & G p1"),
    ("go through the room that is not ph1 to ph0", "F p0 & G !p1"),
    ("while avoiding ph1 follow the shortest path to ph0", "F p0 & G !p1"),
    ("do not take ph1 to reach ph0", "F p0 & G !p1"),
    ("go to ph0 without entering ph1, then go to ph2", "F(p0 & F p2) & (!p1 U p0)"),
    ("without passing through ph1, reach ph0 and then ph2", "F(p0 & F p2) & (!p1 U p0)"),
    ("go to ph0, then ph2 without passing through ph1", "F(p0 & F p2) & (!p1 U p2)"),
    ("go to ph0 via ph1 and then to ph2 via ph1", "F(p1 & F(p0 & F(p1 & F p2)))"),
    ("do not enter ph1 before you have been to ph0", "!p1 U p0"),
    ("go to ph0, but not through ph1", "F p0 & G !p1"),
    ("check ph0, then come back here", "F(p0 & F home)"),
    ("stay inside ph0 until you reach ph1", "p0 U p1"),
    ("leave ph0 and go to ph1", "F p1"),
    ("leave ph0", "F !p0"),
    ("go to ph0; you may then enter ph1", "F p0 & (!p1 U p0)"),
    ("find your way to ph0", "F p0"),
    ("go to ph0 or ph1, whichever, then ph2", "F((p0 | p1) & F p2)"),
    ("go to ph0, and on the way, stop at ph1", "F(p1 & F p0)"),
]


@pytest.mark.parametrize("lifted, expected", LIFTED)
def test_grammar_reads_each_construction(lifted: str, expected: str) -> None:
    result = parse_lifted(lifted)
    assert result.confident, result.readings
    atoms = ["p0", "p1", "p2", "home"]
    assert equivalent(result.formula, parse(expected), atoms).equivalent


def test_permission_without_a_route_to_refer_to_is_not_read() -> None:
    """"once there" needs one route: with two, no reading is kept and the model answers."""
    assert not parse_lifted("go to ph0. go to ph2. once there, you may go to ph1").confident


def test_a_place_named_twice_keeps_one_placeholder(paper) -> None:
    from clarinav.language.translate.lifting import lift_instruction

    lifted = lift_instruction("avoid the blue room on your way to the red room, then you can enter the blue room",
                              paper)
    assert lifted.lifted.count("ph0") == 2 and len(lifted.slots) == 2


def test_grammar_declines_words_it_does_not_know() -> None:
    assert not parse_lifted("go to ph0 and juggle three balls near ph1").confident
    assert parse_lifted("go to ph0 and push the chair into ph1").formula == parse("F(p0 & F w1)")


@pytest.fixture(scope="module")
def paper():
    return load_world("worlds/paper.yaml")


@pytest.fixture(scope="module")
def grammar_only() -> EmbeddedTranslator:
    return EmbeddedTranslator(use_model=False)


@pytest.mark.parametrize("text, expected", [
    ("Go to the green room, then the red room, and never enter the blue room.",
     "F(green_room & F red_room) & G !blue_room"),
    ("Visit the red room and the green room in any order.", "F red_room & F green_room"),
    ("Don't enter the blue room until you reach the green room.", "!blue_room U green_room"),
    ("Go to the red room and come back.", "F(red_room & F start_area)"),
    ("Go to either the red room or the green room.", "F(red_room | green_room)"),
])
def test_sentences_on_the_paper_map(paper, grammar_only, text: str, expected: str) -> None:
    result = translate(text, paper, translator=grammar_only)
    assert equivalent(result.formula, parse(expected), paper.ids).equivalent
    assert parse(result.ltl) == result.formula
    assert result.english.endswith(".")


def test_verbalizer_says_the_paper_example(paper, grammar_only) -> None:
    result = translate("go to the green room, then the red room, and never enter the blue room", paper,
                       translator=grammar_only)
    assert result.english == "Go to the green room, then the red room, and never enter the blue room."


def test_ambiguous_and_unknown_places_name_the_words(grammar_only) -> None:
    office = load_world("worlds/office.yaml")
    with pytest.raises(TranslationError, match="'the meeting room' could be meeting_room_a or meeting_room_b"):
        translate("go to the meeting room", office, translator=grammar_only)
    with pytest.raises(TranslationError, match="no region called 'the swimming pool'"):
        translate("go to the swimming pool", office, translator=grammar_only)
    assert TranslationError("x").exit_code == 3


def test_collective_and_any_slots_fill_as_conjunction_and_disjunction(paper) -> None:
    both = Slot("ph0", "the rooms", ("red_room", "green_room"), "all")
    either = Slot("ph1", "any room", ("red_room", "blue_room"), "any")
    formula, _ = fill(parse("F p0 & G !p1"), (both, either), paper)
    expected = "F red_room & F green_room & G !(red_room | blue_room)"
    assert equivalent(formula, parse(expected), paper.ids).equivalent


def test_model_answers_what_the_grammar_cannot(paper) -> None:
    lifted = ["go to ph0 and drag the box into ph1", "move to ph0 and shove the box to ph1",
              "go to ph0", "walk to ph0", "enter ph0 then enter ph1", "go to ph0 then go to ph1"]
    templates = ["F(p0 & F w1)", "F(p0 & F w1)", "F p0", "F p0", "F(p0 & F p1)", "F(p0 & F p1)"]
    translator = EmbeddedTranslator(model=TemplateModel().fit(lifted, [parse(t) for t in templates]))
    result = translator.translate("go to the red room and drag the box into the green room, okay", paper)
    assert result.translator == "embedded:model"
    assert equivalent(result.formula, parse("F(red_room & F green_room)"), paper.ids).equivalent
    assert any("no region for 'green room' with an object" in w for w in result.warnings)


def test_empty_instruction_is_bad_input(paper) -> None:
    from clarinav.errors import InputError

    for text in ("", "   \n"):
        with pytest.raises(InputError):
            translate(text, paper, translator=EmbeddedTranslator(use_model=False))


@pytest.mark.parametrize("sentence", ["reach the red room without passing through the blue room",
                                      "without passing through the blue room, reach the red room"])
def test_a_learned_override_never_swaps_the_places_roles(paper, sentence: str) -> None:
    """A model sure of the swapped reading (the goal avoided, the avoided place the goal) must not win."""
    lifted = ["reach ph0 without passing through ph1", "without passing through ph0, reach ph1",
              "go to ph0", "go to ph0 then ph1"] * 3
    templates = ["F p1 & G !p0", "F p0 & G !p1", "F p0", "F(p0 & F p1)"] * 3
    translator = DatasetTranslator(TemplateModel().fit(lifted, [parse(t) for t in templates]), override_margin=0.0)
    result = translator.translate(sentence, paper)
    assert equivalent(result.formula, parse("!blue_room U red_room"), paper.ids).equivalent


def test_the_shipped_translator_keeps_a_confident_grammar_reading(paper) -> None:
    lifted = ["reach ph0 without passing through ph1", "go to ph0"] * 3
    templates = ["F p0 & G !p1", "F p0"] * 3
    translator = EmbeddedTranslator(model=TemplateModel().fit(lifted, [parse(t) for t in templates]))
    result = translator.translate("reach the red room without passing through the blue room", paper)
    assert result.translator != "embedded:model"  # the grammar's reading, or the mission model's same one
    assert equivalent(result.formula, parse("!blue_room U red_room"), paper.ids).equivalent


def test_the_model_never_sends_the_robot_into_a_place_named_after_an_avoid_word(paper) -> None:
    """A model whose best guess visits the avoided room answers with its best template that keeps out."""
    lifted = ["head to ph0 while you cross ph1 somehow", "move to ph0 somehow", "ph0 please, ph1 avoided"] * 3
    templates = ["F(p1 & F p0)", "F p0", "F p0 & G !p1"] * 3
    translator = EmbeddedTranslator(model=TemplateModel().fit(lifted, [parse(t) for t in templates]))
    result = translator.translate("head to the red room somehow, never cross the blue room somehow", paper)
    assert result.translator == "embedded:model"
    assert equivalent(result.formula, parse("F red_room & G !blue_room"), paper.ids).equivalent
