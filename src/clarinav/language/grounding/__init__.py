"""Grounding referring expressions ("the big meeting room", "my favourite room") against a map.

The shared core of ambiguity detection, lifted translation to LTL and the clarification dialog.
"""

from clarinav.language.grounding.answers import describe, match_answer
from clarinav.language.grounding.ground import ground
from clarinav.language.grounding.model import Grounding, Mention, Status

__all__ = ["Grounding", "Mention", "Status", "describe", "ground", "match_answer"]
