"""The key normalisation rule documented in clarinav.memory.keys."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from clarinav.errors import InputError
from clarinav.language.text import normalise_word
from clarinav.memory import normalise_key
from clarinav.memory.keys import MAX_SPELLINGS, stored_spellings
from clarinav.spelling import SPELLING


@pytest.mark.parametrize(("spoken", "canonical"), [
    ("favourite room", "favourite room"),
    ("Favorite room", "favourite room"),
    ("favourite  room", "favourite room"),
    ("  My FAVOURITE\troom ", "favourite room"),
    ("the favorite room", "favourite room"),
    ("favourite-room", "favourite room"),
    ("favourite_room", "favourite room"),
    ("Favorite colors", "favourite colours"),
    ("colour", "colour"),
    ("my neighbor's parlor", "neighbour parlour"),
    ("the robot’s charging center", "robot charging centre"),
    ("a room for their gray cat", "room for grey cat"),
    ("Don't go there?", "dont go there"),
    ("room 101", "room 101"),
    ("ＦＡＶＯＲＩＴＥ room", "favourite room"),
    ("the metre room", "meter room"),
    ("my storey", "story"),
])
def test_normalise_key(spoken, canonical):
    assert normalise_key(spoken) == canonical


def test_words_that_merely_contain_dropped_words_are_kept():
    assert normalise_key("theatre mystery") == "theatre mystery"
    assert normalise_key("an anteroom") == "anteroom"


@pytest.mark.parametrize("empty", ["", "   ", "the", "my the a", "?!", "'s"])
def test_key_with_no_words_left_is_an_input_error(empty):
    with pytest.raises(InputError):
        normalise_key(empty)


def test_non_text_key_is_an_input_error():
    with pytest.raises(InputError):
        normalise_key(42)  # type: ignore[arg-type]


def test_keys_compare_as_grounding_compares_words():
    for uk, us in SPELLING.items():
        assert normalise_key(uk) == normalise_key(us), (uk, us)
        assert normalise_word(uk)[0] == normalise_word(us)[0]


def test_the_spellings_a_key_may_be_stored_under():
    assert stored_spellings("favourite room") == ["favourite room"]
    assert stored_spellings("meter story") == ["meter story", "meter storey", "metre story", "metre storey"]
    assert len(stored_spellings(" ".join(["meter"] * 40))) == MAX_SPELLINGS


@settings(derandomize=True, max_examples=300)
@given(st.text(max_size=40))
def test_normalising_twice_changes_nothing(text):
    try:
        once = normalise_key(text)
    except InputError:
        return
    assert normalise_key(once) == once
