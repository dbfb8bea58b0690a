"""LTLf to a minimal complete DFA, by formula progression over letter classes.

Construction
------------
1. The formula is put in negation normal form (NNF): negation only on atoms, with the LTLf dualities
   (``!X f = N !f``, ``!(f U g) = !f R !g``, ``!(f W g) = !f M !g``, ``!F f = G !f``); ``->``, ``<->`` and
   ``xor`` are expanded.
2. A state of the construction is a positive Boolean combination of *obligations* (NNF subformulas that
   are not ``&``/``|``/constants) that must hold at the current position, kept in a canonical
   disjunctive normal form: a set of cubes, each cube a set of obligations, with subsumed cubes removed.
   Sets make it canonical modulo associativity, commutativity and idempotence of ``&`` and ``|``;
   constants fold away (``true`` is the set holding the empty cube, ``false`` the empty set). Every
   obligation is a subformula of the NNF, so there are finitely many states.
3. Reading a letter from such a state gives two things (the LTLf expansion laws, e.g.
   ``f U g = g | (f & X(f U g))``): whether the state holds at this position *if it is the last one*
   (strong ``X`` fails there, weak ``N`` holds, ``G f`` holds iff ``f`` does), and the state that must
   hold at the next position otherwise. A DFA state is the pair (obligations, "accept if the trace ended
   here"); the initial state is (formula, False), since the empty trace is not a trace.
4. Moore partition refinement makes the DFA minimal; states are renumbered breadth-first from the
   initial state (0), following letter classes in order, so the result is deterministic.

Letter classes
--------------
Letters that make the same atoms *of the formula* true behave identically, so the automaton is built over
classes, not letters. For ``str`` letters (region ids, one true at a time) there is one class per atom of
the formula that is in the alphabet, plus one class for every other letter ("no atom of the formula is
true"), if there is any. For ``frozenset`` letters the class is the letter's intersection with the
formula's atoms. `DFA.step` maps a letter to its class with one dict look-up and then reads a table, so a
10,000-region alphabet costs one pass to build the dict and nothing per step.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from clarinav.errors import InputError

from .formula import (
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
)
from .semantics import Letter

__all__ = ["DFA", "Equivalence", "FormulaTooComplexError", "LetterClass", "equivalent", "nnf", "to_dfa"]

_Cube = frozenset  # frozenset[Formula]: a conjunction of obligations
_DNF = frozenset  # frozenset[_Cube]: a disjunction of cubes
_TOP: _DNF = frozenset((frozenset(),))
_BOT: _DNF = frozenset()


# --- negation normal form ----------------------------------------------------------------------------
def nnf(f: Formula) -> Formula:
    """An equivalent formula in negation normal form over ``! (on atoms) & | X N U R W M F G``."""
    memo: dict[tuple[Formula, bool], Formula] = {}

    def go(g: Formula, neg: bool) -> Formula:
        key = (g, neg)
        hit = memo.get(key)
        if hit is not None:
            return hit
        kind = type(g)
        if kind is Atom:
            out: Formula = Not(g) if neg else g
        elif kind is Constant:
            out = Constant(g.value != neg)  # type: ignore[attr-defined]
        elif kind is Not:
            out = go(g.arg, not neg)  # type: ignore[attr-defined]
        elif kind is And or kind is Or:
            parts = [go(c, neg) for c in g.children]
            out = (Or if (kind is And) == neg else And)(*parts)
        elif kind in _DUAL:
            dual = _DUAL[kind] if neg else kind
            out = dual(*(go(c, neg) for c in g.children))
        elif kind is Implies:
            a, b = g.children
            out = And(go(a, False), go(b, True)) if neg else Or(go(a, True), go(b, False))
        elif kind is Equiv or kind is Xor:
            a, b = g.children
            same = (kind is Equiv) != neg  # the formula says "a and b agree"
            if same:
                out = Or(And(go(a, False), go(b, False)), And(go(a, True), go(b, True)))
            else:
                out = Or(And(go(a, False), go(b, True)), And(go(a, True), go(b, False)))
        else:  # pragma: no cover
            raise TypeError(f"not a formula node: {g!r}")
        memo[key] = out
        return out

    return go(f, False)


_DUAL = {
    Next: WeakNext,
    WeakNext: Next,
    Eventually: Always,
    Always: Eventually,
    Until: Release,
    Release: Until,
    WeakUntil: StrongRelease,
    StrongRelease: WeakUntil,
}


# --- canonical DNF of obligations --------------------------------------------------------------------
def _minimal(cubes: Iterable[frozenset]) -> _DNF:
    """The cubes that contain no other cube (absorption: ``x | (x & y) = x``)."""
    kept: list[frozenset] = []
    for cube in sorted(set(cubes), key=len):
        if not any(k <= cube for k in kept):
            kept.append(cube)
    return frozenset(kept)


def _or(a: _DNF, b: _DNF) -> _DNF:
    if not a or b == _TOP:
        return b
    if not b or a == _TOP:
        return a
    return _minimal(a | b)


def _and(a: _DNF, b: _DNF) -> _DNF:
    if not a or not b:
        return _BOT
    if a == _TOP:
        return b
    if b == _TOP:
        return a
    return _minimal(x | y for x in a for y in b)


class _Builder:
    """Expansion of NNF obligations over the letter classes of one formula (memoised)."""

    def __init__(self, class_atoms: Sequence[frozenset[str]]) -> None:
        self.class_atoms = class_atoms
        self._expand_memo: dict[tuple[Formula, int], tuple[bool, _DNF]] = {}
        self._dnf_memo: dict[Formula, _DNF] = {}

    def dnf(self, g: Formula) -> _DNF:
        hit = self._dnf_memo.get(g)
        if hit is not None:
            return hit
        kind = type(g)
        if kind is Constant:
            out = _TOP if g.value else _BOT  # type: ignore[attr-defined]
        elif kind is And:
            out = _TOP
            for c in g.children:
                out = _and(out, self.dnf(c))
        elif kind is Or:
            out = _BOT
            for c in g.children:
                out = _or(out, self.dnf(c))
        else:
            out = frozenset((frozenset((g,)),))
        self._dnf_memo[g] = out
        return out

    def expand(self, g: Formula, ci: int) -> tuple[bool, _DNF]:
        """(does g hold at a last position reading class ci, what must hold at the next position)."""
        key = (g, ci)
        hit = self._expand_memo.get(key)
        if hit is not None:
            return hit
        kind = type(g)
        if kind is Atom or kind is Not:  # NNF: Not only wraps an atom
            true = (g.name if kind is Atom else g.arg.name) in self.class_atoms[ci]  # type: ignore[attr-defined]
            value = true if kind is Atom else not true
            out = (value, _TOP if value else _BOT)
        elif kind is Constant:
            out = (g.value, _TOP if g.value else _BOT)  # type: ignore[attr-defined]
        elif kind is And or kind is Or:
            parts = [self.expand(c, ci) for c in g.children]
            if kind is And:
                nxt = _TOP
                for _, n in parts:
                    nxt = _and(nxt, n)
                out = (all(a for a, _ in parts), nxt)
            else:
                nxt = _BOT
                for _, n in parts:
                    nxt = _or(nxt, n)
                out = (any(a for a, _ in parts), nxt)
        elif kind is Next:
            out = (False, self.dnf(g.arg))  # type: ignore[attr-defined]
        elif kind is WeakNext:
            out = (True, self.dnf(g.arg))  # type: ignore[attr-defined]
        else:
            me = frozenset((frozenset((g,)),))
            if kind is Eventually or kind is Always:
                a, n = self.expand(g.arg, ci)  # type: ignore[attr-defined]
                out = (a, _or(n, me) if kind is Eventually else _and(n, me))
            else:
                al, nl = self.expand(g.left, ci)  # type: ignore[attr-defined]
                ar, nr = self.expand(g.right, ci)  # type: ignore[attr-defined]
                if kind is Until:  # g | (f & X(f U g))
                    out = (ar, _or(nr, _and(nl, me)))
                elif kind is WeakUntil:  # g | (f & N(f W g))
                    out = (ar or al, _or(nr, _and(nl, me)))
                elif kind is Release:  # g & (f | N(f R g))
                    out = (ar, _and(nr, _or(nl, me)))
                elif kind is StrongRelease:  # g & (f | X(f M g))
                    out = (ar and al, _and(nr, _or(nl, me)))
                else:  # pragma: no cover - NNF has no other node kinds
                    raise TypeError(f"not an NNF node: {g!r}")
        self._expand_memo[key] = out
        return out

    def step(self, state: _DNF, ci: int) -> tuple[bool, _DNF]:
        accept = False
        nxt = _BOT
        for cube in state:
            cube_accept = True
            cube_next = _TOP
            for obligation in cube:
                a, n = self.expand(obligation, ci)
                cube_accept = cube_accept and a
                cube_next = _and(cube_next, n)
                if not cube_accept and not cube_next:
                    break
            accept = accept or cube_accept
            nxt = _or(nxt, cube_next)
        return accept, nxt


# --- the automaton -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class LetterClass:
    """Letters of the alphabet that the formula cannot tell apart."""

    index: int
    atoms: frozenset[str]
    """The formula's atoms that every letter of the class makes true (empty: none of them)."""
    letters: tuple[Letter, ...]
    """The class's letters, in alphabet order."""

    @property
    def representative(self) -> Letter:
        """The first letter of the class (used in witnesses and counterexamples)."""
        return self.letters[0]


