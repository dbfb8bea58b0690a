"""How large a world file may be: every cap the parser and the loader enforce, in one documented place.

A world file can come from anyone (the server accepts uploads), so its cost must be bounded before it is
read: the YAML parser stops at the first value past a cap, and the loader refuses worlds with more regions,
vertices or text than below. The defaults are far above any hand-written or imported map (the largest
example has 40 regions) and keep the worst accepted file to a few seconds of validation.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class WorldLimits:
    """Caps on one world file; an input past one is refused with an error naming the cap."""

    file_bytes: int = 8 * 1024 * 1024
    """Size of the file (uploads also meet the server's request-body limit, 1 MiB by default)."""
    yaml_values: int = 500_000
    """Values in the document (scalars, lists, mappings, keys); an alias counts every value it repeats."""
    yaml_depth: int = 32
    """Nesting of lists and mappings (a world needs 7)."""
    number_chars: int = 40
    """Characters of one number."""
    string_chars: int = 10_000
    """Characters of one string in the YAML."""
    regions: int = 10_000
    vertices: int = 256
    """Vertices of one polygon."""
    connections: int = 50_000
    name_chars: int = 200
    """Characters of a world or region name, an alias or an attribute value."""
    aliases: int = 50
    """Aliases of one region."""
    attributes: int = 50
    """Attributes of one region."""
    description_chars: int = 2_000


LIMITS = WorldLimits()
"""The limits every loader uses unless given others."""
