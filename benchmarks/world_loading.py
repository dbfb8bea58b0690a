"""World loading and hostile uploads: how long a large map takes to load, and what a bad upload costs a server.

Part 1, in this process: `load_world` on a 32 x 32 grid world (1,024 regions, no `connections`, so they
are inferred), with the world cache off, against PyYAML's own `safe_load` of the same text as a baseline
(pure Python, and with libyaml) in the same process. Part 2, new processes: `clarinav world show` and a
cold `clarinav plan` on that file, with an empty world cache (first sight of the file) and with the
cache filled by an earlier run; `python -c "import clarinav.world"` is the import floor of loading, and
importing what a plan needs (NumPy, SciPy's sparse graphs, pydrake.solvers, Lark) that of planning. Wall
time and CPU time (user + system, from the child's rusage) are both reported, since the machine may be
shared. Every command runs once before it is measured, with Python's bytecode cache on (in a private
directory), as an installed clarinav would: the figures are not the compiling of clarinav's sources.
Part 3, two `clarinav serve` processes on one SQLite database on loopback: a 5,000-region upload to the
first, the alias bomb of issue 15 (with the first server's resident memory before and after), then the
world list from both processes, and the uploaded world read from the second.

    .venv/bin/python benchmarks/world_loading.py [--runs 5] [--regions 5000] [--json out.json] [--parts 123]
    .venv/bin/python benchmarks/world_loading.py --baseline-src ../main/src   # part 2 also with other code

--baseline-src runs the part-2 commands a second time with another checkout's `src` first on the path
(an older clarinav), in the same run, and prints the ratio of CPU times.

Medians of --runs (3 for the server figures). The load average is printed with the results.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

from load_test import start_server  # noqa: E402  (the load test's way of starting `clarinav serve`)
from recording import record  # noqa: E402

from clarinav.world import grid_world, load_world  # noqa: E402

CLARINAV = [sys.executable, "-m", "clarinav.cli.main"]


def grid_text(rows: int, cols: int, name: str, shape: str = "polygon") -> str:
    """A rows x cols grid world as YAML, without `connections`; `shape` is polygon (4 vertices) or box."""
    data = grid_world(rows, cols).to_dict()
    data["name"] = name
    del data["connections"]
    if shape == "box":
        for region in data["regions"]:
            (x0, y0), _, (x1, y1), _ = region["shape"]["polygon"]
            region["shape"] = {"box": [[min(x0, x1), min(y0, y1)], [max(x0, x1), max(y0, y1)]]}
    return yaml.safe_dump(data, sort_keys=False)


def alias_bomb(levels: int = 6, width: int = 10) -> str:
    lines = ["a0: &a0 [lol]"] + [f"a{n}: &a{n} [" + ", ".join([f"*a{n - 1}"] * width) + "]"
                                 for n in range(1, levels + 1)]
    return "\n".join(lines) + "\n"


def median_ms(action, runs: int) -> float:
    times = []
    for _ in range(runs):
        started = time.perf_counter()
        action()
        times.append((time.perf_counter() - started) * 1000)
    return statistics.median(times)


def in_process(path: Path, runs: int) -> list[tuple[str, float]]:
    import clarinav.world.cache as cache

    text = path.read_text()
    saved, cache.MIN_CHARS = cache.MIN_CHARS, 1 << 62   # cache off: every run parses and validates
    try:
        load = median_ms(lambda: load_world(path), runs)
    finally:
        cache.MIN_CHARS = saved
    pure = median_ms(lambda: yaml.load(text, Loader=yaml.SafeLoader), runs)
    libyaml = median_ms(lambda: yaml.load(text, Loader=yaml.CSafeLoader), runs)
    return [("load_world, cache off", load), ("yaml.safe_load (pure Python), same text", pure),
            ("yaml.load with CSafeLoader (libyaml), same text", libyaml)]


def timed_process(command: list[str], env: dict[str, str]) -> tuple[float, float]:
    """(wall s, CPU s) of one child process."""
    started = time.perf_counter()
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - started
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{' '.join(command)} failed")
    return wall, usage.ru_utime + usage.ru_stime


PLAN_IMPORTS = "import numpy, scipy.sparse.csgraph, pydrake.solvers, lark"
CASES = ("import_floor", "plan_imports", "show_first", "show_cached", "plan_first", "plan_cached")


def processes(path: Path, runs: int, source: Path | None = None) -> list[tuple[str, str, float, float]]:
    """(key, label, median wall s, median CPU s) of each command, with `source` first on PYTHONPATH if given."""
    rows = []
    path_env = {"PYTHONPATH": str(source)} if source else {}
    plan = [*CLARINAV, "plan", "-w", str(path), "--ltl", "F r31_c31 & G !r16_c16", "--json"]
    cases = [("python -c 'import clarinav.world' (import floor)", [sys.executable, "-c", "import clarinav.world"],
              True),
             (f"python -c '{PLAN_IMPORTS}' (what a plan imports)", [sys.executable, "-c", PLAN_IMPORTS], True),
             ("clarinav world show, first sight (empty world cache)", [*CLARINAV, "world", "show", str(path)], False),
             ("clarinav world show, world cached", [*CLARINAV, "world", "show", str(path)], True),
             ("clarinav plan (cold process), first sight", plan, False),
             ("clarinav plan (cold process), world cached", plan, True)]
    for key, (label, command, warm) in zip(CASES, cases, strict=True):
        walls, cpus = [], []
        with tempfile.TemporaryDirectory() as directory:
            env = {name: value for name, value in os.environ.items() if name != "PYTHONDONTWRITEBYTECODE"}
            env.update(CLARINAV_CACHE_DIR=directory, PYTHONPYCACHEPREFIX=str(Path(directory) / "bytecode"),
                       **path_env)
            timed_process(command, env)   # bytecode compiled, grammar and models cached, world cached
            for _ in range(runs):
                if not warm:
                    for entry in Path(directory, "worlds").glob("*.pickle"):
                        entry.unlink()
                wall, cpu = timed_process(command, env)
                walls.append(wall)
                cpus.append(cpu)
        rows.append((key, label, statistics.median(walls), statistics.median(cpus)))
    return rows


def cpu_s(pid: int) -> float:
    """CPU seconds (user + system) process `pid` has used so far."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def resident_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def servers(regions: int, runs: int) -> list[tuple[str, str]]:
    rows: list[tuple[str, str]] = []
    with tempfile.TemporaryDirectory() as directory:
        database = str(Path(directory) / "server.sqlite3")
        token = subprocess.run([*CLARINAV, "users", "add", "bench", "--database", database], check=True,
                               capture_output=True, text=True).stdout.strip()
        headers = {"Authorization": f"Bearer {token}"}
        ports = (18731, 18732)
        first = start_server(database, ports[0], 1, Path(directory) / "first.log")
        second = start_server(database, ports[1], 1, Path(directory) / "second.log")
        try:
            with httpx.Client(base_url=f"http://127.0.0.1:{ports[0]}", headers=headers, timeout=600) as one, \
                    httpx.Client(base_url=f"http://127.0.0.1:{ports[1]}", headers=headers, timeout=600) as two:
                side = max(d for d in range(1, int(regions ** 0.5) + 1) if regions % d == 0)
                text = grid_text(side, regions // side, f"grid-{regions}", shape="box").replace(
                    "description: ''", f"description: run {time.time_ns()}")   # new text: no world cache hit
                started, cpu = time.perf_counter(), cpu_s(first.pid)
                answer = one.post("/api/worlds", content=text, headers={"Content-Type": "application/yaml"})
                rows.append((f"POST {regions}-region world ({len(text) // 1024} KiB)",
                             f"{answer.status_code} in {time.perf_counter() - started:.2f} s (server CPU "
                             f"{cpu_s(first.pid) - cpu:.2f} s)"))
                before = resident_mb(first.pid)
                started = time.perf_counter()
                bomb = one.post("/api/worlds", content=alias_bomb(), headers={"Content-Type": "application/yaml"})
                rows.append((f"POST alias bomb ({len(alias_bomb())} bytes)",
                             f"{bomb.status_code} in {(time.perf_counter() - started) * 1000:.0f} ms, resident "
                             f"memory {before:.0f} -> {resident_mb(first.pid):.0f} MB: {bomb.json()['message']}"))
                for label, client in (("first", one), ("second", two)):
                    listed = median_ms(lambda c=client: c.get("/api/worlds").raise_for_status(), runs)
                    rows.append((f"GET /api/worlds, {label} process", f"{listed:.0f} ms"))
                started, cpu = time.perf_counter(), cpu_s(second.pid)
                two.get(f"/api/worlds/grid-{regions}").raise_for_status()
                rows.append((f"GET /api/worlds/grid-{regions}, second process, first time",
                             f"{(time.perf_counter() - started) * 1000:.0f} ms (server CPU "
                             f"{(cpu_s(second.pid) - cpu) * 1000:.0f} ms)"))
                again = median_ms(lambda: two.get(f"/api/worlds/grid-{regions}").raise_for_status(), runs)
                rows.append((f"GET /api/worlds/grid-{regions}, second process, again", f"{again:.0f} ms"))
        finally:
            for server in (first, second):
                server.terminate()
                server.wait(30)
    return rows


