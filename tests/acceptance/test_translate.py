"""`clarinav translate --json` on new maps and new wording, checked by LTL equivalence over the world's ids."""

from __future__ import annotations

import pytest

from clarinav.ltl import equivalent, parse
from clarinav.world import load_world

from .conftest import cli, world

# world, sentence, acceptable formulas (any one, up to equivalence over the world's region ids)
CASES = [
    # visit
    ("university", "go to the cafeteria", ["F cafeteria"]),
    ("warehouse", "head over to the packing bench", ["F packing_station"]),
    ("apartment", "please go to the kitchenette", ["F kitchen"]),
    ("university", "go to the lifts", ["F elevator_lobby"]),
    ("apartment", "go to Sam's bedroom", ["F bedroom"]),
    ("apartment", "go to the green room", ["F study"]),
    ("warehouse", "go to the large loading dock", ["F loading_dock_a"]),
    # sequences
    ("university", "go to the chem lab, then the canteen", ["F(chemistry_lab & F cafeteria)"]),
    ("warehouse", "visit aisle 1 before aisle 3",
     ["F(aisle_1 & F aisle_3)", "!aisle_3 U aisle_1 & F aisle_3"]),
    ("warehouse", "go to the packing station after the break room", ["F(break_room & F packing_station)"]),
    ("university", "first go to the seminar room, then to the physics lab, and finally to the cafeteria",
     ["F(seminar_room & F(physics_lab & F cafeteria))"]),
    ("apartment", "go to the study and come back to the entryway", ["F(study & F entryway)"]),
    ("university", "visit lecture hall 2 and then return to the elevator lobby",
     ["F(lecture_hall_2 & F elevator_lobby)"]),
    ("warehouse", "go to dock B, then dock A, then Maria's office",
     ["F(loading_dock_b & F(loading_dock_a & F manager_office))"]),
    ("warehouse", "Go to aisle two. After that, go to the break room.", ["F(aisle_2 & F break_room)"]),
    ("apartment", "visit the lounge, the study and the kitchen, in that order",
     ["F(living_room & F(study & F kitchen))"]),
    ("university", "go to the big lecture hall then the small lecture hall",
     ["F(lecture_hall_1 & F lecture_hall_2)"]),
    ("warehouse", "go to the red aisle and then the orange dock", ["F(aisle_1 & F loading_dock_b)"]),
    ("university", "go to the cafeteria, but before that, visit the seminar room",
     ["F(seminar_room & F cafeteria)", "!cafeteria U seminar_room & F cafeteria"]),
    ("apartment", "after visiting the study, go to the kitchen", ["F(study & F kitchen)"]),
    ("university", "go to the chemistry lab, and come back to the elevator lobby",
     ["F(chemistry_lab & F elevator_lobby)"]),
    # all in any order
    ("university", "visit the chemistry lab, the physics lab and the cafeteria in any order",
     ["F chemistry_lab & F physics_lab & F cafeteria"]),
    ("warehouse", "visit aisle 1, aisle 2 and aisle 3 in any order", ["F aisle_1 & F aisle_2 & F aisle_3"]),
    ("apartment", "go to the kitchen and the bedroom", ["F kitchen & F bedroom"]),
    ("university", "visit both labs", ["F chemistry_lab & F physics_lab"]),
    ("warehouse", "visit every loading dock", ["F loading_dock_a & F loading_dock_b"]),
    # either / or
    ("university", "go to either the west restroom or the east restroom", ["F(restroom_west | restroom_east)"]),
    ("apartment", "go to the kitchen or the living room", ["F(kitchen | living_room)"]),
    ("university", "go to any restroom", ["F(restroom_west | restroom_east)"]),
    # never / avoid / stay out of
    ("university", "go to the cafeteria and never enter the chemistry lab", ["F cafeteria & G !chemistry_lab"]),
    ("apartment", "stay out of the kitchen", ["G !kitchen"]),
    ("warehouse", "never go into aisle 2", ["G !aisle_2"]),
    ("university", "avoid both lecture halls", ["G !lecture_hall_1 & G !lecture_hall_2"]),
    ("university", "keep away from the cafeteria and go to the supply closet",
     ["G !cafeteria & F supply_closet"]),
    ("warehouse", "stay out of the break room and the packing station", ["G !break_room & G !packing_station"]),
    # avoid until
    ("university", "don't enter the cafeteria until you have visited the seminar room",
     ["!cafeteria U seminar_room"]),
    ("warehouse", "do not go into the break room until you reach dock A", ["!break_room U loading_dock_a"]),
    ("apartment", "reach the bedroom without passing through the living room", ["!living_room U bedroom"]),
    ("warehouse", "get to aisle 3 without going through aisle 2", ["!aisle_2 U aisle_3"]),
    ("warehouse", "without passing through the break room, reach Maria's office",
     ["!break_room U manager_office"]),
    ("warehouse", "without going through aisle 2, get to aisle 3", ["!aisle_2 U aisle_3"]),
    ("warehouse", "reach Maria's office without passing through the break room",
     ["!break_room U manager_office"]),
    # stay within
    ("apartment", "stay within the hallway and the entryway", ["G(hallway | entryway)"]),
    ("warehouse", "always stay in the main aisle or the charging bay", ["G(main_aisle | charging_bay)"]),
    # combinations
    ("university", "go to the physics lab then the cafeteria, and never enter lecture hall 1",
     ["F(physics_lab & F cafeteria) & G !lecture_hall_1"]),
    ("warehouse", "visit dock A and dock B in any order while avoiding the packing station",
     ["F loading_dock_a & F loading_dock_b & G !packing_station"]),
    ("apartment", "go to the bathroom, then the kitchen, but stay out of the bedroom",
     ["F(bathroom & F kitchen) & G !bedroom"]),
    ("university", "go to Kim's office or the seminar room, then the cafeteria",
     ["F((kim_office | seminar_room) & F cafeteria)"]),
    ("university", "never visit the physics lab; go to the chemistry lab and then the east restroom",
     ["G !physics_lab & F(chemistry_lab & F restroom_east)"]),
]


