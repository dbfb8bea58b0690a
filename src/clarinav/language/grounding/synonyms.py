"""Places named by meaning: "the washroom" for a restroom, "the sleeping quarters" for the bedrooms.

A phrase whose words the map does not know is compared with every region's names and type, and with the
synonym-table names of those ("toilet", "loo", "powder room" for a restroom), by the cosine of their
all-MiniLM-L6-v2 embeddings (the embedder the project ships). Calibrated on
data/referring/synonyms.jsonl (benchmarks/synonyms.py prints the table; docs/grounding.md quotes it):
- at or above GROUND_SIMILARITY, with the next other kind of place at least MARGIN below, the phrase means
  the regions of the best kind (every region whose best label scores within TIE of the best);
- from ASK_SIMILARITY up, the robot asks, offering the best kind alone when it leads the others by MARGIN
  ("Do you mean the arts and crafts room?"), else the likely places first, then the rest of the category;
- below, the phrase stays an unknown place.
MiniLM is a sentence model: on single words it scores unrelated rooms high ("washroom" ~ "laundry room"), so
the grounding band is narrow and most matches are asked about. Without the model installed the phrase stays
unknown, as before.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from clarinav.language.grounding.index import TYPE_KEYS, WorldIndex
from clarinav.language.text import phrase_words
from clarinav.language.grounding.vocabulary import SYNONYM_GROUPS
from clarinav.world import World
from clarinav.world.derived import per_world

GROUND_SIMILARITY = 0.85
ASK_SIMILARITY = 0.60
MARGIN = 0.08
TIE = 0.02


@dataclass(frozen=True)
class Match:
    """Regions a phrase may mean by meaning, best first, with the best similarity and its lead."""

    regions: tuple[str, ...]
    similarity: float
    lead: float
    kind: tuple[str, ...] = ()  # the regions of the best-scoring kind (ties within TIE)

    @property
    def grounds(self) -> bool:
        return self.similarity >= GROUND_SIMILARITY and self.lead >= MARGIN

    @property
    def asks(self) -> bool:
        return bool(self.regions) and self.similarity >= ASK_SIMILARITY

    @property
    def offers(self) -> tuple[str, ...]:
        """What a question in the asking band offers: the best kind alone when it leads every other by MARGIN
        ("the painting room": "Do you mean the arts and crafts room?"), else every likely place, best first."""
        return self.kind if self.kind and self.lead >= MARGIN else self.regions


@lru_cache(maxsize=1)
def _embedder():  # type: ignore[no-untyped-def]
    """The shipped MiniLM embedder (disk-cached), or None when its model package is not installed."""
    from clarinav.language.embedders import get_embedder
    from clarinav.language.embedders.minilm import ModelUnavailableError

    try:
        embedder = get_embedder("minilm")
        embedder.embed(["room"])
    except (ModelUnavailableError, OSError, ImportError):
        return None
    return embedder


def _other_names(text: str) -> tuple[str, ...]:
    """The synonym-table names of a region name or type that ends with one of a group's names ("guest
    restroom" -> "toilet", "washroom", "loo"...): a paraphrase is nearer to one of them than to the name."""
    words = phrase_words(text)
    found: list[str] = []
    for group in SYNONYM_GROUPS:
        if any(words[-len(name) :] == name for name in (phrase_words(member) for member in group) if name):
            found.extend(group)
    return tuple(found)


class _RegionTexts:
    """Each region's names and type, and the synonym-table names of those, as embedded texts, computed once
    per world."""

    def __init__(self, world: World) -> None:
        owners: list[str] = []
        texts: list[str] = []
        for region in world.places:
            values = [str(region.attributes[k]) for k in TYPE_KEYS if isinstance(region.attributes.get(k), str)]
            names = [t.lower() for t in (*region.labels, *values)]
            for text in dict.fromkeys((*names, *(other for name in names for other in _other_names(name)))):
                owners.append(region.id)
                texts.append(text)
        self.owners = tuple(owners)
        self.texts = tuple(texts)
        self._vectors: np.ndarray | None = None

    def vectors(self, embedder) -> np.ndarray:  # type: ignore[no-untyped-def]
        if self._vectors is None:
            self._vectors = embedder.embed(list(self.texts))
        return self._vectors


_texts = per_world(_RegionTexts)


def similar(index: WorldIndex, phrase: str, among: frozenset[str] | None = None) -> Match | None:
    """The regions `phrase` ("sleeping quarters") may mean by meaning, or None without the model."""
    embedder = _embedder()
    if embedder is None or not phrase.strip():
        return None
    texts = _texts(index.world)
    scores = texts.vectors(embedder) @ embedder.embed([phrase])[0]
    best: dict[str, float] = {}
    for owner, score in zip(texts.owners, scores.tolist()):
        if (among is None or owner in among) and score > best.get(owner, -1.0):
            best[owner] = score
    if not best:
        return None
    ranked = sorted(best.items(), key=lambda item: -item[1])
    top = ranked[0][1]
    kind = tuple(r for r, score in ranked if score >= top - TIE)
    rest = [score for r, score in ranked if r not in kind]
    lead = top - (rest[0] if rest else 0.0)
    ordered = tuple(index.sort(kind)) + tuple(r for r, score in ranked if r not in kind and score >= ASK_SIMILARITY)
    return Match(regions=ordered, similarity=top, lead=lead, kind=tuple(index.sort(kind)))
