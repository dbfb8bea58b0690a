"""Reading LTL formulas from text: Spot-style infix, CleanUp prefix notation and the Drone data set's infix.

The Spot-style and Drone grammars are Lark LALR grammars beside this file (``spot_syntax.lark``,
``drone_syntax.lark``); the CleanUp prefix notation is read by a small recursive-descent reader, since
Polish notation needs no grammar machinery. Every error is an `LTLSyntaxError` with a 1-based column.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from functools import cache
from pathlib import Path
from typing import Literal

from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from clarinav.errors import InputError

from .formula import (
    FALSE,
    TRUE,
    Always,
    And,
    Atom,
    Equiv,
    Eventually,
    Formula,
    Implies,
    Next,
    Not,
    Or,
    Release,
    StrongRelease,
    Until,
    WeakNext,
    WeakUntil,
    Xor,
    rename_atoms,
)

__all__ = ["CLEANUP_ATOMS", "LTLSyntaxError", "Syntax", "parse"]

Syntax = Literal["spot", "cleanup", "drone"]

#: The CleanUp World atoms (Gopalan et al. 2018). ``X`` is an atom there (blue room with the chair), not next.
CLEANUP_ATOMS: Mapping[str, str] = {
    "B": "blue room",
    "C": "green room",
    "R": "red room",
    "Y": "yellow room",
    "X": "blue room with the chair",
    "Z": "green room with the chair",
}


class LTLSyntaxError(InputError):
    """A formula that does not parse. `column` is 1-based (one past the end for a formula cut short)."""

    def __init__(self, message: str, column: int, text: str | None = None) -> None:
        super().__init__(message)
        self.column = column
        self.text = text


def parse(text: str, syntax: Syntax = "spot", atoms: Mapping[str, str] | None = None) -> Formula:
    """Read a formula.

    syntax:
      - ``"spot"``: Spot-style infix (``F G X U R W M ! & | -> <-> xor true false 1 0 && ||``, parentheses,
        atoms ``[a-z][a-z0-9_]*`` or double-quoted). ``X``/``X[!]`` is the strong next, ``N`` the weak next.
      - ``"cleanup"``: CleanUp prefix (Polish) notation: ``F G ! & |`` and the atoms ``B C R Y X Z``
        (``X`` is an atom); e.g. ``F & B F C`` is ``F(B & F C)``.
      - ``"drone"``: the Drone data set's infix: ``F G U & | ~ !``, parentheses, ``[a-z][a-z0-9_]*`` atoms.

    atoms: renames atoms after reading (``{"B": "blue_room"}``); names it does not mention are kept. For
    ``cleanup`` its keys are also accepted as atom tokens besides ``B C R Y X Z``.
    """
    if not isinstance(text, str):
        raise TypeError(f"parse() reads a str, got {type(text).__name__}")
    if syntax == "cleanup":
        result = _parse_cleanup(text, atoms or {})
    elif syntax in ("spot", "drone"):
        result = _parse_lark(text, syntax)
    else:
        raise ValueError(f"unknown syntax {syntax!r}: expected 'spot', 'cleanup' or 'drone'")
    return rename_atoms(result, atoms) if atoms else result


# --- Lark-based readers ------------------------------------------------------------------------------
class _Build(Transformer):
    """Builds formulas bottom-up while the LALR parser reduces (no intermediate parse tree)."""

    def atom(self, children: list[Token]) -> Formula:
        return Atom(str(children[0]))

    def quoted_atom(self, children: list[Token]) -> Formula:
        body = str(children[0])[1:-1]
        out: list[str] = []
        i = 0
        while i < len(body):
            if body[i] == "\\" and i + 1 < len(body):
                i += 1
            out.append(body[i])
            i += 1
        name = "".join(out)
        if not name:
            raise _EmptyAtom(children[0])
        return Atom(name)

    def true(self, _children: list) -> Formula:
        return TRUE

    def false(self, _children: list) -> Formula:
        return FALSE

    def not_(self, c: list) -> Formula:
        return Not(c[0])

    def eventually(self, c: list) -> Formula:
        return Eventually(c[0])

    def always(self, c: list) -> Formula:
        return Always(c[0])

    def next_(self, c: list) -> Formula:
        return Next(c[0])

    def weak_next(self, c: list) -> Formula:
        return WeakNext(c[0])

    def until(self, c: list) -> Formula:
        return Until(c[0], c[1])

    def release(self, c: list) -> Formula:
        return Release(c[0], c[1])

    def weak_until(self, c: list) -> Formula:
        return WeakUntil(c[0], c[1])

    def strong_release(self, c: list) -> Formula:
        return StrongRelease(c[0], c[1])

    def implies(self, c: list) -> Formula:
        return Implies(c[0], c[1])

    def equiv(self, c: list) -> Formula:
        return Equiv(c[0], c[1])

    def xor(self, c: list) -> Formula:
        return Xor(c[0], c[-1])  # c[1] is the kept XOR keyword token

    def disj(self, c: list) -> Formula:
        return Or(*c)

    def conj(self, c: list) -> Formula:
        return And(*c)


class _EmptyAtom(Exception):
    def __init__(self, token: Token) -> None:
        self.token = token


@cache
def _lark(syntax: str) -> Lark:
    grammar = Path(__file__).with_name(f"{syntax}_syntax.lark").read_text(encoding="utf-8")
    return Lark(grammar, parser="lalr", lexer="basic", transformer=_Build(), maybe_placeholders=False,
                cache=_parser_cache(syntax))


def _parser_cache(syntax: str) -> str | bool:
    """Where Lark keeps its analysed grammar (building the LALR tables is most of a cold `clarinav plan`'s
    parsing): clarinav's own cache directory, never a shared temporary one, since the entry is a pickle.
    Lark checks the grammar's hash before using it; False (no cache) when the directory cannot be made."""
    import os

    import lark

    override = os.environ.get("CLARINAV_CACHE_DIR")
    if override:
        root = Path(override)
    else:
        import platformdirs

        root = Path(platformdirs.user_cache_dir("clarinav", appauthor=False))
    try:
        (root / "ltl").mkdir(mode=0o700, parents=True, exist_ok=True)
    except OSError:
        return False
    return str(root / "ltl" / f"{syntax}-lark-{lark.__version__}.cache")


