"""Check text against a GBNF grammar (llama.cpp's grammar format) in pure Python.

Servers may ignore a grammar (OpenAI does; a misconfigured llama.cpp server can), so every grammar-constrained
answer is checked afterwards. No maintained Python library reads GBNF, so this module translates the GBNF subset
llama.cpp documents (rules, string literals, character classes, `.`, groups, `|`, `* + ?`, `{m}`, `{m,}`,
`{m,n}`, `#` comments) into a Lark grammar and lets Lark's Earley parser do the recognising. Each terminal is
emitted as an escaped regular expression, so no GBNF literal can change the meaning of the Lark grammar.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

_TOKEN = re.compile(r"""
      (?P<space>[ \t\r\n]+|\#[^\n]*)
    | (?P<define>::=)
    | (?P<name>[A-Za-z0-9_-]+)
    | (?P<string>"(?:\\.|[^"\\])*")
    | (?P<cls>\[(?:\\.|[^\]\\])*\])
    | (?P<repeat>\{\s*\d+\s*(?:,\s*\d*\s*)?\})
    | (?P<op>[()|*+?.])
""", re.VERBOSE | re.DOTALL)
_REGEX_META = frozenset(".^$*+?{}[]\\|()/-#&~ ")
_ESCAPES = {"n": "\n", "t": "\t", "r": "\r", "\\": "\\", '"': '"', "[": "[", "]": "]", "-": "-", "^": "^"}


class GbnfSyntaxError(ValueError):
    """The grammar itself is not valid GBNF."""


@dataclass(frozen=True)
class _Token:
    kind: str
    text: str
    position: int


def _tokenize(grammar: str) -> list[_Token]:
    tokens, position = [], 0
    while position < len(grammar):
        match = _TOKEN.match(grammar, position)
        if match is None:
            raise GbnfSyntaxError(f"unexpected {grammar[position]!r} at offset {position} of the grammar")
        if match.lastgroup != "space":
            tokens.append(_Token(match.lastgroup or "", match.group(), position))
        position = match.end()
    return tokens


def _unescape(body: str, position: int) -> list[str]:
    """The characters of a literal or class body, escapes resolved (\\n, \\xHH, \\uHHHH, \\UHHHHHHHH...)."""
    chars, index = [], 0
    while index < len(body):
        char = body[index]
        if char != "\\":
            chars.append(char)
            index += 1
            continue
        if index + 1 >= len(body):
            raise GbnfSyntaxError(f"dangling backslash in the grammar near offset {position}")
        code = body[index + 1]
        width = {"x": 2, "u": 4, "U": 8}.get(code)
        if width is not None:
            digits = body[index + 2:index + 2 + width]
            if len(digits) != width or not all(c in "0123456789abcdefABCDEF" for c in digits):
                raise GbnfSyntaxError(f"bad \\{code} escape in the grammar near offset {position}")
            chars.append(chr(int(digits, 16)))
            index += 2 + width
        elif code in _ESCAPES:
            chars.append(_ESCAPES[code])
            index += 2
        else:
            raise GbnfSyntaxError(f"unknown escape \\{code} in the grammar near offset {position}")
    return chars


def _regex_char(char: str) -> str:
    """One character as Lark regex text. Lark resolves \\x escapes before compiling, so metacharacters are
    backslash-escaped and only non-printable or non-ASCII characters use \\x/\\u codes."""
    if char in _REGEX_META:
        return "\\" + char
    if char.isascii() and char.isprintable():
        return char
    code = ord(char)
    return f"\\x{code:02x}" if code < 0x100 else (f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}")


def _literal_terminal(token: _Token) -> str:
    chars = _unescape(token.text[1:-1], token.position)
    if not chars:
        return ""
    return "/" + "".join(_regex_char(c) for c in chars) + "/"


def _class_terminal(token: _Token) -> str:
    body = token.text[1:-1]
    negated = body.startswith("^")
    chars = _unescape(body[1:] if negated else body, token.position)
    parts, index = [], 0
    while index < len(chars):
        if index + 2 < len(chars) and chars[index + 1] == "-":
            parts.append(f"{_regex_char(chars[index])}-{_regex_char(chars[index + 2])}")
            index += 3
        else:
            parts.append(_regex_char(chars[index]))
            index += 1
    if not parts:
        raise GbnfSyntaxError(f"empty character class at offset {token.position} of the grammar")
    return "/[" + ("^" if negated else "") + "".join(parts) + "]/s"


class _Translator:
    """Recursive-descent reader of one rule body, writing the Lark equivalent."""

    def __init__(self, tokens: list[_Token], rule_names: dict[str, str]) -> None:
        self.tokens, self.index, self.rule_names = tokens, 0, rule_names

    def peek(self) -> _Token | None:
        return self.tokens[self.index] if self.index < len(self.tokens) else None

    def alternatives(self) -> str:
        options = [self.sequence()]
        while (token := self.peek()) is not None and token.text == "|":
            self.index += 1
            options.append(self.sequence())
        return " | ".join(options)

    def sequence(self) -> str:
        items = []
        while (token := self.peek()) is not None and token.text not in ("|", ")"):
            item = self.item()
            while (token := self.peek()) is not None and (token.text in ("*", "+", "?") or token.kind == "repeat"):
                self.index += 1
                item = self.repeat(item, token)
            if item:
                items.append(item)
        return " ".join(items)

    def item(self) -> str:
        token = self.tokens[self.index]
        self.index += 1
        if token.kind == "name":
            if token.text not in self.rule_names:
                raise GbnfSyntaxError(f"the grammar uses rule '{token.text}' but never defines it")
            return self.rule_names[token.text]
        if token.kind == "string":
            return _literal_terminal(token)
        if token.kind == "cls":
            return _class_terminal(token)
        if token.text == ".":
            return "/./s"
        if token.text == "(":
            inner = self.alternatives()
            closing = self.peek()
            if closing is None or closing.text != ")":
                raise GbnfSyntaxError(f"unclosed '(' at offset {token.position} of the grammar")
            self.index += 1
            return f"({inner})" if inner.strip() else ""
        raise GbnfSyntaxError(f"unexpected {token.text!r} at offset {token.position} of the grammar")

    @staticmethod
    def repeat(item: str, token: _Token) -> str:
        if not item:
            return ""
        if token.text in ("*", "+", "?"):
            return f"({item}){token.text}"
        low_text, _, high_text = token.text[1:-1].replace(" ", "").partition(",")
        low = int(low_text)
        high = low if "," not in token.text else (int(high_text) if high_text else None)
        if high is not None and high < low:
            raise GbnfSyntaxError(f"repetition {token.text} at offset {token.position} has max < min")
        if high is None:
            return f"({item})*" if low == 0 else f"(({item}) ~ {low} ({item})*)"
        if high == 0:
            return ""
        if low == 0:
            return f"(({item}) ~ 1..{high})?"
        return f"(({item}) ~ {low}..{high})"


def gbnf_to_lark(grammar: str) -> str:
    """The Lark grammar (start rule `start`) that accepts exactly the strings `grammar`'s `root` accepts."""
    tokens = _tokenize(grammar)
    starts = [i for i in range(len(tokens) - 1) if tokens[i].kind == "name" and tokens[i + 1].kind == "define"]
    if not starts or starts[0] != 0:
        raise GbnfSyntaxError("a GBNF grammar is a list of rules of the form: name ::= expression")
    names = [tokens[i].text for i in starts]
    if "root" not in names:
        raise GbnfSyntaxError("the grammar has no 'root' rule")
    duplicates = sorted({name for name in names if names.count(name) > 1})
    if duplicates:
        raise GbnfSyntaxError(f"the grammar defines rule '{duplicates[0]}' more than once")
    rule_names = {name: f"r{index}_{re.sub(r'[^a-z0-9]', '_', name.lower())}" for index, name in enumerate(names)}
    lines = [f"start: {rule_names['root']}"]
    for number, begin in enumerate(starts):
        end = starts[number + 1] if number + 1 < len(starts) else len(tokens)
        translator = _Translator(tokens[begin + 2:end], rule_names)
        body = translator.alternatives()
        if (stray := translator.peek()) is not None:
            raise GbnfSyntaxError(f"unexpected {stray.text!r} at offset {stray.position} of the grammar")
        lines.append(f"{rule_names[names[number]]}: {body}")
    return "\n".join(lines) + "\n"


