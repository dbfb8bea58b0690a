"""Lists of designators after one plural noun ("aisles 1, 2 and 3", "meeting rooms A or B").

The noun is repeated before each later designator as a zero-width token at the designator's position, so
each item grounds like "aisle 2" on its own while every mention's span stays in the original text ("2").
"""

from __future__ import annotations

from dataclasses import replace

from clarinav.language.grounding.index import WorldIndex
from clarinav.language.text import Token

_JOINERS = frozenset({"and", "or"})


def _is_designator(tokens: list[Token], k: int) -> bool:
    return k < len(tokens) and (tokens[k].norm.isdigit() or tokens[k].is_upper_letter)


def distribute(index: WorldIndex, tokens: list[Token], text: str) -> list[Token]:
    """`tokens` with the plural head noun of a designator list repeated before each later designator."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        head = tokens[i]
        out.append(head)
        i += 1
        if not (head.plural and index.is_head(head.norm) and _is_designator(tokens, i)
                and not tokens[i].boundary_before):
            continue
        out.append(tokens[i])
        i += 1
        while i < len(tokens):
            if tokens[i].lower in _JOINERS and _is_designator(tokens, i + 1):
                out.append(tokens[i])
                i += 1
            elif not (_is_designator(tokens, i) and text[tokens[i - 1].end:tokens[i].start].strip() == ","):
                break
            designator = tokens[i]
            out.append(replace(head, raw=head.norm, lower=head.norm, start=designator.start, end=designator.start,
                               plural=False, boundary_before=designator.boundary_before))
            out.append(replace(designator, boundary_before=False))
            i += 1
    return out
