"""YAML that remembers where each value came from.

PyYAML's `safe_load` drops positions, but error messages must name the line of the offending field, so
we compose the node tree ourselves and record the 1-based line and column of every mapping value and
sequence item under its path, e.g. ``("regions", 2, "shape")``.
"""

from __future__ import annotations

from typing import Any

import yaml

from clarinav.errors import InputError, Location

Path = tuple[str | int, ...]


class SourceMap:
    """Positions of the values of one parsed document, looked up by path."""

    def __init__(self, file: str | None, positions: dict[Path, tuple[int, int]]) -> None:
        self.file = file
        self._positions = positions

    def locate(self, path: Path) -> Location:
        """Location of `path`, or of its nearest ancestor whose position is known."""
        field = ".".join(str(p) if isinstance(p, str) else f"[{p}]" for p in path).replace(".[", "[")
        probe = path
        while probe and probe not in self._positions:
            probe = probe[:-1]
        line, column = self._positions.get(probe, (None, None))
        return Location(file=self.file, line=line, column=column, field=field or None)


def load_yaml(text: str, file: str | None = None) -> tuple[Any, SourceMap]:
    """Parse one YAML document into plain Python values and a map of their positions."""
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        problem = getattr(exc, "problem", None) or str(exc)
        location = Location(file=file, line=mark.line + 1 if mark else None,
                            column=mark.column + 1 if mark else None)
        raise InputError(f"invalid YAML: {problem}", location) from None
    positions: dict[Path, tuple[int, int]] = {}
    if node is None:
        return None, SourceMap(file, positions)
    constructor = yaml.SafeLoader("")

    def convert(current: yaml.Node, path: Path) -> Any:
        positions[path] = (current.start_mark.line + 1, current.start_mark.column + 1)
        if isinstance(current, yaml.MappingNode):
            result: dict[Any, Any] = {}
            for key_node, value_node in current.value:
                key = constructor.construct_object(key_node, deep=True)
                if key in result:
                    raise InputError(f"duplicate key '{key}'", Location(
                        file=file, line=key_node.start_mark.line + 1,
                        column=key_node.start_mark.column + 1, field=str(key)))
                result[key] = convert(value_node, (*path, str(key)))
            return result
        if isinstance(current, yaml.SequenceNode):
            return [convert(item, (*path, index)) for index, item in enumerate(current.value)]
        return constructor.construct_object(current, deep=True)

    return convert(node, ()), SourceMap(file, positions)