class DFA:
    """A minimal complete DFA over an alphabet of letters, stored over letter classes.

    States are ``0 .. num_states-1``; ``initial`` is 0 and never accepting (traces are non-empty).
    ``letter_classes[i]`` tells which letters class ``i`` stands for; ``step`` works on letters,
    ``step_class`` and ``transitions_from`` on class indices.
    """

    __slots__ = ("_class_of", "_table", "accepting", "alphabet", "atoms", "initial", "letter_classes", "live")

    def __init__(
        self,
        *,
        alphabet: tuple[Letter, ...],
        atoms: frozenset[str],
        letter_classes: tuple[LetterClass, ...],
        class_of: dict[Letter, int],
        table: tuple[tuple[int, ...], ...],
        initial: int,
        accepting: frozenset[int],
    ) -> None:
        self.alphabet = alphabet
        self.atoms = atoms
        self.letter_classes = letter_classes
        self._class_of = class_of
        self._table = table
        self.initial = initial
        self.accepting = accepting
        self.live = _co_reachable(table, accepting)

    @property
    def num_states(self) -> int:
        return len(self._table)

    def class_of(self, letter: Letter) -> int:
        """The index of the letter's class. ValueError if the letter is not in the alphabet."""
        try:
            return self._class_of[letter]
        except (KeyError, TypeError):
            raise ValueError(f"letter {letter!r} is not in this automaton's alphabet") from None

    def step(self, state: int, letter: Letter) -> int:
        """The state after reading `letter` in `state` (O(1): a dict look-up and a table read)."""
        try:
            return self._table[state][self._class_of[letter]]
        except (KeyError, TypeError):
            raise ValueError(f"letter {letter!r} is not in this automaton's alphabet") from None

    def step_class(self, state: int, letter_class: int) -> int:
        """The state after reading any letter of class `letter_class` in `state`."""
        return self._table[state][letter_class]

    def transitions_from(self, state: int) -> Mapping[int, int]:
        """``{class index: next state}`` for every letter class: the moves out of `state`."""
        return dict(enumerate(self._table[state]))

    def run(self, trace: Iterable[Letter], state: int | None = None) -> int:
        """The state reached from `state` (default: the initial state) after reading `trace`."""
        current = self.initial if state is None else state
        for letter in trace:
            current = self.step(current, letter)
        return current

    def accepts(self, trace: Sequence[Letter]) -> bool:
        """True iff `trace` is non-empty and accepted (an empty trace is never accepted)."""
        return self.run(trace) in self.accepting

    def is_empty(self) -> bool:
        """True iff no non-empty trace is accepted (every state of a minimal DFA is reachable)."""
        return not self.accepting

    def witness(self) -> tuple[Letter, ...] | None:
        """A shortest accepted trace (each letter its class's first letter), or None if there is none."""
        if not self.accepting:
            return None
        parent: dict[int, tuple[int, int]] = {self.initial: (-1, -1)}
        queue = deque([self.initial])
        while queue:
            state = queue.popleft()
            for ci, target in enumerate(self._table[state]):
                if target in parent:
                    continue
                parent[target] = (state, ci)
                if target in self.accepting:
                    path: list[Letter] = []
                    node = target
                    while parent[node][0] != -1:
                        node, cls = parent[node]
                        path.append(self.letter_classes[cls].representative)
                    return tuple(reversed(path))
                queue.append(target)
        return None  # pragma: no cover - accepting states of a minimal DFA are reachable

    def to_hoa(self, alive: str = "alive") -> str:
        """The DFA in the HOA format, in Spot's LTLf encoding (what ``spot.from_ltlf`` produces).

        A finite trace w0..w(n-1) becomes the infinite word ``alive&w0 ... alive&w(n-1) (!alive)^omega``;
        each letter class is labelled by the valuation of the formula's atoms it stands for, accepting
        states step on ``!alive`` into an accepting sink. Spot reads this with ``spot.automaton(text)``.
        """
        atoms = sorted(self.atoms)
        if alive in self.atoms:
            raise ValueError(f"the 'alive' proposition {alive!r} is also an atom of the formula")
        names = " ".join(_hoa_string(name) for name in [alive, *atoms])
        sink = self.num_states
        lines = [
            "HOA: v1",
            f"States: {self.num_states + 1}",
            f"Start: {self.initial}",
            f"AP: {len(atoms) + 1} {names}",
            "acc-name: Buchi",
            "Acceptance: 1 Inf(0)",
            "properties: trans-labels explicit-labels state-acc deterministic",
            "--BODY--",
        ]
        labels = []
        for cls in self.letter_classes:
            literals = ["0"] + [(str(i + 1) if a in cls.atoms else f"!{i + 1}") for i, a in enumerate(atoms)]
            labels.append("&".join(literals))
        for state, row in enumerate(self._table):
            lines.append(f"State: {state}")
            lines.extend(f"[{labels[ci]}] {target}" for ci, target in enumerate(row))
            if state in self.accepting:
                lines.append(f"[!0] {sink}")
        lines += [f"State: {sink} {{0}}", f"[!0] {sink}", "--END--"]
        return "\n".join(lines) + "\n"

    def __repr__(self) -> str:
        return (
            f"DFA(num_states={self.num_states}, classes={len(self.letter_classes)}, "
            f"letters={len(self.alphabet)}, accepting={sorted(self.accepting)})"
        )


