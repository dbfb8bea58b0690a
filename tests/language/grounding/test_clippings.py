"""Clipped words for the long words of institutional names (grounding/clippings.py): "chem" is Chemistry when
the map has it, a clipping whose full words name different places is not read, two-letter clippings count
only in upper case."""

from __future__ import annotations

import pytest

from clarinav.language import ground
from clarinav.language.grounding.clippings import full_word
from clarinav.world import World, world_from_dict


def _world(names: list[str]) -> World:
    regions = [{"id": f"r{k}", "name": name, "shape": {"box": [[6 * k, 0], [6 * k + 6, 6]]}}
               for k, name in enumerate(names)]
    return world_from_dict({"name": "campus", "bounds": [[0, 0], [6 * len(names), 6]], "start": "r0",
                            "regions": regions})


CAMPUS = _world(["Department of Chemistry - Hall A", "Evans Hall - Department of Mathematics",
                 "Department of Psychology", "Soda Hall - Computer Sciences", "Sproul Hall (Administration)",
                 "Orthopedic Surgery Clinic", "Pediatrics Unit - 3 North"])


@pytest.mark.parametrize("text, region", [
    ("go to chem", "r0"), ("head to the chem building", "r0"), ("take me to math", "r1"),
    ("take me to psych", "r2"), ("go to comp sci", "r3"), ("go to the CS building", "r3"),
    ("go to admin", "r4"), ("go to ortho", "r5"), ("go to peds", "r6"),
])
def test_a_clipping_names_the_place_of_its_full_word(text: str, region: str) -> None:
    (mention,) = ground(text, CAMPUS).mentions
    assert (mention.status, mention.candidates) == ("resolved", (region,))


def test_a_clipping_of_words_of_different_places_is_not_read() -> None:
    descriptors = {"psychology": frozenset({"a"}), "psychiatry": frozenset({"b"})}
    assert full_word("psych", "psych", descriptors) is None
    assert full_word("psych", "psych", {"psychology": frozenset({"a"})}) == "psychology"


def test_a_word_the_map_has_is_not_a_clipping() -> None:
    assert full_word("lab", "lab", {"lab": frozenset({"a"}), "laboratory": frozenset({"b"})}) is None


def test_short_clippings_count_only_in_upper_case() -> None:
    descriptors = {"computer": frozenset({"a"}), "occupational": frozenset({"b"})}
    assert full_word("cs", "CS", descriptors) == "computer"
    assert full_word("cs", "cs", descriptors) is None
    assert full_word("ot", "ot", descriptors) is None
