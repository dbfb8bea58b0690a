"""Words of a phrase the dialog talks about: its head noun, for questions, answers and references.

Shared by the issues (which place words are generic), the wording (how a question names the phrase) and
the conversation (which earlier place "the other one" is the other of); kept apart so none imports another.
"""

from __future__ import annotations

import re

DETERMINERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "my", "our", "your", "some", "any"})
CLAUSE_START = frozenset({"where", "that", "which", "who", "whose", "i", "we", "you", "they", "he", "she",
                          "next", "near", "beside", "by", "with", "of", "from", "on", "in", "at", "for", "to"})
DEICTIC = frozenset({"there", "here", "where", "somewhere", "anywhere", "everywhere"})


def words(text: str) -> list[str]:
    return re.findall(r"[\w'’-]+", text)


def head_phrase(span: str) -> str:
    """The noun phrase a span is about: "the room where I forgot my keys" -> "room"; "there" -> ""."""
    head: list[str] = []
    for word in words(span):
        lower = word.lower()
        if not head and lower in DETERMINERS:
            continue
        if lower in CLAUSE_START or lower in DEICTIC:
            break
        head.append(word)
    return " ".join(head)
