"""Does a translation ever drop a place the sentence names? Commands of every mission pattern on two maps with
long proper names (data/place_positions/), each rendered with every role filled by a map place (full names
and short forms), then with one role at a time filled by a short form the map does not have ("security",
"P9", "the kiosk"), lower-cased as in chat, and with spoken self-corrections ("X — no wait, Y", X taken back).

    .venv/bin/python benchmarks/place_positions.py [--details out.jsonl] [--seed 0]

An answer *drops a place* when it is returned although its formula leaves out a place the sentence names
(for a sentence naming an unknown place: when it has no region for it; one that reads the unknown words as
some other region of the map is a guess, counted wrong). A sentence with an
unknown place is right when the translator refuses and the grounding reports that place as unknown (the dialog
asks about it); a sentence whose places are all on the map is right when the formula is equivalent to the
gold one under Spot. A self-correction is right when the place taken back is neither kept nor asked about.
The table gives, per variant and per pattern: right, wrong (a plan with every place, but another task),
dropped, refused.
"""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from clarinav.language import ground  # noqa: E402
from clarinav.ltl import patterns  # noqa: E402
from clarinav.language.translate.embedded import EmbeddedTranslator  # noqa: E402
from clarinav.language.translate.types import TranslationError  # noqa: E402
from clarinav.ltl import Atom, conj, to_spot  # noqa: E402
from clarinav.world import load_world  # noqa: E402

DATA = ROOT / "data" / "place_positions"
COUNT_WORDS = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five"}
ROLE = re.compile(r"\{([A-EXLN])\}")


def join(items: list[str], rng: random.Random) -> str:
    if len(items) == 1:
        return items[0]
    return ", ".join(items[:-1]) + rng.choice([" and ", ", and ", " and "]) + items[-1]


def parts_of(frame: dict) -> list[tuple[str, list[str], int | None]]:
    if "parts" in frame:
        return [(p[0], p[1], p[2] if len(p) > 2 else None) for p in frame["parts"]]
    roles = ["L"] if "{L}" in frame["frame"] else sorted(set(ROLE.findall(frame["frame"])) - {"N", "X"})
    return [(frame["pattern"], roles, None)]


def variants(frame: dict, world: str, places: dict, rng: random.Random):
    """(variant, text, gold places per role, unknown words or None, taken-back words or None, count)."""
    known = places["known"]
    roles = sorted(set(ROLE.findall(frame["frame"])) - {"N", "X"})
    size = rng.randint(2, 5) if "L" in roles else 0
    slots = [r for r in roles if r != "L"] + [f"L{i}" for i in range(size)]
    count = rng.randint(1, 5) if "{N}" in frame["frame"] else None
    regions = rng.sample(sorted({region for _, region in known}), len(slots) + 1)
    chosen = {}
    for slot, region in zip(slots, regions):
        chosen[slot] = (rng.choice([name for name, r in known if r == region]), region)
    spare = rng.choice([name for name, r in known if r == regions[-1]])

    def text(names: dict[str, str], taken_back: str) -> str:
        def fill(match: re.Match) -> str:
            role = match.group(1)
            if role == "N":
                return COUNT_WORDS[count]
            if role == "X":
                return taken_back
            if role == "L":
                return join([names[f"L{i}"] for i in range(size)], rng)
            return names[role]
        said = ROLE.sub(fill, frame["frame"])
        return said[0].upper() + said[1:] if frame["frame"][0] == "{" else said

    names = {slot: name for slot, (name, _) in chosen.items()}
    gold = {slot: region for slot, (_, region) in chosen.items()}
    unknown_word = rng.choice(places["unknown"])
    is_correction = "{X}" in frame["frame"]
    if is_correction:
        yield "correction", text(names, unknown_word), gold, None, unknown_word, count
        yield "correction", text(names, spare), gold, None, spare, count
        return
    yield "known", text(names, ""), gold, None, None, count
    yield "lower-case", text(names, "").lower(), gold, None, None, count
    if frame["pattern"] == "nonplace":
        return
    for slot in slots if size <= 3 else [s for s in slots if s in ("L0", f"L{size // 2}", f"L{size - 1}")
                                         or not s.startswith("L")]:
        word = rng.choice(places["unknown"])
        yield "unknown", text({**names, slot: word}, ""), {s: r for s, r in gold.items() if s != slot}, word, None, count


