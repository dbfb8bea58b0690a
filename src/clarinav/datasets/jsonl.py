"""Reading the project's JSON Lines files (data/*.jsonl): one object per line, blank lines skipped.

Every reader of a data file (instructions, mission-pattern and combination wordings, dialog scenarios) goes
through `read_jsonl`, so each reads UTF-8 the same way, counts lines the same way (split on "\\n" only, as
`read_pairs` warns for the public sets: `splitlines()` also splits on the separators some sentences hold)
and reports a bad line the same way: an InputError naming the file, the 1-based line and the column.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from clarinav.errors import InputError, Location


def read_jsonl(path: str | Path, what: str = "data file") -> Iterator[tuple[Location, dict[str, Any]]]:
    """Each non-blank line of the file as (where it is, the object it holds).

    Raises InputError when the file cannot be read, or a line is not JSON or not a JSON object.
    """
    file = Path(path)
    try:
        lines = file.read_text(encoding="utf-8").split("\n")
    except FileNotFoundError:
        raise InputError(f"{what} not found: {file}") from None
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"cannot read {what} {file}: {error}") from None
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as error:
            raise InputError(f"invalid JSON: {error.msg}",
                             Location(file=str(file), line=number, column=error.colno)) from None
        if not isinstance(record, dict):
            raise InputError(f"a line must hold a JSON object, got {type(record).__name__}",
                             Location(file=str(file), line=number))
        yield Location(file=str(file), line=number), record
