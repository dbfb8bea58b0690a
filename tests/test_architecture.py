"""The package structure docs/architecture.md promises: no import circle in src/, and each package imports only
what its row of the "may import" table lists (read from the page itself, so page and code cannot drift).

Imports are read with `ast`, not by importing, and every import statement counts, wherever it is: at module level,
inside a function (a lazy import that dodges the import-time loop is still a circle of dependencies), or under
`if TYPE_CHECKING:`.
"""

from __future__ import annotations

import ast
import re
from collections import defaultdict
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCE = ROOT / "src"
PAGE = ROOT / "docs" / "architecture.md"


def _modules() -> dict[str, Path]:
    found = {}
    for path in (SOURCE / "clarinav").rglob("*.py"):
        parts = list(path.relative_to(SOURCE).with_suffix("").parts)
        found[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return found


MODULES = _modules()


def _targets(node: ast.Import | ast.ImportFrom, module: str) -> Iterator[str]:
    """The clarinav modules an import statement loads (`from a import b` loads a.b when b is a module)."""
    if isinstance(node, ast.Import):
        names = [alias.name for alias in node.names]
    else:
        base = node.module or ""
        if node.level:
            package = module.split(".") if MODULES[module].name == "__init__.py" else module.split(".")[:-1]
            base = ".".join(package[:len(package) - node.level + 1] + ([node.module] if node.module else []))
        names = [f"{base}.{alias.name}" if f"{base}.{alias.name}" in MODULES else base for alias in node.names]
    yield from (name for name in names if name == "clarinav" or name.startswith("clarinav."))


def _imports(module: str, source: str | None = None) -> set[str]:
    """The clarinav modules `module` imports anywhere in its text (`source` instead of its file, for the tests)."""
    tree = ast.parse(MODULES[module].read_text(encoding="utf-8") if source is None else source)
    return {name for node in ast.walk(tree) if isinstance(node, (ast.Import, ast.ImportFrom))
            for name in _targets(node, module)}


IMPORTS = {module: _imports(module) for module in MODULES}


def _base_modules() -> set[str]:
    """The modules the page says are "below every package": the backticked names of that paragraph."""
    paragraph = next(p for p in PAGE.read_text(encoding="utf-8").split("\n\n") if "below every package" in p)
    return set(re.findall(r"`(\w+)`", paragraph.split("below every package")[0]))


BASE = _base_modules()


def _circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected groups of more than one module (Tarjan), each a circle of imports."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    circles = []

    def connect(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        for target in graph[node]:
            if target not in index:
                connect(target)
                low[node] = min(low[node], low[target])
            elif target in stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            group = []
            while not group or group[-1] != node:
                group.append(stack.pop())
            if len(group) > 1:
                circles.append(sorted(group))

    for node in graph:
        if node not in index:
            connect(node)
    return circles


def _package(module: str) -> str:
    return module.split(".")[1] if "." in module else "clarinav"


def _table() -> dict[str, set[str] | None]:
    """The page's "may import" column per package (None for "everything")."""
    allowed: dict[str, set[str] | None] = {}
    for line in PAGE.read_text(encoding="utf-8").splitlines():
        row = re.fullmatch(r"\| `(\w+)` \|[^|]*\| ([^|]*) \|", line.strip())
        if row:
            cell = row.group(2)
            allowed[row.group(1)] = None if cell.strip() == "everything" else set(re.findall(r"`(\w+)`", cell))
    return allowed


def test_the_circle_finder_finds_a_circle():
    assert _circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_the_import_reader_counts_imports_inside_functions_and_for_typing():
    source = ("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from clarinav.world import World\n"
              "def late():\n    from .kinds import said_words\n    import clarinav.ltl\n")
    assert _imports("clarinav.language.grounding.index", source) == {
        "clarinav.world", "clarinav.language.grounding.kinds", "clarinav.ltl"}


def test_no_import_circle_in_src():
    graph = {module: {t for t in IMPORTS[module] if t in MODULES and t != module} for module in MODULES}
    assert _circles(graph) == []


def _initialised(module: str, target: str) -> set[str]:
    """What importing `target` from `module` runs: `target` and each package above it that is not one of
    `module`'s own (those are already being imported when `module` runs)."""
    parts = target.split(".")
    packages = {".".join(parts[:k]) for k in range(1, len(parts))}
    return {target} | {p for p in packages if not (module == p or module.startswith(p + "."))}


def test_no_import_circle_through_a_package_init():
    graph = {module: {t for target in IMPORTS[module] for t in _initialised(module, target)
                      if t in MODULES and t != module} for module in MODULES}
    assert _circles(graph) == []


def test_each_package_imports_only_what_the_architecture_page_allows():
    allowed = _table()
    packages = {_package(m) for m in MODULES if "." in m} - BASE
    assert packages <= set(allowed), f"packages missing from the table in {PAGE.name}: {packages - set(allowed)}"
    wrong = defaultdict(set)
    for module, every in IMPORTS.items():
        source = _package(module)
        if source in BASE or source == "clarinav" or allowed.get(source) is None:
            continue
        for target in every:
            package = _package(target)
            if package not in (source, "clarinav") and package not in BASE and package not in allowed[source]:
                wrong[source].add(f"{module} -> {target}")
    assert not wrong, dict(wrong)


def test_base_modules_import_no_package():
    assert BASE == {"errors", "spelling", "resources", "files", "timing"}
    for module in MODULES:
        if _package(module) in BASE:
            assert {_package(t) for t in IMPORTS[module]} <= BASE | {"clarinav"}, module


# Where formula text may be read back into a formula: the edges, where text comes from outside (files, stored
# states, the command line and the API, LLM answers), and Spot, which reads formulas as text. Everywhere else
# formulas are `clarinav.ltl` objects.
FORMULA_TEXT_EDGES = {
    "clarinav.planning.spec": "resolve_formula: --ltl of `clarinav plan`, formulas given to the API as text, and "
                              "a stored plan's formula (ros.export of a plan read back from the server's store)",
    "clarinav.dialog.session": "a stored dialog state (JSON) holds its task as text",
    "clarinav.dialog.scenarios": "data/dialogs.jsonl states the expected formulas as text",
    "clarinav.language.translate.corpus": "the data sets' formulas (CleanUp, Drone, data/instructions.jsonl)",
    "clarinav.language.translate.llm": "an LLM's answer",
    "clarinav.language.translate.mission_training": "Spot compares two formulas up to the order of & and | "
                                                    "(spot.formula of their to_spot text), at training time",
}
# What reads formula text: clarinav.ltl's `parse` (the function, or the module's functions) and Spot's `formula`.
_LTL_PARSE = {("clarinav.ltl", "parse"), ("clarinav.ltl.parse", "parse"), ("clarinav.ltl.parse", "_parse_lark"),
              ("clarinav.ltl.parse", "_parse_cleanup"), ("spot", "formula")}


def _formula_parsers(module: str, source: str | None = None) -> list[int]:
    """Lines of `module` that call a reader of formula text, however it was imported: `from clarinav.ltl import
    parse as p` (absolute or relative), `from clarinav import ltl` then `ltl.parse(...)`, `import clarinav.ltl`
    then `clarinav.ltl.parse(...)`, `import spot` then `spot.formula(...)`."""
    tree = ast.parse(MODULES[module].read_text(encoding="utf-8") if source is None else source)
    functions: set[str] = set()          # local names of a reader
    holders: dict[str, str] = {}         # local name -> the module it is ("clarinav.ltl", "spot")
    package = module.split(".") if module in MODULES and MODULES[module].name == "__init__.py" \
        else module.split(".")[:-1]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.asname:
                    holders[alias.asname] = alias.name
                else:
                    holders[alias.name.split(".")[0]] = alias.name.split(".")[0]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                base = ".".join(package[:len(package) - node.level + 1] + ([node.module] if node.module else []))
            for alias in node.names:
                local = alias.asname or alias.name
                if (base, alias.name) in _LTL_PARSE:
                    functions.add(local)
                elif f"{base}.{alias.name}" in {m for m, _ in _LTL_PARSE}:
                    holders[local] = f"{base}.{alias.name}"

    def dotted(node: ast.expr) -> str | None:
        if isinstance(node, ast.Name):
            return holders.get(node.id)
        if isinstance(node, ast.Attribute):
            inner = dotted(node.value)
            return None if inner is None else f"{inner}.{node.attr}"
        return None

    lines = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        func = node.func
        if isinstance(func, ast.Name) and func.id in functions:
            lines.append(node.lineno)
        elif isinstance(func, ast.Attribute) and (dotted(func.value), func.attr) in _LTL_PARSE:
            lines.append(node.lineno)
    return lines


def test_the_formula_reader_finder_sees_every_way_of_calling_them():
    ways = ["from clarinav.ltl import parse as read\nread(x)", "from ...ltl import parse\nparse(x)",
            "from clarinav import ltl\nltl.parse(x)", "import clarinav.ltl\nclarinav.ltl.parse(x)",
            "import clarinav.ltl as L\nL.parse(x)", "from clarinav.ltl.parse import _parse_lark\n_parse_lark(x, 's')",
            "import spot\nspot.formula(x)", "from spot import formula\nformula(x)"]
    for way in ways:
        assert _formula_parsers("clarinav.language.translate.embedded", way) == [2], way
    assert _formula_parsers("clarinav.language.translate.embedded", "from clarinav.ltl import to_spot\n"
                            "parse = str\nparse(to_spot(x))") == []


def test_formula_text_is_parsed_only_at_the_edges():
    parsing = {module: lines for module in MODULES if not module.startswith("clarinav.ltl")
               and (lines := _formula_parsers(module))}
    assert set(parsing) <= set(FORMULA_TEXT_EDGES), {m: parsing[m] for m in set(parsing) - set(FORMULA_TEXT_EDGES)}
    assert set(FORMULA_TEXT_EDGES) <= set(parsing), f"edges that no longer parse: {set(FORMULA_TEXT_EDGES) - set(parsing)}"


# Folders of tests/ that test no one package: whole-system acceptance, the docs' code blocks, the built wheel.
CROSS_CUTTING_TESTS = {"acceptance", "docs", "packaging"}


def test_tests_mirror_the_package_tree():
    tests = Path(__file__).resolve().parent
    packages = {".".join(m.split(".")[1:]) for m, path in MODULES.items() if path.name == "__init__.py"}
    folders = {".".join(d.relative_to(tests).parts) for d in tests.rglob("*") if d.is_dir() and any(d.glob("test_*.py"))}
    strays = {f for f in folders if f.split(".")[0] not in CROSS_CUTTING_TESTS and f not in packages}
    assert strays == set(), f"test folders that name no package of src/clarinav: {sorted(strays)}"


# ---- the walk of an instruction, watched call by call -----------------------------------------------------------
# `clarinav chat` from the first line to the plan, with the default translator: every call of a clarinav function is
# seen (`sys.setprofile`), so the page's diagram is checked on what runs, not on what is imported.
WALKS = {
    "office": ["Go to the meeting room and then come back to the lobby", "the big one"],
    "paper": ["Go to the room, then my favourite room, and avoid the blue room", "the green one", "the red room"],
}
# Lower modules that run a function handed to them by a higher one (results kept per world): those calls go up
# the layers by design and are not edges of the walk.
CALLBACK_RUNNERS = {("clarinav/world/derived.py", "remembered"), ("clarinav/planning/memo.py", "get")}


def _unit(filename: str) -> str | None:
    """The part of clarinav a source file belongs to: its package, and for `language` its subpackage."""
    if f"{SOURCE}/clarinav/" not in filename:
        return None
    parts = Path(filename).relative_to(SOURCE / "clarinav").with_suffix("").parts
    parts = parts[:-1] if parts[-1] == "__init__" else parts
    return ".".join(parts[:2] if parts[:1] == ("language",) else parts[:1]) or "clarinav"


class _Watch:
    """Cross-unit calls, and the calls of the functions a turn must run once (by the text they were given)."""

    COUNTED = {("language/grounding/ground.py", "ground"), ("dialog/issues.py", "clarification_issues"),
               ("dialog/issues.py", "preference_issues"), ("language/translate/__init__.py", "translate"),
               ("language/verbalize.py", "verbalize"), ("planning/planner.py", "plan"), ("ltl/parse.py", "parse")}

    def __init__(self) -> None:
        self.edges: dict[str, set[str]] = defaultdict(set)
        self.entered: list[str] = []
        self.calls: dict[str, list[str]] = defaultdict(list)
        self.examples: dict[str, str] = {}     # edge -> the first call seen on it

    def __call__(self, frame, event, _arg) -> None:  # noqa: ANN001 - the sys.setprofile signature
        if event != "call":
            return
        code = frame.f_code
        callee = _unit(code.co_filename)
        if callee is None:
            return
        if callee not in self.entered:
            self.entered.append(callee)
        where = code.co_filename.split("/clarinav/", 1)[1]
        if (where, code.co_name) in self.COUNTED:
            said = frame.f_locals.get("text", frame.f_locals.get("grounding"))
            self.calls[code.co_name].append(getattr(said, "text", said) if said is not None else "")
        caller = frame.f_back
        while caller is not None and _unit(caller.f_code.co_filename) is None:
            caller = caller.f_back
        if caller is None or (f"clarinav/{caller.f_code.co_filename.split('/clarinav/', 1)[1]}",
                              caller.f_code.co_name) in CALLBACK_RUNNERS:
            return
        source = _unit(caller.f_code.co_filename)
        if source != callee and callee not in self.edges[source]:
            self.edges[source].add(callee)
            self.examples[f"{source} -> {callee}"] = f"{caller.f_code.co_qualname} -> {code.co_qualname}"


def _chat(world: str, user: str, memory: Path, watch: _Watch | None = None) -> None:
    import gc
    import io
    import sys

    from clarinav.cli.main import main
    from clarinav.resources import find_world

    stdin, hooks = sys.stdin, gc.callbacks[:]
    sys.stdin = io.StringIO("\n".join(WALKS[world]) + "\n")
    gc.callbacks.clear()   # the interpreter calls these wherever a collection starts (a server's GC clock): not the walk
    try:
        sys.setprofile(watch)
        code = main(["chat", "--world", str(find_world(world)), "--user", user, "--yes", "--memory", str(memory)])
    finally:
        sys.setprofile(None)
        sys.stdin = stdin
        gc.callbacks[:] = hooks
    assert code == 0


@pytest.mark.parametrize("world", sorted(WALKS))
def test_a_walk_from_chat_to_the_plan_visits_each_part_once_in_one_direction(world, tmp_path, capsys):
    """One errand with a clarifying question (and on `paper` a preference question) through `clarinav chat`: each
    version of the text is grounded once and its issues derived once, the translator, the read-back and the planner
    run once, no formula text is parsed, the ambiguity detector is never entered, and the calls between the parts
    of clarinav go one way only (no circle; each allowed by the page's table)."""
    _chat(world, "warm-up", tmp_path / "memory.sqlite3")   # models loaded, caches filled: the walk is a warm turn
    watch = _Watch()
    _chat(world, "walker", tmp_path / "memory.sqlite3", watch)
    transcript = capsys.readouterr().out
    assert "Here is my plan" in transcript, transcript

    grounded = watch.calls["ground"]
    assert len(grounded) == len(set(grounded)) >= len(WALKS[world]), grounded
    for check in ("clarification_issues", "preference_issues"):
        assert sorted(watch.calls[check]) == sorted(set(watch.calls[check])), (check, watch.calls[check])
        assert set(watch.calls[check]) <= set(grounded)
    assert [len(watch.calls[name]) for name in ("translate", "verbalize", "plan")] == [1, 1, 1], dict(watch.calls)
    assert watch.calls["translate"][0] in grounded   # the translator read the one grounding of its text
    assert watch.calls["parse"] == []
    assert "language.ambiguity" not in watch.entered

    assert _circles({unit: watch.edges.get(unit, set()) for unit in watch.entered}) == []
    allowed = _table()
    upward = {f"{source} -> {target}": watch.examples[f"{source} -> {target}"] for source, targets in watch.edges.items() for target in targets
              if (package := _package(f"clarinav.{source}")) not in BASE | {"clarinav", "cli"}
              and allowed[package] is not None and _package(f"clarinav.{target}") not in
              {package, "clarinav", *BASE, *allowed[package]}}
    assert upward == {}
    order = [unit for unit in watch.entered if unit.split(".")[0] in ("dialog", "language", "planning")]
    assert order.index("dialog") < order.index("language.grounding") < order.index("language.translate") \
        < order.index("planning"), order
