"""The one text layer of the language side: how every component cuts and reads words.

Every component that reads words goes through this package, so that "isn't" and "isn t", "colour" and
"color", "Ana's" and "ana", "yep" and "yes" mean one thing everywhere:

- `tokens`: the one tokenizer. `tokenize` gives `Token`s with spans, canonical forms (`norm`) and said words
  (`said`); grounding chunks them and the map index reads labels with it (`phrase_words`); `normalise_text` is
  the same tokens as the sentence the translator (lexicon, grammar, template and mission models, pattern
  recogniser) and the clarifier read;
- `words`: one written word's forms, `normalise_word` (lower case, no accents, American spelling, possessive
  stripped, plural made singular, number words as digits) and `said_words` (contractions and clitics as
  words), from one contraction table;
- `negation`: the one negation vocabulary and reader (`negation_at`, `has_negation`, `negates_description`,
  the word tuples the translator's regexes are built from with `alternation`);
- `instruction`: what can be an instruction at all (`clean_instruction`: not empty, not huge, Latin
  script), checked where text enters;
- `replies`: the one yes/no vocabulary (`read_yes_no`), used by the dialog and by grounding's answers;
- spelling: `SPELLING`, `american`, `british` from `clarinav.spelling`, the one British -> American table
  (it lives below every package so that preference keys in `clarinav.memory` compare words by it too).

Plain tables and a regex are enough: the words are closed classes of English, small and easy to audit.
"""

from __future__ import annotations

from clarinav.language.text.instruction import MAX_CHARACTERS, clean_instruction
from clarinav.language.text.negation import (
    CONDITION_OPENERS,
    CORRELATIVE_NEGATORS,
    DESCRIPTION_NEGATION_PAIRS,
    DESCRIPTION_NEGATIONS,
    NEGATED_AUXILIARIES,
    NEGATING_DETERMINER,
    NEGATION_CUES,
    NEGATION_PAIRS,
    NEGATION_WORDS,
    NOT_WORDS,
    VERB_NEGATORS,
    WITHOUT,
    alternation,
    has_negation,
    negates_description,
    negation_at,
)
from clarinav.language.text.replies import NO_WORDS, YES_WORDS, read_yes_no
from clarinav.language.text.tokens import Token, normalise_text, phrase_words, tokenize
from clarinav.language.text.words import (
    COLOUR_FORMS,
    IRREGULAR_SINGULARS,
    NUMBER_WORDS,
    ORDINAL_ABBREVIATIONS,
    SPLIT_NEGATIONS,
    normalise_word,
    said_words,
    singular,
    without_accents,
)
from clarinav.spelling import SPELLING, american, british

__all__ = [
    "COLOUR_FORMS", "CONDITION_OPENERS", "CORRELATIVE_NEGATORS", "DESCRIPTION_NEGATIONS",
    "DESCRIPTION_NEGATION_PAIRS", "IRREGULAR_SINGULARS", "MAX_CHARACTERS", "NEGATED_AUXILIARIES", "NEGATING_DETERMINER",
    "NEGATION_CUES", "NEGATION_PAIRS", "NEGATION_WORDS", "NOT_WORDS", "NO_WORDS", "NUMBER_WORDS",
    "ORDINAL_ABBREVIATIONS", "SPELLING", "SPLIT_NEGATIONS", "Token", "VERB_NEGATORS", "WITHOUT", "YES_WORDS",
    "alternation", "american", "british", "clean_instruction", "has_negation", "negates_description", "negation_at", "normalise_text",
    "normalise_word", "phrase_words", "read_yes_no", "said_words", "singular", "tokenize", "without_accents",
]
