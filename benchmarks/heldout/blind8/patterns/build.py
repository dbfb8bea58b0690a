"""Builds patterns/commands.jsonl from commands_src.py and checks it.

Checks: every gold (and ltl_alt) parses with Spot and names only region ids of its world, never its free
connecting region; every world passes `clarinav world show`; 8 commands per pattern (4 per world, 2 named by
full map names and 2 by short forms), 24 combinations (12 per world); lists of 1-5 places, counts 1-5; no
duplicate sentence.
Run: PYTHONPATH=src .venv/bin/python benchmarks/heldout/blind8/patterns/build.py (or, from /work/blind8: patterns/build.py)
"""
import collections
import json
import pathlib
import subprocess
import sys

import spot
import yaml

HERE = pathlib.Path(__file__).resolve().parent
# the gold templates are blind2's: ../../blind2 once this folder sits in benchmarks/heldout/, else /work/main's
for _b2 in (HERE.parent.parent / "blind2", pathlib.Path("/work/main/benchmarks/heldout/blind2")):
    if (_b2 / "templates.py").exists():
        sys.path.insert(0, str(_b2))
        break
else:
    sys.exit("cannot find blind2/templates.py")
sys.path.insert(0, str(HERE))
from templates import alt, gold  # noqa: E402
from commands_src import C, P  # noqa: E402

CLARINAV = str(pathlib.Path(sys.executable).with_name("clarinav"))
ALT_PATTERNS = {"strictly_ordered_visit", "fair_visit", "ordered_patrolling", "strictly_ordered_patrolling",
                "fair_patrolling", "exact_restricted_avoidance"}
N_COMBINATIONS = 24
PER_PATTERN, PER_WORLD, FULL_PER_WORLD = 8, 4, 2


def world_info(fname):
    w = yaml.safe_load((HERE / fname).read_text())
    ids = {r["id"] for r in w["regions"]}
    free = {r["id"] for r in w["regions"] if r.get("kind") == "free"}
    names = {r["id"]: r["name"] for r in w["regions"]}
    return ids, free, names


def atoms(f):
    return {str(a) for a in spot.atomic_prop_collect(spot.formula(f))}


def naming(text, places, names):
    """'full' when every place is named by its exact full map name, else 'short'."""
    return "full" if all(names[p] in text for p in places) else "short"


def part_gold(part, use_alt=False):
    if isinstance(part, str):
        return str(spot.formula(part)), False
    pat, places, *n = part
    n = n[0] if n else None
    if use_alt and pat in ALT_PATTERNS:
        a = alt(pat, places, n)
        if a:
            return a, True
    return gold(pat, places, n), False


def main():
    worlds = {}
    for fname in sorted({r[0] for r in P} | {r[0] for r in C}):
        out = subprocess.run([CLARINAV, "world", "show", str(HERE / fname)], capture_output=True, text=True)
        assert out.returncode == 0, (fname, out.stderr)
        worlds[fname] = world_info(fname)
    rows = []
    for world, pattern, places, n, text in P:
        ids, free, names = worlds[world]
        row = {"world": world, "pattern": pattern, "text": text, "ltl": gold(pattern, places, n)}
        if pattern in ALT_PATTERNS:
            a = alt(pattern, places, n)
            if a:
                row["ltl_alt"] = a
        row["places"] = places
        if n is not None:
            row["n"] = n
        row["naming"] = naming(text, places, names)
        rows.append(row)
    for world, label, parts, text in C:
        ids, free, names = worlds[world]
        g = str(spot.formula(" & ".join(f"({part_gold(p)[0]})" for p in parts)))
        row = {"world": world, "pattern": "combination", "combination": label, "text": text, "ltl": g}
        alts = [part_gold(p, True) for p in parts]
        if any(used for _, used in alts):
            row["ltl_alt"] = str(spot.formula(" & ".join(f"({f})" for f, _ in alts)))
        places = sorted(atoms(g))
        row["places"] = places
        row["naming"] = naming(text, places, names)
        rows.append(row)
    for r in rows:
        ids, free, _ = worlds[r["world"]]
        for key in ("ltl", "ltl_alt"):
            if key in r:
                f = spot.formula(r[key])  # raises on a parse error
                bad = atoms(str(f)) - (ids - free)
                assert not bad, (r["text"], bad)
        assert set(r["places"]) <= atoms(r["ltl"]), r["text"]
        assert 1 <= len(r["places"]) <= 5, r["text"]
        assert r.get("n") is None or 1 <= r["n"] <= 5, r["text"]
        if "ltl_alt" in r:
            assert not spot.are_equivalent(spot.formula(r["ltl"]), spot.formula(r["ltl_alt"])), r["text"]
    texts = [r["text"] for r in rows]
    dup = [t for t, k in collections.Counter(t.lower() for t in texts).items() if k > 1]
    assert not dup, ("duplicate sentence", dup)
    per = collections.Counter((r["pattern"], r["world"]) for r in rows)
    per_naming = collections.Counter((r["pattern"], r["world"], r["naming"]) for r in rows)
    pats = collections.Counter(r["pattern"] for r in rows)
    assert len(pats) == 23, sorted(pats)
    for p, k in pats.items():
        if p != "combination":
            assert k == PER_PATTERN, (p, k)
            for w in worlds:
                assert per[(p, w)] == PER_WORLD, (p, w)
                assert per_naming[(p, w, "full")] == FULL_PER_WORLD, (p, w, per_naming[(p, w, "full")])
    assert pats["combination"] == N_COMBINATIONS
    assert all(per[("combination", w)] == N_COMBINATIONS // len(worlds) for w in worlds)
    with open(HERE / "commands.jsonl", "w") as fh:
        for r in rows:
            fh.write(json.dumps(r, ensure_ascii=False) + "\n")
    print(f"{len(rows)} commands, {sum('ltl_alt' in r for r in rows)} with ltl_alt")
    for p, k in pats.items():
        print(f"  {p:30s} {k}")
    print("naming:", dict(collections.Counter(r["naming"] for r in rows)))
    print("naming (patterns only):", dict(collections.Counter(r["naming"] for r in rows if r["pattern"] != "combination")))
    print("naming (combinations):", dict(collections.Counter(r["naming"] for r in rows if r["pattern"] == "combination")))
    print("list sizes:", dict(sorted(collections.Counter(len(r["places"]) for r in rows if r["pattern"] != "combination").items())))
    print("counts:", dict(sorted(collections.Counter(r["n"] for r in rows if "n" in r).items())))


if __name__ == "__main__":
    main()