def _hoa_string(name: str) -> str:
    return '"' + name.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _co_reachable(table: Sequence[Sequence[int]], accepting: frozenset[int]) -> frozenset[int]:
    """States from which an accepting state is reachable (accepting states included)."""
    preds: list[list[int]] = [[] for _ in table]
    for state, row in enumerate(table):
        for target in row:
            preds[target].append(state)
    seen = set(accepting)
    queue = deque(accepting)
    while queue:
        for p in preds[queue.popleft()]:
            if p not in seen:
                seen.add(p)
                queue.append(p)
    return frozenset(seen)


def _classify(
    alphabet: Iterable[Letter], atoms: frozenset[str]
) -> tuple[tuple[Letter, ...], dict[Letter, int], list[frozenset[str]], list[list[Letter]]]:
    """Deduplicate the alphabet and group its letters by the formula atoms they make true."""
    single = {a: frozenset((a,)) for a in atoms}
    none: frozenset[str] = frozenset()
    class_of: dict[Letter, int] = {}
    index_of_key: dict[frozenset[str], int] = {}
    keys: list[frozenset[str]] = []
    members: list[list[Letter]] = []
    for letter in alphabet:
        if letter in class_of:
            continue
        if isinstance(letter, str):
            key = single.get(letter, none)
        elif isinstance(letter, frozenset):
            key = letter & atoms
        else:
            raise TypeError(f"a letter is a str or a frozenset of str, got {type(letter).__name__}: {letter!r}")
        ci = index_of_key.get(key)
        if ci is None:
            ci = index_of_key[key] = len(keys)
            keys.append(key)
            members.append([])
        class_of[letter] = ci
        members[ci].append(letter)
    return tuple(class_of), class_of, keys, members


