"""The colour table and CIEDE2000 (reference pairs from Sharma, Wu & Dalal 2005, table 1)."""

from __future__ import annotations

import pytest

from clarinav.language.grounding.colours import ciede2000, colour_name, distance, family, joined_name, lab_of

SHARMA = [
    ((50.0, 2.6772, -79.7751), (50.0, 0.0, -82.7485), 2.0425),
    ((50.0, 3.1571, -77.2803), (50.0, 0.0, -82.7485), 2.8615),
    ((50.0, 2.8361, -74.0200), (50.0, 0.0, -82.7485), 3.4412),
    ((50.0, 0.0, 0.0), (50.0, -1.0, 2.0), 2.3669),
    ((50.0, 2.5, 0.0), (73.0, 25.0, -18.0), 27.1492),
    ((50.0, 2.5, 0.0), (61.0, -5.0, 29.0), 22.8977),
    ((50.0, 2.5, 0.0), (56.0, -27.0, -3.0), 31.9030),
    ((50.0, 2.5, 0.0), (58.0, 24.0, 15.0), 19.4535),
]


@pytest.mark.parametrize(("first", "second", "expected"), SHARMA)
def test_ciede2000_matches_the_published_pairs(first, second, expected):
    assert ciede2000(first, second) == pytest.approx(expected, abs=1e-3)
    assert ciede2000(second, first) == pytest.approx(expected, abs=1e-3)


def test_names_come_from_the_xkcd_and_css_tables_with_derived_forms():
    assert {colour_name(w) for w in ("emerald", "mustard", "crimson")} == {"emerald", "mustard", "crimson"}
    assert colour_name("rosy") == "rose"
    assert colour_name("reddish") is not None and colour_name("bluey") == "blue"
    assert colour_name("coffee") is None and colour_name("coffee", framed=True) == "coffee"
    assert colour_name("kitchen") is None and colour_name("ready") is None
    assert joined_name(("light", "pink")) == "lightpink" and joined_name(("green", "master")) is None
    assert family("navyblue") == "blue" and family("emerald") is None
    assert lab_of("#ffffff") == pytest.approx((100.0, 0.0, 0.0), abs=0.01)


def test_perceptual_neighbours():
    assert distance("crimson", "red") < distance("crimson", "brown")
    assert distance("emerald", "green") < distance("emerald", "blue")
    assert distance("mustard", "yellow") < distance("mustard", "orange")
    assert distance("rose", "pink") < distance("rose", "red")


def test_a_colour_belongs_to_a_basic_family_only_when_it_lies_clearly_in_it():
    from clarinav.language.grounding.colours import nearest_family

    assert [nearest_family(n) for n in ("tangerine", "lemon", "emerald", "navyblue")] == [
        "orange", "yellow", "green", "blue"]
    # between two basic colours: no family, so a bare "the crimson room" is confirmed, never guessed
    assert [nearest_family(n) for n in ("crimson", "lavender", "teal", "salmon")] == [None] * 4
