"""One written word's forms: its canonical form for matching, and the words it says in a sentence.

`normalise_word` is how grounding compares a map label with the text ("Ana's" -> "ana" and a possessive flag,
"colours" -> "color", "two" -> "2"); `said_words` is what the same written word says in a sentence ("isn't"
-> "is not", "can't" -> "cannot", "Ana's" -> "ana s"), the words of `normalise_text`. Both read the one
contraction table below, so a negation means the same to the grounding and to the translator.
"""

from __future__ import annotations

import unicodedata
from functools import lru_cache

from clarinav.spelling import american

# fmt: off

NUMBER_WORDS = {
    "zero": "0", "one": "1", "two": "2", "three": "3", "four": "4", "five": "5", "six": "6", "seven": "7",
    "eight": "8", "nine": "9", "ten": "10", "eleven": "11", "twelve": "12", "thirteen": "13", "fourteen": "14",
    "fifteen": "15", "sixteen": "16", "seventeen": "17", "eighteen": "18", "nineteen": "19", "twenty": "20",
}
ORDINAL_ABBREVIATIONS = {"1st": "first", "2nd": "second", "3rd": "third", "4th": "fourth", "5th": "fifth",
                         "6th": "sixth", "7th": "seventh", "8th": "eighth", "9th": "ninth", "10th": "tenth"}
IRREGULAR_SINGULARS = {"children": "child", "people": "person", "men": "man", "women": "woman",
                       "feet": "foot", "geese": "goose", "mice": "mouse", "teeth": "tooth", "stairs": "stairs",
                       "premises": "premises", "quarters": "quarters", "kids": "kid", "series": "series"}
# Colour adjectives in other forms, read as the colour ("the golden gallery" is the gold one).
COLOUR_FORMS = {"golden": "gold", "reddish": "red", "bluish": "blue", "greenish": "green", "yellowish": "yellow",
                "greyish": "gray", "grayish": "gray", "pinkish": "pink", "purplish": "purple", "silvery": "silver",
                "whitish": "white", "blackish": "black", "brownish": "brown"}

# The verb of a negated contraction, written "isn't", "isn t" (apostrophe lost) or "isnt" (glued).
SPLIT_NEGATIONS = {"isn": "is", "aren": "are", "wasn": "was", "weren": "were", "don": "do", "doesn": "does",
                   "didn": "did", "can": "can", "won": "will", "shouldn": "should", "mustn": "must",
                   "couldn": "could", "wouldn": "would", "hasn": "has", "haven": "have", "hadn": "had"}
# The other clitics, each a word of its own in a sentence: "you'll" -> "you ll", "Ana's" -> "ana s".
CLITICS = frozenset({"s", "ll", "re", "ve", "m", "d"})
# fmt: on


def without_accents(word: str) -> str:
    """ "café" -> "cafe", so a name typed without its accents still matches."""
    if word.isascii():
        return word
    return "".join(c for c in unicodedata.normalize("NFKD", word) if not unicodedata.combining(c))


def singular(word: str) -> str:
    """A plural noun's singular by the regular English rules; other words come back unchanged."""
    if word in IRREGULAR_SINGULARS:
        return IRREGULAR_SINGULARS[word]
    if len(word) <= 3 or not word.endswith("s") or word.endswith(("ss", "us", "is", "ous", "ics")):
        return word
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "xes", "zes", "sses")):
        return word[:-2]
    return word[:-1]


def negated_verb(stem: str) -> tuple[str, ...]:
    """The words of a negated contraction's verb stem ("isn" -> "is not", "can" -> "cannot", "won" -> "will not")."""
    verb = SPLIT_NEGATIONS.get(stem, stem)
    if not verb:  # "n't" written apart: "is n't"
        return ("not",)
    return ("cannot",) if verb == "can" else (verb, "not")


def _lower(word: str) -> str:
    return word.lower().replace("’", "'")


def _negated_stem(lower: str) -> str | None:
    """ "isn't" -> "isn", "isnt" -> "isn", "ain't" -> "ai"; None for a word that is no negated contraction."""
    if lower.endswith("n't"):
        return lower[:-2] if lower[:-2] in SPLIT_NEGATIONS else lower[:-3]
    if lower.endswith("t") and lower[:-1] in SPLIT_NEGATIONS:
        return lower[:-1]
    return None


def _joined(lower: str) -> str:
    """A word with an inner apostrophe that is no clitic: "o'toole" -> "otoole"; "they're"-like -> the host."""
    head, _, tail = lower.partition("'")
    return head + tail.replace("'", "") if len(head) == 1 and tail.isalpha() else head


@lru_cache(maxsize=16384)  # a pure function of the word, asked for every word of every text and map label
def normalise_word(word: str) -> tuple[str, bool, bool]:
    """(canonical form, was plural, was possessive) of one word."""
    lower = without_accents(_lower(word))
    possessive = False
    if lower.endswith("'s"):
        lower, possessive = lower[:-2], True
    elif lower.endswith("'"):
        lower, possessive = lower[:-1], True
    elif _negated_stem(lower) is not None:  # "isn't", "isnt"
        return "not", False, False
    if "'" in lower:
        lower = _joined(lower)  # O'Toole; they're
    lower = american(lower)
    lower = ORDINAL_ABBREVIATIONS.get(lower, COLOUR_FORMS.get(lower, lower))
    if lower in NUMBER_WORDS:
        return NUMBER_WORDS[lower], False, possessive
    single = singular(lower)
    return single, single != lower, possessive


@lru_cache(maxsize=16384)
def said_words(word: str) -> tuple[str, ...]:
    """The words one written word says in a sentence, lower case: a negated contraction is its verb and "not"
    ("isn't", "isn t", "isnt" -> "is not"; "can't" -> "cannot"; "won't" -> "will not"); any other clitic is a
    word of its own, as it is written ("Ana's" -> "ana s", "you've" -> "you ve", "I'd" -> "i d": "'s" may be
    "is", "has" or a possessive, "'d" "would" or "had", so it is not expanded); a name's apostrophe joins it
    ("O'Toole" -> "otoole")."""
    lower = _lower(word)
    if "'" not in lower and not lower.endswith("t"):
        return (lower,)
    stem = _negated_stem(lower)
    if stem is not None:
        return negated_verb(stem)
    if "'" not in lower:
        return (lower,)
    head, _, tail = lower.rpartition("'")
    head = _joined(head) if "'" in head else head
    if tail in CLITICS:
        return (head, tail)
    if not tail:
        return (head,)
    return (_joined(lower),)
