"""Mission commands written for this test only, read by no model or rule file: every pattern of the catalogue and
combinations of them, in verbose, colloquial and several-sentence styles. data/patterns_unseen.jsonl is on two maps
whose names are OpenStreetMap-like (digits, '&', '@', apostrophes, commas, dashes: data/patterns/lakeshore_blvd.yaml,
old_town_wharf.yaml); data/patterns_clauses.jsonl (session 10: ordered against sequenced visits, bound delay said
with "now" / "next", strict visits and sequences said over several sentences, combinations; terse, polite,
colloquial and radio styles) on a warehouse and a museum of long names (northgate_warehouse.yaml,
halvorsen_museum.yaml); data/patterns_followups.jsonl (session 11: a visit beside a rule that shares or does not
share its place, ordered against strictly ordered visits, counts in lists and as "x2", a later sentence that makes the
task ongoing, errands over several sentences). The whole shipped translator must read each one as its formula (Spot equivalence over
infinite traces); the known misses are strict xfails, so a fix shows up as a failure to remove from the list.
Whatever it answers, it never drops a place or enters a place the command forbids. (data/patterns_clauses_check.jsonl
and data/patterns_followups_check.jsonl, written with them and kept unread while the code was changed, are scored by
benchmarks/unseen_missions.py.)"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from clarinav.language.translate import EmbeddedTranslator, TranslationError
from clarinav.ltl import patterns
from clarinav.language.translate.combination_wordings import part_formula
from clarinav.ltl import Atom, Formula, conj, to_spot
from clarinav.world import load_world

spot = pytest.importorskip("spot")
ROOT = Path(__file__).resolve().parents[3]
FILES = ("patterns_unseen.jsonl", "patterns_clauses.jsonl", "patterns_followups.jsonl")
COMMANDS = {(name, n): json.loads(line) for name in FILES
            for n, line in enumerate((ROOT / "data" / name).read_text("utf-8").splitlines(), start=1) if line.strip()}
WORLDS = {name: load_world(ROOT / "data" / "patterns" / f"{name}.yaml") for name in {c["world"] for c in COMMANDS.values()}}
TRANSLATOR = EmbeddedTranslator()

# Refused or misread today (file and line number, from 1), each with the reason.
KNOWN_MISSES = {
    ("patterns_unseen.jsonl", 14): "ordered visit said with 'you may only enter b once you have been to a': refused (unsure)",
    ("patterns_unseen.jsonl", 15): "'get to b eventually, but not until after a': read as a sequenced visit",
    ("patterns_unseen.jsonl", 27): "'drop by a and b, switching back and forth': read as a fair patrol, not a fair visit",
    ("patterns_unseen.jsonl", 29): "'keep an eye on a and b: keep going back to both': refused",
    ("patterns_unseen.jsonl", 133): "'whenever a, go to b next, and keep patrolling c and d': refused (the negation check)",
    ("patterns_clauses.jsonl", 9): "'a before b, and b must not be entered ahead of a; both need a visit': read as a strict visit",
    ("patterns_unseen.jsonl", 100): "'go to b at the very next step after every visit to a, and never enter b otherwise': "
                                    "read as an ordered visit",
    ("patterns_followups.jsonl", 8): "'a, then b, one visit each and b never before a': refused",
    ("patterns_followups.jsonl", 20): "'Pick up a map at a. Then drop by b. Once that's done, c.': refused",
}
LINES = [pytest.param(key, id=f"{key[0]}:{key[1]}",
                      marks=[pytest.mark.xfail(strict=True, reason=KNOWN_MISSES[key])] if key in KNOWN_MISSES else [])
         for key in COMMANDS]


def gold(command: dict) -> Formula:
    """The command's formula: the conjunction of its parts' (the combination wordings' schema) over the map's places."""
    atoms = {place.id: Atom(place.id) for place in WORLDS[command["world"]].places}
    return conj(*(part_formula(part, atoms) for part in command["parts"]))


def avoided(part: dict) -> list[str]:
    return part["places"] if part["pattern"] == "global_avoidance" else []


@pytest.mark.parametrize("key", LINES)
def test_read_as_written(key: tuple[str, int]) -> None:
    command = COMMANDS[key]
    answer = TRANSLATOR.translate(command["text"], WORLDS[command["world"]])
    assert spot.are_equivalent(spot.formula(answer.ltl), spot.formula(to_spot(gold(command)))), (
        command["text"], answer.ltl, answer.translator)


@pytest.mark.parametrize("key", [pytest.param(key, id=f"{key[0]}:{key[1]}") for key in COMMANDS])
def test_no_place_dropped_and_no_prohibition_broken(key: tuple[str, int]) -> None:
    command = COMMANDS[key]
    try:
        answer = TRANSLATOR.translate(command["text"], WORLDS[command["world"]])
    except TranslationError:
        return  # a refusal asks; it plans nothing
    expected = gold(command)
    assert answer.formula.atoms() == expected.atoms(), (command["text"], answer.ltl)
    for place in (p for part in command["parts"] for p in avoided(part)):
        entering = spot.formula(f"({answer.ltl}) & F {place}")
        assert spot.translate(entering).is_empty(), (command["text"], answer.ltl, place)


@pytest.mark.parametrize("name", FILES[:2])  # patterns_followups.jsonl is about chosen readings, not every pattern
def test_each_set_covers_every_pattern(name: str) -> None:
    commands = [c for (file, _), c in COMMANDS.items() if file == name]
    named = {p["pattern"] for c in commands for p in c["parts"]}
    assert set(patterns.PATTERNS) <= named | {"then"}
    assert sum(len(c["parts"]) > 1 or c["parts"][0]["pattern"] == "then" for c in commands) >= 15
