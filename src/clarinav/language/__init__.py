"""Natural-language understanding of navigation instructions: grounding referring expressions to regions."""

from clarinav.language.grounding import Grounding, Mention, Status, describe, ground, match_answer

__all__ = ["Grounding", "Mention", "Status", "describe", "ground", "match_answer"]
