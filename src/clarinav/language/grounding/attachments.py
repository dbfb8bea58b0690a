"""What may follow a place noun and belongs to the same mention: relative clauses ("where I forgot my keys",
"that is not red", "I like the most"), "of <owner>", "on floor 2", "on the left", "upstairs", "as yesterday",
"in my favourite colour", and a leading count ("the two meeting rooms").

Each function takes the token index after the head and returns where the mention ends (and what it adds).
"""

from __future__ import annotations

from collections.abc import Sequence

from clarinav.language.grounding.colours import COLOUR_NOUNS, colour_name, framed
from clarinav.language.grounding.index import WorldIndex, keyed_value
from clarinav.language.text import Token
from clarinav.language.grounding.vocabulary import (
    COLOURS,
    DEFINITE,
    FAVOURITE_WORDS,
    HONORIFICS,
    LEVEL_KEYS,
    ORDINALS,
    RELATIVE_WORDS,
    SELF_POSSESSIVE,
    STOP_WORDS,
    SUBJECT_PRONOUNS,
)

MAX_OWNER_WORDS = 3
# "painted green", "done in yellow", "bathed in pink": participles that describe a place by its colour.
_COLOUR_PARTICIPLES = frozenset({"painted", "colored", "coloured", "done", "decorated", "bathed", "washed",
                                 "finished", "tinted", "dyed", "drenched", "swathed", "covered", "dressed",
                                 "decked", "furnished", "styled", "themed", "kept"})
_RELATIVE_COPULAS = frozenset({"that's", "that’s", "thats", "which's", "it's", "it’s"})
_ARTICLES = frozenset({"a", "an", "the", "some"})
_PARTICLES = frozenset({"up", "out", "all", "entirely", "fully", "mostly", "completely", "throughout"})
_SHADES = frozenset({"shade", "tone", "hue", "color", "tint"})
# "whose walls are mustard", "whose paint is pink": what of a room carries its colour.
_SURFACES = frozenset({"wall", "paint", "color", "decor", "paintwork", "interior", "theme"})
_SHADE_WORDS = frozenset({"soft", "warm", "cool", "lovely", "nice", "gentle", "rich", "muted", "subtle",
                          "bold", "vivid", "strong", "calm", "cheerful", "peaceful", "bright", "deep"})
_CLAUSE_JOINERS = frozenset({"or", "and", "nor", "not"})
_SIDES = frozenset({"left", "right", "end", "far", "other", "back", "front", "top", "bottom", "corner"})
_LEVELS = frozenset({"upstairs", "downstairs", "overhead", "below", "above"})
_TIMES = frozenset({"yesterday", "today", "before", "last", "this", "usual", "earlier", "always"})
_COPULAS = frozenset({"is", "are", "was", "were", "look", "looks", "seem", "seems"})
_NEGATED_COPULAS = frozenset({"isn't", "aren't", "wasn't", "weren't", "isn’t", "aren’t", "wasn’t", "weren’t"})
CLAUSE_ENDS = frozenset(
    {
        "then",
        "and",
        "or",
        "but",
        "before",
        "after",
        "while",
        "until",
        "unless",
        "once",
        "afterwards",
        "finally",
        "also",
        "please",
        "pls",
        "plz",
        "thanks",
        "thank",
        "thx",
        "if",
        "so",
        "because",
    }
)
_OWNED = frozenset({"belonging", "owned", "used", "assigned", "reserved", "occupied"})
_CLAUSE_EXITS = frozenset({"to", "into", "through", "towards", "toward", "via", "for"})
_PERSONAL_DETERMINERS = frozenset({"my", "our", "his", "her", "their", "your"})
_TASTE_VERBS = frozenset(
    {
        "like",
        "likes",
        "liked",
        "love",
        "loves",
        "loved",
        "prefer",
        "prefers",
        "preferred",
        "enjoy",
        "enjoys",
        "hate",
        "hates",
        "use",
        "uses",
        "used",
    }
)


