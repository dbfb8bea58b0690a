"""Mission-pattern wordings with slots (data/pattern_wordings.jsonl) rendered as lifted training sentences.

A wording is a command with slots for places and counts ("visit {B}, but only after {A}"; "stop by {P} at
most {T}"), written by several writers in different styles (data/README.md). Rendering fills the place slots
with placeholders numbered by first mention, as `lifting.lift_instruction` numbers grounded places, so a
rendered sentence looks exactly like what the translator sees at run time; the label is the pattern and the
mission order of the placeholders.

Slots: `{L}` a list of places in mission order; `{A}` .. `{D}` single places (the 1st .. 4th of the mission
order, or the two roles of a pair pattern); `{P}` the place of a counting pattern (`{A}` in older wordings);
`{N}` `{D}` `{T}` the count in words, digits, and as "once" / "twice" / "three times" (in counting patterns
`{D}` is the digits, elsewhere the 4th place).
"""

from __future__ import annotations

import random
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from clarinav.datasets.jsonl import read_jsonl
from clarinav.errors import InputError
from clarinav.ltl import patterns
from clarinav.resources import data_file

WORDINGS_FILE = "pattern_wordings.jsonl"
SLOT = re.compile(r"\{([A-Z])\}")
LETTERS = "ABCD"
NUMBER_WORDS = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five"}
TIMES_WORDS = {1: "once", 2: "twice", 3: "three times", 4: "four times", 5: "five times"}
LIST_SIZES = {"visit": (1, 5), "patrolling": (1, 5), "global_avoidance": (1, 5)}  # other list patterns: 2 to 5
DEFAULT_LIST_SIZES = (2, 5)


@dataclass(frozen=True)
class Wording:
    pattern: str
    wording: str
    writer: str
    split: str = "train"


@dataclass(frozen=True)
class Rendered:
    """A lifted training sentence: `order` gives the placeholders in mission order ("ph1", "ph0")."""

    lifted: str
    pattern: str
    order: tuple[str, ...]
    count: int | None
    writer: str


def load_wordings(path: Path | None = None) -> list[Wording]:
    """Every wording of the file; a line that is not a valid wording is an InputError naming the file and line."""
    wordings = []
    for where, record in read_jsonl(path or data_file(WORDINGS_FILE), "wordings file"):
        if record.get("pattern") not in patterns.PATTERNS or not isinstance(record.get("wording"), str):
            raise InputError("not a wording of a catalogue pattern", where)
        wordings.append(Wording(record["pattern"], record["wording"], record.get("writer", ""),
                                record.get("split", "train")))
    return wordings


def _list(tokens: Sequence[str], rng: random.Random) -> str:
    if len(tokens) == 1:
        return tokens[0]
    joiner = rng.choice((" and ", " , and ", " , "))
    return " , ".join(tokens[:-1]) + joiner + tokens[-1]


def render(wording: Wording, rng: random.Random) -> Rendered | None:
    """One lifted sentence of the wording, with a random list length and count; None when the wording
    does not fit its pattern's slots."""
    pattern = patterns.PATTERNS[wording.pattern]
    slots = SLOT.findall(wording.wording)
    count = rng.randint(1, patterns.MAX_COUNT) if pattern.kind == "count" else None
    numbers = {"N": NUMBER_WORDS.get(count or 0, ""), "T": TIMES_WORDS.get(count or 0, "")}
    if pattern.kind == "count":
        numbers["D"] = str(count)
        places = {"P", "A"} & set(slots)
        if len(places) != 1 or not {"N", "D", "T"} & set(slots):
            return None
    elif "L" in slots:
        if set(slots) & set(LETTERS):
            return None
        low, high = LIST_SIZES.get(wording.pattern, DEFAULT_LIST_SIZES)
    else:
        letters = [letter for letter in LETTERS if letter in slots]
        if not letters or pattern.kind == "pair" and letters != ["A", "B"]:
            return None
    mission: dict[str, str] = {}  # role in mission order ("A", "L2") -> placeholder
    pieces, cursor = [], 0
    for match in SLOT.finditer(wording.wording):
        name = match.group(1)
        pieces.append(wording.wording[cursor:match.start()])
        cursor = match.end()
        if name in numbers and (pattern.kind == "count" or name != "D"):
            pieces.append(numbers[name])
        elif name == "L":
            if not any(role.startswith("L") for role in mission):
                size = rng.randint(low, high)
                for i in range(size):
                    mission[f"L{i}"] = f"ph{len(mission)}"
            pieces.append(_list([mission[f"L{i}"] for i in range(sum(r.startswith("L") for r in mission))], rng))
        else:
            if name not in mission:
                mission[name] = f"ph{len(mission)}"
            pieces.append(mission[name])
    pieces.append(wording.wording[cursor:])
    order = tuple(mission[role] for role in sorted(mission))  # L0 < L1 < ...; A < B < C < D
    return Rendered(" ".join("".join(pieces).split()), wording.pattern, order, count, wording.writer)


def rendered_examples(wordings: Iterable[Wording], per_wording: int = 3, seed: int = 0) -> list[Rendered]:
    """`per_wording` renderings of each wording (different list lengths and counts), seeded."""
    rng = random.Random(seed)
    rendered = []
    for wording in wordings:
        for _ in range(per_wording):
            example = render(wording, rng)
            if example is not None:
                rendered.append(example)
    return rendered