def report_processes(path: Path, args: argparse.Namespace, results: dict) -> None:
    print(f"\n| new process (median of {args.runs}) | wall s | CPU s |\n|---|---|---|")
    results["processes_s"] = {}
    mine = processes(path, args.runs, ROOT / "src")
    for key, label, wall, cpu in mine:
        results["processes_s"][label] = {"wall": wall, "cpu": cpu}
        print(f"| {label} | {wall:.2f} | {cpu:.2f} |")
        for unit_key, value in (("wall_s", wall), ("cpu_s", cpu)):
            record(f"world_loading.grid32.{key}.{unit_key}", value, "s",
                   f"{label}, 32 x 32 grid world, {'wall-clock' if unit_key == 'wall_s' else 'CPU (user + system)'}",
                   runs=args.runs, state="cold process")
    if args.baseline_src:
        print(f"\n| with {args.baseline_src} (median of {args.runs}) | wall s | CPU s | its CPU / ours |"
              "\n|---|---|---|---|")
        results["baseline_s"] = {}
        theirs = processes(path, args.runs, args.baseline_src.resolve())
        for (key, label, wall, cpu), (_, _, _, ours) in zip(theirs, mine, strict=True):
            results["baseline_s"][label] = {"wall": wall, "cpu": cpu}
            print(f"| {label} | {wall:.2f} | {cpu:.2f} | {cpu / ours:.1f}x |")
            record(f"world_loading.grid32.{key}.baseline_cpu_ratio", cpu / ours, "x",
                   f"{label}: CPU of {args.baseline_src.name or args.baseline_src} over this code's, same run",
                   statistic="ratio", runs=args.runs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=5, help="runs per figure (median; default 5)")
    parser.add_argument("--regions", type=int, default=5000, help="regions of the uploaded world (default 5000)")
    parser.add_argument("--parts", default="123", help="the parts to run (default: 123)")
    parser.add_argument("--baseline-src", type=Path, default=None, metavar="DIR",
                        help="also run part 2 with this src directory first on PYTHONPATH, for a ratio")
    parser.add_argument("--json", type=Path, default=None, metavar="FILE", help="also write the figures as JSON")
    args = parser.parse_args()
    results: dict = {"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "machine": platform.machine(),
                     "cpus": os.cpu_count(), "python": platform.python_version(), "yaml": yaml.__version__,
                     "load_average_start": os.getloadavg()}
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "grid32.yaml"
        path.write_text(grid_text(32, 32, "grid32"))
        print(f"32 x 32 grid world, 1,024 regions, {path.stat().st_size // 1024} KiB, connections inferred")
        if "1" in args.parts:
            print("\n| in this process (median of %d) | ms |\n|---|---|" % args.runs)
            results["in_process_ms"] = dict(in_process(path, args.runs))
            for label, value in results["in_process_ms"].items():
                print(f"| {label} | {value:.0f} |")
        if "2" in args.parts:
            report_processes(path, args, results)
    if "3" in args.parts:
        print("\n| two `clarinav serve` processes, one SQLite database | result |\n|---|---|")
        results["server"] = {}
        for label, value in servers(args.regions, 3):
            results["server"][label] = value
            print(f"| {label} | {value} |")
    results["load_average_end"] = os.getloadavg()
    print(f"\nload average at start {results['load_average_start'][0]:.1f}, at end {results['load_average_end'][0]:.1f}"
          f" ({os.cpu_count()} CPUs)")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(results, indent=2) + "\n")


if __name__ == "__main__":
    main()
