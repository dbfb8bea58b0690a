"""Words of a phrase the dialog talks about: its head noun, for questions, answers and references.

Shared by the issues (the head of a phrase the grounding found no place in) and the wording (how a question
and a rewrite name the phrase); kept apart so neither imports the other. Words are cut by the one tokenizer
of `clarinav.language.text`.
"""

from __future__ import annotations

from clarinav.language.text import tokenize

DETERMINERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "my", "our", "your", "some", "any"})
CLAUSE_START = frozenset({"where", "that", "which", "who", "whose", "i", "we", "you", "they", "he", "she",
                          "next", "near", "beside", "by", "with", "of", "from", "on", "in", "at", "for", "to"})
DEICTIC = frozenset({"there", "here", "where", "somewhere", "anywhere", "everywhere"})


def words(text: str) -> list[str]:
    """The written words of `text`, as the one tokenizer cuts them."""
    return [token.raw for token in tokenize(text)]


def head_phrase(span: str) -> str:
    """The noun phrase of a span the grounding did not read as a mention ("the four-bed riom in waed A" ->
    "four-bed riom"; "there" -> ""); a mention carries its own (`Mention.head`)."""
    head = []
    for token in tokenize(span):
        if not head and token.lower in DETERMINERS:
            continue
        if token.lower in CLAUSE_START or token.lower in DEICTIC:
            break
        head.append(token)
    return span[head[0].start : head[-1].end] if head else ""
