"""Grounding on the example worlds: every status, spans, negation, several mentions per sentence."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.language import Grounding, Mention, ground
from clarinav.world import load_world

WORLDS = Path(__file__).resolve().parents[3] / "worlds"
PAPER, OFFICE, HOUSE = (load_world(WORLDS / f"{name}.yaml") for name in ("paper", "office", "house"))


def only(grounding: Grounding) -> Mention:
    assert len(grounding.mentions) == 1, grounding.mentions
    return grounding.mentions[0]


def summary(text: str, world) -> list[tuple[str, str, tuple[str, ...]]]:
    return [(m.text, m.status, m.candidates) for m in ground(text, world).mentions]


@pytest.mark.parametrize(
    ("world", "text", "phrase", "region"),
    [
        (PAPER, "Go to the red room.", "the red room", "red_room"),
        (PAPER, "move to the green area", "the green area", "green_room"),
        (PAPER, "return to the charging station", "the charging station", "start_area"),
        (OFFICE, "Please go to the lab", "the lab", "lab"),
        (OFFICE, "wait at reception", "reception", "lobby"),
        (OFFICE, "bring this to Ana's office", "Ana's office", "ana_office"),
        (OFFICE, "bring this to the office of Ben", "the office of Ben", "ben_office"),
        (OFFICE, "go to the big meeting room", "the big meeting room", "meeting_room_a"),
        (OFFICE, "go to the blue meeting room", "the blue meeting room", "meeting_room_a"),
        (OFFICE, "go to meeting-room B", "meeting-room B", "meeting_room_b"),
        (OFFICE, "go to the bathroom", "the bathroom", "restroom"),
        (HOUSE, "go to the kids' bedroom", "the kids' bedroom", "kids_bedroom"),
        (HOUSE, "go to the kids bedroom", "the kids bedroom", "kids_bedroom"),
        (HOUSE, "go to the smaller bedroom", "the smaller bedroom", "kids_bedroom"),
        (HOUSE, "go to the purple bedroom", "the purple bedroom", "master_bedroom"),
        (HOUSE, "go to the white kitchen", "the white kitchen", "kitchen"),
        (HOUSE, "go to the Living-Room", "the Living-Room", "living_room"),
    ],
)
def test_resolved_references(world, text, phrase, region):
    mention = only(ground(text, world))
    assert (mention.text, mention.status, mention.candidates) == (phrase, "resolved", (region,))
    assert text[mention.start : mention.end] == mention.text


@pytest.mark.parametrize(
    ("world", "text", "phrase", "candidates"),
    [
        (PAPER, "go to the room", "the room", ("red_room", "green_room", "blue_room")),
        (OFFICE, "go to the meeting room", "the meeting room", ("meeting_room_a", "meeting_room_b")),
        (OFFICE, "go to the office", "the office", ("ana_office", "ben_office")),
        (HOUSE, "go to the bathroom", "the bathroom", ("main_bathroom", "guest_bathroom")),
        (HOUSE, "go to the bed room", "the bed room", ("master_bedroom", "kids_bedroom")),
        (
            PAPER,
            "go to the room where I forgot my keys",
            "the room where I forgot my keys",
            ("red_room", "green_room", "blue_room"),
        ),
        (
            PAPER,
            "Go to the room where we had the meeting.",
            "the room where we had the meeting",
            ("red_room", "green_room", "blue_room"),
        ),
        (
            PAPER,
            "Make your way to the room that feels less crowded",
            "the room that feels less crowded",
            ("red_room", "green_room", "blue_room"),
        ),
        (PAPER, "go to the other room", "the other room", ("red_room", "green_room", "blue_room")),
        (PAPER, "go to the room that is not red", "the room that is not red", ("green_room", "blue_room")),
    ],
)
def test_ambiguous_references(world, text, phrase, candidates):
    grounding = ground(text, world)
    mention = only(grounding)
    assert (mention.text, mention.status, mention.candidates) == (phrase, "ambiguous", candidates)
    assert grounding.is_ambiguous and grounding.ambiguous == (mention,)


def test_unknown_references():
    assert summary("go to the swimming pool", OFFICE) == [("the swimming pool", "unknown", ())]
    crimson = only(ground("Head past the crimson chamber.", PAPER))
    assert (crimson.text, crimson.status) == ("the crimson chamber", "unknown")
    assert set(crimson.candidates) == {"red_room", "green_room", "blue_room"}
    illuminated = only(ground("go to the illuminated space", PAPER))
    assert illuminated.status == "unknown"
    assert summary("go to the yellow room", PAPER)[0][:2] == ("the yellow room", "unknown")
    assert summary("go to meeting room C", OFFICE) == [
        ("meeting room C", "unknown", ("meeting_room_a", "meeting_room_b"))
    ]
    grounding = ground("go to the swimming pool", OFFICE)
    assert grounding.is_ambiguous and grounding.unknown == grounding.mentions


@pytest.mark.parametrize(
    ("world", "text", "phrase", "candidates"),
    [
        (OFFICE, "check both meeting rooms", "both meeting rooms", ("meeting_room_a", "meeting_room_b")),
        (HOUSE, "vacuum all the bedrooms", "all the bedrooms", ("master_bedroom", "kids_bedroom")),
        (HOUSE, "clean the bathrooms", "the bathrooms", ("main_bathroom", "guest_bathroom")),
        (HOUSE, "clean each of the bathrooms", "each of the bathrooms", ("main_bathroom", "guest_bathroom")),
        (PAPER, "visit every room", "every room", ("red_room", "green_room", "blue_room")),
    ],
)
def test_collective_references(world, text, phrase, candidates):
    assert summary(text, world) == [(phrase, "collective", candidates)]


@pytest.mark.parametrize(
    ("world", "text", "phrase", "candidates"),
    [
        (OFFICE, "go to a meeting room", "a meeting room", ("meeting_room_a", "meeting_room_b")),
        (HOUSE, "go to any bathroom", "any bathroom", ("main_bathroom", "guest_bathroom")),
        (HOUSE, "go to one of the bedrooms", "one of the bedrooms", ("master_bedroom", "kids_bedroom")),
        (OFFICE, "go to either meeting room", "either meeting room", ("meeting_room_a", "meeting_room_b")),
    ],
)
def test_free_choice_references(world, text, phrase, candidates):
    assert summary(text, world) == [(phrase, "any", candidates)]


@pytest.mark.parametrize(
    ("world", "text", "phrase", "key"),
    [
        (PAPER, "go to my favourite room", "my favourite room", "favourite room"),
        (PAPER, "go to my favorite room", "my favorite room", "favourite room"),
        (PAPER, "go to the room I like best", "the room I like best", "favourite room"),
        (PAPER, "go to the room I like the most", "the room I like the most", "favourite room"),
        (PAPER, "go to my preferred room", "my preferred room", "favourite room"),
        (PAPER, "go to the room I like the least", "the room I like the least", "least liked room"),
        (PAPER, "go to my least favourite room", "my least favourite room", "least liked room"),
        (PAPER, "go where I usually read", "where I usually read", "reading room"),
        (HOUSE, "go to my usual spot", "my usual spot", "usual spot"),
        (OFFICE, "go to my office", "my office", "my office"),
        (HOUSE, "go to my bedroom", "my bedroom", "my bedroom"),
    ],
)
def test_preference_references(world, text, phrase, key):
    grounding = ground(text, world)
    mention = only(grounding)
    assert (mention.text, mention.status, mention.preference_key) == (phrase, "preference", key)
    assert mention.candidates and all(world.region(r).kind == "room" for r in mention.candidates)
    assert grounding.needs_preference and grounding.preferences == (mention,)
    assert not grounding.is_ambiguous


def test_my_office_candidates_are_the_offices():
    assert only(ground("go to my office", OFFICE)).candidates == ("ana_office", "ben_office")


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("go to the kitchen but never enter the lab", [("the kitchen", False), ("the lab", True)]),
        ("avoid the red room and go to the blue room", [("the red room", True), ("the blue room", False)]),
        ("do n't enter the green room and go to the blue room", [("the green room", True), ("the blue room", False)]),
        ("do n't leave the green room until the blue room is free", [("the green room", False), ("the blue room", False)]),
        ("never stop visiting the green room", [("the green room", False)]),
        ("stay out of the red room, then go to the green room", [("the red room", True), ("the green room", False)]),
        (
            "go to the blue room without passing through the red room or the green room",
            [("the blue room", False), ("the red room", True), ("the green room", True)],
        ),
        (
            "while avoiding the red room follow the shortest path to the green room",
            [("the red room", True), ("the green room", False)],
        ),
    ],
)
def test_negation_scope(text, expected):
    world = OFFICE if "lab" in text else PAPER
    grounding = ground(text, world)
    assert [(m.text, m.negated) for m in grounding.mentions] == expected
    assert all(m.status == "resolved" for m in grounding.mentions)


def test_dataset_style_sentences():
    assert summary("go to the blue room then the green room", PAPER) == [
        ("the blue room", "resolved", ("blue_room",)),
        ("the green room", "resolved", ("green_room",)),
    ]
    assert summary("go through blue to reach green", PAPER) == [
        ("blue", "resolved", ("blue_room",)),
        ("green", "resolved", ("green_room",)),
    ]
    assert summary("head to the blue rectangular room without passing through a green square room", PAPER) == [
        ("the blue rectangular room", "resolved", ("blue_room",)),
        ("a green square room", "resolved", ("green_room",)),
    ]
    assert [m.text for m in ground("go through either the red or the blue room", PAPER).mentions] == [
        "the red",
        "the blue room",
    ]


def test_paper_examples_with_two_references():
    assert summary("Go to the room and then pass by the red room", PAPER) == [
        ("the room", "ambiguous", ("red_room", "green_room", "blue_room")),
        ("the red room", "resolved", ("red_room",)),
    ]
    statuses = [m.status for m in ground("Head to the room, and then go past the crimson chamber.", PAPER).mentions]
    assert statuses == ["ambiguous", "unknown"]


@pytest.mark.parametrize(
    "text",
    [
        "go",
        "then come back",
        "first wait here, then go back",
        "turn left and stop",
        "",
        "   ",
        "go to sleep",
        "take the keys and wait",
        "please hurry up",
    ],
)
def test_sentences_without_places_have_no_mentions(text):
    for world in (PAPER, OFFICE, HOUSE):
        assert ground(text, world).mentions == ()


def test_typos_are_corrected():
    assert summary("go to the kitchn then the libary", OFFICE) == [
        ("the kitchn", "resolved", ("kitchen",)),
        ("the libary", "resolved", ("library",)),
    ]
    assert summary("go to the laboratroy", OFFICE) == [("the laboratroy", "resolved", ("lab",))]


def test_free_regions_match_only_by_name():
    assert "hall" not in only(ground("go to the room", PAPER)).candidates
    assert summary("wait in the hall", PAPER) == [("the hall", "resolved", ("hall",))]
    assert summary("walk down the hallway", OFFICE) == [("the hallway", "resolved", ("corridor",))]


def test_numbers_and_letters_in_names():
    assert summary("go to meeting room A and then meeting room b", OFFICE) == [
        ("meeting room A", "resolved", ("meeting_room_a",)),
        ("meeting room b", "resolved", ("meeting_room_b",)),
    ]


@pytest.mark.parametrize(
    ("world", "text", "phrase", "status", "candidates"),
    [
        (
            HOUSE,
            "go to the bathroom near the kids' bedroom",
            "the bathroom near the kids' bedroom",
            "resolved",
            ("main_bathroom",),
        ),
        (OFFICE, "go to the office near the lab", "the office near the lab", "resolved", ("ben_office",)),
        (
            OFFICE,
            "go to the meeting room next to the kitchen",
            "the meeting room next to the kitchen",
            "resolved",
            ("meeting_room_b",),
        ),
        (HOUSE, "go to the room next to the kitchen", "the room next to the kitchen", "resolved", ("garden",)),
        (
            HOUSE,
            "go to the bathroom next to the garage",
            "the bathroom next to the garage",
            "resolved",
            ("guest_bathroom",),
        ),
        (
            HOUSE,
            "go to the room next to the hallway",
            "the room next to the hallway",
            "ambiguous",
            ("living_room", "kitchen", "master_bedroom", "kids_bedroom", "guest_bathroom"),
        ),
    ],
)
def test_places_next_to_another_place(world, text, phrase, status, candidates):
    assert summary(text, world) == [(phrase, status, candidates)]


def test_a_single_named_place_keeps_its_neighbour_as_a_separate_mention():
    assert summary("go to the kitchen near the lab", OFFICE) == [
        ("the kitchen", "resolved", ("kitchen",)),
        ("the lab", "resolved", ("lab",)),
    ]


def test_where_you_started_is_the_start_region():
    assert summary("then go back to where you started", OFFICE) == [("where you started", "resolved", ("lobby",))]


def test_coordinated_modifiers_share_the_head():
    assert summary("avoid the red and blue rooms", PAPER) == [
        ("the red and blue rooms", "collective", ("red_room", "blue_room"))
    ]
    assert summary("go to the red or green room", PAPER) == [
        ("the red or green room", "any", ("red_room", "green_room"))
    ]
    assert summary("go to the red or pink room", PAPER)[0][1] == "unknown"


def test_english_words_are_not_mistaken_for_typos():
    assert summary("go to the closest meeting room", OFFICE) == [
        ("the closest meeting room", "ambiguous", ("meeting_room_a", "meeting_room_b"))
    ]


def test_noun_modifiers_and_letters_after_a_generic_head():
    assert summary("go to the office kitchen", OFFICE) == [("the office kitchen", "resolved", ("kitchen",))]
    assert summary("go to room A", PAPER)[0][:2] == ("room A", "unknown")
    assert summary("go to a spot in the green room", PAPER) == [("the green room", "resolved", ("green_room",))]
    assert summary("bring it to Ana's", OFFICE) == [("Ana's", "resolved", ("ana_office",))]


@pytest.mark.parametrize(
    ("world", "text", "expected"),
    [
        (OFFICE, "Go to the lab first, then back to the start", [("the lab", "lab"), ("the start", "lobby")]),
        (OFFICE, "return to your starting position", [("your starting position", "lobby")]),
        (PAPER, "go back to the starting point", [("the starting point", "start_area")]),
        (PAPER, "paint the wall red", []),
        (OFFICE, "at this point go to the lab", [("the lab", "lab")]),
    ],
)
def test_the_start_and_words_that_only_look_like_places(world, text, expected):
    assert [(m.text, m.candidates[0]) for m in ground(text, world).mentions] == expected


@pytest.mark.parametrize("text", ["Go to the lab and then where I usually read",
                                  "Visit the kitchen, finally where I usually read"])
def test_a_habit_clause_after_a_sequence_word_is_a_preference_place(text):
    mentions = ground(text, OFFICE).mentions
    assert [m.status for m in mentions] == ["resolved", "preference"]
    assert mentions[-1].text == "where I usually read"


@pytest.mark.parametrize("text, spans", [
    ("Go to meeting rooms A and B.", [("meeting rooms A", "meeting_room_a"), ("B", "meeting_room_b")]),
    ("Visit meeting rooms B, A and then the lab.", [("meeting rooms B", "meeting_room_b"), ("A", "meeting_room_a"),
                                                     ("the lab", "lab")]),
])
def test_a_plural_noun_with_a_list_of_designators_names_each_place(text, spans):
    mentions = ground(text, OFFICE).mentions
    assert [(m.text, m.candidates[0]) for m in mentions] == spans
    assert all(text[m.start:m.end] == m.text and m.status == "resolved" for m in mentions)


@pytest.mark.parametrize(
    ("world", "text", "head"),
    [
        (PAPER, "Go to the room.", "room"),
        (OFFICE, "go to the big meeting room", "big meeting room"),
        (PAPER, "go to the room where we had the meeting", "room"),
        (HOUSE, "go to the kids' bedroom", "kids' bedroom"),
        (HOUSE, "go to the bedroom that isn't blue", "bedroom"),
        (OFFICE, "go to every office", "office"),
        (OFFICE, "Go to the same meeting room as yesterday.", "same meeting room"),
        (PAPER, "go there", ""),
        (OFFICE, "go where I usually read", ""),
    ],
)
def test_mentions_carry_their_head_noun_phrase(world, text, head):
    """The noun phrase a mention is about, as written, without its determiner and what follows the noun:
    what a clarifying question names ("Which room do you mean ...?")."""
    assert only(ground(text, world)).head == head