def copula_at(tokens: Sequence[Token], k: int) -> tuple[int, bool] | None:
    """(index after "is", "are not", "isn't"..., whether negated) when a copula starts at k, else None."""
    if k >= len(tokens):
        return None
    if tokens[k].lower in _NEGATED_COPULAS:
        return k + 1, True
    if tokens[k].norm in _COPULAS or tokens[k].lower in _COPULAS:
        negated = k + 1 < len(tokens) and tokens[k + 1].norm == "not"
        return k + 1 + negated, negated
    return None


def relative_copula(tokens: Sequence[Token], start: int) -> tuple[int, bool] | None:
    """(index after the copula, negated) for "that is (not)", "which are", "that's (not)" starting at `start`."""
    if tokens[start].lower in _RELATIVE_COPULAS:
        negated = start + 1 < len(tokens) and tokens[start + 1].norm == "not"
        return start + 1 + negated, negated
    if tokens[start].lower in ("that", "which"):
        return copula_at(tokens, start + 1)
    return copula_at(tokens, start) if tokens[start].lower in ("is", "are") else None  # "whichever room is red"


def clause_end(index: WorldIndex, tokens: list[Token], start: int) -> int:
    """End of a relative clause: a copular one ("that is not red") stops after its describing words."""
    copula = relative_copula(tokens, start)
    if copula is not None:
        m = begin = stop = copula[0]
        while m < len(tokens) and (m == begin or not tokens[m].boundary_before or tokens[m].lower == "not"):
            word = tokens[m]
            if word.lower in _CLAUSE_JOINERS and m > begin:
                m += 1
            elif (
                word.norm in index.descriptors or word.norm in COLOURS or colour_name(word.norm) is not None
            ) and word.lower not in STOP_WORDS:
                m = stop = m + 1
            else:
                break
        if stop > begin:
            return stop
    m = start + 1
    while (
        m < len(tokens)
        and not tokens[m].boundary_before
        and tokens[m].lower not in CLAUSE_ENDS
        and not _leaves_clause(tokens, m)
    ):
        m += 1
    return m


def _leaves_clause(tokens: list[Token], m: int) -> bool:
    """ "... where I took them off to the bedroom", "... for me": a preposition that starts the next part."""
    if tokens[m].lower not in _CLAUSE_EXITS or m + 1 >= len(tokens) or tokens[m - 1].lower.startswith("belong"):
        return False
    following = tokens[m + 1].lower
    return following in DEFINITE or following in SELF_POSSESSIVE or following in ("me", "us", "a", "an")


def clause_starts(tokens: list[Token], end: int) -> bool:
    """True when a relative clause ("where ...", "that ...", "I like ...", "with the ...") starts at `end`."""
    if end >= len(tokens) or tokens[end].boundary_before:
        return False
    word = tokens[end].lower
    if word in SUBJECT_PRONOUNS:
        return True
    if word in _PERSONAL_DETERMINERS:
        return any(t.lower in _TASTE_VERBS for t in tokens[end + 1 : end + 4])
    if word == "with" and end + 1 < len(tokens) and tokens[end + 1].lower in DEFINITE | SELF_POSSESSIVE | {"a", "an"}:
        return True
    if word in _OWNED and end + 1 < len(tokens) and tokens[end + 1].lower in ("to", "by"):
        return True  # "the bedroom belonging to Kai", "the office used by June"
    return (word in RELATIVE_WORDS or word in _RELATIVE_COPULAS) and end + 1 < len(tokens) and not tokens[
        end + 1
    ].boundary_before


