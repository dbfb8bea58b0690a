"""The dataset worlds and a small held-out check on the public sets (skipped when they are absent)."""

from __future__ import annotations

import random

import pytest

from clarinav.language.translate.corpus import (
    CLEANUP_ATOMS,
    corrected_template,
    lift_example,
    public_available,
    public_examples,
    world_named,
)
from clarinav.language.translate.evaluation import DatasetTranslator, group_keys, score
from clarinav.language.translate.lifting import lift_instruction
from clarinav.language.translate.training import lifted_examples, train
from clarinav.language.translate.types import TranslationError
from clarinav.ltl import equivalent, parse

DRONE_ATOMS = {f"{c}_room" for c in ("blue", "green", "orange", "purple", "red", "yellow")} | {
    f"{n}_floor" for n in ("first", "second", "third")} | {f"landmark_{i}" for i in (1, 2, 3)}


def test_dataset_atoms_are_the_regions_of_their_worlds() -> None:
    assert set(world_named("cleanup").ids) == set(CLEANUP_ATOMS.values())
    assert set(world_named("drone").ids) == DRONE_ATOMS


@pytest.mark.parametrize("world, text, ids", [
    ("cleanup", "go to the pink room then the purple room", ("red_room", "blue_room")),
    ("cleanup", "go through the room which isn t red to get to the blue room", ("red_room", "blue_room")),
    ("drone", "go to landmark three then the 2nd floor", ("landmark_3", "second_floor")),
])
def test_dataset_wording_grounds(world: str, text: str, ids: tuple[str, ...]) -> None:
    lifted = lift_instruction(text, world_named(world))
    assert tuple(s.ids[0] for s in lifted.slots) == ids


def test_pushing_the_chair_reaches_the_chair_region() -> None:
    world = world_named("cleanup")
    lifted = lift_instruction("go to the red room and push the chair into the blue room", world)
    from clarinav.language.translate.lifting import fill

    formula, _ = fill(parse("F(p0 & F w1)"), lifted.slots, world)
    assert formula == parse("F(red_room & F chair_alcove_east)")


def test_noise_correction_only_touches_the_avoid_label() -> None:
    assert equivalent(corrected_template(parse("F(p0 & !p1)")), parse("F p0 & G !p1"), ["p0", "p1", "q"])
    assert corrected_template(parse("F(p0 & F p1)")) == parse("F(p0 & F p1)")


needs_data = pytest.mark.skipif(not (public_available("cleanup") and public_available("drone")),
                                reason="public data sets not available (set CLARINAV_DATASETS)")


@needs_data
@pytest.mark.parametrize("name, floor", [("cleanup", 0.9), ("drone", 0.85)])
def test_held_out_accuracy_on_a_sample(name: str, floor: float) -> None:
    examples = public_examples(name)
    random.Random(0).shuffle(examples)
    training, testing = examples[:1500], examples[1500:1800]
    translator = DatasetTranslator(train(lifted_examples(training), corrected=False))
    assert score(translator, testing, name).accuracy >= floor


@needs_data
def test_drone_groups_join_copies_of_one_command() -> None:
    examples = public_examples("drone")[:400]
    keys = group_keys(examples)
    assert len(set(keys)) < len(keys) / 2
    for key in set(keys):
        members = [e for e, k in zip(examples, keys) if k == key]
        templates = {lift_example(e).template for e in members if lift_example(e)}
        assert len(templates) <= 1


def test_unknown_places_are_scenery_only_when_asked() -> None:
    world = world_named("cleanup")
    text = "move through the hallway to the blue room"
    with pytest.raises(TranslationError, match="hallway"):
        lift_instruction(text, world)
    lifted = lift_instruction(text, world, skip_unknown=True)
    assert [s.ids for s in lifted.slots] == [("blue_room",)]
    assert "hallway" in lifted.lifted
    with pytest.raises(TranslationError):
        lift_instruction("go to the hallway", world, skip_unknown=True)
