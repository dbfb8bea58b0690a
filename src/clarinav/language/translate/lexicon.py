"""Wording -> grammar tokens: the many ways people say "go to", "avoid", "then" become one token each.

Normalising phrases first keeps the grammar (lifted.lark) small and lets it fail on any word it does not
know, which is how the parser signals that it is not confident and the learned model should answer.
"""

from __future__ import annotations

import re

_GO = r"(?:go(?:es|ing)?|went|gone|move(?:s|d)?|moving|head(?:s|ed|ing)?|navigate(?:s|d)?|navigating|travel(?:s|led|ling|ing)?" \
      r"|proceed(?:s|ed|ing)?|walk(?:s|ed|ing)?|drive(?:s|ing)?|fly(?:ing)?|run(?:ning)?|get(?:ting)?|make (?:your|its) way|continue)"
_ENTER = r"(?:enter(?:s|ed|ing)?|visit(?:s|ed|ing)?|reach(?:es|ed|ing)?|arrive(?:s|d)? (?:at|in)|arriving (?:at|in)" \
         r"|stop(?:ping)? (?:by|at)|check(?:ing)? out|pass(?:ing)? by|touch(?:ing)?|step(?:ping)? (?:in|into|on))"
_INTO = r"(?:to|into|in|inside|towards?|over to|on to|onto|up to|down to|at)"
_THROUGH = r"(?:through|thru|via|across|by way of)"
_TRAVERSE = rf"(?:(?:{_GO}|pass(?:es|ed|ing)?|cross(?:es|ed|ing)?|cut(?:ting)?) {_THROUGH}|cross(?:es|ed|ing)?|pass(?:es|ed|ing)?)"
_NEG = r"(?:do not|does not|dont|never|not|must not|should not|cannot|can not|may not|no)"

# (pattern, token); earlier patterns win, so longer phrases come first.
LEXICON: tuple[tuple[str, str], ...] = (
    (rf"(?:(?:{_GO}|pass(?:ing)?|cross(?:ing)?) )?(?:only )?(?:{_THROUGH}|using|use) (?:the |a |any )?room that is not", "AVOID"),
    ((r"(?:push|move|bring|take|carry|drag|get|put|shove)(?:s|ed|ing)? (?:the |a |an |that |this )?(?:[a-z]+ ){0,2}?"
      r"(?:chair|object|item|thing|box|block|it)(?: (?:back|over|up|out))*(?: (?:in)?to| towards?| in)"), "DELIVER"),
    (r"in (?:any|whatever|no particular|an arbitrary|either) order|(?:the )?order (?:does not|doesn t) matter", "ANYORDER"),
    (r"(?:come|coming|go|going|get|head|move|fly|drive) back(?: (?:to|into|in))?|return(?:s|ing)?(?: (?:to|into))?", "RETURN"),
    ((rf"(?:stay(?:s|ing)?|remain(?:s|ing)?|keep(?:ing)?|be|stick(?:ing)?) (?:away from|out of|clear of|outside(?: of)?)"
      rf"|steer(?:ing)? clear of|avoid(?:s|ed|ing)?(?: (?:{_ENTER}|{_GO} {_INTO}|{_TRAVERSE}))?|keep(?:ing)? off"), "AVOID"),
    (rf"{_NEG} (?:leave|leaving|exit|exiting|go(?:ing)? out of|get(?:ting)? out of|step(?:ping)? out of)", "STAY"),
    (rf"{_NEG} (?:{_GO} {_INTO}|{_TRAVERSE}|{_ENTER}|{_GO})", "NOTGO"),
    (rf"without (?:ever )?(?:{_TRAVERSE}|{_ENTER}|{_GO} {_INTO}|{_GO})", "WITHOUT"),
    (r"(?:stay(?:s|ing)?|remain(?:s|ing)?|keep(?:ing)?|be) (?:with)?in(?:side)?(?: of)?|(?:stay(?:s|ing)?|remain(?:s|ing)?) on|only (?:move|travel|stay) (?:with)?in", "STAY"),
    (rf"(?:{_GO}) {_THROUGH}|{_TRAVERSE}|{_THROUGH}", "THROUGH"),
    (r"until|till|unless", "UNTIL"),
    (r"and then|, then|then|after that|afterwards|next|subsequently|followed by|and later|later", "THEN"),
    (r"finally|lastly|at last|in the end|at the end", "FINALLY"),
    (r"first of all|firstly|first|to start(?: with)?|start by|begin by|initially", "FIRST"),
    (r"before|prior to|ahead of", "BEFORE"),
    (r"after|once", "AFTER"),
    (rf"(?:{_GO}) {_INTO}|{_ENTER}|(?:{_GO})", "VISIT"),
    (r"either|one of", "EITHER"),
    (r"both|all of|each of|every one of", "BOTH"),
    (r"always|at all times|ever|at any time|at any point|all the time", "ALWAYS"),
    (r"while|whilst|as you|when you", "WHILE"),
    (r"but|however|though", "BUT"),
    (r"and|as well as|plus|also", "AND"),
    (r"or", "OR"),
    (r"to|into|in|towards?|toward|at|on", "TO"),
    ((r"please|robot|can you|could you|would you|i want you to|i would like you to|i need you to|you should|you must"
      r"|you need to|you have to|should|must|need to|have to|make sure (?:to|that you|you)|be sure to|try to|kindly"
      r"|the|a|an|you|now|just|directly|straight|quickly|eventually|will|can|could|go ahead and"
      r"|you have (?:been|gone)|have been|been|has been|have|are|is|there|it|way|your|ll|ve|s|t"), "FILLER"),
)

