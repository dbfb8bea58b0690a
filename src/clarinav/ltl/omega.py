"""LTL on infinite traces of regions: the semantics of tasks that end and tasks that do not.

A robot's behaviour is an infinite sequence of regions. A task that ends is a finite trace w after which
the robot stays in its last region forever: the infinite trace w·last^ω. An ongoing task (patrolling,
trigger rules) is a lasso prefix·cycle^ω. Both are read with the standard LTL semantics; a step is a
move to another region (consecutive regions differ), except once the robot has stopped.

Two tools, each where it fits:

- **Tasks that end: our own LTLf engine, exactly.** `stop_formula(f)` is an LTLf formula whose finite
  models are exactly the traces w with w·last^ω |= f, so the fast DFA of `clarinav.ltl.to_dfa` (letter
  classes over 10,000 regions, O(1) steps) decides every task that ends. Why it is exact: from position
  n-1 on, the infinite trace is the constant word last^ω, on which every suffix is the same, so each
  temporal operator's range of positions k >= i can be cut to [i, n-1]; that is the LTLf reading of
  F, G, U, R, W, M unchanged. Only next differs at the last position (LTLf's strong X fails there, but
  on last^ω the next position looks like this one), so X f and N f become ``X f | (N false & f)``.
  Without X or N, `stop_formula(f)` is f itself.
- **Ongoing tasks: Spot's Büchi automata.** Finding a lasso needs an omega-automaton, and translating
  LTL to small Büchi automata well (simplification, degeneralisation, SCC pruning) is a research-grade
  job that Spot does and a hand-written tableau would do worse. Spot is imported only here and only
  when a lasso is needed, so `import clarinav` and tasks that end never pay for it. Spot's letters are
  sets of true atoms; a region makes exactly its own atom true, so the automaton's edges are evaluated
  once per letter class (one per atom of the formula, one for every other region) into a small
  transition table.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache

from .automaton import nnf
from .formula import (
    FALSE,
    Always,
    And,
    Atom,
    Constant,
    Eventually,
    Formula,
    Next,
    Not,
    Or,
    StrongRelease,
    Until,
    WeakNext,
    rebuild,
    to_spot,
)


def stop_formula(f: Formula) -> Formula:
    """The LTLf formula satisfied by exactly the finite traces w with w·last^ω |= f (module docstring)."""
    memo: dict[Formula, Formula] = {}

    def go(node: Formula) -> Formula:
        if node in memo:
            return memo[node]
        if isinstance(node, Next | WeakNext):
            inner = go(node.arg)
            result: Formula = Or(Next(inner), And(WeakNext(FALSE), inner))
        else:
            result = rebuild(node, [go(child) for child in node.children])
        memo[node] = result
        return result

    return go(f)


def can_end(f: Formula, alphabet: Iterable[str]) -> bool:
    """Whether some finite trace over the region letters of `alphabet`, followed by staying in its last
    region, satisfies `f`: the task can end (on a map that lets the robot drive that trace). When False,
    every plan for `f` is a lasso (patrolling, a rule that keeps demanding moves)."""
    from .automaton import to_dfa

    return not to_dfa(stop_formula(f), list(alphabet)).is_empty()


def has_next(f: Formula) -> bool:
    """Whether `f` uses X or N anywhere (only then does `stop_formula` change it)."""
    return any(isinstance(node, Next | WeakNext) for node in f.subformulas())


def ends_whenever_satisfiable(f: Formula) -> bool:
    """A sufficient syntactic test: if any infinite trace satisfies `f`, a prefix of it followed by
    staying in its last region does too, so a lasso never has to be searched for.

    True for co-safety formulas (in negation normal form only atoms, negated atoms, &, |, F, U, M, X and
    N, which on infinite traces is X:
    every model has a good prefix, and staying after it keeps the formula true), for G of a
    propositional formula (every letter of the trace satisfies it, the last one too), and for
    conjunctions and disjunctions of those.
    """
    def propositional(node: Formula) -> bool:
        return all(isinstance(sub, Atom | Constant | Not | And | Or) for sub in node.subformulas())

    def co_safe(node: Formula) -> bool:
        return all(isinstance(sub, Atom | Constant | Not | And | Or | Eventually | Until | StrongRelease
                                            | Next | WeakNext)
                   for sub in node.subformulas())

    def invariant(node: Formula) -> bool:
        return isinstance(node, Always) and propositional(node.arg)

    def ok(node: Formula) -> bool:
        if co_safe(node) or invariant(node):
            return True
        if isinstance(node, And):
            return all(co_safe(a) or invariant(a) for a in node.args)
        return isinstance(node, Or) and all(ok(a) for a in node.args)

    return ok(nnf(f))


def infinite_text(f: Formula) -> str:
    """`f` in Spot's LTL syntax. On infinite traces the strong and weak next coincide, so N becomes X."""
    def go(node: Formula) -> Formula:
        children = [go(child) for child in node.children]
        if isinstance(node, WeakNext):
            return Next(children[0])
        return rebuild(node, children)

    return to_spot(go(f))


