"""Routes are not goals: the corridor or the stairs a sentence goes *along* on the way to a place.

"go down the corridor to the kitchen", "walk along the hallway to X", "take the stairs up to X", "scoot down the
corridor and into X", "go up the stairs and along the upper hallway to X": the passage says how the robot gets
there, not where it must go, so it is no mention (no goal, no question about which hallway is meant). A passage
is a via only where the sentence says so: "through the lobby and into X", "via the stairs to X" keep it as a
place the route passes (the translator reads "through" / "via"). A passage said without a place after it ("walk
down the corridor") stays the goal, and a street is no passage ("go down Main St to X" names it).
"""

from __future__ import annotations

from clarinav.language.grounding.index import WorldIndex
from clarinav.language.grounding.matching import Reading
from clarinav.language.grounding.phrases import Phrase
from clarinav.language.text import Token

Settled = tuple[Phrase, Reading]

# Nouns of passages people move along inside a building.
PASSAGE_NOUNS = frozenset({
    "corridor", "hallway", "hall", "passage", "passageway", "aisle", "stairs", "stair", "staircase", "stairway",
    "steps", "stairwell", "ramp", "walkway", "path", "elevator", "lift", "escalator", "gangway", "concourse",
})
# Words that put a passage before the robot as a way, not a place: "down / along / up the corridor", "take the
# stairs". "through" and "via" are not here: they say the route passes the place.
_ALONG = frozenset({"down", "along", "up", "across", "take", "taking", "took", "use", "using", "climb",
                    "climbing", "descend", "descending", "ascend", "ascending"})
# Between the passage and where it leads: "take the stairs up to X", "down the hall all the way to X".
_DIRECTIONS = frozenset({"up", "down", "upstairs", "downstairs", "all", "the", "way", "over", "back", "right"})
_LEADS_TO = frozenset({"to", "into", "toward", "towards", "till", "until"})


def drop_route_passages(index: WorldIndex, tokens: list[Token], settled: list[Settled]) -> list[Settled]:
    """The mentions without passages the sentence only moves along on its way to a place that follows."""
    kept: list[Settled] = []
    leads_on = False  # the settled item after the one looked at is a place (or a passage dropped before it)
    for k in range(len(settled) - 1, -1, -1):
        phrase, reading = settled[k]
        following = settled[k + 1][0] if k + 1 < len(settled) else None
        if (following is not None and _is_passage(index, tokens, phrase, reading)
                and _along(tokens, phrase) and _leads_to(tokens, phrase, following, chained=leads_on)):
            leads_on = True
            continue
        kept.append(settled[k])
        leads_on = False
    return kept[::-1]


def _is_passage(index: WorldIndex, tokens: list[Token], phrase: Phrase, reading: Reading) -> bool:
    """A corridor, hallway or staircase by the word said or by the names of the places it means (a street,
    "down Main St to X", is a place of its own: the route is said to use it)."""
    if tokens[phrase.stop - 1].norm in PASSAGE_NOUNS:
        return True
    return bool(reading.candidates) and all(
        r not in index.rooms and (index.world.region(r).name.lower().split() or [""])[-1] in PASSAGE_NOUNS
        for r in reading.candidates)


def _along(tokens: list[Token], phrase: Phrase) -> bool:
    return phrase.first > 0 and not tokens[phrase.first].boundary_before and tokens[phrase.first - 1].lower in _ALONG


def _leads_to(tokens: list[Token], phrase: Phrase, following: Phrase, chained: bool) -> bool:
    """The words between the passage and the next mention say it leads there: "to", "and into", or "and" with
    another passage that does ("up the stairs and along the hallway to X")."""
    between = [t.lower for t in tokens[phrase.stop:following.first]]
    if any(t.boundary_before for t in tokens[phrase.stop:following.first + 1]):
        return False
    while between and between[0] in _DIRECTIONS:
        between = between[1:]
    if between[:1] == ["and"]:
        between = between[1:]
        if chained and len(between) == 1 and between[0] in _ALONG:
            return True
    return len(between) == 1 and between[0] in _LEADS_TO
