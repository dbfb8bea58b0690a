"""Short forms of long proper names whose words are said out of order or with words left out.

Maps from mapping services name places "Main St @ 3rd Ave", "Holiday Inn Express & Suites - Airport Rd.",
"Walgreens #9921 - Lake Ave."; people say "Main and 3rd", "3rd and Main", "the corner of Main and 3rd", "the
airport Holiday Inn", "the Lake Ave Walgreens". A contiguous part of a name is read by `phrases._name_part`;
this module reads a run of name words as a *set*: the run names the one place whose names hold every word of
it, in any order, when the run holds a word of few names (not only street words such as "St" or "Ave", nor
generic nouns). Joiners between the words ("and", "&", "at", "@", "/") are part of the run, and "the corner
of" / "the intersection of" before it says it is a street corner. Several places holding the words leave the
reading to the contiguous rules (which ask when a proper-name word is shared).
"""

from __future__ import annotations

from clarinav.language.grounding.index import WorldIndex, is_generic
from clarinav.language.text import Token
from clarinav.language.grounding.vocabulary import CLOSED_CLASS, STOP_WORDS, STREET_WORDS

_JOINERS = frozenset({"and", "at"})  # "&", "@" and "/" leave no token: "Oak & Elm" is two words in a row
_CORNERS = (("corner", "of"), ("intersection", "of"), ("junction", "of"), ("crossing", "of"))
MIN_WORDS = 2


def corner_start(tokens: list[Token], j: int) -> int:
    """Where the street names start after "corner of" / "intersection of" at j (j when neither is there)."""
    for cue in _CORNERS:
        if tuple(t.lower for t in tokens[j : j + len(cue)]) == cue and j + len(cue) < len(tokens):
            return j + len(cue)
    return j


def _telling(index: WorldIndex, word: str) -> bool:
    """A word that narrows the places down: a word of few names, not a street, grammar, order or common word
    ("third floor" is no short form of "third floor stair core"), nor a generic noun."""
    owners = index.descriptors.get(word, frozenset())
    return 0 < len(owners) <= few_names(index) and word not in STREET_WORDS and not is_generic(word) and word not in CLOSED_CLASS


def name_set_end(index: WorldIndex, tokens: list[Token], j: int) -> tuple[int, frozenset[str]] | None:
    """(end, regions) for the longest run of words from j, read as a set of name words, that the names of one
    region, or of a few (at most a third of the map's), hold entirely: "the rail siding" for "Rail Transfer
    Siding - North" and "... - South" is one of the two, to ask about, never an unknown place; None when no run
    of two words or more does."""
    start = corner_start(tokens, j)
    run: list[Token] = []
    for m in range(start, min(len(tokens), start + index.longest_label + 3)):
        token = tokens[m]
        if (m > start and token.boundary_before) or token.corrected:
            break
        joiner = token.lower in _JOINERS and m > start
        if not joiner and (
            token.norm not in index.descriptors
            or ((token.norm,) in index.acronyms and not token.raw.isupper())  # "or" is no "OR" (operating room)
        ):
            break
        run.append(token)
        if _several(index, token):
            break  # "avoid the rail sidings": the last word, the places so named together
    for length in range(len(run), MIN_WORDS - 1, -1):
        span = run[:length]
        if span[-1].lower in _JOINERS or span[-1].lower in STOP_WORDS:
            continue
        said = tuple(t.norm for t in span)
        words = {t.norm for t in span if t.lower not in _JOINERS or t is span[0]}
        if len(words) < MIN_WORDS or said in index.parts or not any(_telling(index, w) for w in words):
            continue  # a part of a name as it is written is for the contiguous rules (`phrases._name_part`)
        owners = frozenset.intersection(*(index.descriptors[w] for w in words))
        owners = frozenset(r for r in owners if words <= index.name_words[r])
        if _several(index, span[-1]) and len(owners) < 2:
            continue  # "all three classrooms" is a set, not one place's name
        if owners and (len(owners) == 1 or (len(owners) <= few_names(index) and not any(
                t.lower in _JOINERS for t in span))):  # "Main and 3rd" with two such corners is left to ask below
            return start + length, owners
    return None


def _several(index: WorldIndex, token: Token) -> bool:
    """A plural word that no name holds as it is ("sidings", not the "Commons")."""
    return token.plural and token.lower not in index.plural_names


def few_names(index: WorldIndex) -> int:
    """How many places a word may name and still tell places apart: a third of the map's, at least two."""
    return max(2, len(index.entries) // 3)