class GbnfChecker:
    """Decides whether a text is in the language of a GBNF grammar."""

    def __init__(self, grammar: str) -> None:
        import lark

        self.grammar = grammar
        try:
            self._parser = lark.Lark(gbnf_to_lark(grammar), start="start", parser="earley",
                                     lexer="dynamic", ambiguity="resolve")
        except lark.exceptions.GrammarError as error:
            raise GbnfSyntaxError(f"the grammar cannot be used: {error}") from error

    def error(self, text: str) -> str | None:
        """None when `text` matches; otherwise a one-line reason naming the first offending position."""
        import lark

        try:
            self._parser.parse(text)
        except lark.exceptions.UnexpectedEOF:
            return "the answer stops before it is complete"
        except lark.exceptions.UnexpectedInput as error:
            column = getattr(error, "column", None) or getattr(error, "pos_in_stream", 0) + 1
            snippet = text[max(0, column - 1):column + 9]
            return f"unexpected text at column {column}: {snippet!r}"
        return None

    def matches(self, text: str) -> bool:
        return self.error(text) is None


@lru_cache(maxsize=32)
def gbnf_checker(grammar: str) -> GbnfChecker:
    """A cached checker: callers tend to reuse one grammar for a whole session."""
    return GbnfChecker(grammar)
