"""Builds referring/commands.jsonl from commands_src.py and checks it: every gold (and ltl_alt) parses with Spot
and names only room ids of hatchery_cowork.yaml (never the corridors or the stair and lift lobby), the world passes
`clarinav world show`, 120 commands in 11 kinds, no duplicate sentence.
Run: PYTHONPATH=src .venv/bin/python benchmarks/heldout/blind8/referring/build.py (or, from /work/blind8: referring/build.py)
"""
import collections
import json
import pathlib
import subprocess
import sys

import spot
import yaml

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from commands_src import ASK, R, W  # noqa: E402

KINDS = ["colour_extended", "colour_after_noun", "synonym", "owner", "size_comparative", "floor", "quantifier",
         "permission", "order", "non_place", "colloquial"]
N = 120


def main():
    out = subprocess.run([str(pathlib.Path(sys.executable).with_name("clarinav")), "world", "show", str(HERE / W)],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    world = yaml.safe_load((HERE / W).read_text())
    ids = {r["id"] for r in world["regions"]}
    free = {r["id"] for r in world["regions"] if r.get("kind") == "free"}
    rows = []
    for kind, text, g in R:
        assert kind in KINDS, kind
        row = {"world": W, "kind": kind, "text": text}
        if g == ASK:
            row["expect"] = "ask"
        else:
            ltl, alt = g if isinstance(g, tuple) else (g, None)
            for key, f in (("ltl", ltl), ("ltl_alt", alt)):
                if f is None:
                    continue
                f = spot.formula(f)  # raises on a parse error
                aps = {str(a) for a in spot.atomic_prop_collect(f)}
                assert aps <= ids - free, (text, aps - (ids - free))
                row[key] = str(f)
            if alt is not None:
                assert not spot.are_equivalent(spot.formula(row["ltl"]), spot.formula(row["ltl_alt"])), text
        rows.append(row)
    texts = [r["text"].lower() for r in rows]
    assert len(texts) == len(set(texts)), "duplicate sentence"
    assert len(rows) == N, len(rows)
    with open(HERE / "commands.jsonl", "w") as fh:
        for r in rows:
            fh.write(json.dumps(r, ensure_ascii=False) + "\n")
    c = collections.Counter(r["kind"] for r in rows)
    a = collections.Counter(r["kind"] for r in rows if r.get("expect") == "ask")
    print(f"{len(rows)} commands, {sum(a.values())} expect ask, {sum('ltl_alt' in r for r in rows)} with ltl_alt")
    for k in KINDS:
        print(f"  {k:22s} {c[k]:3d}  (ask {a[k]})")


if __name__ == "__main__":
    main()