def check_equivalent(world_name: str, got: str, acceptable: list[str]) -> None:
    ids = load_world(world(world_name)).ids
    formula = parse(got)
    verdicts = [equivalent(formula, parse(expected), ids) for expected in acceptable]
    assert any(verdicts), (f"got {got!r}, expected one of {acceptable}; "
                           f"counterexample {verdicts[0].counterexample}")


@pytest.mark.parametrize(("world_name", "sentence", "acceptable"), CASES)
def test_translation_is_equivalent_to_the_expected_formula(world_name, sentence, acceptable):
    run = cli("translate", "--world", world(world_name), "--json", sentence)
    assert run.code == 0, run.err
    answer = run.json()
    assert isinstance(answer["english"], str) and answer["english"]
    assert answer["translator"]
    check_equivalent(world_name, answer["ltl"], acceptable)


@pytest.mark.parametrize(("world_name", "sentence", "words"), [
    ("university", "go to the gym", "gym"),
    ("warehouse", "go to the parking lot", "parking lot"),
    ("apartment", "go to the garage and then the kitchen", "garage"),
    ("university", "visit the library, then the cafeteria", "library"),
])
def test_unknown_place_is_exit_3_naming_the_words(world_name, sentence, words):
    run = cli("translate", "--world", world(world_name), "--json", sentence)
    assert run.code == 3
    errors = run.error_lines()
    assert len(errors) == 1, run.err
    assert words in errors[0]


@pytest.mark.parametrize(("world_name", "sentence", "words", "ids"), [
    ("university", "go to the lab", "lab", ["chemistry_lab", "physics_lab"]),
    ("warehouse", "go to the loading dock and then the charging bay", "loading dock",
     ["loading_dock_a", "loading_dock_b"]),
])
def test_ambiguous_place_is_exit_3_naming_the_words(world_name, sentence, words, ids):
    run = cli("translate", "--world", world(world_name), "--json", sentence)
    assert run.code == 3
    errors = run.error_lines()
    assert len(errors) == 1, run.err
    assert words in errors[0]
    for region_id in ids:
        assert region_id in errors[0] or load_world(world(world_name)).region(region_id).name in errors[0]


@pytest.mark.parametrize(("world_name", "sentence"), [(w, s) for w, s, _ in CASES[::5]])
def test_translation_names_only_regions_of_the_world_and_plans(world_name, sentence):
    """Every formula names only the map's ids; feasible ones plan (translate -> plan end to end)."""
    answer = cli("translate", "--world", world(world_name), "--json", sentence).json()
    loaded = load_world(world(world_name))
    atoms = set(parse(answer["ltl"]).atoms())
    assert atoms <= set(loaded.ids), atoms - set(loaded.ids)
    run = cli("plan", "--world", world(world_name), "--ltl", answer["ltl"], "--json")
    assert run.code in (0, 3), run.err


def test_empty_and_huge_input_never_crash():
    empty = cli("translate", "--world", world("apartment"), "--json", "")
    assert empty.code == 2, "an empty instruction is bad input (exit 2), not an impossible request"
    assert len(empty.error_lines()) == 1
    run = cli("translate", "--world", world("apartment"), "--json", "go to the kitchen " * 6000)
    assert run.code in (0, 2, 3)
    assert len(run.error_lines()) <= 1
