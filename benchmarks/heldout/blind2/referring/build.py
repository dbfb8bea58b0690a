import json, pathlib, sys, collections
import spot, yaml
HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from commands_src import C, ALT
W = "willow_cottage.yaml"
ids = {r["id"] for r in yaml.safe_load((HERE / W).read_text())["regions"]}
rows = []
for kind, text, g in C:
    r = {"world": W, "kind": kind, "text": text}
    if g == "ask":
        r["expect"] = "ask"
    else:
        f = spot.formula(g)
        assert {str(a) for a in spot.atomic_prop_collect(f)} <= ids, text
        r["ltl"] = str(f)
        if text in ALT:
            r["ltl_alt"] = str(spot.formula(ALT[text]))
    rows.append(r)
assert len({r["text"] for r in rows}) == len(rows)
(HERE / "commands.jsonl").write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in rows))
print(len(rows), "commands;", sum(r.get("expect") == "ask" for r in rows), "ask;", collections.Counter(r["kind"] for r in rows))