def _where(text: str, line: int | None, column: int | None) -> tuple[str, int]:
    column = column if column and column > 0 else 1
    if line and line > 1:
        return f"line {line}, column {column}", column
    return f"column {column}", column


def _parse_lark(text: str, syntax: str) -> Formula:
    try:
        return _lark(syntax).parse(text)
    except UnexpectedCharacters as err:
        where, column = _where(text, err.line, err.column)
        char = text[err.pos_in_stream] if 0 <= err.pos_in_stream < len(text) else ""
        if char == '"':
            raise LTLSyntaxError(f"unterminated quoted atom at {where}", column, text) from None
        raise LTLSyntaxError(f"unknown operator '{char}' at {where}", column, text) from None
    except UnexpectedToken as err:
        if err.token.type == "$END":
            raise _end_error(text) from None
        where, column = _where(text, err.token.line, err.token.column)
        raise LTLSyntaxError(f"unexpected '{err.token.value}' at {where}", column, text) from None
    except UnexpectedEOF:
        raise _end_error(text) from None
    except UnexpectedInput as err:  # pragma: no cover - the three above are all LALR raises
        raise LTLSyntaxError(f"syntax error at column {err.column}", err.column, text) from None
    except _EmptyAtom as err:
        where, column = _where(text, err.token.line, err.token.column)
        raise LTLSyntaxError(f"empty quoted atom at {where}", column, text) from None


def _end_error(text: str) -> LTLSyntaxError:
    if not text.strip():
        return LTLSyntaxError("empty formula: unexpected end of formula", len(text) + 1, text)
    return LTLSyntaxError("unexpected end of formula", len(text) + 1, text)


# --- CleanUp prefix notation -------------------------------------------------------------------------
_CLEANUP_UNARY: Mapping[str, Callable[[Formula], Formula]] = {"F": Eventually, "G": Always, "!": Not}
_CLEANUP_BINARY: Mapping[str, Callable[[Formula, Formula], Formula]] = {"&": And, "|": Or}


def _parse_cleanup(text: str, atoms: Mapping[str, str]) -> Formula:
    tokens: list[tuple[str, int]] = []
    column = 0
    for piece in text.split():
        column = text.index(piece, column)
        tokens.append((piece, column + 1))
        column += len(piece)
    known_atoms = set(CLEANUP_ATOMS) | set(atoms)
    pos = 0

    def read() -> Formula:
        nonlocal pos
        if pos >= len(tokens):
            raise _end_error(text)
        token, col = tokens[pos]
        pos += 1
        if token in _CLEANUP_UNARY:
            return _CLEANUP_UNARY[token](read())
        if token in _CLEANUP_BINARY:
            left = read()
            return _CLEANUP_BINARY[token](left, read())
        if token in known_atoms:
            return Atom(token)
        raise LTLSyntaxError(f"unknown operator '{token}' at column {col}", col, text)

    try:
        result = read()
    except RecursionError:
        raise LTLSyntaxError("formula nested too deeply", 1, text) from None
    if pos < len(tokens):
        token, col = tokens[pos]
        raise LTLSyntaxError(f"unexpected '{token}' at column {col}", col, text)
    return result
