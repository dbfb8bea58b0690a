"""Mission commands written for this test only (data/patterns_unseen.jsonl, read by no model or rule file): every
pattern of the catalogue and combinations of them, in verbose, colloquial and several-sentence styles, on two
maps whose names are OpenStreetMap-like (digits, '&', '@', apostrophes, commas, dashes: data/patterns/
lakeshore_blvd.yaml, old_town_wharf.yaml). The whole shipped translator must read each one as its formula
(Spot equivalence over infinite traces); the known misses are strict xfails, so a fix shows up as a failure to
remove from the list. Whatever it answers, it never drops a place or enters a place the command forbids."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from clarinav.language.translate import EmbeddedTranslator, TranslationError
from clarinav.language.translate import patterns
from clarinav.language.translate.combinations import then
from clarinav.ltl import Atom, Formula, conj, to_spot
from clarinav.world import load_world

spot = pytest.importorskip("spot")
ROOT = Path(__file__).resolve().parents[3]
COMMANDS = [json.loads(line) for line in (ROOT / "data" / "patterns_unseen.jsonl").read_text("utf-8").splitlines()
            if line.strip()]
WORLDS = {name: load_world(ROOT / "data" / "patterns" / f"{name}.yaml") for name in {c["world"] for c in COMMANDS}}
TRANSLATOR = EmbeddedTranslator()

# Refused or misread today (line numbers of data/patterns_unseen.jsonl, from 1), each with the reason.
KNOWN_MISSES = {
    14: "ordered visit said with 'you may only enter b once you have been to a': refused (unsure)",
    15: "'get to b eventually, but not until after a': read as a sequenced visit",
    27: "'drop by a and b, switching back and forth': read as a fair patrol, not a fair visit",
    29: "'keep an eye on a and b: keep going back to both': refused",
    133: "'whenever a, go to b next, and keep patrolling c and d': refused (the negation check)",
}


def part_formula(part: dict) -> Formula:
    if part["pattern"] == "then":
        formula = then(part_formula(part["first"]), part_formula(part["next"]))
        assert formula is not None
        return formula
    return patterns.build(part["pattern"], [Atom(p) for p in part["places"]], part.get("count"))


def gold(command: dict) -> Formula:
    return conj(*(part_formula(p) for p in command["parts"]))


def avoided(part: dict) -> list[str]:
    return part["places"] if part["pattern"] == "global_avoidance" else []


@pytest.mark.parametrize("line", [
    pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=KNOWN_MISSES[n])) if n in KNOWN_MISSES else n
    for n in range(1, len(COMMANDS) + 1)])
def test_read_as_written(line: int) -> None:
    command = COMMANDS[line - 1]
    answer = TRANSLATOR.translate(command["text"], WORLDS[command["world"]])
    assert spot.are_equivalent(spot.formula(answer.ltl), spot.formula(to_spot(gold(command)))), (
        command["text"], answer.ltl, answer.translator)


@pytest.mark.parametrize("line", range(1, len(COMMANDS) + 1))
def test_no_place_dropped_and_no_prohibition_broken(line: int) -> None:
    command = COMMANDS[line - 1]
    try:
        answer = TRANSLATOR.translate(command["text"], WORLDS[command["world"]])
    except TranslationError:
        return  # a refusal asks; it plans nothing
    expected = gold(command)
    assert answer.formula.atoms() == expected.atoms(), (command["text"], answer.ltl)
    for place in (p for part in command["parts"] for p in avoided(part)):
        entering = spot.formula(f"({answer.ltl}) & F {place}")
        assert spot.translate(entering).is_empty(), (command["text"], answer.ltl, place)


def test_the_set_covers_every_pattern_on_both_maps() -> None:
    named = {p["pattern"] for c in COMMANDS for p in c["parts"]}
    assert set(patterns.PATTERNS) <= named | {"then"}
    assert set(WORLDS) == {"lakeshore_blvd", "old_town_wharf"}
    assert sum(len(c["parts"]) > 1 or c["parts"][0]["pattern"] == "then" for c in COMMANDS) >= 40
