"""Reading one phrase against the map (grounding/matching.py): numbered siblings and plural shared names."""

from __future__ import annotations

from pathlib import Path

from clarinav.language import ground
from clarinav.world import load_world

WORLDS = Path(__file__).resolve().parents[3] / "data" / "referring" / "worlds"


def _mentions(text: str, world: str) -> list[tuple[str, str, tuple[str, ...]]]:
    return [(m.text, m.status, m.candidates) for m in ground(text, load_world(WORLDS / f"{world}.yaml")).mentions]


def test_a_plural_name_several_places_share_is_all_of_them_to_avoid_and_one_of_them_to_go_to():
    assert _mentions("steer clear of the showers and go to the laundry room", "juniper_dorm") == [
        ("the showers", "collective", ("showers_a", "showers_b")), ("the laundry room", "resolved", ("laundry",))]
    assert _mentions("go to the showers", "juniper_dorm") == [("the showers", "ambiguous", ("showers_a", "showers_b"))]
    assert _mentions("avoid the restrooms", "ashford_wing") == [
        ("the restrooms", "collective", ("restrooms_1", "restrooms_2"))]
    assert _mentions("never enter the Commons", "ashford_wing") == [("the Commons", "resolved", ("commons",))]


SERIES = """name: series
bounds: [[0, 0], [12, 4]]
regions:
  - {id: restroom, name: restroom, shape: {box: [[0, 0], [4, 4]]}}
  - {id: restroom_2, name: restroom 2, shape: {box: [[4, 0], [8, 4]]}}
  - {id: second_kitchen, name: second kitchen, shape: {box: [[8, 0], [12, 4]]}}
"""


def test_a_plain_name_beside_numbered_siblings_asks_and_a_numbered_one_does_not(tmp_path):
    (tmp_path / "series.yaml").write_text(SERIES, encoding="utf-8")
    world = load_world(tmp_path / "series.yaml")
    said = {text: [(m.status, m.candidates) for m in ground(text, world).mentions]
            for text in ("go to the restroom", "go to restroom 2", "go to the kitchen")}
    assert said["go to the restroom"] == [("ambiguous", ("restroom", "restroom_2"))]
    assert said["go to restroom 2"] == [("resolved", ("restroom_2",))]
    assert said["go to the kitchen"] == [("resolved", ("second_kitchen",))]


def test_a_comparative_compares_the_places_the_other_words_leave():
    assert _mentions("go to the larger bathroom upstairs", "hillcrest_house") == [
        ("the larger bathroom upstairs", "resolved", ("bathroom",))]  # medium beside a small en-suite
    assert _mentions("go to the smaller of the yellow classrooms", "ashford_wing")[0][1:] == ("resolved", ("a102",))
    assert _mentions("go to the larger lab", "ashford_wing")[0][1:] == ("ambiguous", ("chem_lab", "bio_lab"))
    assert _mentions("go to the large bathroom upstairs", "hillcrest_house")[0][1] == "unknown"  # none is large


def test_all_of_an_owners_places_beside_a_place_named_for_the_owner():
    assert _mentions("visit both of Leo's rooms", "hillcrest_house") == [
        ("both of Leo's rooms", "collective", ("playroom", "leo_bedroom"))]  # "Leo's room" and his playroom
    assert _mentions("go to Leo's room", "hillcrest_house") == [("Leo's room", "resolved", ("leo_bedroom",))]


def test_every_one_of_is_all_of_them():
    assert _mentions("check every one of the bathrooms", "hillcrest_house") == [
        ("every one of the bathrooms", "collective", ("powder_room", "bathroom", "ensuite"))]
    assert _mentions("go to one of the bathrooms", "hillcrest_house")[0][1] == "any"
