"""Typo tolerance: map a word to the one vocabulary word at most one edit away.

The edit distance is rapidfuzz's optimal string alignment (insertions, deletions, substitutions and adjacent
swaps), run in C++ over the vocabulary words whose length is within one of the word's; a word of length n can
only be one edit from those, so the pool stays small even for a 1600-region map.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable

from rapidfuzz import process
from rapidfuzz.distance import OSA

MIN_TYPO_LENGTH = 5


class TypoCorrector:
    """Corrects words of at least MIN_TYPO_LENGTH letters to a unique vocabulary word one edit away."""

    def __init__(self, vocabulary: Iterable[str]) -> None:
        self._vocabulary = frozenset(w for w in vocabulary if len(w) >= MIN_TYPO_LENGTH - 2 and w.isalpha())
        by_length: dict[int, list[str]] = defaultdict(list)
        for word in sorted(self._vocabulary):
            by_length[len(word)].append(word)
        self._by_length = dict(by_length)

    def _one_edit_away(self, word: str) -> list[str]:
        pool = [w for n in (len(word) - 1, len(word), len(word) + 1) for w in self._by_length.get(n, ())]
        found = process.extract(word, pool, scorer=OSA.distance, score_cutoff=1, limit=None)
        return [match for match, _, _ in found if match != word]

    def near(self, word: str) -> bool:
        """True when some vocabulary word other than `word` is one edit away (a possible typo of it)."""
        if not word.isalpha() or len(word) < MIN_TYPO_LENGTH - 2:
            return False
        return bool(self._one_edit_away(word))

    def nearest(self, word: str, min_length: int = MIN_TYPO_LENGTH) -> list[str]:
        """The vocabulary words `word` may be a typo of (one edit away, at least min_length - 1 letters)."""
        if len(word) < min_length or not word.isalpha() or word in self._vocabulary:
            return []
        return [t for t in self._one_edit_away(word) if len(t) >= min_length - 1]

    def correct(self, word: str, min_length: int = MIN_TYPO_LENGTH) -> str | None:
        """The vocabulary word `word` is a typo of, or None when there is none or several."""
        matches = self.nearest(word, min_length)
        return matches[0] if len(matches) == 1 else None
