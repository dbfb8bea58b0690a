"""Ambiguity detection on a map: the paper's embedding + random forest classifier, made map-aware.

`AmbiguityDetector.load_default().analyze(text, world)` returns an `Analysis`: whether the instruction
is ambiguous on this map, a calibrated `ambiguity` in [0, 1], the phrases at fault with their candidate
regions, and whether it needs a personal preference.
"""

from clarinav.language.ambiguity.detector import AmbiguityDetector, Analysis
from clarinav.language.ambiguity.features import Span
from clarinav.language.ambiguity.inputs import MAX_CHARACTERS, clean_instruction

__all__ = ["MAX_CHARACTERS", "AmbiguityDetector", "Analysis", "Span", "clean_instruction"]
