"""The fenced code blocks of README.md and docs/*.md, with where they are and whether they may be skipped.

A hand-written reader because the rules are this project's own (see README "Documentation is tested"): a
```sh / ```python block runs; a ```text block is output, and a transcript when its first line starts with
"$ " (the commands after "$ " run, and the lines below each must appear in its output, in order, "..."
standing for anything); `<!-- skip: reason -->` on the line before a fence skips it, visibly, with the
reason. pytest-markdown-docs, sybil and pytest-codeblocks each run one of these kinds and have their own
skip syntax; this reader is 80 lines.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
RUN_LANGUAGES = {"sh": "sh", "bash": "sh", "shell": "sh", "console": "sh", "python": "python", "py": "python"}
OTHER_LANGUAGES = {"text", "yaml", "json", "jsonl", "toml", "gbnf", "lark", "sql", "html", "ini", "mermaid",
                   "diff"}
FENCE = re.compile(r"^(?P<indent> {0,3})(?P<fence>`{3,}|~{3,})\s*(?P<lang>[^\s`]*)")
SKIP = re.compile(r"^\s*<!--\s*skip:\s*(?P<reason>.+?)\s*-->\s*$")


@dataclass(frozen=True)
class Block:
    path: Path
    line: int              # 1-based line of the opening fence
    lang: str
    code: str
    skip: str | None       # the reason given in <!-- skip: reason -->, if any

    @property
    def where(self) -> str:
        return f"{self.path.relative_to(ROOT)}:{self.line}"

    @property
    def kind(self) -> str:
        """"sh", "python", "transcript", "other", or "untagged"."""
        if self.lang in RUN_LANGUAGES:
            return RUN_LANGUAGES[self.lang]
        if self.lang == "text" and self.code.startswith("$ "):
            return "transcript"
        return "other" if self.lang in OTHER_LANGUAGES else "untagged"


def doc_files() -> list[Path]:
    return [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def blocks(path: Path) -> list[Block]:
    """Every fenced block of one Markdown file, in order; an unclosed fence runs to the end of the file."""
    lines = path.read_text(encoding="utf-8").splitlines()
    found: list[Block] = []
    index = 0
    while index < len(lines):
        opening = FENCE.match(lines[index])
        if not opening:
            index += 1
            continue
        fence, indent = opening["fence"], len(opening["indent"])
        previous = next((lines[i] for i in range(index - 1, -1, -1) if lines[i].strip()), "")
        skip = SKIP.match(previous)
        body: list[str] = []
        end = index + 1
        while end < len(lines) and not (lines[end].strip().startswith(fence[0] * len(fence))
                                        and not lines[end].strip().strip(fence[0])):
            body.append(lines[end][indent:] if lines[end][:indent].isspace() else lines[end])
            end += 1
        found.append(Block(path, index + 1, opening["lang"].lower(), "\n".join(body) + "\n",
                           skip["reason"] if skip else None))
        index = end + 1
    return found


def transcript(code: str) -> list[tuple[str, list[str]]]:
    """(command, expected output lines) for each "$ command" of a transcript block."""
    steps: list[tuple[str, list[str]]] = []
    for line in code.splitlines():
        if line.startswith("$ "):
            steps.append((line[2:], []))
        elif steps and line.strip():
            steps[-1][1].append(line)
    return steps


def missing_lines(expected: list[str], output: str) -> list[str]:
    """The expected lines not found in `output` in order ("..." matches anything; spacing is not compared)."""
    def pattern(line: str) -> re.Pattern[str]:
        parts = [re.escape(" ".join(part.split())) for part in line.split("...")]
        return re.compile(r"^\s*" + ".*".join(parts) + r"\s*$")

    actual = [" ".join(line.split()) for line in output.splitlines()]
    position, missing = 0, []
    for line in expected:
        wanted = pattern(line)
        hit = next((i for i in range(position, len(actual)) if wanted.match(actual[i])), None)
        if hit is None:
            missing.append(line)
        else:
            position = hit + 1
    return missing