def possessor_end(index: WorldIndex, tokens: list[Token], end: int) -> tuple[int, tuple[str, ...]]:
    """ "the office of Dr. Ben Ng": the describing words after "of" become modifiers."""
    if end >= len(tokens) or tokens[end].lower != "of":
        return end, ()
    k = end + 1 + (end + 1 < len(tokens) and tokens[end + 1].lower in DEFINITE)
    if k + 1 < len(tokens) and tokens[k].lower in HONORIFICS and tokens[k + 1].norm in index.descriptors:
        k += 1  # "the classroom of Mrs Ito"
    owner: list[str] = []
    while (
        k < len(tokens)
        and len(owner) < MAX_OWNER_WORDS
        and not tokens[k].boundary_before
        and tokens[k].norm in index.descriptors
        and tokens[k].lower not in STOP_WORDS
        and not index.is_head(tokens[k].norm)
    ):
        owner.append(tokens[k].norm)
        k += 1
    return (k, tuple(owner)) if owner else (end, ())


def attribute_end(index: WorldIndex, tokens: list[Token], end: int) -> tuple[int, tuple[str, ...]]:
    """ "on floor 2", "on the second floor", "at level three": an attribute of the map named with its value;
    "upstairs", "on the ground floor", "on the upper level": the highest or lowest storey (`WorldIndex.level`)."""
    if end < len(tokens) and not tokens[end].boundary_before and index.level(tokens[end].lower) is not None:
        if tokens[end].lower in ("upstairs", "downstairs"):
            return end + 1, (str(index.level(tokens[end].lower)),)
    if end >= len(tokens) or tokens[end].lower not in ("on", "at", "in") or not index.attribute_keys:
        return end, ()
    k = end + 1 + (end + 1 < len(tokens) and tokens[end + 1].lower in DEFINITE)
    pair = tokens[k : k + 2]
    if len(pair) < 2 or pair[1].boundary_before:
        return end, ()
    storey = index.level(pair[0].norm)
    if storey is not None and pair[1].norm in LEVEL_KEYS:
        return k + 2, (storey,)
    # "on level 2" where the map says floor: one storey by another word
    storey_key = next((key for key in LEVEL_KEYS if key in index.attribute_keys), None)
    for key, value in ((pair[0], pair[1]), (pair[1], pair[0])):
        number = str(ORDINALS[value.norm]) if value.norm in ORDINALS else value.norm
        if key.norm in index.attribute_keys and number.isdigit():
            return k + 2, (keyed_value(key.norm, number),)
        if storey_key is not None and key.norm in LEVEL_KEYS and number.isdigit():
            return k + 2, (keyed_value(storey_key, number),)
        if key is pair[1] and key.norm in index.attribute_keys and keyed_value(key.norm, value.norm) in index.descriptors:
            return k + 2, (keyed_value(key.norm, value.norm),)  # "in the east wing", "in the north block"
    return end, ()


def _colour_at(tokens: list[Token], k: int) -> str | None:
    """The canonical colour word at k ("green", "lightpink", "sand-colored" after a frame), or None."""
    if k >= len(tokens) or tokens[k].boundary_before or tokens[k].lower in STOP_WORDS:
        return None
    word = tokens[k].norm
    if colour_name(word) is not None:
        return word
    return framed(word) if colour_name(word, framed=True) is not None else None


def _frame_done(tokens: list[Token], k: int) -> bool:
    """True when the colour frame ends at k: nothing more of the phrase follows, or a colour noun ("hue"), or
    where the place is ("in navy blue upstairs")."""
    return (k >= len(tokens) or tokens[k].boundary_before or tokens[k].lower in STOP_WORDS | _CLAUSE_JOINERS
            or tokens[k].lower in _LEVELS | _RELATIVE_COPULAS)