@dataclass(frozen=True)
class Buchi:
    """A state-based Büchi automaton over region letters, tabulated by letter class.

    `letter_classes[c]` is the set of the formula's atoms a letter of class c makes true (one atom, or
    none for the class of every other region); `transitions` are (source, class, target) triples; a run
    is accepting iff it visits `accepting` states infinitely often. States are Spot's.
    """

    num_states: int
    initial: int
    accepting: frozenset[int]
    letter_classes: tuple[frozenset[str], ...]
    transitions: tuple[tuple[int, int, int], ...]

    def class_of(self, letter: str) -> int:
        """The class of a region letter: the class of its atom, or the class of "none of the atoms"."""
        single = frozenset((letter,))
        for index, atoms in enumerate(self.letter_classes):
            if atoms == single:
                return index
        return self.letter_classes.index(frozenset())


def to_buchi(f: Formula, alphabet: Iterable[str]) -> Buchi:
    """A Büchi automaton (Spot) accepting the infinite traces over the region letters of `alphabet`
    (exactly one true at a time) that satisfy `f`.

    It depends on the alphabet only through which of f's atoms it holds and whether it holds other
    letters, so it is remembered by those (a server plans the same patrols on the same maps often).
    """
    letters = set(alphabet)
    atoms = tuple(a for a in sorted(f.atoms()) if a in letters)
    return _translate(f, atoms, len(atoms) < len(letters))


@lru_cache(maxsize=256)
def _translate(f: Formula, atoms: tuple[str, ...], others: bool) -> Buchi:
    """Spot's translation, with its "low" optimisation level: on the mission patterns it gives automata
    of the same size or one state larger than "high" at 1/10 to 1/100 of the time (a five-visit count
    with two patrolled places: 33 states either way, about 1 ms against 120 ms)."""
    with warnings.catch_warnings():     # Spot's SWIG bindings warn about their own types on import
        warnings.simplefilter("ignore", DeprecationWarning)
        import spot
        import buddy  # installed by spottl; importable once spot is

    classes = [frozenset((a,)) for a in atoms]
    if others:
        classes.append(frozenset())
    automaton = spot.translate(spot.formula(infinite_text(f)), "buchi", "sbacc", "deterministic", "low")
    dictionary = automaton.get_dict()
    propositions = [p.ap_name() for p in automaton.ap()]
    cubes = []
    for true_atoms in classes:
        cube = " & ".join(_spot_literal(p, p in true_atoms) for p in propositions) or "1"
        cubes.append(spot.formula_to_bdd(spot.formula(cube), dictionary, automaton))
    transitions = []
    for source in range(automaton.num_states()):
        for edge in automaton.out(source):
            for index, cube in enumerate(cubes):
                if buddy.bdd_and(edge.cond, cube) != buddy.bddfalse:
                    transitions.append((source, index, int(edge.dst)))
    accepting = frozenset(s for s in range(automaton.num_states()) if automaton.state_is_accepting(s))
    return Buchi(num_states=automaton.num_states(), initial=int(automaton.get_init_state_number()),
                 accepting=accepting, letter_classes=tuple(classes), transitions=tuple(sorted(set(transitions))))


def _spot_literal(proposition: str, true: bool) -> str:
    quoted = '"' + proposition.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return quoted if true else f"!{quoted}"


def lasso_word(prefix: Sequence[str], cycle: Sequence[str], atoms: Iterable[str]) -> str:
    """The infinite trace prefix·cycle^ω (cycle empty: the last region forever) as a Spot word over
    `atoms`, each letter a full cube (its region's atom true, every other false), for `spot.parse_word`."""
    names = sorted(set(atoms))

    def letter(region: str) -> str:
        return " & ".join(_spot_literal(a, a == region) for a in names) or "1"

    loop = list(cycle) or [prefix[-1]]
    head = "; ".join(letter(r) for r in prefix)
    body = "; ".join(letter(r) for r in loop)
    return f"{head}; cycle{{{body}}}" if head else f"cycle{{{body}}}"