class FormulaTooComplexError(InputError):
    """The formula's automaton would exceed the state budget (formulas can come from an LLM)."""


def to_dfa(f: Formula, alphabet: Iterable[Letter], *, max_states: int = 10_000) -> DFA:
    """The minimal complete DFA accepting exactly the non-empty traces over `alphabet` that satisfy `f`.

    `alphabet` is a sequence of letters (``str`` region ids and/or ``frozenset`` of true atoms); its
    order fixes the numbering of letter classes and so of states. Duplicates are ignored.
    `FormulaTooComplexError` if the construction passes `max_states` states before minimisation (ten
    unordered visits, ``F a & F b & ...``, need about 2,000 and take about a second).
    """
    if not isinstance(f, Formula):
        raise TypeError(f"to_dfa() needs a Formula, got {type(f).__name__}")
    atoms = f.atoms()
    letters, class_of, keys, members = _classify(alphabet, atoms)
    builder = _Builder(keys)
    num_classes = len(keys)

    # Explore the Moore machine whose states are (obligations, accept-if-the-trace-ended-here).
    start = (builder.dnf(nnf(f)), False)
    ids: dict[tuple[_DNF, bool], int] = {start: 0}
    order: list[tuple[_DNF, bool]] = [start]
    rows: dict[_DNF, list[tuple[_DNF, bool]]] = {}
    table: list[list[int]] = []
    i = 0
    while i < len(order):
        obligations = order[i][0]
        successors = rows.get(obligations)
        if successors is None:
            successors = rows[obligations] = [
                (n, a) for a, n in (builder.step(obligations, ci) for ci in range(num_classes))
            ]
        row = []
        for target in successors:
            tid = ids.get(target)
            if tid is None:
                if len(order) >= max_states:
                    raise FormulaTooComplexError(
                        f"the automaton for {f} needs more than {max_states} states; simplify the request"
                    )
                tid = ids[target] = len(order)
                order.append(target)
            row.append(tid)
        table.append(row)
        i += 1
    accepting = [key[1] for key in order]
    min_table, min_initial, min_accepting = _minimise(table, accepting, num_classes)
    classes = tuple(LetterClass(ci, keys[ci], tuple(members[ci])) for ci in range(num_classes))
    return DFA(
        alphabet=letters,
        atoms=atoms,
        letter_classes=classes,
        class_of=class_of,
        table=min_table,
        initial=min_initial,
        accepting=min_accepting,
    )