def described_end(tokens: list[Token], end: int) -> tuple[int, tuple[str, ...]]:
    """ "painted green", "in green", "that's green", "which is pale pink", "with a green theme", "bathed in
    yellow", "of a rosy hue", "in shades of blue": (end, the colour word) when a colour follows the noun."""
    k = end
    if k >= len(tokens) or tokens[k].boundary_before:
        return end, ()
    word = tokens[k].lower
    walls = False
    if word in _RELATIVE_COPULAS:
        k += 1
        k += k + 1 < len(tokens) and tokens[k].lower == "been"  # "that's been painted"
    elif word in ("that", "which") and k + 1 < len(tokens) and tokens[k + 1].lower in ("is", "are", "was", "were"):
        k += 2
    elif (word in ("that", "which") and k + 2 < len(tokens) and tokens[k + 1].lower in ("has", "have", "had")
          and tokens[k + 2].lower == "been"):
        k += 3  # "the office that has been painted olive green"
    elif (word == "whose" and k + 2 < len(tokens) and tokens[k + 1].norm in _SURFACES
          and tokens[k + 2].lower in _COPULAS):
        k += 3  # "the classroom whose walls are a deep mustard colour"
        walls = True
    participle = walls or (k < len(tokens) and tokens[k].lower in _COLOUR_PARTICIPLES)
    if participle:
        k += not walls
        while k < len(tokens) and tokens[k].lower in _PARTICLES:  # "done up in cream", "painted all in red"
            k += 1
    frame = tokens[k].lower if k < len(tokens) else ""
    if frame in ("in", "with", "of") or (participle and frame in _ARTICLES):
        k += frame not in _ARTICLES
        k += k < len(tokens) and tokens[k].lower in _ARTICLES
        k += k + 1 < len(tokens) and tokens[k].lower in _SHADE_WORDS and tokens[k + 1].norm in _SHADES
        if k + 1 < len(tokens) and tokens[k].norm in _SHADES and tokens[k + 1].lower == "of":
            k += 2
    colour = _colour_at(tokens, k)
    if colour is None or k == end:
        return end, ()
    k += 1
    if k < len(tokens) and not tokens[k].boundary_before and tokens[k].norm in COLOUR_NOUNS:
        k += 1
    elif frame in ("with", "of"):
        return end, ()  # "with a green door", "of green glass": not the place's colour
    if not _frame_done(tokens, k):
        return end, ()
    return k, (colour,)


def count_words(tokens: list[Token], j: int, end: int) -> int:
    """1 when the phrase starts with a cardinal before a plural head ("the two meeting rooms"), else 0."""
    return int(end - j > 1 and tokens[j].norm.isdigit() and tokens[end - 1].plural)


def side_end(tokens: list[Token], end: int) -> tuple[int, tuple[str, ...]]:
    """ "on the left", "at the end", "upstairs", "as yesterday": a position or history the map does not
    record, so the phrase stays vague."""
    if end < len(tokens) and not tokens[end].boundary_before and tokens[end].lower in _LEVELS:
        return end + 1, ("other",)
    if (
        end + 1 < len(tokens)
        and tokens[end].lower == "as"
        and not tokens[end + 1].boundary_before
        and tokens[end + 1].lower in _TIMES
    ):
        return side_end(tokens, end + 2 + (tokens[end + 1].lower == "this"))[0], ("same",)
    if end < len(tokens) and tokens[end].lower in ("on", "at", "to") and not tokens[end].boundary_before:
        k = end + 1 + (end + 1 < len(tokens) and tokens[end + 1].lower in DEFINITE | SELF_POSSESSIVE)
        if k < len(tokens) and tokens[k].lower in _SIDES and not tokens[k].boundary_before:
            stop = k + 1 + (k + 1 < len(tokens) and tokens[k + 1].lower in ("side", "hand"))
            return stop, (tokens[k].lower,)
    return end, ()


def favourite_attribute_end(tokens: list[Token], end: int) -> tuple[int, str | None]:
    """ "the room in my favourite colour": (end, the attribute word) when the phrase names a favourite value."""
    k = end
    if (
        k + 3 <= len(tokens)
        and tokens[k].lower in ("in", "with", "of")
        and tokens[k + 1].lower in SELF_POSSESSIVE
        and tokens[k + 2].norm in FAVOURITE_WORDS
        and k + 3 < len(tokens)
        and not any(t.boundary_before for t in tokens[k : k + 4])
    ):
        return k + 4, tokens[k + 3].norm
    return end, None
