"""A data set's labelling conventions: which formula its annotators gave sentences the grammar reads alike.

Public sets disagree on the same wording: "go to y without passing through x" is `F y & G !x` in CleanUp
and `!x U y` in the project's own data. Counting, per map (one map per data set) and per grammar
construction or reading, the labels training sentences received shows such a convention as a label that
outnumbers the grammar's own reading. On a map the training never saw, the counts of every training map
are pooled, but only from maps whose labels use every operator of the grammar's reading: CleanUp's
formulas have no U, so its preference for `F y & G !x` over `!x U y` says what it could write, not how
its annotators read the sentence, and must not carry over to a set that has U.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache

from clarinav.language.translate.roles import canonical
from clarinav.ltl import Formula, to_spot

Counts = dict[Formula, int]


@lru_cache(maxsize=4096)
def operators(formula: Formula) -> frozenset[str]:
    """The operator kinds a formula uses ('Until', 'Always', ...)."""
    return frozenset(type(node).__name__ for node in formula.subformulas() if node.children)


class Conventions:
    """Label counts per (map, key), where a key is a grammar construction or a canonical grammar reading;
    labels are lifted formulas in their canonical form (`roles.canonical`)."""

    def __init__(self) -> None:
        self.counts: dict[tuple[str, str | Formula], Counts] = {}
        self.operators: dict[str, frozenset[str]] = {}

    def learn(self, worlds: Sequence[str], constructions: Sequence[str], readings: Sequence[Formula | None],
              templates: Sequence[Formula]) -> Conventions:
        for world, built, reading, template in zip(worlds, constructions, readings, templates):
            self.operators[world] = self.operators.get(world, frozenset()) | operators(template)
            if reading is None:
                continue
            for key in (canonical(reading), built):
                row = self.counts.setdefault((world, key), {})
                row[canonical(template)] = row.get(canonical(template), 0) + 1
        return self

    def knows(self, world: str) -> bool:
        """True when training had sentences on `world`."""
        return world in self.operators

    def labels(self, world: str, key: str | Formula, reading: Formula) -> Counts:
        """The labels sentences with this key got on `world`, or pooled over the training maps that could
        have written `reading` when `world` is new."""
        if world in self.operators:
            return self.counts.get((world, key), {})
        needed = operators(reading)
        pooled: Counts = {}
        for source, used in self.operators.items():
            if needed <= used:
                for label, count in self.counts.get((source, key), {}).items():
                    pooled[label] = pooled.get(label, 0) + count
        return pooled

    def prefers(self, world: str, reading: Formula, alternative: Formula) -> bool:
        """True when sentences read as `reading` were labelled `alternative` more often than `reading`."""
        row = self.labels(world, canonical(reading), reading)
        return row.get(canonical(alternative), 0) > row.get(canonical(reading), 0)

    def usual(self, world: str, built: str, reading: Formula, share: float = 0.5) -> Formula | None:
        """The label sentences of this construction got most often, when that is not the grammar's
        `reading`, was seen at least twice and is more than `share` of the labels."""
        row = self.labels(world, built, reading)
        if not row:
            return None
        label, count = max(row.items(), key=lambda item: (item[1], to_spot(item[0])))
        own = canonical(reading)
        return label if label != own and count >= 2 and count > share * sum(row.values()) else None
