"""The one text layer: word forms, spelling, contractions, negation cues and yes/no."""

from __future__ import annotations

import pytest

from clarinav.language.text import (
    NEGATION_CUES,
    NEGATION_WORDS,
    VERB_NEGATORS,
    alternation,
    american,
    british,
    has_negation,
    negation_at,
    normalise_text,
    normalise_word,
    read_yes_no,
)


def test_word_forms():
    assert normalise_word("Colours") == ("color", True, False)
    assert normalise_word("Ana's") == ("ana", False, True)
    assert normalise_word("kids'") == ("kid", True, True)
    assert normalise_word("Café") == ("cafe", False, False)
    assert normalise_word("two") == ("2", False, False)
    assert normalise_word("isn't") == ("not", False, False)
    assert normalise_word("doesnt") == ("not", False, False)


@pytest.mark.parametrize("contraction", ["isn't", "isn t", "isnt", "doesn’t", "doesnt", "don't", "dont", "can't",
                                         "cant", "can t", "won't", "wont", "shouldn't", "shouldnt"])
def test_both_tokenisers_read_a_contraction_as_a_negation(contraction):
    from clarinav.language.text import tokenize

    text = f"you {contraction} enter the lab"
    words, norms = normalise_text(text).split(), [token.norm for token in tokenize(text)]
    assert any(negation_at(words, i) for i in range(len(words)))
    assert any(negation_at(norms, i) for i in range(len(norms)))


def test_one_spelling_table_both_ways():
    assert american("favourite") == "favorite" and british("favorite") == "favourite"
    assert american("neighbouring") == "neighboring" and american("grey") == "gray"
    assert all(american(british(word)) == word for word in ("color", "colored", "harbor", "center", "gray"))


@pytest.mark.parametrize("text", ["isn't", "isn t", "isnt", "is not"])
def test_contractions_expand_the_same_way(text):
    assert normalise_text(f"The lab {text} open.") == "the lab is not open ."


def test_contractions_and_punctuation():
    assert normalise_text("Don't go; dont stop, won't you?") == "do not go . do not stop , will not you ."


@pytest.mark.parametrize(
    ("text", "expected"),
    [("avoid the lab", True), ("stay out of the lab", True), ("steer clear of it", True),
     ("never enter", True), ("don't go there", True), ("go to the lab and out", False), ("go to the lab", False)],
)
def test_negation_cues(text, expected):
    assert has_negation(text) is expected


@pytest.mark.parametrize("negator", VERB_NEGATORS)
def test_every_reader_takes_its_negation_words_from_the_one_vocabulary(negator):
    from clarinav.language.translate.lexicon import tokens
    from clarinav.language.translate.recognise import negated_places

    sentence = f"go to ph0 and {negator} enter ph1"
    assert has_negation(sentence)
    assert negated_places(sentence) == {"p1"}
    assert tokens(sentence) == ["VISIT", "ph0", "AND", "NOTGO", "ph1"]


@pytest.mark.parametrize("negator", VERB_NEGATORS)
def test_a_negated_before_states_no_order(negator):
    from clarinav.language.translate.mission_model import stated_order

    assert stated_order("visit ph0 before ph1") == ("ph0", "ph1")
    assert stated_order(f"you {negator} visit ph0 before ph1") is None


def test_negation_vocabulary_as_regex_groups():
    assert set(NEGATION_WORDS) <= NEGATION_CUES
    assert alternation(VERB_NEGATORS, "no", but=("not",)) == "(?:never|cannot|can not|no)"


def test_negation_at_a_position():
    words = ["keep", "away", "from", "the", "lab"]
    assert negation_at(words, 1) and not negation_at(words, 0)


@pytest.mark.parametrize(
    ("answer", "expected"),
    [("yes", True), ("Yep, go ahead", True), ("sure", True), ("no", False), ("nope", False),
     ("no, not that, please", None), ("the kitchen", None), ("Don't", False)],
)
def test_yes_no(answer, expected):
    assert read_yes_no(answer) is expected


@pytest.mark.parametrize(
    ("text", "sentence"),
    [("Isn't it Ana's?", "is not it ana s ."), ("go to St. Brendan's, then the drop-off", "go to st brendan s , then the drop off"),
     ("H&M #3 — “quoted”", "h m 3 quoted"), ("O'Toole's; then P.S. 118!", "otoole s . then p s 118 ."),
     ("can t go, cant go, won t", "cannot go , cannot go , will not")],
)
def test_the_sentence_is_the_tokens_said_words(text, sentence):
    """`normalise_text` is `tokenize`'s words as said, with the sentence marks between them: one tokenizer."""
    from clarinav.language.text import tokenize

    assert normalise_text(text) == sentence
    assert [w for t in tokenize(text) for w in t.said] == [w for w in sentence.split() if w not in ",."]


@pytest.mark.parametrize("text", ["the lab isn't open", "the lab isn t open", "the lab isnt open", "the lab is not open",
                                  "the lab isn’t open"])
def test_both_views_of_a_contraction_agree(text):
    from clarinav.language.text import tokenize

    tokens = tokenize(text)
    assert normalise_text(text) == "the lab is not open"
    assert "not" in [t.norm for t in tokens] and [w for t in tokens for w in t.said] == "the lab is not open".split()
