"""Colour words as colours: a name table, CIELAB coordinates and the CIEDE2000 distance between two colours.

The names come from matplotlib (already a dependency): the XKCD survey's 949 names (what people call a
colour: "mustard", "emerald", "rose", "light pink", "true blue") and the 148 CSS4 names, XKCD first. A phrase is
looked up without spaces ("light pink" = "lightpink"), with derived forms ("reddish", "rosy", "greyish",
"mustard-coloured" reach "red", "rose", "grey", "mustard"). sRGB -> XYZ (D65) -> L*a*b* and CIEDE2000
(Sharma, Wu & Dalal 2005) are written out here: they are a dozen lines of published formulas, and the libraries
that ship them (scikit-image, colour-science) would be heavy dependencies for one function.

Why CIEDE2000 and not the plain Euclidean CIE76 distance: CIE76 over-weights lightness, so "crimson" comes out
nearer to brown than to red and "turquoise" nearest to grey; CIEDE2000 puts both where people do.

CIEDE2000 is made for small differences: past about 30 it flattens, so teal is as far from blue (43) as
scarlet is (44), and lime nearer yellow than green. Which basic colour a name is a shade of comes instead
from the survey's own words (`membership`): the XKCD names that hold a basic colour word ("lime green",
"bright yellow green", "teal blue", "blue green") vote, by nearness, for the basic colours of the names
around a colour, so lime is green (0.88) and a little yellow, teal green (0.68) and blue (0.32), scarlet
red only. `affinity` is how much two colours share (the overlap of their votes), and `choose` decides
what a colour word means among the places of a category by distance first and by affinity next.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import lru_cache

from matplotlib.colors import CSS4_COLORS, XKCD_COLORS, to_rgb

Lab = tuple[float, float, float]

# Basic colour terms (Berlin & Kay's eleven, and "gray" spelled both ways): the hue family of a compound name
# ("navy blue", "light pink") is its last basic word.
BASIC_COLOURS = frozenset({"red", "green", "blue", "yellow", "orange", "purple", "pink", "brown", "black", "white",
                           "gray", "grey"})
# Table names that are first of all ordinary nouns or adjectives ("sky", "wine", "coffee", "dark"): read as
# a colour only in a colour frame ("sand-coloured", "painted wine", "of a sky hue"), never alone.
FRAMED_ONLY = frozenset({
    "dark", "pale", "royal", "sea", "sky", "forest", "earth", "ice", "dust", "dusk", "desert", "stone", "sand",
    "clay", "steel", "cement", "leather", "velvet", "grass", "leaf", "pine", "tea", "coffee", "mud", "dirt", "wine",
    "blood", "apple", "banana", "ocean", "marine", "midnight", "twilight", "straw", "butter", "lemon", "shit",
    "poo", "poop", "puke", "vomit", "diarrhea", "snot", "booger", "bile", "bland", "drab", "barney", "camo", "pear",
    "pea", "melon", "mango", "squash", "mushroom", "celery", "cherry", "berry", "grape", "plum", "kiwi", "wheat",
    "bruise", "fern", "moss", "swamp", "spruce", "putty", "camel", "heather", "iris", "buff", "brick",     "tomato", "pumpkin", "avocado", "chocolate", "cocoa", "mocha",     "orchid", "rosa", "sandy", "pinky", "canary", "denim",     "honey", "custard", "hazel", "algae", "seaweed", "lichen", "asparagus", "carnation", "dandelion",
    "sunflower", "watermelon", "strawberry", "raspberry", "blueberry", "cranberry", "mulberry", "grapefruit",
    "tangerine", "pistachio", "cinnamon", "caramel", "butterscotch", "eggplant", "aubergine", "parchment",
    "manilla", "eggshell", "fawn", "gunmetal", "lipstick", "petrol", "shamrock", "wintergreen", "spearmint",
    "evergreen", "light", "deep", "bright", "dull", "warm", "cool", "soft", "true", "hot", "electric", "neon",
})
# Words that say how deep or bright a colour is ("a deep scarlet", "dark navy blue", "a soft sage"): when the
# table has no name for the pair, the colour is read as the colour word alone.
SHADE_WORDS = frozenset({"deep", "dark", "light", "pale", "bright", "soft", "rich", "vivid", "muted", "dusty", "warm",
                         "cool", "pastel", "hot", "neon", "brilliant", "strong", "faded", "dull", "lovely",
                         "gorgeous", "vibrant", "bold", "subtle", "gentle", "calm", "calming", "cheerful"})
# Words that turn a word into a colour frame when glued after it ("green-toned", "mustard-coloured").
COLOUR_SUFFIXES = frozenset({"toned", "hued", "colored", "coloured", "tinted", "painted", "themed", "shaded",
                             "tone", "hue", "color", "colour", "walled", "tinged"})
# Words that hedge a colour without changing it ("kinda rosy", "sort of lime-ish", "a bit pink").
HEDGES = frozenset({"kinda", "kind", "sort", "sorta", "of", "somewhat", "a", "bit", "little", "slightly", "rather",
                    "quite", "very", "really", "mostly", "fairly", "pretty", "ish", "more", "like", "sorta"})
# Nouns that follow a colour in a frame ("with a green theme", "of a rosy hue", "in a pink shade").
COLOUR_NOUNS = frozenset({"color", "colour", "hue", "shade", "tone", "tint", "theme", "paint", "walls", "wall",
                          "scheme", "finish", "decor", "palette", "accent", "accents", "paintwork", "coat"})


@lru_cache(maxsize=8192)  # asked for every two- and three-word span of every text
def _compact(name: str) -> str:
    return "".join(ch for ch in name.lower() if ch.isalpha())


def _table() -> dict[str, str]:
    names: dict[str, str] = {}
    for name, hex_value in CSS4_COLORS.items():
        names[_compact(name)] = hex_value
    for name, hex_value in XKCD_COLORS.items():
        names[_compact(name.removeprefix("xkcd:"))] = hex_value
    names["gray"] = names["grey"]
    return names


_NAMES = _table()


def joined_name(words: tuple[str, ...]) -> str | None:
    """The table name of a two- or three-word colour ("light pink", "true blue"), whose last word is a colour."""
    if len(words) not in (2, 3) or _compact(words[-1]) not in _NAMES:   # most spans end in no colour: cheap test first
        return None
    compact = "".join(_compact(word) for word in words)
    return compact if compact in _NAMES else None


def _srgb_to_lab(rgb: tuple[float, float, float]) -> Lab:
    """sRGB in [0, 1] to CIE L*a*b* under the D65 white point."""
    linear = [c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in rgb]
    r, g, b = linear
    x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047
    y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b
    z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883

    def f(t: float) -> float:
        return math.cbrt(t) if t > (6 / 29) ** 3 else t / (3 * (6 / 29) ** 2) + 4 / 29

    fx, fy, fz = f(x), f(y), f(z)
    return 116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)


def _derived(word: str) -> str | None:
    """The table name a derived form stands for: "reddish" -> red, "rosy" -> rose, "greyish" -> grey."""
    for suffix, replacement in (("dish", "d"), ("ish", ""), ("ish", "e"), ("ey", ""), ("y", ""), ("y", "e"),
                                ("ed", ""), ("ened", "")):
        if word.endswith(suffix) and len(word) - len(suffix) >= 3:
            stem = word[: -len(suffix)] + replacement
            if stem in _NAMES:
                return stem
    return None


FRAMED = "-colored"  # the canonical form of a colour word said in a colour frame: "sand-coloured" -> "sand-colored"


def framed(name: str) -> str:
    """The canonical token of a colour said in a colour frame, so that "sand" counts as a colour there."""
    return name if name.endswith(FRAMED) else name + FRAMED


@lru_cache(maxsize=4096)
def colour_name(word: str, framed: bool = False) -> str | None:
    """The table name that `word` (a canonical token, multi-word names compacted) means as a colour, or None.

    Words that are first of all something else ("sky", "coffee") count only when `framed` (or marked so).
    """
    if word.endswith(FRAMED):
        word, framed = word.removesuffix(FRAMED), True
    compact = _compact(word)
    if not compact:
        return None
    name = compact if compact in _NAMES else _derived(compact)
    if name is None or (not framed and (compact in FRAMED_ONLY or name in FRAMED_ONLY)):
        return None
    return name


@lru_cache(maxsize=4096)
def lab_of(name: str) -> Lab | None:
    """L*a*b* of a table name or of a "#rrggbb" value."""
    value = name if name.startswith("#") else _NAMES.get(_compact(name))
    if value is None:
        return None
    try:
        return _srgb_to_lab(to_rgb(value))
    except ValueError:
        return None


def family(name: str) -> str | None:
    """The basic colour a name belongs to by its words: "navyblue" -> blue, "lightpink" -> pink."""
    for basic in sorted(BASIC_COLOURS, key=len, reverse=True):
        if name.endswith(basic):
            return "gray" if basic == "grey" else basic
    return None


FAMILY_DISTANCE = 20.0  # a colour this close to one basic colour's table value ...
FAMILY_LEAD = 15.0  # ... and this much closer to it than to any other basic colour belongs to its family


@lru_cache(maxsize=4096)
def nearest_family(name: str) -> str | None:
    """The basic colour a name clearly belongs to by where it lies ("tangerine" -> orange, "lemon" -> yellow,
    "emerald" -> green), or None when it lies between two ("crimson": red or brown; "lavender": pink or
    purple; "teal": green or grey): the family by name first, else the nearest basic colour by CIEDE2000
    when within FAMILY_DISTANCE and FAMILY_LEAD nearer than the next."""
    named = family(name)
    if named is not None:
        return named
    said = lab_of(name)
    if said is None:
        return None
    ranked = sorted((ciede2000(said, lab), basic) for basic, lab in _basic_labs())
    (best, basic), (second, _) = ranked[0], ranked[1]
    return basic if best <= FAMILY_DISTANCE and second - best >= FAMILY_LEAD else None


@lru_cache(maxsize=1)
def _basic_labs() -> tuple[tuple[str, Lab], ...]:
    found = ((basic, lab_of(basic)) for basic in sorted(BASIC_COLOURS - {"grey"}))
    return tuple((basic, lab) for basic, lab in found if lab is not None)


def ciede2000(first: Lab, second: Lab) -> float:
    """The CIEDE2000 colour difference (kL = kC = kH = 1)."""
    l1, a1, b1 = first
    l2, a2, b2 = second
    c_mean = (math.hypot(a1, b1) + math.hypot(a2, b2)) / 2
    g = 0.5 * (1 - math.sqrt(c_mean**7 / (c_mean**7 + 25**7)))
    a1, a2 = (1 + g) * a1, (1 + g) * a2
    c1, c2 = math.hypot(a1, b1), math.hypot(a2, b2)
    h1 = math.degrees(math.atan2(b1, a1)) % 360
    h2 = math.degrees(math.atan2(b2, a2)) % 360
    dh = 0.0 if c1 * c2 == 0 else (h2 - h1 + 180) % 360 - 180
    d_hue = 2 * math.sqrt(c1 * c2) * math.sin(math.radians(dh / 2))
    l_mean, c_mean = (l1 + l2) / 2, (c1 + c2) / 2
    if c1 * c2 == 0:
        h_mean = h1 + h2
    elif abs(h1 - h2) <= 180:
        h_mean = (h1 + h2) / 2
    else:
        h_mean = (h1 + h2 + 360) / 2 if h1 + h2 < 360 else (h1 + h2 - 360) / 2
    t = (1 - 0.17 * math.cos(math.radians(h_mean - 30)) + 0.24 * math.cos(math.radians(2 * h_mean))
         + 0.32 * math.cos(math.radians(3 * h_mean + 6)) - 0.20 * math.cos(math.radians(4 * h_mean - 63)))
    rotation = 30 * math.exp(-(((h_mean - 275) / 25) ** 2))
    r_c = 2 * math.sqrt(c_mean**7 / (c_mean**7 + 25**7))
    s_l = 1 + 0.015 * (l_mean - 50) ** 2 / math.sqrt(20 + (l_mean - 50) ** 2)
    s_c = 1 + 0.045 * c_mean
    s_h = 1 + 0.015 * c_mean * t
    r_t = -math.sin(math.radians(2 * rotation)) * r_c
    dl, dc, dhh = (l2 - l1) / s_l, (c2 - c1) / s_c, d_hue / s_h
    return math.sqrt(dl**2 + dc**2 + dhh**2 + r_t * dc * dhh)


def distance(said: str, recorded: str) -> float | None:
    """CIEDE2000 between two table names (or hex values); None when either is not a known colour."""
    first, second = lab_of(said), lab_of(recorded)
    if first is None or second is None:
        return None
    return ciede2000(first, second)



NEIGHBOURS = 12  # survey names that vote on the basic colour of a colour without a basic word in its name ...
VOTE_RADIUS = 10.0  # ... those of them this close (CIEDE2000); the nearest alone when none is


@lru_cache(maxsize=1)
def _voters() -> tuple[tuple[Lab, str], ...]:
    """(L*a*b*, basic colour) of every XKCD survey name that ends in a basic colour word ("lime green")."""
    found = []
    for name in XKCD_COLORS:
        compact = _compact(name.removeprefix("xkcd:"))
        basic, lab = family(compact), lab_of(XKCD_COLORS[name])
        if basic is not None and lab is not None:
            found.append((lab, basic))
    return tuple(found)


@lru_cache(maxsize=4096)
def membership(name: str) -> tuple[tuple[str, float], ...]:
    """How much a colour is each basic colour, shares summing to 1, largest first: a name with a basic word
    is that colour ("navyblue" -> blue 1.0); another is voted on by the NEIGHBOURS nearest survey names with
    a basic word within VOTE_RADIUS, each weighted 1 / (1 + distance) ("lime" -> green 0.88, yellow 0.12), so
    a pale colour is voted on by its pale neighbours only ("cream": yellow and white, not pale green)."""
    named = family(name)
    if named is not None:
        return ((named, 1.0),)
    said = lab_of(name)
    if said is None:
        return ()
    ranked = sorted((ciede2000(said, lab), basic) for lab, basic in _voters())[:NEIGHBOURS]
    nearest = [vote for vote in ranked if vote[0] <= VOTE_RADIUS] or ranked[:1]
    votes: dict[str, float] = {}
    for gap, basic in nearest:
        votes[basic] = votes.get(basic, 0.0) + 1 / (1 + gap)
    total = sum(votes.values())
    return tuple(sorted(((basic, vote / total) for basic, vote in votes.items()), key=lambda kv: -kv[1]))


@lru_cache(maxsize=8192)
def affinity(said: str, recorded: str) -> float:
    """How much two colours are the same basic colour, 0 to 1: the overlap of their memberships ("green" and
    "lime" 0.88, "blue" and "teal" 0.32, "blue" and "scarlet" 0)."""
    other = dict(membership(recorded))
    return sum(min(share, other.get(basic, 0.0)) for basic, share in membership(said))


# What a colour word means among the coloured places of a category (`choose`); calibrated on
# data/referring/hues.jsonl (benchmarks/referring.py, docs/grounding.md "Colours").
SAME_DISTANCE = 6.0  # CIEDE2000: a colour this close to one place's colour is that colour by another name, even alone
GROUND_DISTANCE = 20.0  # CIEDE2000: a colour this close to the nearest place's colour means it ...
TIE_MARGIN = 8.0  # ... unless another place's colour is within this much more (a near tie: ask)
LEAD_DISTANCE = 26.0  # a little farther still means the nearest when it shares some of its basic colour ...
CLEAR_LEAD = 15.0  # ... and every other place's colour is this much farther ("aqua": teal, not blue)
GROUND_AFFINITY = 0.30  # else a place whose colour shares this much of the basic colour said ...
AFFINITY_LEAD = 0.30  # ... and this much more than any other place's colour means it ("lime" is the green one)
SET_AFFINITY = 0.75  # a plural or quantified phrase means every place whose colour is clearly the colour said
CONFIRM_AFFINITY = 0.90  # when the colour alone names the place ("the lime room"), only this much grounds
ASK_AFFINITY = 0.10  # a place sharing this much, or ...
ASK_DISTANCE = 35.0  # ... this close, is a near miss to ask about; a place neither shares nor is near contradicts


@dataclass(frozen=True)
class Choice:
    """The places a colour word means (`soft`: only near them, so the robot asks; none: a contradiction)."""

    regions: frozenset[str]
    soft: bool = False


def choose(name: str, word: str, shades: Mapping[str, tuple[str, ...]], words: Mapping[str, frozenset[str]],
           confirm: bool = False, several: bool = False) -> Choice:
    """What the colour `name` (said as `word`) means among places with colours (`shades`: table names,
    `words`: the words of their colour values). In order:

    1. the places that record it ("navy" for "navy blue", "teal" for teal; a basic word counts here only as
       the whole colour: "green" is exact for green, not for forest green);
    1b. the one place within SAME_DISTANCE of it, even alone ("lavender" for lilac: one colour, two names),
       and for a basic colour the one place whose colour names it when no other is clearly of it ("green"
       for mint green beside teal);
    2. the nearest by CIEDE2000 when within GROUND_DISTANCE and no other is within TIE_MARGIN of it, or
       within LEAD_DISTANCE, sharing ASK_AFFINITY of its basic colour, with every other CLEAR_LEAD farther;
    3. the place whose colour shares most of the basic colour said (`affinity`), at least GROUND_AFFINITY
       and AFFINITY_LEAD more than any other ("lime" for the green kitchen beside a yellow one; "blue" for the
       teal bathroom beside a scarlet one);
    4. else the places that share at least ASK_AFFINITY or lie within ASK_DISTANCE are near misses (soft:
       the robot asks, naming them); none: what was said contradicts every place.

    A basic colour said ("purple") never grounds by distance to a place recorded in another basic colour
    ("blue"), nor to one of several places of its own ("green" for sage green beside forest green: ask).
    With `confirm` (the colour is all that names the place: "the crimson chamber"), steps 2 and 3 need a
    colour that lies clearly in one basic colour (`nearest_family`: "light blue", "purple", "emerald",
    "lemon") and a place sharing CONFIRM_AFFINITY of it; any other colour is confirmed, as in the paper's
    Table II ("Do you mean the red room?").
    With `several` (a plural or quantified phrase: "any blue room", "the green rooms"), the colour is a set:
    the places that record it or share SET_AFFINITY of it, before the steps above; when some of them record it
    (or, for a basic colour, a shade of it by name: "sky blue" for "blue"), only those and the places within
    LEAD_DISTANCE of it ("all the purple ones" are the purple rooms, not the lilac one beside them, 40 away;
    "the blue ones" are the sky-blue and the navy room, 25 away)."""
    exact = frozenset(r for r, said in shades.items() if name in said or (
        word not in BASIC_COLOURS and (word in words[r] or name in words[r])))
    shared = {r: max((affinity(name, shade) for shade in said), default=0.0) for r, said in shades.items()}
    gaps = {r: min((d for shade in said if (d := distance(name, shade)) is not None), default=math.inf)
            for r, said in shades.items()}
    if several and (members := exact | {r for r in shades if shared[r] >= SET_AFFINITY}):
        return Choice(_as_well_as_the_best(name, members, exact, shades, gaps))
    if exact:
        return Choice(exact)
    by_gap = sorted(gaps, key=lambda r: (gaps[r], r))
    nearest = by_gap[0]
    named = not confirm or nearest_family(name) is not None  # alone, only a colour clearly of one basic colour
    if (gaps[nearest] <= SAME_DISTANCE and not _other_basic(name, shades[nearest])
            and all(gaps[r] > gaps[nearest] + TIE_MARGIN for r in by_gap[1:])
            # "yellow" beside lemon yellow and mustard: a basic word said of two places of that very colour asks
            and not (name in BASIC_COLOURS and any(shared[r] >= CONFIRM_AFFINITY for r in by_gap[1:]))):
        return Choice(frozenset({nearest}))  # "lavender" for the lilac room: one colour by two names
    if (name in BASIC_COLOURS and len(by_name := _named_shades(name, shades)) == 1
            and all(shared[r] < SET_AFFINITY for r in shades if r not in by_name)):
        return Choice(by_name)  # "green" for mint green beside teal (green 0.72): the shade named green
    sure = named and (not confirm or shared[nearest] >= CONFIRM_AFFINITY) and not (name in BASIC_COLOURS and any(
        shared[r] > shared[nearest] - AFFINITY_LEAD for r in by_gap[1:]))  # "green": every green place alike
    if (sure and gaps[nearest] <= GROUND_DISTANCE and not _other_basic(name, shades[nearest])
            and all(gaps[r] > gaps[nearest] + TIE_MARGIN for r in by_gap[1:])):
        return Choice(frozenset({nearest}))
    if (sure and len(by_gap) > 1 and gaps[nearest] <= LEAD_DISTANCE and shared[nearest] >= ASK_AFFINITY
            and not _other_basic(name, shades[nearest]) and gaps[by_gap[1]] >= gaps[nearest] + CLEAR_LEAD):
        return Choice(frozenset({nearest}))
    by_share = sorted(shared, key=lambda r: (-shared[r], gaps[r], r))
    best = by_share[0]
    runner_up = shared[by_share[1]] if len(by_share) > 1 else 0.0
    if named and shared[best] >= (CONFIRM_AFFINITY if confirm else GROUND_AFFINITY) and shared[best] - runner_up >= AFFINITY_LEAD:
        return Choice(frozenset({best}))
    strong = frozenset(r for r in shades if shared[r] >= GROUND_AFFINITY and shared[best] - shared[r] < AFFINITY_LEAD)
    if named and strong and all(shared[r] >= CONFIRM_AFFINITY for r in strong):
        return Choice(strong)  # several places of that very colour ("the blue room": navy and sky blue): which?
    near = strong or frozenset(r for r in shades if shared[r] >= ASK_AFFINITY or gaps[r] <= ASK_DISTANCE)
    return Choice(near, soft=True)


def _named_shades(name: str, shades: Mapping[str, tuple[str, ...]]) -> frozenset[str]:
    """The places whose colour names the basic colour said ("sky blue", "navy blue" for "blue")."""
    basic = family(name)
    return frozenset(r for r, said in shades.items() if any(family(shade) == basic for shade in said))


def _as_well_as_the_best(name: str, members: Iterable[str], exact: frozenset[str],
                         shades: Mapping[str, tuple[str, ...]], gaps: Mapping[str, float]) -> frozenset[str]:
    """The members of a colour set that match about as well as the best: a colour voted into the colour said
    ("lilac" is mostly purple by the survey, 40 away from purple) does not join places that record it."""
    named = exact | (_named_shades(name, shades) & frozenset(members) if name in BASIC_COLOURS else frozenset())
    if not named:
        return frozenset(members)
    return frozenset(r for r in members if r in named or gaps[r] <= LEAD_DISTANCE)


def nearness(name: str, recorded: tuple[str, ...]) -> tuple[float, float]:
    """A sort key of how near a place's colours are to a colour said: most shared basic colour, then
    smallest CIEDE2000 (a place with no known colour last)."""
    if not recorded:
        return 0.0, 1000.0
    return (-max(affinity(name, shade) for shade in recorded),
            min((d for shade in recorded if (d := distance(name, shade)) is not None), default=1000.0))


def _other_basic(name: str, recorded: tuple[str, ...]) -> bool:
    """ "purple" said, "blue" recorded: two basic colour terms are two categories, never one another's shade."""
    return name in BASIC_COLOURS and any(family(shade) not in (None, family(name)) for shade in recorded)


def contradicts(said: str, recorded: str) -> bool:
    """Whether a colour said contradicts a place's recorded colour: they share less than ASK_AFFINITY of a
    basic colour and lie farther apart than ASK_DISTANCE (both table names or hex values)."""
    gap = distance(said, recorded)
    return affinity(said, recorded) < ASK_AFFINITY and (gap is None or gap > ASK_DISTANCE)
