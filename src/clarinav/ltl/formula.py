"""The LTL abstract syntax tree: immutable, hashable formulas, and their Spot-syntax printer.

Every node is a frozen dataclass. Hashes are computed once, at construction, so formulas can be used as
dictionary keys and set members cheaply (the DFA construction does this a lot). `And` and `Or` are n-ary
and flatten nested operands of the same kind: ``And(a, And(b, c)) == And(a, b, c)``, which is also what
the parser builds for ``a & b & c``. They keep their operands' order and duplicates; `simplify` removes
duplicates.

`str(f)` is `to_spot(f)`: text that `parse` reads back to an equal formula, with as few parentheses as
the precedence rules allow.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass

__all__ = [
    "FALSE",
    "TRUE",
    "Always",
    "And",
    "Atom",
    "Constant",
    "Equiv",
    "Eventually",
    "Formula",
    "Implies",
    "Next",
    "Not",
    "Or",
    "Release",
    "StrongRelease",
    "Until",
    "WeakNext",
    "WeakUntil",
    "Xor",
    "conj",
    "disj",
    "rename_atoms",
    "to_spot",
]


class Formula:
    """Base of all LTL formula nodes (see the subclasses). Immutable and hashable."""

    __slots__ = ("_hash",)
    _hash: int

    # --- structure -------------------------------------------------------------------------------
    @property
    def children(self) -> tuple[Formula, ...]:
        """The direct subformulas, left to right."""
        return ()

    def _key(self) -> tuple:
        """The constructor arguments: `type(self)(*self._key()) == self`."""
        raise NotImplementedError  # pragma: no cover - every subclass overrides it

    def subformulas(self) -> Iterator[Formula]:
        """Every node of the tree, this one first (pre-order, repeats included)."""
        stack: list[Formula] = [self]
        while stack:
            node = stack.pop()
            yield node
            stack.extend(reversed(node.children))

    def atoms(self) -> frozenset[str]:
        """The names of the atomic propositions that occur in the formula."""
        return frozenset(node.name for node in self.subformulas() if isinstance(node, Atom))

    @property
    def size(self) -> int:
        """The number of nodes of the tree (an atom has size 1, ``a U b`` size 3)."""
        return sum(1 for _ in self.subformulas())

    # --- identity --------------------------------------------------------------------------------
    def __hash__(self) -> int:
        return self._hash

    def __eq__(self, other: object) -> bool:
        if self is other:
            return True
        if type(other) is not type(self):
            return NotImplemented if not isinstance(other, Formula) else False
        if self._hash != other._hash:  # type: ignore[attr-defined]
            return False
        return self._key() == other._key()  # type: ignore[attr-defined]

    def __reduce__(self):  # pickling re-runs the constructor, which recomputes the (salted) hash
        return (type(self), self._key())

    def _set(self, **values: object) -> None:
        for name, value in values.items():
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_hash", hash((type(self).__name__, *self._key())))

    # --- convenience -----------------------------------------------------------------------------
    def __str__(self) -> str:
        return to_spot(self)

    def __and__(self, other: Formula) -> Formula:
        return And(self, other)

    def __or__(self, other: Formula) -> Formula:
        return Or(self, other)

    def __invert__(self) -> Formula:
        return Not(self)


def _check(value: object) -> Formula:
    if not isinstance(value, Formula):
        raise TypeError(f"expected a Formula, got {type(value).__name__}: {value!r}")
    return value


@dataclass(frozen=True, eq=False, slots=True)
class Atom(Formula):
    """An atomic proposition; in navigation, "the robot is in region `name`"."""

    name: str

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"an atom's name must be a non-empty string, got {self.name!r}")
        self._set()

    def _key(self) -> tuple:
        return (self.name,)


@dataclass(frozen=True, eq=False, slots=True)
class Constant(Formula):
    """`true` or `false`."""

    value: bool

    def __post_init__(self) -> None:
        if not isinstance(self.value, bool):
            raise TypeError(f"a Constant holds a bool, got {self.value!r}")
        self._set()

    def _key(self) -> tuple:
        return (self.value,)


TRUE = Constant(True)
FALSE = Constant(False)


@dataclass(frozen=True, eq=False, slots=True)
class _Unary(Formula):
    arg: Formula

    def __post_init__(self) -> None:
        _check(self.arg)
        self._set()

    @property
    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)

    def _key(self) -> tuple:
        return (self.arg,)


@dataclass(frozen=True, eq=False, slots=True)
class Not(_Unary):
    """Negation ``!arg``."""


@dataclass(frozen=True, eq=False, slots=True)
class Next(_Unary):
    """Strong next ``X arg``: there is a next position and `arg` holds there."""


@dataclass(frozen=True, eq=False, slots=True)
class WeakNext(_Unary):
    """Weak next ``N arg``: this is the last position, or `arg` holds at the next one."""


@dataclass(frozen=True, eq=False, slots=True)
class Eventually(_Unary):
    """``F arg``: `arg` holds now or at some later position."""


@dataclass(frozen=True, eq=False, slots=True)
class Always(_Unary):
    """``G arg``: `arg` holds now and at every later position (up to the last)."""


@dataclass(frozen=True, eq=False, slots=True)
class _Binary(Formula):
    left: Formula
    right: Formula

    def __post_init__(self) -> None:
        _check(self.left)
        _check(self.right)
        self._set()

    @property
    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)

    def _key(self) -> tuple:
        return (self.left, self.right)


@dataclass(frozen=True, eq=False, slots=True)
class Until(_Binary):
    """``left U right``: `right` holds at some position from now on, and `left` at every one before it."""


@dataclass(frozen=True, eq=False, slots=True)
class Release(_Binary):
    """``left R right``: `right` holds up to and including the first position where `left` holds
    (or to the end if there is none)."""


@dataclass(frozen=True, eq=False, slots=True)
class WeakUntil(_Binary):
    """``left W right``: ``left U right`` or ``G left``."""


@dataclass(frozen=True, eq=False, slots=True)
class StrongRelease(_Binary):
    """``left M right``: ``right U (left & right)``."""


@dataclass(frozen=True, eq=False, slots=True)
class Implies(_Binary):
    """``left -> right``."""


@dataclass(frozen=True, eq=False, slots=True)
class Equiv(_Binary):
    """``left <-> right``."""


@dataclass(frozen=True, eq=False, slots=True)
class Xor(_Binary):
    """``left xor right``."""


@dataclass(frozen=True, eq=False, slots=True, init=False)
class _NAry(Formula):
    args: tuple[Formula, ...]

    def __init__(self, *args: Formula | tuple[Formula, ...] | list[Formula]) -> None:
        if len(args) == 1 and isinstance(args[0], (tuple, list)):
            args = tuple(args[0])
        flat: list[Formula] = []
        for arg in args:
            if type(arg) is type(self):
                flat.extend(arg.args)  # type: ignore[union-attr]
            else:
                flat.append(_check(arg))
        if len(flat) < 2:
            raise ValueError(
                f"{type(self).__name__} needs at least two operands (got {len(flat)}); use conj()/disj() for any number"
            )
        self._set(args=tuple(flat))

    @property
    def children(self) -> tuple[Formula, ...]:
        return self.args

    def _key(self) -> tuple:
        return self.args

    def __repr__(self) -> str:  # matches the constructor: And(a, b, c)
        return f"{type(self).__name__}({', '.join(map(repr, self.args))})"


@dataclass(frozen=True, eq=False, slots=True, init=False, repr=False)
class And(_NAry):
    """Conjunction of two or more operands: ``And(a, b, c)`` or ``And((a, b, c))``; nested `And`s flatten."""


@dataclass(frozen=True, eq=False, slots=True, init=False, repr=False)
class Or(_NAry):
    """Disjunction of two or more operands; nested `Or`s flatten."""


def conj(*args: Formula) -> Formula:
    """The conjunction of any number of formulas: `TRUE` for none, the formula itself for one."""
    if not args:
        return TRUE
    return args[0] if len(args) == 1 else And(*args)


def disj(*args: Formula) -> Formula:
    """The disjunction of any number of formulas: `FALSE` for none, the formula itself for one."""
    if not args:
        return FALSE
    return args[0] if len(args) == 1 else Or(*args)


def rebuild(node: Formula, children: tuple[Formula, ...] | list[Formula]) -> Formula:
    """A node of the same kind as `node` over new children (`node` itself for atoms and constants)."""
    if not node.children:
        return node
    if tuple(children) == node.children:
        return node
    return type(node)(*children)


def rename_atoms(f: Formula, mapping: Mapping[str, str]) -> Formula:
    """`f` with every atom ``a`` replaced by ``mapping[a]`` (atoms not in `mapping` are kept)."""
    memo: dict[Formula, Formula] = {}

    def go(node: Formula) -> Formula:
        if node in memo:
            return memo[node]
        if type(node) is Atom:
            result: Formula = Atom(mapping.get(node.name, node.name))  # type: ignore[attr-defined]
        else:
            result = rebuild(node, [go(child) for child in node.children])
        memo[node] = result
        return result

    return go(_check(f))


# --- printing ------------------------------------------------------------------------------------
# Binding strength, loosest first. Same level for -> and <-> (right-associative, as in Spot); | and &
# are n-ary; xor is left-associative; U R W M are right-associative; prefix operators bind tightest.
_IFF, _OR, _XOR, _AND, _BIN, _UNARY, _PRIMARY = range(1, 8)

_BARE_ATOM = re.compile(r"[a-z][a-z0-9_]*\Z")
KEYWORDS = frozenset({"true", "false", "xor"})
_BINARY_SYMBOL = {Until: "U", Release: "R", WeakUntil: "W", StrongRelease: "M"}
_IFF_SYMBOL = {Implies: "->", Equiv: "<->"}


def quote_atom(name: str) -> str:
    """An atom as the Spot-style parser reads it: bare if it looks like ``[a-z][a-z0-9_]*`` and is not
    a keyword, otherwise in double quotes with ``\\`` and ``"`` escaped by a backslash."""
    if _BARE_ATOM.match(name) and name not in KEYWORDS:
        return name
    return '"' + name.replace("\\", "\\\\").replace('"', '\\"') + '"'


