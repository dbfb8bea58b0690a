"""Turn the user's formula into one over this world's region ids, or say precisely what is wrong with it.

Suggestions for a misspelt atom use rapidfuzz, the fuzzy matcher grounding uses for names in text.
"""

from __future__ import annotations

import re

from rapidfuzz import fuzz, process

from clarinav.errors import InputError
from clarinav.ltl import Formula, parse
from clarinav.planning.labels import region_atoms
from clarinav.world import World

SIMILARITY = 0.6
"""How alike (rapidfuzz's normalised ratio, 0 to 1) a region's id or name must be to an unknown atom to be
suggested."""


def resolve_formula(world: World, formula: Formula | str) -> Formula:
    """Parse `formula` if it is text and check that every atom is one a region of `world` makes true."""
    parsed = parse(formula) if isinstance(formula, str) else formula
    unknown = sorted(parsed.atoms() - set(region_atoms(world)))
    if unknown:
        atom = unknown[0]
        suggestions = close_regions(world, atom)
        hint = f"; did you mean {', '.join(repr(s) for s in suggestions)}?" if suggestions else (
            f"; region ids of world '{world.name}' include {', '.join(world.atoms[:8])}"
            + (" ..." if len(world.atoms) > 8 else ""))
        raise InputError(f"unknown atom '{atom}' in the formula: it is not a region of world '{world.name}'"
                         + hint)
    return parsed


def close_regions(world: World, atom: str, limit: int = 3) -> list[str]:
    """Region ids that look like `atom`, by id spelling and by the region's name and aliases."""
    wanted = _normalise(atom)
    by_label = [p.id for p in world.places if wanted in {_normalise(label) for label in p.labels}]
    keys = {p.id: p.id for p in world.places}
    keys.update({_normalise(label): p.id for p in world.places for label in p.labels})
    close = process.extract(wanted, list(keys), scorer=fuzz.ratio, limit=limit * 2, score_cutoff=SIMILARITY * 100)
    spelled = [keys[label] for label, _, _ in close]
    return list(dict.fromkeys(by_label + spelled))[:limit]


def _normalise(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_")
