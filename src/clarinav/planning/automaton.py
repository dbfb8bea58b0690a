"""The formula's DFA as NumPy arrays indexed by (state, region), which the product search consumes."""

from __future__ import annotations

import numpy as np

from clarinav.ltl import DFA, Formula, to_dfa
from clarinav.planning.product_search import LetterAutomaton
from clarinav.world import World


def world_automaton(formula: Formula, world: World) -> tuple[DFA, LetterAutomaton]:
    """Build the DFA over the world's places (one place true at a time) and tabulate it per region:
    in any part of a place, that place's atom is the one true."""
    dfa = to_dfa(formula, world.atoms)
    return dfa, tabulate(dfa, world.ids, tuple(region.place for region in world.regions))


def tabulate(dfa: DFA, letters: tuple[str, ...], atoms: tuple[str, ...] | None = None) -> LetterAutomaton:
    """`table[q, r] = dfa.step(q, atoms[r])`, from the DFA's few letter classes (one row per state);
    column r is named `letters[r]` and reads the atom `atoms[r]` (default: its own name)."""
    by_class = np.array([[target for _, target in sorted(dfa.transitions_from(q).items())]
                         for q in range(dfa.num_states)], dtype=np.int64)
    atoms = letters if atoms is None else atoms
    class_of_letter = np.fromiter((dfa.class_of(atom) for atom in atoms), dtype=np.int64,
                                  count=len(atoms))
    table = by_class[:, class_of_letter]
    accepting = np.zeros(dfa.num_states, dtype=bool)
    accepting[list(dfa.accepting)] = True
    live = np.zeros(dfa.num_states, dtype=bool)
    live[list(dfa.live)] = True
    return LetterAutomaton(table=table, initial=int(dfa.initial), accepting=accepting, live=live,
                           column={letter: r for r, letter in enumerate(letters)})
