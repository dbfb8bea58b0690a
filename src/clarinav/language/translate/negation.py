"""Negation in translation, as grounding reads it: a place grounding put under a negation is kept out of.

Grounding is the one reader of negation cues (`clarinav.language.grounding.negation`, with the cue words of
`clarinav.language.text`): it flags each mention inside the scope of "avoid", "never", "don't", "steer clear
of", or of a prohibition said after it ("a detour to X should be excluded"), and knows which nouns are not
places ("any interaction with", "a detour to"). Lifting carries the flag on each slot (`Slot.negated`), and
the translator uses it twice:

- `unread_negations`: the negated places no reading of the lifted sentence keeps out of, because its words
  are outside the translator's phrasebook ("avoid any interaction with ph0", "make no detour through ph0");
- `as_avoidance`: the lifted sentence with each clause about such places said plainly ("avoid ph0"), which the
  grammar reads; the final check (validation.py) refuses a reading that does not keep them out.
"""

from __future__ import annotations

import re

from clarinav.language.translate.lifting import LiftedInstruction

_PLACE = re.compile(r"\bph(\d+)\b")
# Clause boundaries of a lifted sentence: punctuation and the words that join clauses.
_CLAUSES = re.compile(r"(\s*[,.;:!?]\s*|\s+(?:but|while|whilst|and then|then|and|just|so|though|however|or)\s+)",
                      re.IGNORECASE)


def negated_slots(lifted: LiftedInstruction) -> frozenset[str]:
    """Lifted atoms ('p0', ...) of the places grounding says to keep out of."""
    return frozenset(f"p{index}" for index, slot in enumerate(lifted.slots) if slot.negated)


# A negation of a number of visits: "no fewer than 3 visits to ph0", "don't visit ph0 more than twice", "no
# more and no less than 4 times".
_COUNTED = re.compile(r"\b(?:no|not|never|nor|t)\b(?:\s+\w+){0,6}?\s+(?:fewer|less|more|over|above|under|below"
                      r"|exceed\w*)\b|\b(?:more|fewer|less) (?:or|nor|and) (?:no )?(?:fewer|less|more)\b",
                      re.IGNORECASE)


def counted_negations(lifted: LiftedInstruction) -> frozenset[str]:
    """The negated places whose negation is of a number of visits ("no fewer than 3 visits to ph0", "keep
    visiting ph0, and do not go to ph1 more than once"): in a one-place sentence, or in a clause of its own
    (`combinations.split`) that names that place alone. The count is the translator's reading of it
    (`mission_model.read_count` turns "no fewer than 3" into at least 3), so the place is not kept out of for
    good."""
    from clarinav.language.translate.combinations import split
    from clarinav.language.translate.mission_model import read_count

    negated = negated_slots(lifted)
    if not negated:
        return frozenset()
    clauses = [lifted.lifted] if len(lifted.slots) == 1 else [p.lifted for p in split(lifted.lifted)]
    counted = set()
    for clause in clauses:
        places = {f"p{m.group(1)}" for m in _PLACE.finditer(clause)}
        if (len(places) == 1 and places <= negated and _COUNTED.search(clause.replace("'", " "))
                and read_count(clause, "exact_restricted_avoidance") is not None):
            counted |= places
    return frozenset(counted)


def unread_negations(lifted: LiftedInstruction, read: frozenset[str]) -> frozenset[str]:
    """The negated places (lifted atoms) missing from `read`, the translator's own reading of the sentence's
    negations."""
    return negated_slots(lifted) - read


def as_avoidance(lifted: LiftedInstruction, unread: frozenset[str]) -> str | None:
    """The lifted sentence with each clause that names only places of `unread` replaced by "avoid" and those
    places ("go to ph0 and make no detour through ph1" -> "go to ph0 and avoid ph1"); None when no clause
    is only about them (a negated place said together with a goal is left to the readings as they are)."""
    pieces = _CLAUSES.split(lifted.lifted)
    changed = False
    for n in range(0, len(pieces), 2):
        atoms = [f"p{m.group(1)}" for m in _PLACE.finditer(pieces[n])]
        if atoms and set(atoms) <= unread:
            pieces[n] = "avoid " + " and ".join(f"ph{atom[1:]}" for atom in dict.fromkeys(atoms))
            changed = True
    return " ".join("".join(pieces).split()) if changed else None
