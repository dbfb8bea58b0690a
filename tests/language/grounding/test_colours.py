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
    assert [nearest_family(n) for n in ("crimson", "lavender", "teal", "salmon")] == [None] * 4


def test_the_survey_names_say_which_basic_colour_a_colour_is():
    from clarinav.language.grounding.colours import membership

    main = {n: membership(n)[0][0] for n in ("tangerine", "lemon", "emerald", "navyblue", "lime", "crimson",
                                             "mustard", "plum", "turquoise")}
    assert main == {"tangerine": "orange", "lemon": "yellow", "emerald": "green", "navyblue": "blue",
                    "lime": "green", "crimson": "red", "mustard": "yellow", "plum": "purple", "turquoise": "blue"}
    assert all(abs(sum(share for _, share in membership(n)) - 1) < 1e-9 for n in main)
    assert dict(membership("teal")).keys() == {"green", "blue"}  # a blue green: some of each


def test_affinity_is_what_two_colours_share_of_a_basic_colour():
    from clarinav.language.grounding.colours import affinity, contradicts

    assert affinity("green", "green") == pytest.approx(1.0)
    assert affinity("green", "lime") > 0.8 > affinity("yellow", "lime")
    assert affinity("blue", "teal") > 0.2 > affinity("blue", "scarlet") == 0.0
    assert contradicts("pink", "scarlet") and contradicts("blue", "scarlet") and not contradicts("blue", "teal")
    assert not contradicts("purple", "plum") and not contradicts("navy", "blue")


@pytest.mark.parametrize(("said", "shades", "regions", "soft"), [
    ("blue", {"b": ("blue",), "t": ("teal",), "s": ("scarlet",)}, {"b"}, False),  # exact
    ("blue", {"t": ("teal",), "s": ("scarlet",)}, {"t"}, True),  # teal is only partly blue: ask, naming it
    ("aqua", {"t": ("teal",), "b": ("blue",)}, {"t"}, False),  # clearly nearest
    ("lime", {"g": ("green",), "y": ("yellow",)}, {"g"}, False),  # lime is a green, though nearer yellow
    ("navy", {"b": ("blue",), "t": ("teal",), "s": ("scarlet",)}, {"b"}, False),
    ("green", {"l": ("lime",), "f": ("forestgreen",)}, {"l", "f"}, True),  # two greens: ask
    ("red", {"c": ("crimson",), "s": ("scarlet",)}, {"c", "s"}, True),  # both red: a basic word names neither
    ("amber", {"y": ("yellow",), "o": ("orange",)}, {"y", "o"}, True),  # half yellow, half orange: ask
    ("purple", {"b": ("blue",)}, {"b"}, True),  # another basic colour, but near: ask naming it
    ("pink", {"s": ("scarlet",), "g": ("green",)}, set(), True),  # far from every place: a contradiction
])
def test_what_a_colour_word_means_among_places(said, shades, regions, soft):
    from clarinav.language.grounding.colours import choose

    words = {r: frozenset(names) for r, names in shades.items()}
    choice = choose(said, said, shades, words)
    assert (set(choice.regions), choice.soft or not choice.regions) == (regions, soft)


def test_a_colour_alone_names_a_place_only_when_clearly_of_one_basic_colour():
    from clarinav.language.grounding.colours import choose

    shades = {"r": ("red",), "g": ("green",), "b": ("blue",)}
    words = {r: frozenset(names) for r, names in shades.items()}
    assert choose("crimson", "crimson", shades, words, confirm=True).soft  # the paper's Table II
    assert choose("scarlet", "scarlet", shades, words, confirm=True).soft  # red, but not clearly: confirmed
    assert choose("emerald", "emerald", shades, words, confirm=True).regions == {"g"}  # clearly green
    assert choose("lightgreen", "lightgreen", shades, words, confirm=True).regions == {"g"}
    assert not choose("lightgreen", "lightgreen", shades, words, confirm=True).soft


def test_a_plural_colour_is_every_place_clearly_of_it():
    from clarinav.language.grounding.colours import choose

    shades = {"s": ("sagegreen",), "f": ("forestgreen",), "t": ("teal",), "r": ("red",)}
    words = {r: frozenset(names) for r, names in shades.items()}
    assert choose("green", "green", shades, words, several=True).regions == {"s", "f"}


def test_a_colour_set_holds_only_places_that_match_about_as_well_as_the_best():
    from clarinav.language.grounding.colours import choose

    shades = {"art": ("purple",), "music": ("purple",), "quiet": ("lilac",), "plum": ("plum",)}
    words = {r: frozenset(names) for r, names in shades.items()}
    # lilac is voted purple by the survey but lies 40 from it; plum lies 18 away: one of the purple ones
    assert choose("purple", "purple", shades, words, several=True).regions == {"art", "music", "plum"}
    alone = {"quiet": ("lilac",), "lav": ("lavender",), "r": ("red",)}
    assert choose("purple", "purple", alone, {r: frozenset(n) for r, n in alone.items()},
                  several=True).regions == {"quiet", "lav"}  # no place records purple: the clear shades of it
    blues = {"n": ("navyblue",), "s": ("skyblue",), "t": ("turquoise",)}
    assert choose("blue", "blue", blues, {r: frozenset(n) for r, n in blues.items()},
                  several=True).regions == {"n", "s"}  # shades named blue; turquoise is voted blue, 54 away


def test_one_colour_by_another_name_and_the_one_shade_named_by_a_basic_colour_ground():
    from clarinav.language.grounding.colours import choose

    shades = {"quiet": ("lilac",), "tv": ("purple",), "bed": ("purple",)}
    words = {r: frozenset(names) for r, names in shades.items()}
    # "the lavender room": alone a colour between pink and purple is confirmed, but lilac lies 2 from it
    assert choose("lavender", "lavender", shades, words, confirm=True) == choose("lavender", "lavender", shades, words)
    assert choose("lavender", "lavender", shades, words, confirm=True).regions == {"quiet"}
    baths = {"powder": ("mintgreen",), "ensuite": ("teal",)}
    found = choose("green", "green", baths, {r: frozenset(n) for r, n in baths.items()})
    assert found.regions == {"powder"} and not found.soft  # teal is green 0.72 only: the shade named green
    greens = {"sage": ("sagegreen",), "forest": ("forestgreen",)}
    assert choose("green", "green", greens, {r: frozenset(n) for r, n in greens.items()}).regions == {"sage", "forest"}
