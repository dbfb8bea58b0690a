"""The learned mission-pattern reader: its wordings file, how it renders them, the count it reads, the label
of reversed mission orders, and that a model learned from some writers reads another writer's phrasing."""

from __future__ import annotations

import random
from collections import Counter

import pytest

from clarinav.ltl import patterns
from clarinav.language.translate.mission_model import MissionModel, label, read_count, role_text
from clarinav.language.translate.mission_training import train_mission_model
from clarinav.language.translate.wordings import Wording, load_wordings, render, rendered_examples

WORDINGS = load_wordings()


def test_every_pattern_has_wordings_from_several_writers() -> None:
    writers: dict[str, set[str]] = {}
    for wording in WORDINGS:
        writers.setdefault(wording.pattern, set()).add(wording.writer)
    assert set(writers) == set(patterns.PATTERNS)
    assert all(len(names) >= 3 for names in writers.values()), writers


def test_every_wording_renders() -> None:
    rng = random.Random(0)
    failing = [w.wording for w in WORDINGS if render(w, rng) is None]
    assert not failing


def test_rendering_numbers_places_by_first_mention_and_keeps_mission_order() -> None:
    rendered = render(Wording("sequenced_visit", "visit {B}, but only after {A}", "t"), random.Random(0))
    assert rendered is not None
    assert rendered.lifted == "visit ph0, but only after ph1"
    assert rendered.order == ("ph1", "ph0")
    assert label(rendered.pattern, rendered.order) == "sequenced_visit:reversed"


def test_a_list_slot_renders_two_to_five_places() -> None:
    sizes = Counter(len(r.order) for r in rendered_examples([Wording("sequenced_visit", "go to {L} in order", "t")],
                                                            per_wording=60))
    assert set(sizes) == {2, 3, 4, 5}


def test_count_slots_render_the_same_number_as_the_label() -> None:
    for r in rendered_examples([Wording("lower_restricted_avoidance", "visit {P} at least {T}", "t"),
                                Wording("exact_restricted_avoidance", "stop at {P} exactly {D} times", "t")], 20):
        assert read_count(r.lifted, r.pattern) == r.count


LOWER, UPPER, EXACT = "lower_restricted_avoidance", "upper_restricted_avoidance", "exact_restricted_avoidance"


@pytest.mark.parametrize("lifted, pattern, expected", [
    ("visit ph0 at least twice", LOWER, 2),
    ("go to ph0 no more than three times", UPPER, 3),
    ("do not enter ph0 more than twice", UPPER, 2),
    ("stop by ph0 more than two times", LOWER, 3),
    ("enter ph0 fewer than 4 times", UPPER, 3),
    ("never visit ph0 fewer than 4 times", LOWER, 4),
    ("make exactly five trips to ph0", EXACT, 5),
    ("visit ph0 a single time and never again", EXACT, 1),
    ("visit ph0", EXACT, None),
    ("visit ph0 two or three times", EXACT, None),
    ("go to ph0 9 times", UPPER, None),
    ("limit your visits to ph0 to a maximum of 3", UPPER, 3),
    ("ph0 should be visited 2 or more separate times", LOWER, 2),
    ("keep the number of visits to ph0 at or below five", UPPER, 5),
    ("you may enter ph0 up to three times, and not once more", UPPER, 3),
    ("visits to ph0: 4, exactly", EXACT, 4),
])
def test_read_count(lifted: str, pattern: str, expected: int | None) -> None:
    assert read_count(lifted, pattern) == expected


def test_role_text_names_first_middle_and_last_places() -> None:
    assert role_text("go to ph0, ph1 and ph2, then ph0 again") == "go to pha , phm and phz , then pha again"


def test_label_of_an_order_that_is_neither_mention_nor_reverse_is_none() -> None:
    assert label("sequenced_visit", ("ph1", "ph0", "ph2")) is None
    assert label("visit", ("ph0", "ph1")) == "visit"


def test_a_pattern_whose_formula_ignores_the_order_has_one_class() -> None:
    assert label("bound_reaction", ("ph1", "ph0")) == "bound_reaction"
    assert label("global_avoidance", ("ph2", "ph0", "ph1")) == "global_avoidance"
    assert label("delayed_reaction", ("ph1", "ph0")) == "delayed_reaction:reversed"


def test_a_plain_before_asks_for_both_places() -> None:
    model = train_mission_model([w for w in WORDINGS if w.split != "test"][:900], embeddings=False)
    assert not {"past_avoidance", "past_avoidance:reversed", "future_avoidance"} & set(
        model.probabilities("visit ph0 before ph1"))


def test_a_model_reads_another_writers_phrasing() -> None:
    """Trained without writer w2, the n-gram model (no MiniLM, so it runs anywhere) reads most of w2's
    wordings; an easy floor that fails if the features or labels break."""
    train = [w for w in WORDINGS if w.writer != "w2" and w.split != "test"]
    test = [(r.lifted, label(r.pattern, r.order)) for r in rendered_examples(
        [w for w in WORDINGS if w.writer == "w2"], per_wording=1, seed=3)]
    model = train_mission_model(train, embeddings=False)
    right = sum(1 for text, gold in test if gold is not None and _label(model, text) == gold)
    assert right / len(test) >= 0.7


def _label(model: MissionModel, lifted: str) -> str | None:
    reading = model.read(lifted)
    if reading is None:
        return None
    return label(reading.pattern, tuple("ph" + p[1:] for p in reading.places))


def test_pair_patterns_need_two_places_and_counts_a_number() -> None:
    model = train_mission_model(WORDINGS[:400], embeddings=False)
    assert all(not c.startswith(("wait", "bound_delay")) for c in model.probabilities("visit ph0 and ph1 and ph2"))
    assert not any("restricted" in c for c in model.probabilities("visit ph0 as often as you like"))


def test_a_reading_below_the_threshold_is_refused_with_it_as_the_best_guess() -> None:
    from pathlib import Path

    from clarinav.language.translate import EmbeddedTranslator, TranslationError
    from clarinav.language.translate.model import TemplateModel
    from clarinav.ltl import parse
    from clarinav.world import load_world

    world = load_world(Path(__file__).resolve().parents[3] / "worlds" / "house.yaml")
    model = train_mission_model([w for w in WORDINGS if w.split != "test"][:900], embeddings=False)
    one_place = TemplateModel().fit(["go to ph0", "go to ph1 later"] * 3,
                                    [parse("F p0"), parse("F p1")] * 3)  # drops a place
    never_sure = EmbeddedTranslator(model=one_place, mission=model, mission_min_probability=1.01)
    with pytest.raises(TranslationError) as refused:
        never_sure.translate("blorp the kitchen and the garden, zibble wabble", world)
    guess = refused.value.best_guess
    assert guess is not None and {"kitchen", "garden"} <= set(guess.formula.atoms())


@pytest.mark.parametrize("lifted, expected", [
    ("visit ph0 before ph1", ("ph0", "ph1")),
    ("please go to ph1 before you visit ph0", ("ph1", "ph0")),
    ("never reach ph0 before ph1", None),
    ("visit ph0 before ph1 and ph2", None),
    ("before ph0 , visit ph1", None),
])
def test_a_plain_before_states_the_order(lifted: str, expected: tuple[str, str] | None) -> None:
    from clarinav.language.translate.mission_model import stated_order

    assert stated_order(lifted) == expected