_COMPILED = tuple((re.compile(rf"\b(?:{pattern})\b"), token) for pattern, token in LEXICON)
_PLACEHOLDER = re.compile(r"\bph\d+\b")
_PUNCTUATION = re.compile(r"[^\w\s,.;!?]")


def normalise(lifted: str) -> str:
    """Lower-case, expand contractions, make punctuation separate words."""
    text = lifted.lower().replace("n't", " not").replace("’", "'")
    text = re.sub(r"\b(do|does|did|is|are|was|were|should|must|could|can|would) ?nt\b", r"\1 not", text)
    text = re.sub(r"\bdon t\b|\bdont\b", "do not", text)
    text = _PUNCTUATION.sub(" ", text)
    text = re.sub(r"[.;!?]+", " . ", text)
    text = re.sub(r",", " , ", text)
    return " ".join(text.split())


def tokens(lifted: str) -> list[str] | None:
    """The token sequence of a lifted sentence, or None when a word is not in the lexicon."""
    text = normalise(lifted)
    out: list[str] = []
    position = 0
    while position < len(text):
        if text[position] == " ":
            position += 1
            continue
        placeholder = _PLACEHOLDER.match(text, position)
        if placeholder:
            out.append(placeholder.group(0))
            position = placeholder.end()
            continue
        if text[position] in ",.":
            out.append("COMMA" if text[position] == "," else "PERIOD")
            position += 1
            continue
        for pattern, token in _COMPILED:
            match = pattern.match(text, position)
            if match:
                if token != "FILLER":
                    out.append(token)
                position = match.end()
                break
        else:
            return None
    while out and out[-1] == "PERIOD":
        out.pop()
    return out


_FOLDS: tuple[tuple[tuple[str, ...], tuple[str, ...]], ...] = (
    (("COMMA", "AND", "THEN"), ("THEN",)), (("PERIOD", "THEN"), ("THEN",)), (("COMMA", "THEN"), ("THEN",)),
    (("AND", "THEN"), ("THEN",)), (("THEN", "FINALLY"), ("THEN",)), (("COMMA", "AND", "FINALLY"), ("THEN",)),
    (("AND", "FINALLY"), ("THEN",)), (("COMMA", "FINALLY"), ("THEN",)), (("FINALLY",), ("THEN",)),
    (("COMMA", "BEFORE"), ("BEFORE",)), (("PERIOD", "BEFORE"), ("BEFORE",)),
    (("COMMA", "AND", "WHILE"), ("WHILE",)), (("COMMA", "WHILE"), ("WHILE",)), (("AND", "WHILE"), ("WHILE",)),
    (("COMMA", "BUT"), ("WHILE",)), (("BUT",), ("WHILE",)), (("COMMA", "AND"), ("AND",)),
    (("COMMA", "OR"), ("OR",)),
)
_STEP_STARTS = frozenset({"VISIT", "THROUGH", "RETURN"})


def simplify(sequence: list[str]) -> list[str]:
    """Fold tokens that do not change the meaning: "always" (every constraint here is global), "first" at
    the start of a step, and the many spellings of "then" and of "and". A trailing "first" ("go to a
    but through b first") is kept, so the grammar fails on it and the model answers."""
    out: list[str] = []
    for index, token in enumerate(sequence):
        following = sequence[index + 1] if index + 1 < len(sequence) else None
        if token == "ALWAYS":
            continue
        if token == "FIRST" and (following in _STEP_STARTS or (following or "").startswith("ph")):
            continue
        out.append(token)
        for pattern, replacement in _FOLDS:
            if tuple(out[-len(pattern):]) == pattern:
                out[-len(pattern):] = replacement
                break
    return out
