#!/usr/bin/env python3
"""Score clarinav's translator on a held-out command set written blind.

    PYTHONPATH=/work/X/src python score.py --set patterns      # or referring, nav2, or a path to a .jsonl

Each line of SET/commands.jsonl is {"world", "text", "ltl"} (gold, Spot syntax over region ids) or
{"world", "text", "expect": "ask"}; optional "pattern" / "kind" groups the per-group table, optional
"ltl_alt" is a second accepted reading (reported apart).  Worlds are paths relative to the set's directory.

How a command is judged
  gold ltl    correct when clarinav's formula is equivalent to the gold one under Spot
              (spot.are_equivalent).  A second column judges it "one region at a time": both formulas
              conjoined with G(at most one of their atoms), since a robot is in one region at a time;
              that forgives e.g. G(a -> G!b) vs G(a -> XG!b).  A refusal counts as wrong.
  ask         correct when the translator refuses with exit 3 (exit 2 also counted, reported apart) or
              `clarinav analyze --json` says the instruction is ambiguous.

The executable is $CLARINAV (default: `clarinav` on PATH, else /work/main/.venv/bin/clarinav); the
checkout scored is the one PYTHONPATH points at (the environment is passed through unchanged).  The
batch mode (`translate --world W --json` with instructions on stdin) is used when it answers one JSON
line per input line, else one process per command (in parallel, --jobs).
Failures go to SET/failures[-LABEL].jsonl (or --failures PATH).
"""
import argparse
import collections
import concurrent.futures as cf
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

import spot

HERE = pathlib.Path(__file__).resolve().parent


def clarinav_cmd():
    exe = os.environ.get("CLARINAV") or shutil.which("clarinav") or "/work/main/.venv/bin/clarinav"
    return exe.split()


def run(cmd, stdin=None, timeout=120):
    try:
        p = subprocess.run(cmd, input=stdin, capture_output=True, text=True, timeout=timeout,
                           env=os.environ.copy())
        return p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired:
        return -9, "", "timeout"


def translate_batch(exe, world, texts):
    """One process for all texts of a world; None if the batch mode does not work here."""
    rc, out, err = run(exe + ["translate", "--world", str(world), "--json"], "\n".join(texts) + "\n",
                       timeout=60 + 10 * len(texts))
    lines = [l for l in out.splitlines() if l.strip()]
    if len(lines) != len(texts):
        return None
    res = []
    for t, l in zip(texts, lines):
        try:
            d = json.loads(l)
        except json.JSONDecodeError:
            return None
        if "ltl" in d and d.get("ltl") is not None:
            res.append({"exit": 0, "ltl": d["ltl"], "raw": d})
        else:
            res.append({"exit": int(d.get("exit", 3)), "error": d.get("error", ""), "raw": d})
    return res


def translate_one(exe, world, text):
    rc, out, err = run(exe + ["translate", "--world", str(world), "--json", text])
    if rc == 0:
        try:
            d = json.loads(out.strip().splitlines()[-1])
            return {"exit": 0, "ltl": d.get("ltl"), "raw": d}
        except (json.JSONDecodeError, IndexError):
            return {"exit": 0, "ltl": None, "error": "unparsable output: " + out[-300:]}
    return {"exit": rc, "error": (err.strip().splitlines() or [""])[-1][:500]}


def translate_api(world, texts):
    from clarinav.world import load_world
    from clarinav.language.translate import translate
    w = load_world(str(world))
    out = []
    for t in texts:
        try:
            spec = translate(t, w)
            out.append({"exit": 0, "ltl": str(getattr(spec, "formula", spec))})
        except Exception as e:  # refusal or crash: both are not a translation
            out.append({"exit": 3, "error": f"{type(e).__name__}: {e}"[:500]})
    return out


