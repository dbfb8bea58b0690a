"""The last check every translator's answer passes: it keeps every place the grounding found and keeps out of
every place the instruction negates. A place named only in a permission ("feel free to pass through ph1")
is allowed, not required: a reading may leave it out, and may not ask to go there.

A translation that leaves out a place ("find ph0, ph1, ph2, ph3 and ph4" read as four of them) or turns a
prohibition into a visit ("ph0 and ph1 should never be visited" read as a route through them) is worse
than a refusal: the robot would do something nobody asked for. The negated places are grounding's
(`Slot.negated`: the one reading of negation cues, which knows prohibitions said after the places, "...
should never be visited", and that "never stop visiting" negates no place), with the places the grammar's
avoid words build formulas for (parser.avoided_places). The reverse holds too: a place the sentence plainly
asks to reach ("go to ph0") may not be forbidden by the reading, and no reading may forbid outright a place
nothing in the sentence negates: "begin at ph0 and end at ph1" is never "G !ph0", "go to ph0, ph1 is
off-limits" never "G !ph0". A negated number of visits ("no fewer than 3 visits to ph0") is read by the
count, not as keeping out of the place (`negation.counted_negations`). One exception: when grounding put no place under a negation but the sentence
does say to keep out ("never, at any point, go to ph0", "ph0 and ph1 : off limits, always", the
recogniser's cue words) and asks to reach no place, a bare prohibition of its places is what it says.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from clarinav.language.translate.lifting import LiftedInstruction, object_variants
from clarinav.language.translate.negation import counted_negations, negated_slots
from clarinav.language.translate.parser import avoided_places
from clarinav.language.translate.recognise import (
    permitted_places,
    says_to_keep_out,
    stated_goals,
)
from clarinav.ltl import Always, And, Atom, Eventually, Formula, FormulaTooComplexError, Not, Or, conj, nnf, to_dfa

if TYPE_CHECKING:
    from clarinav.language.grounding import Grounding
    from clarinav.world import World


def _kept_out(formula: Formula) -> frozenset[str]:
    return frozenset(node.arg.name for node in nnf(formula).subformulas()
                     if isinstance(node, Not) and isinstance(node.arg, Atom))


def _globally_avoided(formula: Formula) -> frozenset[str]:
    """Atoms a top-level conjunct "G !a" (or "G !(a | b)") keeps out of for ever."""
    parts = formula.args if isinstance(formula, And) else (formula,)
    found: set[str] = set()
    for part in parts:
        if isinstance(part, Always) and isinstance(part.arg, Not):
            inner = part.arg.arg
            atoms = inner.args if isinstance(inner, Or) else (inner,)
            found |= {a.name for a in atoms if isinstance(a, Atom)}
    return frozenset(found)


def _only_avoids(formula: Formula) -> bool:
    """Whether the formula is a bare prohibition: every top-level conjunct is "G !a" (or "G !(a | b)")."""
    parts = formula.args if isinstance(formula, And) else (formula,)
    return all(isinstance(part, Always) and isinstance(part.arg, Not) for part in parts)


def _requires(formula: Formula, places: tuple[str, ...], world: World) -> bool:
    """Whether every trace over the map's regions that satisfies `formula` enters one of `places`: the
    formula with "never enter them" added has no trace. "At most once" does not require a place; "F(a & F b)"
    requires both."""
    try:
        return to_dfa(And(formula, conj(*(Always(Not(Atom(p))) for p in places))), world.atoms).witness() is None
    except FormulaTooComplexError:
        return False


def _positive(formula: Formula) -> frozenset[str]:
    """Atoms that occur somewhere not negated (negation normal form)."""
    negated = {id(node.arg) for node in nnf(formula).subformulas() if isinstance(node, Not)}
    return frozenset(node.name for node in nnf(formula).subformulas()
                     if isinstance(node, Atom) and id(node) not in negated)


def _ends(formula: Formula, world: World) -> bool:
    """Whether `formula` has a finite trace: the DFA checks below mean something only then (an ongoing task,
    G F a & G F b, has none, as two places cannot both hold at the last step)."""
    try:
        return to_dfa(formula, world.atoms).witness() is not None
    except FormulaTooComplexError:
        return False


def _forbids(formula: Formula, places: tuple[str, ...], world: World) -> bool:
    """Whether no trace that satisfies `formula` ever enters any of `places` (for an ongoing task: whether
    they occur only negated)."""
    if not _ends(formula, world):
        return not set(places) & _positive(formula)
    try:
        return all(to_dfa(And(formula, Eventually(Atom(p))), world.atoms).witness() is None for p in places)
    except FormulaTooComplexError:
        return False


def _goes_to(formula: Formula, places: tuple[str, ...], world: World) -> bool:
    """Whether the reading requires entering one of `places` (for an ongoing task: whether one occurs
    not negated)."""
    if not _ends(formula, world):
        return bool(set(places) & _positive(formula))
    return _requires(formula, places, world)


def problem(formula: Formula, lifted: LiftedInstruction, world: World, keep_every_place: bool = True) -> str | None:
    """Why `formula` does not say what the instruction says about its places, or None when it does;
    `keep_every_place` False (dataset evaluations only) lets a reading leave a place out."""
    atoms = formula.atoms()
    missing = []
    permitted = permitted_places(lifted.lifted)
    for index, slot in enumerate(lifted.slots if keep_every_place else ()):
        if f"p{index}" in permitted:
            continue
        names = set(slot.ids) | {v for region in slot.ids for v in object_variants(region, world)}
        if not names & atoms:
            missing.append(slot.text)
    if missing:
        return f"the reading leaves out places the instruction names: {', '.join(missing)}"
    for index in sorted(int(atom[1:]) for atom in permitted) if keep_every_place else ():
        if index < len(lifted.slots) and _requires(formula, lifted.slots[index].ids, world):
            return f"the instruction only allows {lifted.slots[index].text}, but the reading asks to go there"
    kept_out = _kept_out(formula)
    counted = counted_negations(lifted)
    negated = (avoided_places(lifted.lifted) | negated_slots(lifted)) - counted
    for atom in sorted(permitted - negated) if keep_every_place else ():
        index = int(atom[1:])
        if index < len(lifted.slots) and set(lifted.slots[index].ids) <= _globally_avoided(formula):
            return f"the instruction only allows {lifted.slots[index].text}, but the reading forbids it"
    for atom in sorted(negated):
        index = int(atom[1:])
        if index >= len(lifted.slots):
            continue
        slot = lifted.slots[index]
        if not set(slot.ids) <= kept_out:
            return f"the instruction says to keep out of {slot.text}, but the reading does not"
    for atom in sorted(negated_slots(lifted) - counted) if keep_every_place else ():
        index = int(atom[1:])
        if index < len(lifted.slots) and _goes_to(formula, lifted.slots[index].ids, world):
            return f"the instruction only says to keep out of {lifted.slots[index].text}, but the reading goes there"
    prohibition = keep_every_place and not negated and _only_avoids(formula) and not stated_goals(lifted.lifted) \
        and says_to_keep_out(lifted.lifted)
    for index, slot in enumerate(lifted.slots) if keep_every_place and not prohibition else ():
        atom = f"p{index}"
        if atom in negated or atom in permitted or not set(slot.ids) & kept_out:
            continue
        if set(slot.ids) <= _globally_avoided(formula):
            return f"nothing in the instruction says to keep out of {slot.text}, but the reading does"
    for atom in sorted(stated_goals(lifted.lifted) - negated) if keep_every_place else ():
        index = int(atom[1:])
        slot = lifted.slots[index] if index < len(lifted.slots) else None
        if slot is not None and set(slot.ids) & kept_out and _forbids(formula, slot.ids, world):
            return f"the instruction asks to go to {slot.text}, but the reading forbids it"
    return None


def dropped_places(formula: Formula, grounding: Grounding, world: World) -> str | None:
    """Why a formula from any translator drops a place the grounding found in the instruction, or None: a
    place the map does not have cannot be in any formula (the robot must ask, not plan without it), and
    every place it does have must occur (one of its candidates, or the region with the object in it)."""
    unknown = [m.text for m in grounding.mentions if not m.candidates]
    if unknown:
        return "; ".join(f"no region called '{words}'" for words in unknown)
    atoms = formula.atoms()
    missing = [m.text for m in grounding.mentions
               if not {*m.candidates, *(v for region in m.candidates for v in object_variants(region, world))} & atoms]
    if missing:
        return f"the formula leaves out places the instruction names: {', '.join(missing)}"
    return None
