"""Errors of the memory store that are not the caller's bad input (those are `clarinav.errors.InputError`)."""

from __future__ import annotations

from clarinav.errors import ClarinavError


class StoreError(ClarinavError):
    """The store cannot be used right now: unreachable server, lock held too long, closed store (exit 3)."""

    exit_code = 3


class SchemaError(StoreError):
    """The store was written by a newer clarinav, or the migration list itself is malformed (exit 3)."""
