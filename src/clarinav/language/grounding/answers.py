"""Understand a user's answer to a clarifying question, and name candidate regions in a question.

An answer is read in this order, the first rule that picks something wins:
1. places it names ("meeting room A", "I left it in the lab", "the blue one"), narrowed to the candidates
   when they overlap them, else kept as an explicit choice outside the candidates;
   "the one near the kitchen" picks the candidates nearest to the kitchen;
2. describing words that tell the candidates apart ("the big one", "B", "the kids' one");
3. ordinals ("the second one", "the last");
4. "both"/"either"/"any" (all candidates), "yes" for a single candidate, else nothing ("neither", "no").
"""

from __future__ import annotations

from collections.abc import Sequence

from clarinav.language.grounding.ground import ground
from clarinav.language.grounding.index import WorldIndex, index_of
from clarinav.language.grounding.matching import holders, nearest
from clarinav.language.grounding.tokens import Token, tokenize
from clarinav.language.grounding.vocabulary import ORDINALS, STOP_WORDS
from clarinav.world import World

_ALL = frozenset({"both", "all", "either", "any", "whichever", "each", "every", "anywhere"})
_YES = frozenset({"yes", "yeah", "yep", "yup", "correct", "right", "sure", "exactly", "indeed", "ok", "okay"})
_NEAR = frozenset({"near", "next", "beside", "by", "adjacent", "close", "closest", "nearest", "nearby",
                   "neighbouring", "neighboring", "opposite", "beyond", "after"})
_LAST = frozenset({"last", "latter", "final"})


def _spatial(world: World, answer: str, candidates: Sequence[str], tokens: list[Token]) -> tuple[str, ...] | None:
    """The candidates closest to a place the answer names after "near"/"next to"; None when it names none."""
    for mention in ground(answer, world).mentions:
        before = [t for t in tokens if t.end <= mention.start][-3:]
        if mention.status == "resolved" and any(t.lower in _NEAR for t in before):
            near = set(nearest(index_of(world), candidates, mention.candidates))
            return tuple(c for c in candidates if c in near)
    return None


def _named(world: World, answer: str, candidates: Sequence[str]) -> tuple[str, ...]:
    chosen: list[str] = []
    for mention in ground(answer, world).mentions:
        if mention.status == "unknown" or mention.negated:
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
        position = ORDINALS.get(token.lower)
        if position is not None and position <= len(candidates):
            return (candidates[position - 1],)
    return None


def match_answer(answer: str, candidates: Sequence[str], world: World) -> tuple[str, ...]:
    """Which candidates the answer picks (possibly regions outside them that it names explicitly)."""
    candidates = tuple(dict.fromkeys(c for c in candidates if world.has(c)))
    index = index_of(world)
    tokens = index.canonical(tokenize(answer))
    words = {t.lower for t in tokens}
    spatial = _spatial(world, answer, candidates, tokens)
    if spatial is not None:
        return spatial
    for rule in (lambda: _named(world, answer, candidates) or None,
                 lambda: _described(index, tokens, candidates),
                 lambda: _ordinal(tokens, candidates)):
        picked = rule()
        if picked is not None:
            return picked
    if words & _ALL:
        return candidates
    if len(candidates) == 1 and words & _YES:
        return candidates
    return ()


def _with_article(name: str) -> str:
    words = name.split()
    proper = name[:1].isupper() or "'" in name or "’" in name
    designated = len(words) > 1 and (words[-1].isdigit() or (len(words[-1]) == 1 and words[-1].isupper()))
    return name if proper or designated else f"the {name}"


def describe(region_ids: Sequence[str], world: World) -> str:
    """The regions' names for a question: "meeting room A or meeting room B", "the red room, ... or ..."."""
    names = [_with_article(world.region(r).name) for r in dict.fromkeys(region_ids)]
    if len(names) <= 1:
        return "".join(names)
    return f"{', '.join(names[:-1])} or {names[-1]}"
