"""The GBNF-to-Lark translation on the grammar features llama.cpp documents."""

from __future__ import annotations

import pytest

from clarinav.llm import GbnfChecker, GbnfSyntaxError, gbnf_to_lark


def accepts(grammar: str, *texts: str) -> list[bool]:
    checker = GbnfChecker(grammar)
    return [checker.matches(text) for text in texts]


def test_literals_alternatives_and_rule_references():
    grammar = 'root ::= greeting " " name\ngreeting ::= "hi" | "hello"\nname ::= "bob" | "al-ice"'
    assert accepts(grammar, "hi bob", "hello al-ice", "hey bob", "hi  bob") == [True, True, False, False]


def test_repetition_operators_and_bounded_counts():
    grammar = 'root ::= "a"* "b"+ "c"? d{2} e{1,2} f{2,} g{0,1}\nd ::= "d"\ne ::= "e"\nf ::= "f"\ng ::= "g"'
    assert accepts(grammar, "bddeff", "aabbbcddeeffffg", "ddeff", "bdeff", "bddeeeff", "bddef") == [
        True, True, False, False, False, False]


def test_character_classes_escapes_and_any():
    grammar = r'root ::= [a-c0-9_] [^\]\\"] "\n" "\x41" "\u00e9" . [\-|/]'
    assert accepts(grammar, "ab\nAéz-", "9x\nAé\n|", "_/\nAé//", 'a"\nAéz-', "a]\nAéz-", "db\nAéz-") == [
        True, True, True, False, False, False]


def test_metacharacters_in_literals_are_literal():
    grammar = r'root ::= "(a|b)*" "." "\\" "/x/" "#"'
    assert accepts(grammar, "(a|b)*.\\/x/#", "ab.\\/x/#") == [True, False]


def test_comments_multiline_rules_and_empty_alternatives():
    grammar = """# a comment
root ::= item (
    "," item
)*  # trailing comment
item ::= "x" |
"""
    assert accepts(grammar, "x,x", "x,,x", "", ",", "x,y", "xx") == [True, True, True, True, False, False]


@pytest.mark.parametrize("grammar, message", [
    ('item ::= "x"', "no 'root' rule"),
    ('root ::= other', "never defines it"),
    ('root ::= "x"\nroot ::= "y"', "more than once"),
    ('root ::= ("x"', "unclosed"),
    ('root ::= "x" )', r"unexpected '\)'"),
    ('root ::= "\\q"', "unknown escape"),
    ('root ::= "x"{3,1}', "max < min"),
    ('"x" ::= root', "list of rules"),
    ('root ::= "x" @', "unexpected '@'"),
])
def test_malformed_grammars_are_reported(grammar, message):
    with pytest.raises(GbnfSyntaxError, match=message):
        gbnf_to_lark(grammar)


def test_errors_name_the_position():
    checker = GbnfChecker('root ::= "F " ("kitchen" | "bath")')
    assert checker.error("F kitchen") is None
    assert "column 3" in checker.error("F garage")
    assert "stops before it is complete" in checker.error("F ")
