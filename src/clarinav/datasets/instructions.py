"""Reading data/instructions.jsonl: our labelled navigation commands (see data/README.md for the schema)."""

from __future__ import annotations

import json
from pathlib import Path

from clarinav.datasets.schema import Instruction, instruction_from_dict
from clarinav.errors import InputError, Location
from clarinav.resources import data_file

DEFAULT_INSTRUCTIONS = data_file("instructions.jsonl")


def load_instructions(path: str | Path | None = None) -> list[Instruction]:
    """All records of a JSONL file (default: the repository's data/instructions.jsonl), validated.

    Raises InputError naming the file, the 1-based line and the field of the first bad record, or a
    duplicate id.
    """
    file = Path(path) if path is not None else DEFAULT_INSTRUCTIONS
    try:
        lines = file.read_text(encoding="utf-8").split("\n")
    except FileNotFoundError:
        raise InputError(f"instruction file not found: {file}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read instruction file {file}: {exc}") from None
    records: list[Instruction] = []
    seen: set[str] = set()
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            data = json.loads(line)
        except json.JSONDecodeError as exc:
            raise InputError(
                f"invalid JSON: {exc.msg}", Location(file=str(file), line=number, column=exc.colno)
            ) from None
        record = instruction_from_dict(data, file=str(file), line=number)
        if record.id in seen:
            raise InputError(f"duplicate id {record.id!r}", Location(file=str(file), line=number, field="id"))
        seen.add(record.id)
        records.append(record)
    return records
