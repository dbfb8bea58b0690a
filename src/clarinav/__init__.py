"""clarinav: plain-English navigation instructions for mobile robots, made precise.

The pipeline: detect ambiguity against the map and ask, ask for personal preferences once and remember
them, translate to LTL over the map's regions, say it back in English, and plan a path that provably
satisfies the formula.
"""

__version__ = "0.1.0"
