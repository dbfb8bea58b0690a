"""Understand a user's answer to a clarifying question, and name candidate regions in a question.

An answer is read in this order, the first rule that picks something wins:
1. places it names ("meeting room A", "I left it in the lab", "the blue one"), narrowed to the candidates
   when they overlap them, else kept as an explicit choice outside the candidates;
   "the one near the kitchen" picks the candidates nearest to the kitchen;
2. describing words that tell the candidates apart ("the big one", "B", "the kids' one");
3. ordinals ("the second one", "the last");
then "not ..." / "anything but ..." takes the complement of what was picked;
4. "both", "either", "whichever", "doesn't matter", "you choose" (all candidates), "yes" for a single
   candidate, else nothing ("neither", "no", "I don't know").
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import pairwise

from clarinav.language.grounding.ground import ground
from clarinav.language.grounding.index import COLOUR_KEYS, WorldIndex, index_of
from clarinav.language.grounding.matching import holders
from clarinav.language.grounding.model import Mention
from clarinav.language.grounding.spatial import nearest
from clarinav.language.text import Token, tokenize
from clarinav.language.grounding.vocabulary import ORDINALS, STOP_WORDS
from clarinav.language.text import read_yes_no
from clarinav.world import Place, World

_ALL = frozenset({"both", "all", "either", "any", "whichever", "each", "every", "anywhere", "whatever", "whatsoever"})
_FREE = ("matter", "care", "mind", "indifferent")
_DECIDE = ("choose", "decide", "pick", "like", "want", "prefer")
_NEAR = frozenset(
    {
        "near",
        "next",
        "beside",
        "by",
        "adjacent",
        "close",
        "closest",
        "nearest",
        "nearby",
        "neighbouring",
        "neighboring",
        "opposite",
        "beyond",
        "after",
    }
)
_LAST = frozenset({"last", "latter", "final"})


def _spatial(index: WorldIndex, mentions: Sequence[Mention], candidates: Sequence[str],
             tokens: list[Token]) -> tuple[str, ...] | None:
    """The candidates closest to a place the answer names after "near"/"next to"; None when it names none."""
    for mention in mentions:
        before = [t for t in tokens if t.end <= mention.start][-3:]
        if mention.status == "resolved" and any(t.lower in _NEAR for t in before):
            near = set(nearest(index, candidates, mention.candidates))
            return tuple(c for c in candidates if c in near)
    return None


def _named(mentions: Sequence[Mention], candidates: Sequence[str]) -> tuple[str, ...]:
    chosen: list[str] = []
    for mention in mentions:
        if mention.status == "unknown":
            continue
        inside = [c for c in mention.candidates if c in candidates]
        if len(inside) == len(candidates) > 1 and mention.status != "collective":
            continue
        if inside:
            chosen.extend(inside)
        elif mention.status == "resolved":
            chosen.extend(mention.candidates)
    inside = [c for c in candidates if c in chosen]
    return tuple(dict.fromkeys([*inside, *(c for c in chosen if c not in candidates)]))


def _described(index: WorldIndex, tokens: list[Token], candidates: Sequence[str]) -> tuple[str, ...] | None:
    pool = frozenset(candidates)
    kept, used = pool, False
    for token in tokens:
        word = token.norm
        if (token.lower in STOP_WORDS and not token.is_upper_letter) or token.lower in ("one", "ones"):
            continue
        fits = holders(index, word, pool)
        if fits is None or fits == pool:
            continue
        kept, used = kept & fits, True
    return tuple(c for c in candidates if c in kept) if used else None


def _ordinal(tokens: list[Token], candidates: Sequence[str]) -> tuple[str, ...] | None:
    for token in tokens:
        if token.lower in _LAST:
            return (candidates[-1],)
        if token.lower == "former":
            return (candidates[0],)
        position = ORDINALS.get(token.norm)
        if position is not None and position <= len(candidates):
            return (candidates[position - 1],)
    return None


def _rejects(tokens: list[Token]) -> bool:
    """ "not the big one", "no, not B", "anything but the lab": the answer names what it does not want."""
    lowered = [t.lower for t in tokens]
    if any(t.norm == "not" for t in tokens[:3]):
        return True
    return any(pair in pairwise(lowered) for pair in (("anything", "but"), ("other", "than"))) or "except" in lowered


def _leaves_it_open(tokens: list[Token]) -> bool:
    """ "either", "whichever", "doesn't matter", "you choose": any of the candidates will do."""
    lowered = [t.lower for t in tokens]
    return (
        bool(set(lowered) & _ALL)
        or any(word in lowered for word in _FREE)
        or ("you" in lowered and any(w in lowered for w in _DECIDE))
    )


def _pick(
    index: WorldIndex, mentions: Sequence[Mention], candidates: tuple[str, ...], tokens: list[Token]
) -> tuple[str, ...] | None:
    spatial = _spatial(index, mentions, candidates, tokens)
    if spatial is not None:
        return spatial
    return _named(mentions, candidates) or _described(index, tokens, candidates) or _ordinal(tokens, candidates)


def match_answer(answer: str, candidates: Sequence[str], world: World) -> tuple[str, ...]:
    """Which candidates the answer picks (possibly regions outside them that it names explicitly); the answer
    is grounded once."""
    options = tuple(dict.fromkeys(c for c in candidates if world.has(c)))
    index = index_of(world)
    tokens = index.canonical(tokenize(answer))
    picked = _pick(index, ground(answer, world).mentions, options, tokens)
    if picked:
        return tuple(c for c in options if c not in picked) if _rejects(tokens) else picked
    if _leaves_it_open(tokens):
        return options
    if len(options) == 1 and read_yes_no(answer):
        return options
    return ()


def _with_article(name: str) -> str:
    """ "the kitchen", "the Egyptian gallery", "the ICU", but "Ana's office", "meeting room A", "Café Olé"."""
    words = name.split()
    possessive = "'" in name or "’" in name
    designated = len(words) > 1 and (words[-1].isdigit() or (len(words[-1]) == 1 and words[-1].isupper()))
    proper = all(w[:1].isupper() and not w.isupper() for w in words)
    return name if possessive or designated or proper or words[0].lower() == "the" else f"the {name}"


def _colour_of(world: World, region_id: str) -> str | None:
    """The colour that tells a region apart from others of its kind ("the green master bedroom" beside a pink
    bedroom), or None when its name already says it, it is the only one of its kind, or not every region of
    its kind records a colour."""
    region = world.place(region_id)
    colour = next((str(region.attributes[k]) for k in COLOUR_KEYS if isinstance(region.attributes.get(k), str)), None)
    if colour is None or colour.startswith("#") or any(w in region.name.lower().split() for w in colour.lower().split()):
        return None
    kind = _kind(region)
    same = [other for other in world.places if other.id != region_id and _kind(other) == kind]
    if not same or not all(any(isinstance(o.attributes.get(k), str) for k in COLOUR_KEYS) for o in same):
        return None
    return colour


def _kind(region: Place) -> str:
    return str(region.attributes.get("type", region.name.split()[-1])).lower()


def _name_with_colour(world: World, region_id: str) -> str:
    """How a question or a read-back names one region: its name, with the colour that tells it apart."""
    name = world.place(region_id).name
    plain = _with_article(name)
    colour = _colour_of(world, region_id)
    if colour is None or not (plain.startswith("the ") or ("'" in name and name[:1].islower())):
        return plain
    return f"the {colour} {name}"


def describe(region_ids: Sequence[str], world: World) -> str:
    """The regions' names for a question or a read-back: "meeting room A or meeting room B", "the red room, ...
    or ...", "the yellow restroom" (a colour that tells a region apart from others of its kind is named)."""
    names = [_name_with_colour(world, r) for r in dict.fromkeys(region_ids)]
    if len(names) <= 1:
        return "".join(names)
    return f"{', '.join(names[:-1])} or {names[-1]}"
