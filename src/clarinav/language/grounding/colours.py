"""Colour words as colours: a name table, CIELAB coordinates and the CIEDE2000 distance between two colours.

The names come from matplotlib (already a dependency): the XKCD survey's 949 names (what people call a
colour: "mustard", "emerald", "rose", "light pink", "true blue") and the 148 CSS4 names, XKCD first. A phrase is
looked up without spaces ("light pink" = "lightpink"), with derived forms ("reddish", "rosy", "greyish",
"mustard-coloured" reach "red", "rose", "grey", "mustard"). sRGB -> XYZ (D65) -> L*a*b* and CIEDE2000
(Sharma, Wu & Dalal 2005) are written out here: they are a dozen lines of published formulas, and the libraries
that ship them (scikit-image, colour-science) would be heavy dependencies for one function.

Why CIEDE2000 and not the plain Euclidean CIE76 distance: CIE76 over-weights lightness, so "crimson" comes out
nearer to brown than to red and "turquoise" nearest to grey; CIEDE2000 puts both where people do.
"""

from __future__ import annotations

import math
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
# Nouns that follow a colour in a frame ("with a green theme", "of a rosy hue", "in a pink shade").
COLOUR_NOUNS = frozenset({"color", "colour", "hue", "shade", "tone", "tint", "theme", "paint", "walls", "wall",
                          "scheme", "finish", "decor", "palette", "accent", "accents", "paintwork", "coat"})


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

