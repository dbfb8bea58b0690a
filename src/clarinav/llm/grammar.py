"""Decoding constraints for LTL answers: a GBNF grammar over a map's region ids and JSON schemas.

The grammar admits Spot-syntax LTL over the given atoms only (F G X U R W M ! & | -> <-> true false and
parentheses), so a grammar-constrained model cannot name a region that does not exist. It is deliberately a
canonical subset of what Spot reads: letter operators U R W M are written with one space on each side (Spot
would read `aUb` as one atom), and at most one space separates other tokens, which keeps a sampler from
padding with blanks. Precedence is not encoded: the grammar decides which strings are formulas, and Spot
decides how they parse.
"""

from __future__ import annotations

import json
import re
from collections.abc import Sequence

ATOM_PATTERN = re.compile(r"^[a-z_][a-z0-9_]*$")
RESERVED_WORDS = frozenset({"true", "false", "xor"})
UNARY_OPERATORS = ("!", "F", "G", "X")
SYMBOL_OPERATORS = ("<->", "->", "&", "|")
LETTER_OPERATORS = ("U", "R", "W", "M")


def _checked_atoms(atoms: Sequence[str]) -> list[str]:
    if isinstance(atoms, str):
        raise TypeError("atoms must be a sequence of region ids, not one string")
    unique = sorted(set(atoms))
    if not unique:
        raise ValueError("an LTL grammar needs at least one atom")
    for atom in unique:
        if not isinstance(atom, str) or not ATOM_PATTERN.match(atom) or atom in RESERVED_WORDS:
            raise ValueError(f"{atom!r} cannot be an LTL atom: use lower-case letters, digits and '_', "
                             "starting with a letter, and none of true, false, xor")
    return unique


def _alternatives(words: Sequence[str]) -> str:
    return " | ".join(json.dumps(word) for word in words)


def ltl_formula_rules(atoms: Sequence[str], prefix: str = "ltl") -> list[str]:
    """GBNF rules defining `<prefix>-formula`, for embedding an LTL formula in a larger grammar."""
    names = {part: f"{prefix}-{part}" for part in ("formula", "unary", "primary", "binop", "atom", "ws")}
    return [
        f'{names["formula"]} ::= {names["unary"]} ({names["binop"]} {names["unary"]})*',
        (f'{names["binop"]} ::= {names["ws"]} ({_alternatives(SYMBOL_OPERATORS)}) {names["ws"]}'
         f' | " " ({_alternatives(LETTER_OPERATORS)}) " "'),
        (f'{names["unary"]} ::= ({_alternatives(UNARY_OPERATORS)}) {names["ws"]} {names["unary"]}'
         f' | {names["primary"]}'),
        (f'{names["primary"]} ::= {names["atom"]} | "true" | "false"'
         f' | "(" {names["ws"]} {names["formula"]} {names["ws"]} ")"'),
        f'{names["atom"]} ::= {_alternatives(_checked_atoms(atoms))}',
        f'{names["ws"]} ::= " "?',
    ]


def ltl_gbnf(atoms: Sequence[str]) -> str:
    """A GBNF grammar whose strings are exactly the (canonically spaced) LTL formulas over `atoms`."""
    return "\n".join(["root ::= ltl-formula", *ltl_formula_rules(atoms)]) + "\n"


def ltl_answer_schema() -> dict:
    """JSON schema of a structured translation answer: the formula and its English reading.

    It is strict-mode compatible (every property required, no others), as OpenAI's structured outputs demand.
    The formula itself cannot be pinned down by a JSON schema; check it with the LTL parser.
    """
    return {
        "type": "object",
        "properties": {
            "ltl": {"type": "string", "description": "the instruction as an LTL formula in Spot syntax"},
            "english": {"type": "string", "description": "the formula read back in plain English"},
        },
        "required": ["ltl", "english"],
        "additionalProperties": False,
    }


def ltl_answer_gbnf(atoms: Sequence[str]) -> str:
    """GBNF for the JSON answer `{"ltl": ..., "english": ...}` with the formula itself grammar-constrained.

    Formulas over lower-case atoms contain no quote or backslash, so they sit in a JSON string unescaped.
    """
    return "\n".join([
        (r'root ::= "{" ws "\"ltl\"" ws ":" ws "\"" ltl-formula "\"" ws "," ws "\"english\"" ws ":" ws'
         r' json-string ws "}"'),
        r'json-string ::= "\"" ([^"\\\x00-\x1f] | "\\" (["\\/bfnrt] | "u" [0-9a-fA-F]{4}))* "\""',
        r'ws ::= [ \t\n]{0,4}',
        *ltl_formula_rules(atoms),
    ]) + "\n"
