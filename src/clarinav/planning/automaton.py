"""The formula's DFA as NumPy arrays indexed by (state, region), which the product search consumes."""

from __future__ import annotations

import numpy as np

from clarinav.ltl import DFA, Formula, to_dfa
from clarinav.planning.labels import region_atoms
from clarinav.planning.product_search import LetterAutomaton
from clarinav.world import World


def world_automaton(formula: Formula, world: World) -> tuple[DFA, LetterAutomaton]:
    """Build the DFA over the world's region letters (one region true at a time) and tabulate it."""
    letters = region_atoms(world)
    dfa = to_dfa(formula, letters)
    return dfa, tabulate(dfa, letters, world.ids)


def tabulate(dfa: DFA, letters: tuple[str, ...], regions: tuple[str, ...] | None = None) -> LetterAutomaton:
    """`table[q, r] = dfa.step(q, letters[r])`, from the DFA's few letter classes (one row per state);
    column r is region `regions[r]` (default: the letters themselves)."""
    by_class = np.array([[target for _, target in sorted(dfa.transitions_from(q).items())]
                         for q in range(dfa.num_states)], dtype=np.int64)
    class_of_letter = np.fromiter((dfa.class_of(letter) for letter in letters), dtype=np.int64,
                                  count=len(letters))
    table = by_class[:, class_of_letter]
    accepting = np.zeros(dfa.num_states, dtype=bool)
    accepting[list(dfa.accepting)] = True
    live = np.zeros(dfa.num_states, dtype=bool)
    live[list(dfa.live)] = True
    return LetterAutomaton(table=table, initial=int(dfa.initial), accepting=accepting, live=live,
                           column={region: r for r, region in enumerate(regions or letters)})
