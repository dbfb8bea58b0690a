"""The one British -> American spelling table, word by word ("colour" -> "color", "centre" -> "center").

Grounding compares the map and the text in American spelling, and preference keys are stored in it, so
"my favourite colour" and "my favorite color" are one thing everywhere. The table lives below every
package (like `clarinav.errors`) so that the memory can use it without importing the language side. It
is written by hand because no maintained library maps British and American spellings word by word
without pulling in a large dictionary; it covers the words people use when naming places and preferences.
"""

from __future__ import annotations

# fmt: off
_OR_OUR_STEMS = ("arbor", "armor", "behavior", "color", "favor", "flavor", "harbor", "honor", "humor", "labor",
                 "neighbor", "odor", "parlor", "rumor", "savor", "vapor")
_OR_OUR_SUFFIXES = ("", "s", "ed", "ing", "ite", "ites", "ful", "able", "hood", "hoods")
SPELLING: dict[str, str] = {
    **{stem[:-2] + "our" + suffix: stem + suffix for stem in _OR_OUR_STEMS for suffix in _OR_OUR_SUFFIXES},
    "centre": "center", "centres": "centers", "centred": "centered", "theatre": "theater", "theatres": "theaters",
    "grey": "gray", "greyish": "grayish", "metre": "meter", "metres": "meters", "storey": "story",
    "storeys": "stories", "organise": "organize", "programme": "program", "neighbouring": "neighboring",
}
# fmt: on


def american(word: str) -> str:
    """The American spelling of a lower-case word ("colour" -> "color"); other words come back unchanged."""
    return SPELLING.get(word, word)


BRITISH: dict[str, str] = {us: uk for uk, us in SPELLING.items()}
"""The same table read backwards (American -> British): for wording, and for finding keys stored in British."""


def british(word: str) -> str:
    """The British spelling of a lower-case word ("favorite" -> "favourite"); other words come back unchanged."""
    return BRITISH.get(word, word)
