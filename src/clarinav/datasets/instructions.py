"""Reading data/instructions.jsonl: our labelled navigation commands (see data/README.md for the schema)."""

from __future__ import annotations

from pathlib import Path

from clarinav.datasets.jsonl import read_jsonl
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
    records: list[Instruction] = []
    seen: set[str] = set()
    for where, data in read_jsonl(file, "instruction file"):
        record = instruction_from_dict(data, file=where.file, line=where.line)
        if record.id in seen:
            raise InputError(f"duplicate id {record.id!r}", Location(file=where.file, line=where.line, field="id"))
        seen.add(record.id)
        records.append(record)
    return records
