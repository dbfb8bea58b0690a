"""Build data/patterns.jsonl: mission-pattern commands (our own wordings) on the maps of data/patterns/ and
two example worlds, each labelled with its pattern, its places in mission order and its LTL formula.

Each wording below is a command with slots: {L} a list of places, {A} {B} single places, {N} a number of
visits said in words, {D} the same number in digits. Wordings are split in two: "dev" wordings were used
to write the recogniser's rules, "test" wordings were written apart and are only scored (tests and
`benchmarks/patterns.py`). Places are drawn with a fixed seed.

    .venv/bin/python data/build_patterns.py          # writes data/patterns.jsonl
    .venv/bin/python data/build_patterns.py --check  # exit 1 if the committed file differs
"""

from __future__ import annotations

import json
import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from clarinav.language.translate import patterns  # noqa: E402
from clarinav.ltl import Atom, to_spot  # noqa: E402
from clarinav.world import load_world  # noqa: E402

MAPS = ("data/patterns/harbor_town.yaml", "data/patterns/campus.yaml", "data/patterns/downtown.yaml",
        "worlds/office.yaml", "worlds/hospital.yaml")
PER_WORDING = 3
NUMBER_WORDS = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five"}
TIMES_WORDS = {1: "once", 2: "twice", 3: "three times", 4: "four times", 5: "five times"}

# pattern -> (how many places {L} may hold, dev wordings, test wordings)
WORDINGS: dict[str, tuple[tuple[int, int], list[str], list[str]]] = {
    "visit": ((1, 5), [
        "go to {L}", "visit {L} in any order", "make sure {L} are all visited", "find the following {L}",
        "reach {L} in whatever order you like", "head to {L}, the order does not matter",
    ], [
        "I need you to stop by {L}, any order is fine", "swing by {L} at some point",
        "please check out {L}, order is up to you", "get to {L} in no particular order",
        "you should drop in at {L}",
    ]),
    "sequenced_visit": ((2, 5), [
        "visit {L} in this order", "go to {L} one after the other", "visit {L} in that order",
        "head to {L} sequentially",
    ], [
        "first stop at {A}, then go on to {B}", "make your way to {A} and after that to {B}",
        "visit {L}, in exactly the order I listed them, other places in between are fine",
        "start with {A} and then go to {B}",
    ]),
    "ordered_visit": ((2, 5), [
        "visit {L} in that specific order", "go to {A} while avoiding {B}, then go to {B}",
        "do not go to {B} until you have visited {A}, and make sure you visit {B}",
        "visit {B} only after visiting {A}", "in strictly this order visit {L}",
    ], [
        "head to {A} but keep away from {B}, and only then continue to {B}",
        "reach {B}, but not before you have been to {A}",
        "go to {L} in exactly this order and never visit one out of turn",
        "first {A} without passing through {B}, and only after that {B}",
    ]),
    "strictly_ordered_visit": ((2, 5), [
        "visit {L} in this order, each only once", "go to {L} in that order without returning to any of them",
        "visit {L} in order and do not revisit a place", "visit {A} exactly once, then go to {B}",
    ], [
        "go through {L} in sequence, and once you leave a place never go back to it",
        "see {L} in that exact order, one visit each", "visit {L} in turn with no repeated visits",
        "travel to {A} a single time and then to {B}, no revisiting",
    ]),
    "fair_visit": ((2, 4), [
        "visit {L}, alternating between them", "visit {L} equally often",
    ], [
        "go to {L}, taking turns between them", "visit {L} about as often as each other, alternating",
    ]),
    "patrolling": ((1, 5), [
        "keep visiting {L}", "never stop visiting {L}", "patrol {L}", "visit {L} infinitely often",
        "go to {L} over and over again", "keep going to {L} forever",
    ], [
        "watch over {L} around the clock, again and again", "do your rounds of {L} without end",
        "continuously check {L}", "loop through {L} indefinitely", "please keep on patrolling {L}",
    ]),
    "sequenced_patrolling": ((2, 4), [
        "keep visiting {L} in this order", "patrol {A} and then {B}, over and over",
    ], [
        "do rounds of {L} forever, always in that sequence", "repeatedly go to {A} and after that to {B}",
    ]),
    "past_avoidance": ((2, 2), [
        "do not go to {A} until you reach {B}", "avoid {A} until you have been to {B}",
        "you can only enter {A} after {B}", "stay away from {A} until you get to {B}",
    ], [
        "{A} is off limits until you have seen {B}", "until you reach {B}, keep out of {A}",
        "never set foot in {A} before you have visited {B}", "you may go to {A} but only after {B}",
    ]),
    "global_avoidance": ((1, 5), [
        "avoid {L}", "never enter {L}", "{L} should never be visited", "you cannot go to {L}",
    ], [
        "stay out of {L} at all times", "keep clear of {L}", "under no circumstances enter {L}",
        "do not ever go into {L}",
    ]),
    "future_avoidance": ((2, 2), [
        "once {A} is reached, you can never visit {B}", "after you go to {A} you must avoid {B}",
        "if you visit {A}, you are not allowed to enter {B} afterwards",
    ], [
        "as soon as you have been to {A}, stay away from {B} for good",
        "after a visit to {A}, {B} is off limits", "once you have seen {A}, never go to {B} after that",
    ]),
    "lower_restricted_avoidance": ((1, 1), [
        "visit {A} at least {T}", "go to {A} no fewer than {T}", "you must reach {A} {T} or more",
    ], [
        "make at least {N} separate visits to {A}", "stop at {A} a minimum of {T}",
        "drop by {A} {D} times or more", "come to {A} on at least {N} separate occasions",
    ]),
    "upper_restricted_avoidance": ((1, 1), [
        "visit {A} at most {T}", "do not go to {A} more than {T}", "you may enter {A} no more than {T}",
    ], [
        "never visit {A} more than {T}", "you are allowed at most {N} visits to {A}",
        "go into {A} {D} times at the most", "limit your visits to {A} to a maximum of {N}",
    ]),
    "exact_restricted_avoidance": ((1, 1), [
        "visit {A} exactly {T}", "go to {A} exactly {N} separate times",
        "you must go to {A} precisely {T}",
    ], [
        "make exactly {N} separate visits to {A}", "visit {A} {T}, no more and no less",
        "stop at {A} exactly {D} times", "drop in at {A} neither more nor less than {T}",
    ]),
    "instantaneous_reaction": ((2, 2), [
        "whenever you are in {A}, be in {B} at the same time",
    ], [
        "every time you are at {A} you must simultaneously be at {B}",
    ]),
    "delayed_reaction": ((2, 2), [
        "once you visit {A}, you have to visit {B} too", "whenever you reach {A}, go to {B} afterwards",
        "every time you go to {A} you must visit {B} later",
    ], [
        "each time you pass {A}, make a trip to {B} at some point after that",
        "if you ever enter {A}, you need to go to {B} some time later",
        "any time you stop at {A} you should visit {B} eventually",
    ]),
    "prompt_reaction": ((2, 2), [
        "as soon as {A} is observed, visit {B} at the next step", "whenever you reach {A}, go to {B} next",
        "every time you visit {A}, you must go to {B} immediately after",
    ], [
        "whenever you enter {A}, head straight to {B} right away",
        "each time you get to {A}, move to {B} at the very next step",
        "if you find yourself in {A}, go directly to {B} immediately",
    ]),
    "bound_reaction": ((2, 2), [
        "be in {B} exactly when you are in {A}, at the same time and at no other time",
    ], [
        "you must be at {B} at the same time as {A}, and only then",
    ]),
    "bound_delay": ((2, 2), [
        "go to {B} immediately after every visit to {A}, and never visit {B} at any other time",
        "whenever you leave {A} go straight to {B}, and only then may you enter {B}",
    ], [
        "each time you visit {A} go to {B} right after, and do not enter {B} at any other time",
        "right after you see {A}, go to {B}; otherwise {B} must not be visited",
    ]),
    "wait": ((2, 2), [
        "stay in {A} until you reach {B}", "do not leave {A} until you see {B}", "remain at {A} till {B}",
    ], [
        "wait at {A} until {B} is seen", "you must not leave {A} before {B} is observed",
        "keep waiting in {A} until {B}",
    ]),
}


