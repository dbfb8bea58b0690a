"""The formula's DFA as NumPy arrays indexed by (state, region), which the product search consumes."""

from __future__ import annotations

import numpy as np

from clarinav.ltl import DFA, Formula, to_dfa
from clarinav.planning.product_search import LetterAutomaton
from clarinav.world import World


def world_automaton(formula: Formula, world: World) -> tuple[DFA, LetterAutomaton]:
    """Build the DFA over the world's regions (one region true at a time) and tabulate it."""
    ids = world.ids
    dfa = to_dfa(formula, ids)
    return dfa, tabulate(dfa, ids)


def tabulate(dfa: DFA, letters: tuple[str, ...]) -> LetterAutomaton:
    """`table[q, r] = dfa.step(q, letters[r])`, from the DFA's few letter classes (one row per state)."""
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
                           column={letter: r for r, letter in enumerate(letters)})
