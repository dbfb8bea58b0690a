"""The package structure docs/architecture.md promises: no import circle in src/, and each package imports only
what its row of the "may import" table lists (read from the page itself, so page and code cannot drift).

Imports are read with `ast`, not by importing: module-level imports make the circle graph (those under
`if TYPE_CHECKING:` never run, so they are left out); every import, lazy or for typing, counts for the table.
"""

from __future__ import annotations

import ast
import re
from collections import defaultdict
from collections.abc import Iterator
from pathlib import Path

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


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _imports(module: str) -> tuple[set[str], set[str]]:
    """(imports that run when the module is imported, every import in it)."""
    at_import, every = set(), set()

    def visit(nodes: list[ast.stmt], runs: bool) -> None:
        for node in nodes:
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                names = set(_targets(node, module))
                every.update(names)
                if runs:
                    at_import.update(names)
            elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                visit(node.body, False)
            elif isinstance(node, ast.If) and _is_type_checking(node):
                visit(node.body, False)
                visit(node.orelse, runs)
            else:
                for field in ("body", "orelse", "finalbody"):
                    visit(getattr(node, field, []), runs)
                for handler in getattr(node, "handlers", []):
                    visit(handler.body, runs)

    visit(ast.parse(MODULES[module].read_text(encoding="utf-8")).body, True)
    return at_import, every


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


def test_no_import_circle_in_src():
    graph = {module: {t for t in IMPORTS[module][0] if t in MODULES and t != module} for module in MODULES}
    assert _circles(graph) == []


def test_each_package_imports_only_what_the_architecture_page_allows():
    allowed = _table()
    packages = {_package(m) for m in MODULES if "." in m} - BASE
    assert packages <= set(allowed), f"packages missing from the table in {PAGE.name}: {packages - set(allowed)}"
    wrong = defaultdict(set)
    for module, (_, every) in IMPORTS.items():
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
            assert {_package(t) for t in IMPORTS[module][1]} <= BASE | {"clarinav"}, module


# Where formula text may be read back into a formula: the edges, where text comes from outside (files, stored
# states, the command line and the API, LLM answers). Everywhere else formulas are `clarinav.ltl` objects.
FORMULA_TEXT_EDGES = {
    "clarinav.planning.spec": "resolve_formula: --ltl of `clarinav plan` and formulas given to the API as text",
    "clarinav.dialog.session": "a stored dialog state (JSON) holds its task as text",
    "clarinav.dialog.scenarios": "data/dialogs.jsonl states the expected formulas as text",
    "clarinav.language.translate.corpus": "the data sets' formulas (CleanUp, Drone, data/instructions.jsonl)",
    "clarinav.language.translate.llm": "an LLM's answer",
}


def _formula_parsers(module: str) -> list[int]:
    """Lines of `module` that call `clarinav.ltl.parse` (under any name it was imported as)."""
    tree = ast.parse(MODULES[module].read_text(encoding="utf-8"))
    names = {alias.asname or alias.name for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)
             and node.module in ("clarinav.ltl", "clarinav.ltl.parse") for alias in node.names
             if alias.name == "parse"}
    return [node.lineno for node in ast.walk(tree) if isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name) and node.func.id in names]


def test_formula_text_is_parsed_only_at_the_edges():
    parsing = {module: lines for module in MODULES if not module.startswith("clarinav.ltl")
               and (lines := _formula_parsers(module))}
    assert set(parsing) <= set(FORMULA_TEXT_EDGES), {m: parsing[m] for m in set(parsing) - set(FORMULA_TEXT_EDGES)}


# Folders of tests/ that test no one package: whole-system acceptance, the docs' code blocks, the built wheel.
CROSS_CUTTING_TESTS = {"acceptance", "docs", "packaging"}


def test_tests_mirror_the_package_tree():
    tests = Path(__file__).resolve().parent
    packages = {".".join(m.split(".")[1:]) for m, path in MODULES.items() if path.name == "__init__.py"}
    folders = {".".join(d.relative_to(tests).parts) for d in tests.rglob("*") if d.is_dir() and any(d.glob("test_*.py"))}
    strays = {f for f in folders if f.split(".")[0] not in CROSS_CUTTING_TESTS and f not in packages}
    assert strays == set(), f"test folders that name no package of src/clarinav: {sorted(strays)}"
