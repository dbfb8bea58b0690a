"""clarinav.ltl: linear temporal logic on finite traces (LTLf), our own pure-Python engine, and (in
`clarinav.ltl.omega`) the infinite-trace reading the planner uses, with Spot for Büchi automata.

What it offers: `parse` (Spot-style infix, CleanUp prefix notation, Drone infix), an immutable hashable
AST (`Formula` and its node classes), `to_spot` (text that `parse` reads back), `simplify`, `evaluate`
(direct trace semantics), `to_dfa` (a minimal complete DFA) and `equivalent` (with a shortest
counterexample). See docs/ltl.md for the syntax, the semantics and measured timings.

Why hand-written rather than Spot or ltlf2dfa: the issue asks for a pure-Python module of our own, and
the alternatives fit the navigation problem badly.

- Spot is a large C++ library; it reads LTLf only by encoding it into LTL with an extra "alive"
  proposition and builds omega-automata. For finite traces it is a test-only oracle here (the tests
  compare both ways); `clarinav.ltl.omega` uses it, lazily, for tasks that never end.
- Spot and ltlf2dfa (which also needs the external MONA binary) model letters as sets of true
  propositions, i.e. 2^AP valuations. A robot is in exactly one region at a time, so a letter here is a
  region id, and a world can have 10,000 regions. Encoding that as 10,000 propositions plus a
  mutual-exclusion constraint is hopeless for them; here letters that make the same atoms of the
  formula true form one class (for region ids: one class per region the formula names, and one for all
  others), the automaton is built over those few classes, and `DFA.step` maps a letter to its class with
  one dict look-up, so the planner's product search pays O(1) per move.

Semantics (the reading of ``spot.from_ltlf``, with ``X`` written for the strong next): a trace
w0..w(n-1) has n >= 1 letters; an atom holds at i iff the letter w_i makes it true (a ``str`` letter
makes exactly that atom true, a ``frozenset`` letter the atoms it holds); ``X f`` holds at i iff i+1 < n
and f holds at i+1; ``N f`` (weak next) iff i+1 >= n or f at i+1; ``F``, ``G``, ``U``, ``R``, ``W``, ``M``
range over positions i..n-1; a trace satisfies f iff f holds at position 0. Spot itself writes the strong
next ``X[!]`` (also accepted here) and reads a plain ``X`` as the weak one: `to_spot(f, spot_ltlf=True)`
writes text in that convention for Spot.
"""

from __future__ import annotations

from .automaton import DFA, Equivalence, FormulaTooComplexError, LetterClass, equivalent, nnf, to_dfa
from .formula import (
    FALSE,
    TRUE,
    Always,
    And,
    Atom,
    Constant,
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
    conj,
    disj,
    quote_atom,
    rebuild,
    rename_atoms,
    to_spot,
)
from .parse import CLEANUP_ATOMS, LTLSyntaxError, Syntax, parse
from .semantics import Letter, evaluate, letter_atoms
from .simplify import simplify

__all__ = [
    "CLEANUP_ATOMS",
    "DFA",
    "FALSE",
    "TRUE",
    "Always",
    "And",
    "Atom",
    "Constant",
    "Equiv",
    "Equivalence",
    "Eventually",
    # the syntax tree
    "Formula",
    "FormulaTooComplexError",
    "Implies",
    "LTLSyntaxError",
    "Letter",
    "LetterClass",
    "Next",
    "Not",
    "Or",
    "Release",
    "StrongRelease",
    "Syntax",
    "Until",
    "WeakNext",
    "WeakUntil",
    "Xor",
    "conj",
    "disj",
    "equivalent",
    "evaluate",
    "letter_atoms",
    "nnf",
    # reading and writing
    "parse",
    "quote_atom",
    "rebuild",
    "rename_atoms",
    # transformations and semantics
    "simplify",
    # automata
    "to_dfa",
    "to_spot",
]
