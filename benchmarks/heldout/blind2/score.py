#!/usr/bin/env python3
"""Score clarinav on the blind2 held-out sets, in-process through its public Python API.

    .venv/bin/python benchmarks/heldout/blind2/score.py --set patterns|referring

Each line of SET/commands.jsonl is {"world", "pattern"|"kind", "text", "ltl"} (gold, Spot syntax over the
world's region ids, optional "ltl_alt": a second accepted reading) or {..., "expect": "ask"}.

Verdicts (adapted from benchmarks/heldout/score.py):
  gold ltl   right   clarinav.language.translate.translate() returns a formula Spot-equivalent to the gold
                     (or to ltl_alt); the "1-at-a-time" column also forgives differences that vanish when at
                     most one region holds at a time (both formulas conjoined with G(pairwise exclusion)).
             wrong   a formula that is not equivalent (or that Spot cannot parse).
             refused translate() raised a ClarinavError (the documented refusal, CLI exit 2/3).
             crash   any other exception (a traceback on the CLI); counted neither right nor refused.
  dropped    answers (counted in wrong) that lack a region the gold names: a place the text names was dropped.
  ask        right   translate() refuses with a ClarinavError, or AmbiguityDetector.analyze(...).ambiguous.
             wrong   a formula came back and the analyzer saw no ambiguity.
Failures go to SET/failures[-LABEL].jsonl.
"""
import argparse
import collections
import json
import pathlib
import sys
import time

import spot

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from score import equivalent, parse  # noqa: E402  (the first held-out set's Spot comparison)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--set", required=True, help="patterns | referring | path/to/commands.jsonl")
    ap.add_argument("--label", default="")
    ap.add_argument("--limit", type=int, default=0)
    args = ap.parse_args()

    from clarinav.errors import ClarinavError
    from clarinav.language.ambiguity import AmbiguityDetector
    from clarinav.language.translate import translate
    from clarinav.world import load_world

    path = pathlib.Path(args.set)
    if not path.suffix:
        path = HERE / args.set / "commands.jsonl"
    rows = [json.loads(l) for l in path.read_text().splitlines() if l.strip()]
    if args.limit:
        rows = rows[: args.limit]
    import clarinav
    print(f"set {path} ({len(rows)} commands); clarinav from {pathlib.Path(clarinav.__file__).parent}", flush=True)

    worlds, detector = {}, None
    stats = collections.defaultdict(collections.Counter)
    failures = []
    t0 = time.time()
    for r in rows:
        wp = str((path.parent / r["world"]).resolve())
        if wp not in worlds:
            worlds[wp] = load_world(wp)
        world = worlds[wp]
        g = r.get("pattern") or r.get("kind") or "all"
        s = stats[g]
        s["n"] += 1
        got, err, outcome = None, None, None
        try:
            got = translate(r["text"], world).formula
        except ClarinavError as e:
            err, outcome = f"{type(e).__name__}: {e}"[:400], "refused"
        except Exception as e:  # noqa: BLE001 - a crash is a finding, not a refusal
            err, outcome = f"CRASH {type(e).__name__}: {e}"[:400], "crash"
        verdict = {}
        if r.get("expect") == "ask":
            s["asks"] += 1
            amb = False
            if outcome is None:
                if detector is None:
                    detector = AmbiguityDetector.load_default()
                try:
                    amb = bool(detector.analyze(r["text"], world).ambiguous)
                except Exception as e:  # noqa: BLE001
                    verdict["analyze_error"] = str(e)[:200]
            ok = outcome == "refused" or amb
            s["right"] += ok
            s["right_1"] += ok
            s["ask_refused"] += outcome == "refused"
            s["ask_ambiguous"] += amb
            s["crash"] += outcome == "crash"
            s["wrong"] += outcome is None and not ok
            verdict["analyzer_ambiguous"] = amb
        else:
            ok = ok1 = False
            if outcome:
                s[outcome] += 1
            else:
                try:
                    f = parse(str(got))
                    lost = {str(a) for a in spot.atomic_prop_collect(spot.formula(r["ltl"]))} - \
                        {str(a) for a in spot.atomic_prop_collect(f)}
                    if lost:
                        s["dropped"] += 1
                        verdict["dropped_places"] = sorted(lost)
                    ok, ok1 = equivalent(spot.formula(r["ltl"]), f)
                    if not ok1 and r.get("ltl_alt"):
                        a, a1 = equivalent(spot.formula(r["ltl_alt"]), f)
                        if a1:
                            s["only_alt"] += 1
                        ok, ok1 = a, a1
                except Exception as e:  # noqa: BLE001 - unparsable answer is wrong
                    verdict["parse_error"] = str(e)[:200]
                s["right"] += ok
                s["right_1"] += ok1
                s["wrong"] += not ok
        if not ok:
            failures.append({**{k: r[k] for k in ("world", "pattern", "kind", "text", "ltl", "ltl_alt", "expect") if k in r},
                             "got": None if got is None else str(got), "error": err, **verdict})

    tot = collections.Counter()
    for s in stats.values():
        tot.update(s)
    w = max(len(g) for g in list(stats) + ["OVERALL"]) + 2
    head = f"{'group':<{w}} {'n':>4} {'right':>6} {'wrong':>6} {'refused':>8} {'crash':>6} {'right %':>8} {'1-at-a-time %':>14} {'dropped':>8}"
    print("\n" + head)
    for g in sorted(stats) + ["OVERALL"]:
        s = tot if g == "OVERALL" else stats[g]
        print(f"{g:<{w}} {s['n']:>4} {s['right']:>6} {s['wrong']:>6} {s['refused']:>8} {s['crash']:>6} "
              f"{s['right'] / s['n']:>8.1%} {s['right_1'] / s['n']:>14.1%} {s['dropped']:>8}")
    if tot["asks"]:
        print(f"('ask' items: {tot['asks']}, counted right when refused ({tot['ask_refused']}) or reported ambiguous by "
              f"the analyzer ({tot['ask_ambiguous']}); 'refused' counts only items with a gold formula)")
    if tot["only_alt"]:
        print(f"({tot['only_alt']} counted right only against ltl_alt)")
    fpath = path.parent / f"failures{'-' + args.label if args.label else ''}.jsonl"
    fpath.write_text("".join(json.dumps(f, ensure_ascii=False) + "\n" for f in failures))
    print(f"{len(failures)} failures written to {fpath}; {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
