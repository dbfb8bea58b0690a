"""Equivalence-preserving simplification (LTLf reading), bottom-up and deterministic.

Each rule makes the formula smaller, so rewriting stops. The rules, with x, y any formulas:

- constants: ``!true = false``; ``x & true = x``, ``x & false = false`` (and dually for ``|``);
  ``X false = false``, ``N true = true``; ``F``/``G`` of a constant is that constant; for U R W M and
  -> <-> xor, every case with a constant operand (``true U y = F y``, ``false R y = G y``,
  ``x W false = G x``, ``x M true = F x``, ``x -> false = !x``, ``false <-> y = !y``, ...).
- double negation ``!!x = x``.
- ``&``/``|``: flattening, idempotence (the first of equal operands is kept, order is kept),
  complements (``x & !x = false``, ``x | !x = true``), absorption (``x & (x | y) = x``,
  ``x | (x & y) = x``).
- ``F F x = F x``, ``G G x = G x``, ``F(x U y) = F y``, ``G(x R y) = G y``.
- ``x U x = x`` (and for R W M), ``x -> x = true``, ``x <-> x = true``, ``x xor x = false``.

Note ``X true`` is *not* true in LTLf (it says "this is not the last position"), nor is ``N false``
false. Operand order is never changed, so the result reads like the input.
"""

from __future__ import annotations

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
    rebuild,
)

__all__ = ["simplify"]


def simplify(f: Formula) -> Formula:
    """An equivalent formula, usually smaller, never larger (see the module doc for the rules)."""
    memo: dict[Formula, Formula] = {}

    def go(node: Formula) -> Formula:
        hit = memo.get(node)
        if hit is None:
            hit = memo[node] = _rewrite(rebuild(node, [go(c) for c in node.children]))
        return hit

    return go(f)


def _neg(x: Formula) -> Formula:
    """!x, simplified at the top."""
    return _rewrite(Not(x))


def _rewrite(f: Formula) -> Formula:
    """Apply the rules at the root of `f`, whose children are already simplified."""
    kind = type(f)
    if kind is Atom or kind is Constant:
        return f
    if kind is Not:
        arg = f.arg  # type: ignore[attr-defined]
        if type(arg) is Constant:
            return FALSE if arg.value else TRUE
        if type(arg) is Not:
            return arg.arg
        return f
    if kind is And or kind is Or:
        return _junction(f)
    if kind is Next:
        return FALSE if f.arg == FALSE else f  # type: ignore[attr-defined]
    if kind is WeakNext:
        return TRUE if f.arg == TRUE else f  # type: ignore[attr-defined]
    if kind is Eventually or kind is Always:
        arg = f.arg  # type: ignore[attr-defined]
        if type(arg) is Constant or type(arg) is kind:
            return arg
        if kind is Eventually and type(arg) is Until:
            return _rewrite(Eventually(arg.right))
        if kind is Always and type(arg) is Release:
            return _rewrite(Always(arg.right))
        return f
    x, y = f.left, f.right  # type: ignore[attr-defined]
    if kind is Until:
        if y == TRUE or y == FALSE or x == FALSE or x == y:
            return y
        if x == TRUE:
            return _rewrite(Eventually(y))
    elif kind is Release:
        if y == TRUE or y == FALSE or x == TRUE or x == y:
            return y
        if x == FALSE:
            return _rewrite(Always(y))
    elif kind is WeakUntil:
        if y == TRUE or x == FALSE or x == y:
            return y
        if x == TRUE:
            return TRUE
        if y == FALSE:
            return _rewrite(Always(x))
    elif kind is StrongRelease:
        if y == FALSE or x == TRUE or x == y:
            return y
        if x == FALSE:
            return FALSE
        if y == TRUE:
            return _rewrite(Eventually(x))
    elif kind is Implies:
        if x == TRUE or y == TRUE:
            return y
        if x == FALSE or x == y:
            return TRUE
        if y == FALSE:
            return _neg(x)
    elif kind is Equiv or kind is Xor:
        agree = kind is Equiv  # the formula says "x and y agree"
        if x == y:
            return TRUE if agree else FALSE
        for const, other in ((x, y), (y, x)):
            if type(const) is Constant:
                return other if const.value == agree else _neg(other)  # type: ignore[attr-defined]
    return f


def _junction(f: Formula) -> Formula:
    """Constant folding, idempotence, complements and absorption for an And or an Or."""
    is_and = type(f) is And
    unit, zero = (TRUE, FALSE) if is_and else (FALSE, TRUE)
    dual = Or if is_and else And
    operands: list[Formula] = []
    seen: set[Formula] = set()
    for arg in f.children:
        if arg == zero:
            return zero
        if arg == unit or arg in seen:
            continue
        seen.add(arg)
        operands.append(arg)
    for arg in operands:
        if _complement(arg) in seen:
            return zero
    # Absorption: x & (x | y) = x. Drop a dual operand one of whose operands is also an operand here.
    kept = [arg for arg in operands if not (type(arg) is dual and any(inner in seen for inner in arg.children))]
    if len(kept) == len(f.children) and all(a is b for a, b in zip(kept, f.children)):
        return f
    return conj(*kept) if is_and else disj(*kept)


def _complement(f: Formula) -> Formula:
    return f.arg if type(f) is Not else Not(f)  # type: ignore[attr-defined]