def _minimise(
    table: list[list[int]], accepting: list[bool], num_classes: int
) -> tuple[tuple[tuple[int, ...], ...], int, frozenset[int]]:
    """Moore partition refinement, then breadth-first renumbering from state 0 (the initial state)."""
    n = len(table)
    block = [1 if accepting[s] else 0 for s in range(n)]
    count = len(set(block))
    while True:
        signatures: dict[tuple, int] = {}
        new_block = [
            signatures.setdefault((block[s], *(block[t] for t in table[s])), len(signatures)) for s in range(n)
        ]
        if len(signatures) == count:
            break
        block, count = new_block, len(signatures)
    # One representative per block; renumber blocks in breadth-first order from the initial state.
    representative: dict[int, int] = {}
    for s in range(n):
        representative.setdefault(block[s], s)
    number = {block[0]: 0}
    queue = deque([block[0]])
    out_rows: list[tuple[int, ...]] = []
    out_accepting = []
    while queue:
        b = queue.popleft()
        s = representative[b]
        row = []
        for ci in range(num_classes):
            tb = block[table[s][ci]]
            if tb not in number:
                number[tb] = len(number)
                queue.append(tb)
            row.append(number[tb])
        out_rows.append(tuple(row))
        if accepting[s]:
            out_accepting.append(number[b])
    return tuple(out_rows), 0, frozenset(out_accepting)


# --- equivalence -------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Equivalence:
    """The verdict of `equivalent`: a shortest trace on which the formulas differ, if they do."""

    equivalent: bool
    counterexample: tuple[Letter, ...] | None = None

    def __bool__(self) -> bool:
        return self.equivalent


def equivalent(f: Formula, g: Formula, alphabet: Iterable[Letter]) -> Equivalence:
    """Whether `f` and `g` agree on every non-empty trace over `alphabet`, with a shortest
    counterexample (a trace one of them accepts and the other rejects) when they do not."""
    witness = to_dfa(Xor(f, g), alphabet).witness()
    return Equivalence(witness is None, witness)
