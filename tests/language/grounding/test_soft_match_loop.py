"""A soft match asks, and the answer settles it: for each kind of soft match (a colour that only comes near, a
synonym or paraphrase the map does not use, an attribute no place has with the rest of what was said), the
analyzer reports the mention, the dialog's question offers the places that fit first, and an answer to it
gives the formula. Plus the session-9 rules these loops rest on (titles, a stranger's possessive, numbered
names, kinds against the map's own kind), on the maps of data/referring/worlds."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.language.grounding.synonyms import _embedder
from clarinav.world import World, load_world

WORLDS = Path(__file__).resolve().parents[3] / "data" / "referring" / "worlds"
ASKING = ("unknown", "ambiguous")
NEEDS_MINILM = pytest.mark.skipif(_embedder() is None, reason="the MiniLM model package is not installed")


@cache
def world(name: str) -> World:
    return load_world(WORLDS / f"{name}.yaml")


@pytest.fixture(scope="module")
def translator():
    from clarinav.language.translate import EmbeddedTranslator

    return EmbeddedTranslator(use_model=False)


@pytest.fixture
def session(detector, translator, tmp_path):
    from clarinav.dialog import DialogSession
    from clarinav.memory import open_store

    with open_store(tmp_path / "memory.sqlite3") as store:
        yield lambda name: DialogSession(world(name), "alice", store=store, detector=detector,
                                         translator=translator, confirm=False)


LOOPS = [
    # kind, world, instruction, places the question must offer first, answer, formula
    ("colour", "wren_lofts", "go to the green meeting room", {"meet_lime", "meet_forest"}, "the lime one",
     "F meet_lime"),
    ("colour", "aspen_house", "go to the purple bathroom", {"bath_blue"}, "yes", "F bath_blue"),
    ("colour", "larkspur_office", "go to the red phone booth", {"booth_1", "booth_2"}, "the scarlet one",
     "F booth_2"),
    pytest.param("synonym", "two_storey_cottage", "go to the shower room", {"bath_down", "bath_up"},
                 "the upstairs bathroom", "F bath_up", marks=NEEDS_MINILM),
    pytest.param("synonym", "hollis_school", "go to the singing room", {"mozart"}, "Mozart", "F mozart",
                 marks=NEEDS_MINILM),  # "the band room" is a synonym-table name of a music room: it grounds
    ("attribute", "hollis_school", "head to Lane's big office", {"lane_office"}, "yes", "F lane_office"),
    ("attribute", "larkspur_office", "go to Tom's lavender office", {"office_tom"}, "Tom's", "F office_tom"),
    ("attribute", "larkspur_office", "visit the kitchenette on the ground floor", {"snack_bar", "galley"},
     "the Snack Bar", "F snack_bar"),
    ("attribute", "hollis_school", "go to Diaz's small classroom", {"room_102"}, "Room 102", "F room_102"),
    pytest.param("synonym", "sunbeam_daycare", "go to the painting room", {"arts_crafts"}, "yes", "F arts_crafts",
                 marks=NEEDS_MINILM),  # in the asking band, one kind clearly nearest: offered alone
    ("colour", "sunbeam_daycare", "go to the yellow room", {"butterfly_room", "bumblebee_room"}, "the mustard one",
     "F bumblebee_room"),  # "yellow" beside lemon yellow and mustard: both are yellow
    ("attribute", "sunbeam_daycare", "go to Rosa's big classroom", {"butterfly_room"}, "the Butterfly Room",
     "F butterfly_room"),
]


@pytest.mark.parametrize(("kind", "name", "text", "offered", "answer", "ltl"), LOOPS)
def test_a_soft_match_is_asked_and_the_answer_settles_it(session, detector, kind, name, text, offered, answer, ltl):
    assert detector.analyze(text, world(name)).ambiguous, text
    [mention] = ground(text, world(name)).mentions
    assert mention.status in ASKING, mention
    talk = session(name)
    [question] = talk.start(text)
    assert question.kind == "clarify"
    assert set(question.options[: len(offered)]) == offered, question.options
    events = talk.reply(answer)
    assert [e.to_json()["type"] for e in events] == ["spec", "plan"], events
    assert events[0].ltl == ltl


@pytest.mark.parametrize(
    ("name", "text", "region"),
    [
        ("hollis_school", "go to Mr Okafor's classroom", "room_101"),
        ("hollis_school", "go to Ms. Patel's room", "room_202"),
        ("hollis_school", "go to the classroom of Mrs Ito", "room_203"),
        ("larkspur_office", "go to the meeting room in navy blue upstairs", "summit"),
        ("cedar_house", "the little kitchen upstairs", "kitchenette"),  # a kitchenette is a kitchen
        ("two_storey_cottage", "go to the room that belongs to Alex upstairs", "bedroom_main"),
        ("painted_house", "go to the second restroom", "restroom_2"),
        ("painted_house", "go to the bedroom", "bedroom"),  # "master bedroom" is no numbered sibling
        ("larkspur_office", "go to the larger of the two navy meeting rooms on the ground floor", "aspen"),
        ("hollis_school", "go to the smaller of the purple rooms", "studio"),
        ("larkspur_office", "go to whichever restroom is upstairs", "wc_2"),
        ("larkspur_office", "keep away from the kitchenette", "snack_bar"),  # the map types the Galley a kitchen
        ("larkspur_office", "avoid the room where the servers are kept", "rack_room"),
        ("hollis_school", "go to the room in burgundy", "stacks"),
        ("hollis_school", "go to the classroom in a pale blue that's small", "room_201"),
        ("sunbeam_daycare", "go to the restroom on level 2", "staff_toilet"),  # the map says floor
        ("maplewood_library", "go to the office that has been painted olive green", "chen_office"),
        ("sunbeam_daycare", "visit the classroom whose walls are a deep mustard colour", "bumblebee_room"),
        ("sunbeam_daycare", "go to the nap room", "sleeping_room"),
        ("sunbeam_daycare", "go to the arts and crafts room", "arts_crafts"),  # "and" inside a name
        ("sunbeam_daycare", "go to the nurse's office", "health_room"),
        ("sunbeam_daycare", "go to the band room", "music_room"),
        ("maplewood_library", "go to the reading nook", "reading_corner"),
        ("maplewood_library", "go to the upstairs loo", "restroom_2"),
    ],
)
def test_resolved(name, text, region):
    [mention] = ground(text, world(name)).mentions
    assert (mention.status, mention.candidates) == ("resolved", (region,)), mention


@pytest.mark.parametrize(
    ("name", "text", "offered"),
    [
        ("painted_house", "drop in on the restroom", {"restroom", "restroom_2"}),  # beside a "second restroom"
        ("painted_house", "go to restroom", {"restroom", "restroom_2"}),
        ("hollis_school", "go to the counselor's office", {"lane_office"}),  # the one office is Lane's
        ("two_storey_cottage", "go to the room that belongs to Alex on the first floor", set()),
        ("cedar_house", "go to the room painted chocolate brown and that is big", {"den"}),  # the den is small
        ("sunbeam_daycare", "go to the cafeteria", {"kitchen"}),  # a kitchen only hints at a canteen
        ("maplewood_library", "go to the cafeteria", set()),  # nor is a break room one
        ("maplewood_library", "go to the loo", {"restroom_1", "restroom_2"}),
    ],
)
def test_asked(name, text, offered):
    [mention] = ground(text, world(name)).mentions
    assert mention.status in ASKING and offered <= set(mention.candidates), mention


def test_a_colleagues_office_among_several_stays_a_choice_between_them():
    [mention] = ground("take this to my colleague's office", world("larkspur_office")).mentions
    assert mention.status == "ambiguous"
    assert set(mention.candidates) == {"office_ana", "office_tom", "office_li"}


def test_a_short_word_before_a_place_noun_is_not_corrected_into_a_grammar_word():
    [mention] = ground("go to the band room", world("hollis_school")).mentions
    assert mention.text == "the band room"
    assert (mention.status, mention.candidates) == ("resolved", ("mozart",))  # a band room is a music room


@pytest.mark.parametrize(
    "text",
    ["go to reception at your earliest convenience", "at your leisure, go to reception",
     "stop by reception during your rounds"],
)
def test_framing_of_when_is_no_place(text):
    assert [m.candidates for m in ground(text, world("larkspur_office")).mentions] == [("reception",)]


def test_an_order_word_after_a_place_is_no_modifier_of_the_next():
    mentions = ground("check on Li's office first and Ana's office afterwards", world("larkspur_office")).mentions
    assert [(m.status, m.candidates) for m in mentions] == [("resolved", ("office_li",)), ("resolved", ("office_ana",))]


def test_a_colour_set_takes_every_place_of_that_colour_by_name_or_near():
    [mention] = ground("stay away from the blue ones", world("maplewood_library")).mentions
    assert set(mention.candidates) == {"study_a", "study_b"}, mention  # navy (25 away) and sky blue


@pytest.mark.skipif(_embedder() is None, reason="the MiniLM model package is not installed")
def test_a_clear_best_kind_in_the_asking_band_is_offered_alone():
    [mention] = ground("go to the painting room", world("sunbeam_daycare")).mentions
    assert (mention.status, mention.candidates) == ("unknown", ("arts_crafts",)), mention
