"""Combination wordings with slots (data/combination_wordings.jsonl): commands that ask for several mission
patterns at once, and the formula each means.

A line is `{"parts": [PART, ...], "wording", "writer"}`; a PART is `{"pattern", "places", "count"?}` over the
slots `{A}` .. `{E}` (places in the pattern's mission order, as in pattern_wordings.jsonl), or `{"pattern":
"then", "first": PART, "next": PART}`: the first part done, then the next. The command means every part at
once. `formula` builds it over any atoms, with the catalogue's templates (patterns.py) and the composition of
combinations.py for "then", so the gold of a benchmark and the translator's answer use one definition of
"then" while the reading of each part is checked independently.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from clarinav.datasets.jsonl import read_jsonl
from clarinav.errors import InputError
from clarinav.ltl import patterns
from clarinav.language.translate.combinations import then
from clarinav.ltl import Formula, conj
from clarinav.resources import data_file

COMBINATIONS_FILE = "combination_wordings.jsonl"
SLOT = re.compile(r"\{([A-E])\}")


@dataclass(frozen=True)
class CombinationWording:
    parts: tuple[dict[str, Any], ...]
    wording: str
    writer: str

    @property
    def slots(self) -> tuple[str, ...]:
        """The wording's slots in order of first mention."""
        return tuple(dict.fromkeys(SLOT.findall(self.wording)))

    @property
    def size(self) -> int:
        """How many single patterns the command states (a "then" counts its two)."""
        return sum(2 if part["pattern"] == "then" else 1 for part in self.parts)


def _check_part(part: object, where: str) -> set[str]:
    """The slots a part uses; InputError naming `where` when it is not a valid part."""
    if not isinstance(part, dict) or "pattern" not in part:
        raise InputError(f"{where}: a part is an object with a 'pattern'")
    if part["pattern"] == "then":
        return _check_part(part.get("first"), f"{where}.first") | _check_part(part.get("next"), f"{where}.next")
    pattern = patterns.PATTERNS.get(part["pattern"])
    if pattern is None:
        raise InputError(f"{where}: unknown pattern '{part['pattern']}'")
    places = part.get("places")
    if not isinstance(places, list) or not places or not all(isinstance(p, str) and len(p) == 1 for p in places):
        raise InputError(f"{where}: 'places' is a list of slot letters")
    if pattern.kind == "pair" and len(places) != 2 or pattern.kind == "count" and len(places) != 1:
        raise InputError(f"{where}: {pattern.name} takes {2 if pattern.kind == 'pair' else 1} place(s)")
    if pattern.kind == "count" and not (isinstance(part.get("count"), int) and 1 <= part["count"] <= patterns.MAX_COUNT):
        raise InputError(f"{where}: {pattern.name} needs a 'count' from 1 to {patterns.MAX_COUNT}")
    return set(places)


def load_combination_wordings(path: Path | None = None) -> list[CombinationWording]:
    """Every line of the file; a line that is not valid is an InputError naming the file, line and field."""
    path = path or data_file(COMBINATIONS_FILE)
    wordings = []
    for location, record in read_jsonl(path, "combination wordings file"):
        where = f"{path}, line {location.line}"
        parts = record.get("parts")
        if not isinstance(parts, list) or not parts or not isinstance(record.get("wording"), str):
            raise InputError(f"{where}: a line has 'parts' (a list) and 'wording' (text)")
        used = set().union(*(_check_part(part, f"{where}, field 'parts[{n}]'") for n, part in enumerate(parts)))
        said = set(SLOT.findall(record["wording"]))
        if used != said:
            raise InputError(f"{where}, field 'wording': slots {sorted(said)} but the parts use {sorted(used)}")
        wordings.append(CombinationWording(tuple(parts), record["wording"], str(record.get("writer", path.stem))))
    return wordings


def part_formula(part: Mapping[str, Any], places: Mapping[str, Formula]) -> Formula:
    """One part's formula, with `places` giving each slot letter's atom."""
    if part["pattern"] == "then":
        first, following = part_formula(part["first"], places), part_formula(part["next"], places)
        done = then(first, following)
        if done is None:
            raise InputError(f"'then' after {part['first']['pattern']}, a task that does not end with a visit")
        return done
    return patterns.build(part["pattern"], [places[p] for p in part["places"]], part.get("count"))


def formula(wording: CombinationWording, places: Mapping[str, Formula]) -> Formula:
    """What the command means: the conjunction of its parts."""
    return conj(*(part_formula(part, places) for part in wording.parts))


def lifted(wording: CombinationWording) -> str:
    """The wording with its slots as placeholders numbered by first mention, as lifting numbers places."""
    order = {slot: n for n, slot in enumerate(wording.slots)}
    return SLOT.sub(lambda m: f"ph{order[m.group(1)]}", wording.wording)

