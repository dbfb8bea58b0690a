"""`clarinav analyze --json` on new maps: clear, ambiguous (with the right candidates), preference, bad input."""

from __future__ import annotations

import pytest

from clarinav.world import load_world

from .conftest import cli, run_subprocess, world

CLEAR = [
    ("university", "go to the chemistry lab"),
    ("university", "visit both labs"),
    ("university", "go to any restroom"),
    ("university", "go to the cafeteria but never enter the roof access"),
    ("university", "stay out of lecture hall 1 until you reach the seminar room"),
    ("university", "please head to the big lecture hall"),
    ("university", "go to Professor Kim's office and then to the canteen"),
    ("university", "visit either restroom, then the physics lab"),
    ("warehouse", "go to dock A and then dock B"),
    ("warehouse", "visit every aisle"),
    ("warehouse", "go to the red aisle"),
    ("warehouse", "avoid the cold store and go to Maria's office"),
    ("warehouse", "go to the small loading dock"),
    ("warehouse", "bring this to the packing station without passing through aisle 2"),
    ("warehouse", "go to the office"),
    ("apartment", "go to the bedroom"),
    ("apartment", "go to the kitchen then the bathroom"),
    ("apartment", "go to the green room"),
    ("apartment", "go to the bathroom but stay out of the kitchen"),
    ("apartment", "never go on the balcony, and visit the lounge"),
]

# world, text, span words, exact candidate set (None: at least two; 'any': not checked; [] no such place)
AMBIGUOUS = [
    ("university", "go to the lab", "lab", {"chemistry_lab", "physics_lab"}),
    ("university", "go to the lecture hall", "lecture hall", {"lecture_hall_1", "lecture_hall_2"}),
    ("university", "take me to the restroom please", "restroom", {"restroom_west", "restroom_east"}),
    ("university", "go to the lab and then the cafeteria", "lab", {"chemistry_lab", "physics_lab"}),
    ("warehouse", "go to the loading dock", "loading dock", {"loading_dock_a", "loading_dock_b"}),
    ("warehouse", "drive to the dock, then to the packing station", "dock", {"loading_dock_a", "loading_dock_b"}),
    ("university", "go to the room where I left my bag", "where I left my bag", None),
    ("apartment", "go to the room where I forgot my keys", "forgot my keys", None),
    ("warehouse", "go to the room where I left my bag", "where I left my bag", None),
    ("university", "go to the gym", "gym", []),
    ("apartment", "go to the swimming pool", "swimming pool", []),
    ("warehouse", "go to the server room", "server room", "any"),
    ("warehouse", "go to the parking lot", "parking lot", []),
]

PREFERENCE = [
    ("university", "take me to my favourite spot"),
    ("university", "go to the room I like least"),
    ("apartment", "go where I usually read"),
    ("warehouse", "go to my favorite aisle"),
    ("apartment", "take me to the room I like the most"),
]

# An ambiguous phrase beside a preference phrase: ambiguous (ask which one) and incomplete (ask the preference).
AMBIGUOUS_AND_PREFERENCE = [
    ("university", "go to the lab, then to my favourite spot", "lab"),
    ("university", "take me to the room I like least, then the restroom", "restroom"),
    ("warehouse", "visit the loading dock and then my favorite aisle", "loading dock"),
    ("warehouse", "go to my favourite aisle, then to the dock", "dock"),
]


def analyze(world_name: str, *texts: str):
    run = cli("analyze", "--world", world(world_name), "--json", *texts)
    assert run.code == 0, run.err
    return run.json_lines()


def check_shape(answer: dict, text: str) -> None:
    assert answer["text"] == text
    assert isinstance(answer["ambiguous"], bool)
    assert 0.0 <= answer["ambiguity"] <= 1.0
    assert isinstance(answer["needs_preference"], bool)
    for span in answer["spans"]:
        assert text[span["start"]:span["end"]] == span["text"]


@pytest.mark.parametrize(("world_name", "text"), CLEAR)
def test_clear_instruction_is_not_ambiguous(world_name, text):
    [answer] = analyze(world_name, text)
    check_shape(answer, text)
    assert answer["ambiguous"] is False, answer
    assert answer["needs_preference"] is False, answer
    assert answer["ambiguity"] < 0.5


