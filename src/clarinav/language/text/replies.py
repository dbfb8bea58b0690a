"""The one yes/no vocabulary: replies to a yes/no question ("yep", "sure", "nope, wrong")."""

from __future__ import annotations

from clarinav.language.text.tokens import tokenize

# fmt: off
YES_WORDS = frozenset({"yes", "y", "yeah", "yep", "yup", "sure", "ok", "okay", "correct", "right", "go", "confirm",
                       "confirmed", "affirmative", "exactly", "please", "fine", "absolutely", "indeed",
                       "definitely", "certainly", "aye"})
NO_WORDS = frozenset({"no", "n", "nope", "nah", "wrong", "incorrect", "not", "cancel", "stop", "negative"})
# fmt: on


def read_yes_no(answer: str) -> bool | None:
    """True for yes, False for no, None when the reply is neither (or both)."""
    words = {word for token in tokenize(answer) for word in token.said}
    yes, no = bool(words & YES_WORDS), bool(words & NO_WORDS)
    if yes == no:
        return None
    return yes