def gold_formula(frame: dict, gold: dict[str, str], count: int | None):
    formulas = []
    for pattern, roles, fixed in parts_of(frame):
        if roles == ["L"]:
            ids = [gold[s] for s in sorted((s for s in gold if s.startswith("L")), key=lambda s: int(s[1:]))]
        else:
            ids = [gold[r] for r in roles]
        formulas.append(patterns.build(pattern, [Atom(i) for i in ids], fixed or count))
    return conj(*formulas)


def main() -> int:
    import spot

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--details", type=Path)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    frames = [json.loads(line) for line in (DATA / "frames.jsonl").read_text().splitlines() if line.strip()]
    places = json.loads((DATA / "places.json").read_text())
    worlds = {name: load_world(DATA / f"{name}.yaml") for name in places}
    translator = EmbeddedTranslator().load()
    details = args.details.open("w") if args.details else None
    rows: list[tuple[str, str, str]] = []  # variant, pattern, outcome
    for frame in frames:
        for name, world in worlds.items():
            for variant, text, gold, unknown, taken_back, count in variants(frame, name, places[name], rng):
                expected = gold_formula(frame, gold, count) if unknown is None else None
                answer, why = None, ""
                try:
                    answer = translator.translate(text, world)
                except TranslationError as error:
                    why = str(error)
                mentions = ground(text, world).mentions
                if unknown is not None:
                    asked = any(m.status == "unknown" and unknown.lower() in text[m.start:m.end].lower()
                                or text[m.start:m.end].lower() in unknown.lower() and m.status == "unknown"
                                for m in mentions)
                    regions = set(answer.formula.atoms()) & {r.id for r in world.regions} if answer else set()
                    guessed = answer is not None and set(gold.values()) <= regions and len(regions) > len(
                        set(gold.values()))  # the unknown words read as some region of the map: a guess
                    outcome = ("wrong" if guessed else "dropped") if answer else ("right" if asked else "refused")
                else:
                    atoms = set(answer.formula.atoms()) if answer else set()
                    named = set(gold.values())
                    if answer is None:
                        outcome = "refused"
                    elif not named <= atoms:
                        outcome = "dropped"
                    elif taken_back is not None and (any(taken_back.lower() in m.text.lower() for m in mentions)):
                        outcome = "wrong"  # the place taken back is kept or asked about
                    else:
                        same = spot.are_equivalent(spot.formula(answer.ltl), spot.formula(to_spot(expected)))
                        outcome = "right" if same else "wrong"
                rows.append((variant, frame["pattern"], outcome))
                if details is not None:
                    details.write(json.dumps({"variant": variant, "pattern": frame["pattern"], "world": name,
                                              "text": text, "gold": to_spot(expected) if expected else None,
                                              "outcome": outcome,
                                              "answer": answer.ltl if answer else None, "refusal": why,
                                              "unknown": unknown, "taken_back": taken_back,
                                              "mentions": [[m.text, m.status] for m in mentions]}) + "\n")
    table(rows)
    return 0


def table(rows: list[tuple[str, str, str]]) -> None:
    print(f"{'':28} {'n':>5} {'right':>7} {'wrong':>7} {'dropped':>8} {'refused':>8}")
    groups = [("all", rows)]
    groups += [(v, [r for r in rows if r[0] == v]) for v in dict.fromkeys(r[0] for r in rows)]
    groups += [(p, [r for r in rows if r[1] == p]) for p in dict.fromkeys(r[1] for r in rows)]
    for key, group in groups:
        counts = Counter(r[2] for r in group)
        n = len(group)
        print(f"{key:28} {n:5d} " + " ".join(f"{counts[o] / n:{w}.1%}" for o, w in
                                              (("right", 7), ("wrong", 7), ("dropped", 8), ("refused", 8))))


if __name__ == "__main__":
    raise SystemExit(main())