def to_spot(f: Formula, *, spot_ltlf: bool = False) -> str:
    """Spot-style text for `f` with minimal parentheses; `parse(to_spot(f)) == f`.

    Our `X` is the strong next of LTLf and `N` the weak next. Spot's own LTLf reading
    (`spot.from_ltlf`) takes a plain ``X`` as the *weak* next and writes the strong one ``X[!]``; with
    ``spot_ltlf=True`` the text is written that way (strong ``X[!]``, weak ``X``), for handing to Spot.
    That text reads back through `parse` the same except that a weak next becomes a strong one, so it is
    only for Spot.
    """
    return _show(_check(f), spot_ltlf)[0]


def _wrap(part: tuple[str, int], need: bool) -> str:
    return f"({part[0]})" if need else part[0]


def _show(f: Formula, spot_ltlf: bool) -> tuple[str, int]:
    kind = type(f)
    if kind is Atom:
        return quote_atom(f.name), _PRIMARY  # type: ignore[attr-defined]
    if kind is Constant:
        return ("true" if f.value else "false"), _PRIMARY  # type: ignore[attr-defined]
    if isinstance(f, _Unary):
        inner = _show(f.arg, spot_ltlf)
        if kind is Not:
            symbol = "!"
        elif kind is Next:
            symbol = "X[!]" if spot_ltlf else "X"
        elif kind is WeakNext:
            symbol = "X" if spot_ltlf else "N"
        elif kind is Eventually:
            symbol = "F"
        else:
            symbol = "G"
        if inner[1] < _UNARY:
            return f"{symbol}({inner[0]})", _UNARY
        separator = "" if symbol == "!" else " "
        return f"{symbol}{separator}{inner[0]}", _UNARY
    if isinstance(f, _NAry):
        level, symbol = (_AND, " & ") if kind is And else (_OR, " | ")
        parts = [_show(a, spot_ltlf) for a in f.args]
        return symbol.join(_wrap(part, part[1] <= level) for part in parts), level
    assert isinstance(f, _Binary)
    left, right = _show(f.left, spot_ltlf), _show(f.right, spot_ltlf)
    if kind in _BINARY_SYMBOL:  # right-associative
        return f"{_wrap(left, left[1] <= _BIN)} {_BINARY_SYMBOL[kind]} {_wrap(right, right[1] < _BIN)}", _BIN
    if kind is Xor:  # left-associative
        return f"{_wrap(left, left[1] < _XOR)} xor {_wrap(right, right[1] <= _XOR)}", _XOR
    return f"{_wrap(left, left[1] <= _IFF)} {_IFF_SYMBOL[kind]} {_wrap(right, right[1] < _IFF)}", _IFF
