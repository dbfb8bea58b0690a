"""Run the benchmarks and write their figures into one results file: `make bench`.

    .venv/bin/python benchmarks/run.py                    # every benchmark (about 20-30 min on 2 cores)
    .venv/bin/python benchmarks/run.py --only planning    # re-run some; the other figures are kept
    .venv/bin/python benchmarks/run.py --show [PREFIX]    # print the recorded figures, nothing is run
    .venv/bin/python benchmarks/run.py --update-readme    # rewrite each README figure from the results file
    .venv/bin/python benchmarks/run.py --postgres URL     # also the PostgreSQL rows (scratch database)

Each script runs in its own process from the repository root, its table goes to benchmarks/results/NAME.txt,
and the figures it hands over with `recording.record` go to benchmarks/results/results.json together with
the date, the machine, the load average before and after each run and the versions of what was measured.
The README quotes figures from that file only (tests/docs/test_readme_figures.py checks it).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import re
import subprocess
import sys
import tempfile
import time
from importlib import metadata
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
RESULTS_FILE = RESULTS / "results.json"
RECORD_ENV = "CLARINAV_BENCH_RECORD"
TIMEOUT_S = 3600
BENCHMARKS: dict[str, list[str]] = {
    "ltl_to_dfa": ["benchmarks/ltl_to_dfa.py"],
    "planning": ["benchmarks/planning.py"],
    "planning_gaps": ["benchmarks/planning.py", "--gaps"],
    "planning_patrol": ["benchmarks/planning.py", "--patrol"],
    "ambiguity": ["benchmarks/ambiguity.py", "--retrain", "--repeats", "5"],
    "translation": ["benchmarks/translation.py"],
    "memory_writes": ["benchmarks/memory_writes.py"],
    "load_test": ["benchmarks/load_test.py", "--workers", "2", "--think-ms", "3000"],
    "world_loading": ["benchmarks/world_loading.py", "--parts", "2", "--runs", "5"],
    "nav2_import": ["benchmarks/nav2_import.py", "--repeats", "5"],
}
POSTGRES_ARGUMENT = {"memory_writes": [], "load_test": ["--postgres"]}
PACKAGES = ("numpy", "scipy", "scikit-learn", "drake", "spottl", "fastapi", "uvicorn", "psycopg", "ltlf2dfa")


def machine() -> dict[str, object]:
    cpu = platform.processor() or platform.machine()
    try:
        cpu = next(line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                   if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    memory_gib = None
    try:
        kib = next(int(line.split()[1]) for line in Path("/proc/meminfo").read_text().splitlines()
                   if line.startswith("MemTotal"))
        memory_gib = round(kib / 2**20, 1)
    except (OSError, StopIteration, ValueError):
        pass
    return {"platform": platform.platform(), "cpu": cpu, "cores": os.cpu_count(), "memory_gib": memory_gib}


def versions() -> dict[str, str]:
    found = {"python": platform.python_version()}
    for package in ("clarinav", *PACKAGES):
        try:
            found[package] = metadata.version(package)
        except metadata.PackageNotFoundError:
            continue
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                           capture_output=True, text=True)
    if commit.returncode == 0:
        found["git"] = commit.stdout.strip() + ("+changes" if dirty.stdout.strip() else "")
    return found


def load() -> list[float]:
    return [round(value, 2) for value in os.getloadavg()]


def run_one(name: str, command: list[str]) -> tuple[dict[str, object], list[dict[str, object]]]:
    """Run one benchmark script; (its run entry, the figures it recorded)."""
    with tempfile.NamedTemporaryFile(suffix=".jsonl", delete=False) as handle:
        sink = Path(handle.name)
    env = {**os.environ, RECORD_ENV: str(sink),
           "PYTHONPATH": os.pathsep.join(filter(None, [str(ROOT / "benchmarks"), os.environ.get("PYTHONPATH")]))}
    shown = " ".join(["python", *command])
    print(f"bench: {shown}", flush=True)
    started, before, began = datetime.datetime.now(datetime.timezone.utc), load(), time.perf_counter()
    try:
        process = subprocess.run([sys.executable, *command], cwd=ROOT, env=env, capture_output=True, text=True,
                                 timeout=TIMEOUT_S)
        output, code = process.stdout + process.stderr[-4000:], process.returncode
    except subprocess.TimeoutExpired as error:
        output, code = f"{error.stdout or ''}\ntimed out after {TIMEOUT_S} s", -1
    seconds = time.perf_counter() - began
    (RESULTS / f"{name}.txt").write_text(f"$ {shown}\n{output if isinstance(output, str) else output.decode()}",
                                         encoding="utf-8")
    figures = [json.loads(line) for line in sink.read_text(encoding="utf-8").splitlines() if line.strip()]
    sink.unlink(missing_ok=True)
    entry = {"command": shown, "started": started.isoformat(timespec="seconds"), "seconds": round(seconds, 1),
             "load_before": before, "load_after": load(), "exit_code": code, "output": f"benchmarks/results/{name}.txt"}
    for moment in ("before", "after"):   # the load a README sentence states next to the run's figures
        figures.append({"key": f"{name}.load_{moment}", "value": entry[f"load_{moment}"][0], "unit": "",
                        "what": f"1-minute load average {moment} the run", "statistic": "load average", "runs": None,
                        "state": None, "load": entry[f"load_{moment}"][0]})
    print(f"bench: {name}: exit {code}, {len(figures)} figures, {seconds:.0f} s, load {entry['load_after'][0]}",
          flush=True)
    return entry, figures


def read_results(path: Path = RESULTS_FILE) -> dict[str, object]:
    if not path.is_file():
        return {"runs": {}, "figures": {}}
    return json.loads(path.read_text(encoding="utf-8"))


def show(results: dict[str, object], prefix: str) -> None:
    runs = results.get("runs", {})
    for key, figure in sorted(results.get("figures", {}).items()):
        if not key.startswith(prefix):
            continue
        how = ", ".join(str(part) for part in (
            figure["statistic"] + (f" of {figure['runs']}" if figure.get("runs") else ""), figure.get("state"),
            f"load {figure['load']}") if part)
        print(f"{key}  {figure['value']:.4g} {figure['unit']}  ({how})  {figure['what']}  "
              f"[{runs.get(figure['run'], {}).get('command', figure['run'])}]")


README = ROOT / "README.md"
README_FIGURE = re.compile(r"(?P<number>\d[\d,]*(?:\.\d+)?)(?P<between>\s*(?:ns|µs|us|ms|s|min|×|x|%)?[*_]*\s*)"
                           r"(?P<marker><!--\s*bench:\s*(?P<key>[\w.\-]+)\s*-->)")


def update_readme(results: dict[str, object], path: Path = README) -> list[str]:
    """Rewrite the number before each `<!-- bench: KEY -->` with the recorded value, keeping the decimals and
    thousands separators the README shows; returns the keys the results file lacks."""
    figures, missing = results.get("figures", {}), []

    def replace(match: re.Match[str]) -> str:
        figure = figures.get(match["key"])
        if figure is None:
            missing.append(match["key"])
            return match.group()
        text = match["number"]
        decimals = len(text.split(".")[1]) if "." in text else 0
        number = f"{figure['value']:,.{decimals}f}" if "," in text else f"{figure['value']:.{decimals}f}"
        return number + match["between"] + match["marker"]

    lines, fenced = [], False
    for line in path.read_text(encoding="utf-8").split("\n"):
        if re.match(r"^ {0,3}(```|~~~)", line):
            fenced = not fenced
        elif not fenced:   # prose only: a figure's example in a code span or block stays as written
            parts = line.split("`")
            line = "`".join(README_FIGURE.sub(replace, part) if i % 2 == 0 else part for i, part in enumerate(parts))
        lines.append(line)
    path.write_text("\n".join(lines), encoding="utf-8")
    return missing


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="+", choices=sorted(BENCHMARKS), metavar="NAME",
                        help=f"run only these ({', '.join(BENCHMARKS)}), keeping the other figures")
    parser.add_argument("--show", nargs="?", const="", metavar="PREFIX", help="print the recorded figures and stop")
    parser.add_argument("--postgres", metavar="URL", help="scratch PostgreSQL database for the PostgreSQL rows")
    parser.add_argument("--update-readme", action="store_true",
                        help="only rewrite the README's marked figures from the results file")
    args = parser.parse_args()
    results = read_results()
    if args.show is not None:
        show(results, args.show)
        return 0
    if args.update_readme:
        missing = update_readme(results)
        for key in missing:
            print(f"bench: README quotes '{key}', which the results file does not have", file=sys.stderr)
        return 1 if missing else 0
    RESULTS.mkdir(parents=True, exist_ok=True)
    failed = []
    for name in args.only or list(BENCHMARKS):
        command = [*BENCHMARKS[name]]
        if args.postgres and name in POSTGRES_ARGUMENT:
            command += [*POSTGRES_ARGUMENT[name], args.postgres]
        entry, figures = run_one(name, command)
        results["runs"][name] = entry
        results["figures"] = {key: value for key, value in results["figures"].items() if value["run"] != name}
        for figure in figures:
            results["figures"][figure.pop("key")] = {**figure, "run": name}
        if entry["exit_code"] != 0:
            failed.append(name)
        results.update(date=datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                       machine=machine(), versions=versions())
        ordered = {key: results[key] for key in ("date", "machine", "versions", "runs", "figures")}
        RESULTS_FILE.write_text(json.dumps(ordered, indent=1, sort_keys=False) + "\n", encoding="utf-8")
    print(f"bench: wrote {RESULTS_FILE.relative_to(ROOT)}" + (f"; failed: {', '.join(failed)}" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
