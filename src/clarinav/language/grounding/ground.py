"""`ground`: find the place mentions of an instruction and what each denotes on a given map."""

from __future__ import annotations

from clarinav.language.grounding.access import enterable_only
from clarinav.language.grounding.corrections import without_retractions
from clarinav.language.grounding.designators import distribute
from clarinav.language.grounding.discourse import (
    drop_back_references,
    drop_list_references,
    link,
    speaker,
    subtract_exceptions,
    with_context,
)
from clarinav.language.grounding.index import index_of
from clarinav.language.grounding.located import merge_located
from clarinav.language.grounding.matching import Reading, settle, shared_plural_name
from clarinav.language.grounding.model import Grounding, Mention
from clarinav.language.grounding.negation import negated_flags
from clarinav.language.grounding.phrases import Phrase, find_phrases, head_span
from clarinav.language.grounding.routes import drop_route_passages
from clarinav.language.text import tokenize
from clarinav.world import World


def ground(text: str, world: World) -> Grounding:
    """Ground every referring expression of `text` against `world` (see docs/grounding.md); words a
    self-correction takes back ("the pink — sorry, the blue room") are not read (corrections.py)."""
    index = index_of(world)
    said = without_retractions(text)
    tokens = distribute(index, index.canonical(tokenize(said)), said)
    who = speaker(index, tokens)
    settled: list[tuple[Phrase, Reading]] = []
    for phrase in find_phrases(index, tokens):
        if settled and phrase.first < settled[-1][0].stop:
            continue
        read = settle(index, with_context(index, phrase, settled, who))
        if read[1].status == "unknown" and read[0] != phrase:  # "the kitchen, then the blue ones": no blue
            alone = settle(index, phrase)  # kitchen, so "ones" are places of any kind
            read = alone if alone[1].status != "unknown" else read
        settled.append(read)
    settled = drop_list_references(index, merge_located(index, tokens, said, settled))
    settled = drop_route_passages(index, tokens, settled)
    settled = drop_back_references(index, tokens, subtract_exceptions(tokens, link(tokens, settled)))
    phrases = [phrase for phrase, _ in settled]
    mentions = []
    for (phrase, reading), negated in zip(settled, negated_flags(tokens, phrases, said)):
        start, end = tokens[phrase.first].start, tokens[phrase.stop - 1].end
        first, stop = head_span(tokens, phrase)
        status = reading.status
        if negated and status == "ambiguous" and shared_plural_name(index, tokens, phrase, reading.candidates):
            status = "collective"  # "steer clear of the lavatories": Lavatories A and B
        mention = Mention(
            text=text[start:end],
            start=start,
            end=end,
            candidates=reading.candidates,
            status=status,
            preference_key=reading.preference_key,
            negated=negated,
            head=text[tokens[first].start : tokens[stop - 1].end] if stop > first else "",
        )
        mentions.append(enterable_only(mention, index))
    return Grounding(text=text, mentions=tuple(mentions))