def analyze(exe, world, texts):
    rc, out, err = run(exe + ["analyze", "--world", str(world), "--json"], "\n".join(texts) + "\n",
                       timeout=120 + 5 * len(texts))
    lines = [l for l in out.splitlines() if l.strip()]
    if rc != 0 or len(lines) != len(texts):
        return [None] * len(texts)
    out_ = []
    for l in lines:
        try:
            out_.append(json.loads(l))
        except json.JSONDecodeError:
            out_.append(None)
    return out_


def parse(f):
    """Spot formula from clarinav's Spot-style syntax (its weak next N equals X on infinite words)."""
    try:
        return spot.formula(f)
    except SyntaxError:
        g = re.sub(r'(?<![\w"])N(?=[\s(!]|[A-Z])', "X", f)
        return spot.formula(g)


def mutex(fs):
    atoms = sorted({str(a) for f in fs for a in spot.atomic_prop_collect(f)})
    if len(atoms) < 2:
        return spot.formula("1")
    pairs = [f"!({a} & {b})" for i, a in enumerate(atoms) for b in atoms[i + 1:]]
    return spot.formula("G(" + " & ".join(pairs) + ")")


def equivalent(gold, got):
    strict = spot.are_equivalent(gold, got)
    if strict:
        return True, True
    m = mutex([gold, got])
    return False, spot.are_equivalent(spot.formula_And([m, gold]), spot.formula_And([m, got]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--set", required=True, help="patterns | referring | nav2 | path/to/commands.jsonl")
    ap.add_argument("--jobs", type=int, default=3, help="parallel processes without batch mode")
    ap.add_argument("--failures", help="where to write the failures (jsonl)")
    ap.add_argument("--label", default="", help="suffix for the failures file")
    ap.add_argument("--no-batch", action="store_true")
    ap.add_argument("--limit", type=int, default=0)
    ap.add_argument("--api", action="store_true",
                    help="translate in this process with clarinav's Python API (fast, for a loaded machine); "
                         "an exception counts as a refusal with exit 3. The CLI is the reference.")
    args = ap.parse_args()

    path = pathlib.Path(args.set)
    if not path.suffix:
        path = HERE / args.set / "commands.jsonl"
    rows = [json.loads(l) for l in path.read_text().splitlines() if l.strip()]
    if args.limit:
        rows = rows[: args.limit]
    base = path.parent
    exe = clarinav_cmd()
    print(f"set {path} ({len(rows)} commands); clarinav = {' '.join(exe)}; "
          f"PYTHONPATH = {os.environ.get('PYTHONPATH', '')}", flush=True)

    # Nav2 rows name a map_server YAML and a labels file: import them when this checkout can
    # (`clarinav world import`), else use the hand-written stand-in world the row also names.
    imported = {}
    tmpdir = pathlib.Path(tempfile.mkdtemp(prefix="blind-score-"))
    for r in rows:
        if "map" in r and "labels" in r and (r["map"], r["labels"]) not in imported:
            out = tmpdir / f"imported_{len(imported)}.yaml"
            rc, _, err = run(exe + ["world", "import", str(base / r["map"]), "--labels", str(base / r["labels"]),
                                    "--out", str(out)], timeout=300)
            imported[(r["map"], r["labels"])] = out if rc == 0 and out.exists() else None
            print(f"world import {r['map']} --labels {r['labels']}: "
                  + (f"ok -> {out}" if imported[(r['map'], r['labels'])] else
                     f"not available (exit {rc}: {(err.strip().splitlines() or [''])[-1][:200]}); using {r['world']}"),
                  flush=True)

    by_world = collections.defaultdict(list)
    for i, r in enumerate(rows):
        w = imported.get((r.get("map"), r.get("labels"))) or (base / r["world"])
        by_world[pathlib.Path(w).resolve()].append(i)

    results = [None] * len(rows)
    analyses = [None] * len(rows)
    batch_used = False
    for world, idx in by_world.items():
        texts = [rows[i]["text"].replace("\n", " ") for i in idx]
        if args.api:
            res = translate_api(world, texts)
        else:
            res = None if args.no_batch else translate_batch(exe, world, texts)
        if res is not None:
            batch_used = True
            for i, r in zip(idx, res):
                results[i] = r
        else:
            with cf.ThreadPoolExecutor(args.jobs) as pool:
                for i, r in zip(idx, pool.map(lambda t: translate_one(exe, world, t), texts)):
                    results[i] = r
        ask_idx = [i for i in idx if rows[i].get("expect") == "ask"]
        if ask_idx:
            for i, a in zip(ask_idx, analyze(exe, world, [rows[i]["text"] for i in ask_idx])):
                analyses[i] = a
    print(f"translation mode: {'in-process API' if args.api else 'batch' if batch_used else 'one process per command'}",
          flush=True)

    group_of = lambda r: r.get("pattern") or r.get("kind") or ("ask" if r.get("expect") == "ask" else "ltl")
    stats = collections.defaultdict(lambda: collections.Counter())
    failures = []
    for r, res, an in zip(rows, results, analyses):
        g = group_of(r)
        s = stats[g]
        s["n"] += 1
        verdict = {}
        if r.get("expect") == "ask":
            refused3 = res["exit"] == 3
            refused2 = res["exit"] == 2
            amb = bool(an and an.get("ambiguous"))
            ok = refused3 or amb or refused2
            verdict = {"refused": res["exit"], "analyzer_ambiguous": amb}
            s["ok"] += ok
            s["ok_mutex"] += ok
            s["ask_by_exit2_only"] += refused2 and not (refused3 or amb)
        else:
            ok = ok_m = False
            if res["exit"] == 0 and res.get("ltl"):
                try:
                    gold = spot.formula(r["ltl"])
                    got = parse(res["ltl"])
                    ok, ok_m = equivalent(gold, got)
                    if not ok_m and r.get("ltl_alt"):
                        a, a_m = equivalent(spot.formula(r["ltl_alt"]), got)
                        if a_m:
                            s["ok_only_alt"] += 1
                            ok, ok_m = a, a_m
                except Exception as e:  # an unparsable answer is a wrong answer
                    verdict["parse_error"] = str(e)[:200]
            else:
                s["refused"] += 1
            s["ok"] += ok
            s["ok_mutex"] += ok_m
            verdict["mutex_only"] = ok_m and not ok
        if not ok:
            keep = ("world", "pattern", "kind", "text", "ltl", "expect", "ltl_alt")
            failures.append({**{k: r[k] for k in keep if k in r}, "got": res.get("ltl"), "exit": res["exit"],
                             "error": res.get("error"), **verdict})

    tot = collections.Counter()
    for s in stats.values():
        tot.update(s)
    w = max(len(g) for g in stats) + 2
    print(f"\n{'group':<{w}} {'n':>4} {'strict':>8} {'1-at-a-time':>12} {'refused':>8}")
    for g in sorted(stats):
        s = stats[g]
        print(f"{g:<{w}} {s['n']:>4} {s['ok'] / s['n']:>8.1%} {s['ok_mutex'] / s['n']:>12.1%} {s['refused']:>8}")
    print(f"{'OVERALL':<{w}} {tot['n']:>4} {tot['ok'] / tot['n']:>8.1%} {tot['ok_mutex'] / tot['n']:>12.1%} "
          f"{tot['refused']:>8}")
    if tot["ok_only_alt"]:
        print(f"({tot['ok_only_alt']} counted correct only against ltl_alt)")
    if tot["ask_by_exit2_only"]:
        print(f"({tot['ask_by_exit2_only']} 'ask' items counted correct only through an exit-2 refusal)")
    fpath = pathlib.Path(args.failures) if args.failures else base / f"failures{'-' + args.label if args.label else ''}.jsonl"
    with open(fpath, "w") as fh:
        for f in failures:
            fh.write(json.dumps(f, ensure_ascii=False) + "\n")
    print(f"{len(failures)} failures (strict) written to {fpath}")


if __name__ == "__main__":
    main()
