"""Build patterns/commands.jsonl from commands_src.py and the templates; check every formula."""
import json, pathlib, sys
import spot, yaml
HERE = pathlib.Path(__file__).resolve().parent
sys.path[:0] = [str(HERE), str(HERE.parent)]
from commands_src import P, COMBOS
from templates import gold, alt

ids = {w: {r["id"] for r in yaml.safe_load((HERE / w).read_text())["regions"]}
       for w in ("harbor_heights.yaml", "maple_grove.yaml")}
rows = []
assert len(P) == 22, len(P)
for pat, items in P.items():
    assert len(items) == 12, (pat, len(items))
    for it in items:
        w, text, places = it[:3]
        n = it[3] if len(it) > 3 else None
        assert all(p in ids[w] for p in places), (text, places)
        r = {"world": w, "pattern": pat, "text": text, "ltl": gold(pat, places, n)}
        a = alt(pat, places, n)
        if a:
            r["ltl_alt"] = a
        rows.append(r)
assert len(COMBOS) >= 30
for w, text, f, *a in COMBOS:
    r = {"world": w, "pattern": "combination", "text": text, "ltl": str(spot.formula(f))}
    if a:
        r["ltl_alt"] = str(spot.formula(a[0]))
    rows.append(r)
for r in rows:
    for k in ("ltl", "ltl_alt"):
        if k in r:
            f = spot.formula(r[k])
            atoms = {str(a) for a in spot.atomic_prop_collect(f)}
            assert atoms <= ids[r["world"]], (r["text"], atoms - ids[r["world"]])
assert len({r["text"] for r in rows}) == len(rows), "duplicate text"
(HERE / "commands.jsonl").write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in rows))
print(len(rows), "commands;", sum("ltl_alt" in r for r in rows), "with ltl_alt")
