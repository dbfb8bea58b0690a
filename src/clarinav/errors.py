"""Errors users can act on, each with the exit code the CLI returns for it.

`InputError` (exit 2) is bad input: a world file, a formula, a flag. It carries where the problem is
(file, line, column, field) so one line on stderr is enough to fix it. `InfeasibleError` (exit 3) is a
well-formed request that cannot be done, such as a specification no path satisfies.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Location:
    """Where a problem is: any of file, line (1-based), column (1-based) and field may be unknown."""

    file: str | None = None
    line: int | None = None
    column: int | None = None
    field: str | None = None

    def __str__(self) -> str:
        parts = [self.file or "<input>"]
        if self.line is not None:
            parts.append(f"line {self.line}")
        if self.column is not None:
            parts.append(f"column {self.column}")
        text = ", ".join(parts) if len(parts) > 1 else parts[0]
        if self.field:
            text += f", field '{self.field}'"
        return text


class ClarinavError(Exception):
    """Base of every error clarinav raises on purpose."""

    exit_code = 2

    def __init__(self, message: str, location: Location | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.location = location

    def __str__(self) -> str:
        if self.location is None:
            return self.message
        return f"{self.location}: {self.message}"


class InputError(ClarinavError):
    """The input is malformed or refers to something that does not exist (exit code 2)."""

    exit_code = 2


class InfeasibleError(ClarinavError):
    """The input is well formed but the request cannot be carried out (exit code 3)."""

    exit_code = 3
