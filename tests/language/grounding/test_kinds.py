"""Places named by their kind (grounding/kinds.py): ground when one place is of that kind, ask when several
are or only a hint fits, unknown when none is; an attribute that contradicts is never grounded."""

from __future__ import annotations

from clarinav.language import ground
from clarinav.language.grounding.kinds import kind_phrase, lexicon, narrower, places_of
from clarinav.world import World, world_from_dict


def _world(places: list[dict]) -> World:
    regions = [{**place, "shape": {"box": [[6 * k, 0], [6 * k + 6, 6]]}} for k, place in enumerate(places)]
    return world_from_dict({"name": "test strip", "bounds": [[0, 0], [6 * len(places), 6]], "start": regions[0]["id"],
                            "regions": regions})


STRIP = _world([
    {"id": "holiday", "name": "Holiday Inn Express & Suites - Route 9"},
    {"id": "wells", "name": "Wells Fargo ATM - Main St."},
    {"id": "five_guys", "name": "Five Guys #4410"},
    {"id": "walgreens", "name": "Walgreens #2231"},
    {"id": "cvs", "name": "CVS - Elm Ave."},
    {"id": "lot", "name": "Lot 7", "attributes": {"type": "parking lot"}},
    {"id": "blue_cafe", "name": "Morning Glory", "attributes": {"type": "cafe", "color": "blue"}},
])


def only(text: str, world: World = STRIP) -> tuple[str, tuple[str, ...]]:
    (mention,) = ground(text, world).mentions
    return mention.status, mention.candidates


def test_one_place_of_the_kind_is_grounded():
    assert only("go to the hotel") == ("resolved", ("holiday",))
    assert only("go to the bank") == ("resolved", ("wells",))
    assert only("stop by the burger place") == ("resolved", ("five_guys",))


def test_two_places_of_the_kind_are_asked_about():
    assert only("go to the pharmacy") == ("ambiguous", ("walgreens", "cvs"))
    assert only("go to the drugstore") == ("ambiguous", ("walgreens", "cvs"))


def test_a_kind_the_map_lacks_is_an_unknown_place():
    status, candidates = only("go to the bowling alley")
    assert status == "unknown" and "holiday" not in candidates


def test_type_is_used_when_the_name_does_not_say_it():
    assert only("go to the coffee shop") == ("resolved", ("blue_cafe",))
    assert only("go to the car park") == ("resolved", ("lot",))


def test_a_contradicting_attribute_is_never_grounded():
    status, candidates = only("go to the red coffee shop")
    assert status == "unknown" and candidates == ("blue_cafe",)
    assert only("go to the blue coffee shop") == ("resolved", ("blue_cafe",))


def test_a_word_the_map_does_not_record_is_asked_about():
    assert only("go to the fancy hotel") == ("unknown", ("holiday",))


def test_quantified_kinds_denote_every_place_of_the_kind():
    assert only("visit every pharmacy") == ("collective", ("walgreens", "cvs"))
    assert only("go to any pharmacy") == ("any", ("walgreens", "cvs"))


def test_a_kind_noun_without_a_determiner_after_a_cue():
    world = _world([{"id": "tsa", "name": "TSA Checkpoint B"}, {"id": "gate", "name": "Gate B12"}])
    assert only("head to security", world) == ("resolved", ("tsa",))
    assert ground("remember to stop at Gate B12", world).mentions[0].candidates == ("gate",)


def test_the_map_s_own_words_win_when_they_name_the_kind():
    world = _world([{"id": "bank", "name": "First Street Bank"}, {"id": "store", "name": "The Apple Store"}])
    assert only("go to the bank", world) == ("resolved", ("bank",))
    # the only store is no grocery store: asked, not grounded
    assert only("go to the grocery store", world) == ("unknown", ("store",))


def test_a_name_that_holds_the_kind_noun_does_not_hide_another_place_of_that_kind():
    world = _world([{"id": "grand", "name": "Grand Hotel"}, {"id": "hyatt", "name": "Hyatt Regency"}])
    assert only("go to the hotel", world) == ("ambiguous", ("grand", "hyatt"))


def test_a_later_part_of_a_name_only_hints():
    world = _world([{"id": "hertz", "name": "Hertz Car Rental, Terminal B"}, {"id": "t_a", "name": "Terminal A"}])
    assert places_of(world, ["car rental"]).strong == {"hertz"}
    assert "hertz" not in places_of(world, ["airport"]).strong


def test_lexicon_shape():
    kinds = lexicon()
    assert len(kinds) >= 100
    assert {"burger", "pizza"} <= narrower("restaurant")
    said = kind_phrase(("airport", "hotel"))
    assert said is not None and "hotel" in said.kinds and said.modifiers == ("airport",)
    assert kind_phrase(("pizza", "place")) is not None and kind_phrase(("green", "area")) is None


HUB = _world([
    {"id": "lockers", "name": "Left Luggage Lockers"},
    {"id": "waiting", "name": "Waiting Room (North)"},
    {"id": "taxi", "name": "Quayside Taxi Stand"},
])


def test_a_neighbouring_function_is_not_the_kind_said():
    """Baggage claim is not the left-luggage lockers, a lounge is not a waiting room, a kiosk is not a taxi
    stand: a place that only shares a neighbouring word is never grounded."""
    for text, neighbour in (("go to baggage claim", "lockers"), ("go to the lounge", "waiting"),
                            ("go to the kiosk", "taxi")):
        status, candidates = only(text, HUB)
        assert status != "resolved", (text, candidates)
    assert only("go to the lockers", HUB) == ("resolved", ("lockers",))
    assert only("go to the taxi stand", HUB) == ("resolved", ("taxi",))