@pytest.mark.parametrize(("world_name", "text", "words", "candidates"), AMBIGUOUS)
def test_ambiguous_instruction_names_span_and_candidates(world_name, text, words, candidates):
    [answer] = analyze(world_name, text)
    check_shape(answer, text)
    assert answer["ambiguous"] is True, answer
    assert answer["ambiguity"] > 0.5
    spans = [s for s in answer["spans"] if words in s["text"]]
    assert spans, f"no span covers {words!r}: {answer['spans']}"
    found = set(spans[0]["candidates"])
    if candidates == "any":
        assert found <= set(load_world(world(world_name)).ids)
    elif candidates is None:
        loaded = load_world(world(world_name))
        assert len(found) >= 2
        assert found <= set(loaded.ids)
    else:
        assert found == set(candidates)


@pytest.mark.parametrize("world_name", ["university", "warehouse", "apartment"])
def test_candidates_are_never_forbidden_or_unreachable(world_name):
    """A robot that may not enter a region should not offer it as an answer ("where I left my bag")."""
    loaded = load_world(world(world_name))
    [answer] = analyze(world_name, "go to the room where I left my bag")
    offered = {c for span in answer["spans"] for c in span["candidates"]}
    assert offered
    assert not offered & loaded.forbidden, offered & loaded.forbidden
    assert offered <= set(loaded.reachable()), offered - set(loaded.reachable())


@pytest.mark.parametrize(("world_name", "text"), PREFERENCE)
def test_preference_instruction_needs_preference_not_clarification(world_name, text):
    [answer] = analyze(world_name, text)
    check_shape(answer, text)
    assert answer["needs_preference"] is True, answer
    assert answer["ambiguous"] is False, answer


@pytest.mark.parametrize(("world_name", "text", "words"), AMBIGUOUS_AND_PREFERENCE)
def test_ambiguous_phrase_beside_a_preference_is_both(world_name, text, words):
    """The labelled data holds no instruction that is both, so the stacker must not weigh one against the other."""
    [answer] = analyze(world_name, text)
    check_shape(answer, text)
    assert answer["ambiguous"] is True, answer
    assert answer["needs_preference"] is True, answer
    assert any(words in span["text"] for span in answer["spans"]), answer["spans"]


def test_same_words_clear_on_one_map_ambiguous_on_another():
    [apartment] = analyze("apartment", "go to the bathroom")
    [university] = analyze("university", "go to the restroom")
    assert apartment["ambiguous"] is False
    assert university["ambiguous"] is True


def test_stdin_gives_one_object_per_non_empty_line():
    run = cli("analyze", "--world", world("warehouse"), "--json",
              stdin="go to dock A\ngo to the loading dock\ngo to my favourite aisle\n")
    assert run.code == 0, run.err
    answers = run.json_lines()
    assert [a["text"] for a in answers] == ["go to dock A", "go to the loading dock", "go to my favourite aisle"]
    assert [a["ambiguous"] for a in answers] == [False, True, False]
    assert answers[2]["needs_preference"] is True


def test_empty_instruction_is_a_one_line_error():
    run = cli("analyze", "--world", world("warehouse"), "--json", "")
    assert run.code == 2
    assert len(run.error_lines()) == 1


def test_whitespace_only_instruction_is_a_one_line_error():
    run = cli("analyze", "--world", world("warehouse"), "--json", "   \t  ")
    assert run.code == 2
    assert len(run.error_lines()) == 1


@pytest.mark.parametrize("text", [
    "go to the charging bay " * 4500,  # about 100 kB
    "go to\x00 the \x1b[31mcharger\x07 now",
    "Geh bitte in die Kantine und dann zum Dock A",
    "去食堂然后去充电站",
    "🤖➡️🚪",
    "))) F G !! ((",
])
def test_bad_input_gets_an_answer_or_one_line_error(text):
    run = cli("analyze", "--world", world("warehouse"), "--json", text)
    assert run.code in (0, 2), run.err
    if run.code == 0:
        [answer] = run.json_lines()
        assert isinstance(answer["ambiguous"], bool)
    else:
        assert len(run.error_lines()) == 1, run.err


def test_bad_input_never_prints_a_traceback_from_the_shell():
    run = run_subprocess("analyze", "--world", world("warehouse"), "--json",
                         stdin="go to the lab\n\x00\x01\x02\n" + "x" * 100_000 + "\nfahr zur Kantine\n")
    assert "Traceback" not in run.err
    assert run.code in (0, 2)
