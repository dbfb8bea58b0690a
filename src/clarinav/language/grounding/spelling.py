"""Typo tolerance: map a word to the one vocabulary word at most one edit away (Damerau-Levenshtein).

A symmetric-delete index (every word with one letter removed) finds the few possible targets in O(word
length) instead of comparing against the whole vocabulary; the exact check is a dozen lines, so no fuzzy
matching library is pulled in for it.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable

MIN_TYPO_LENGTH = 5


def _deletions(word: str) -> set[str]:
    return {word[:i] + word[i + 1 :] for i in range(len(word))} | {word}


def within_one_edit(a: str, b: str) -> bool:
    """True when one insertion, deletion, substitution or adjacent swap turns `a` into `b`."""
    if a == b:
        return True
    if abs(len(a) - len(b)) > 1:
        return False
    if len(a) == len(b):
        diffs = [i for i, (x, y) in enumerate(zip(a, b)) if x != y]
        if len(diffs) == 1:
            return True
        return (
            len(diffs) == 2 and diffs[1] == diffs[0] + 1 and a[diffs[0]] == b[diffs[1]] and a[diffs[1]] == b[diffs[0]]
        )
    short, long_ = (a, b) if len(a) < len(b) else (b, a)
    i = 0
    while i < len(short) and short[i] == long_[i]:
        i += 1
    return short[i:] == long_[i + 1 :]


class TypoCorrector:
    """Corrects words of at least MIN_TYPO_LENGTH letters to a unique vocabulary word one edit away."""

    def __init__(self, vocabulary: Iterable[str]) -> None:
        self._vocabulary = frozenset(w for w in vocabulary if len(w) >= MIN_TYPO_LENGTH - 2 and w.isalpha())
        self._by_deletion: dict[str, set[str]] = defaultdict(set)
        for word in self._vocabulary:
            for key in _deletions(word):
                self._by_deletion[key].add(word)

    def near(self, word: str) -> bool:
        """True when some vocabulary word other than `word` is one edit away (a possible typo of it)."""
        if not word.isalpha() or len(word) < MIN_TYPO_LENGTH - 2:
            return False
        targets = {t for key in _deletions(word) for t in self._by_deletion.get(key, ())}
        return any(t != word and within_one_edit(word, t) for t in targets)

    def correct(self, word: str, min_length: int = MIN_TYPO_LENGTH) -> str | None:
        """The vocabulary word `word` is a typo of, or None when there is none or several."""
        if len(word) < min_length or not word.isalpha() or word in self._vocabulary:
            return None
        targets = {t for key in _deletions(word) for t in self._by_deletion.get(key, ())}
        matches = sorted(t for t in targets if len(t) >= min_length - 1 and within_one_edit(word, t))
        return matches[0] if len(matches) == 1 else None
