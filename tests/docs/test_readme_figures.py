"""The README's performance figures are those of the committed results file (`make bench` writes it).

A measured figure in README.md is written as the number and its unit followed by the key of the figure in
benchmarks/results/results.json, e.g. `**5 ms**<!-- bench: planning.grid_1000.k3.discrete_ms -->`; it must
equal the recorded value rounded to the decimals the README shows. A time (ns, µs, ms, s, min) or a ratio
(`15×`, `5.8x`) in the README's prose without such a key fails this test: it would be a figure nothing checks.
Numbers in code spans and code blocks are not figures (commands, options, transcripts).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from tests.docs.markdown_blocks import ROOT

README = ROOT / "README.md"
RESULTS = ROOT / "benchmarks" / "results" / "results.json"
MARKER = re.compile(r"<!--\s*bench:\s*(?P<key>[\w.\-]+)\s*-->")
NUMBER_BEFORE = re.compile(r"(?P<number>\d[\d,]*(?:\.\d+)?)\s*(?P<unit>ns|µs|us|ms|s|min|×|x|%)?[*_]*\s*$")
TIMING = re.compile(r"(?<![\w.,])(?P<number>\d[\d,]*(?:\.\d+)?)(?:\s?(?P<time>ns|µs|us|ms|s|min|minutes|seconds)\b"
                    r"|(?P<ratio>[×x])(?![\w]))")
UNITS = {"×": "x", "us": "µs"}


def _prose_lines() -> list[tuple[int, str]]:
    """(line number, text) of README lines outside fenced blocks, with inline code spans blanked out."""
    lines, fenced = [], False
    for number, line in enumerate(README.read_text(encoding="utf-8").splitlines(), 1):
        if re.match(r"^ {0,3}(```|~~~)", line):
            fenced = not fenced
            continue
        if not fenced:
            lines.append((number, re.sub(r"`[^`]*`", lambda m: " " * len(m.group()), line)))
    return lines


@pytest.fixture(scope="module")
def figures() -> dict[str, dict]:
    if not RESULTS.is_file():
        pytest.fail(f"{RESULTS.relative_to(ROOT)} is missing: run `make bench`", pytrace=False)
    results = json.loads(RESULTS.read_text(encoding="utf-8"))
    for field in ("date", "machine", "versions", "runs", "figures"):
        assert field in results, f"{RESULTS.relative_to(ROOT)} has no '{field}'"
    for run in results["runs"].values():
        assert {"command", "load_before", "load_after"} <= set(run)
    return results["figures"]


def test_every_marked_figure_is_the_recorded_value(figures: dict[str, dict]) -> None:
    problems = []
    for number, line in _prose_lines():
        for marker in MARKER.finditer(line):
            key, where = marker["key"], f"README.md:{number}"
            quoted = NUMBER_BEFORE.search(MARKER.sub("", line[:marker.start()]))
            if key not in figures:
                problems.append(f"{where}: no figure '{key}' in {RESULTS.relative_to(ROOT)} (`python "
                                "benchmarks/run.py --show` lists them; `make bench` records them)")
                continue
            if quoted is None:
                problems.append(f"{where}: <!-- bench: {key} --> must follow the number it vouches for")
                continue
            figure, text = figures[key], quoted["number"].replace(",", "")
            decimals = len(text.split(".")[1]) if "." in text else 0
            expected = round(figure["value"], decimals)
            unit = UNITS.get(quoted["unit"] or "", quoted["unit"] or "")
            if abs(float(text) - expected) > 10 ** -(decimals + 3):
                problems.append(f"{where}: README says {quoted['number']} but {key} is {figure['value']:.6g} "
                                f"{figure['unit']} (shown with {decimals} decimals: {expected:.{decimals}f})")
            elif unit and unit != figure["unit"]:
                problems.append(f"{where}: README's unit '{quoted['unit']}' is not the recorded '{figure['unit']}'"
                                f" of {key}")
    assert not problems, "\n".join(problems)


def test_no_timing_or_ratio_in_the_readme_without_its_recorded_figure() -> None:
    unmarked = []
    for number, line in _prose_lines():
        for match in TIMING.finditer(line):
            if not MARKER.match(re.sub(r"^[\s*_]*", "", line[match.end():])):
                unmarked.append(f"README.md:{number}: '{match.group().strip()}'")
    assert not unmarked, ("measured figures without <!-- bench: KEY --> (record them in a benchmark, run `make "
                          "bench`, and quote them with their key; see README 'Adding a figure'):\n"
                          + "\n".join(unmarked))