def _list(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def examples() -> list[dict]:
    rng = random.Random(0)
    worlds = [load_world(ROOT / path) for path in MAPS]
    rows = []
    for name, (sizes, dev, test) in WORDINGS.items():
        pattern = patterns.PATTERNS[name]
        for split, wordings in (("dev", dev), ("test", test)):
            for wording in wordings:
                for _ in range(PER_WORDING):
                    world = rng.choice(worlds)
                    rooms = [r for r in world.regions if r.kind == "room"]
                    pairs = "{A}" in wording or "{B}" in wording
                    size = 2 if pairs and pattern.kind != "count" else 1 if pattern.kind == "count" else \
                        rng.randint(*sizes)
                    chosen = rng.sample(rooms, size)
                    names = [f"the {r.name}" if r.name.islower() else r.name for r in chosen]
                    lowest = 2 if name == "lower_restricted_avoidance" or "{N}" in wording or "{D}" in wording else 1
                    n = rng.randint(lowest, patterns.MAX_COUNT) if pattern.kind == "count" else None
                    text = wording.format(L=_list(names), A=names[0], B=names[-1],
                                          N=NUMBER_WORDS.get(n, ""), T=TIMES_WORDS.get(n, ""), D=n)
                    places = [Atom(r.id) for r in chosen]
                    formula = patterns.build(name, places, n)
                    rows.append({"text": text, "world": world.name, "pattern": name,
                                 "places": [r.id for r in chosen], "count": n, "ltl": to_spot(formula),
                                 "split": split})
    return rows


def main() -> int:
    target = ROOT / "data" / "patterns.jsonl"
    text = "".join(json.dumps(row, ensure_ascii=False) + "\n" for row in examples())
    if "--check" in sys.argv:
        return 0 if target.read_text(encoding="utf-8") == text else 1
    target.write_text(text, encoding="utf-8")
    print(f"wrote {text.count(chr(10))} commands to {target.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
