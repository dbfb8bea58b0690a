"""Bounded YAML that remembers where each value came from.

World files come from anyone (the server takes uploads), so PyYAML's own composer is not used: it
recurses once per nesting level, and constructing its node graph expands every alias again (a 500-byte
"billion laughs" document takes minutes and gigabytes). Instead the values are built here from libyaml's
event stream (PyYAML's pure-Python parser when libyaml is missing) with an explicit stack, and every
cap of `WorldLimits` is checked on the event that would pass it, before any work is done for it: the
number of values (an alias counts every value it repeats, but is shared, not copied), the nesting
depth, the length of strings and numbers. Only plain data is accepted: no tags beyond YAML's core
types, no merge keys, no lists or mappings as keys. Each problem becomes one `InputError` naming the
line and column.

Positions are recorded for every value under its path, e.g. ``("regions", 2, "shape")``; a mapping
entry is placed at its key, which is what an error about that field should point at.
"""

from __future__ import annotations

import reprlib
from dataclasses import dataclass, field
from typing import Any

import yaml
from yaml.constructor import SafeConstructor
from yaml.resolver import Resolver

from clarinav.errors import InputError, Location
from clarinav.world.limits import LIMITS, WorldLimits

Path = tuple[str | int, ...]

_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_CORE = "tag:yaml.org,2002:"
_SCALAR_TAGS = frozenset(_CORE + name for name in ("str", "int", "float", "bool", "null", "timestamp"))
_COLLECTION_TAGS = {yaml.MappingStartEvent: _CORE + "map", yaml.SequenceStartEvent: _CORE + "seq"}
_NUMBER_TAGS = frozenset((_CORE + "int", _CORE + "float"))


class SourceMap:
    """Positions of the values of one parsed document, looked up by path."""

    def __init__(self, file: str | None, positions: dict[Path, tuple[int, int]]) -> None:
        self.file = file
        self._positions = positions

    def locate(self, path: Path) -> Location:
        """Location of `path`, or of its nearest ancestor whose position is known."""
        field_name = _one_line(".".join(str(p) if isinstance(p, str) else f"[{p}]" for p in path).replace(".[", "["))
        probe = path
        while probe and probe not in self._positions:
            probe = probe[:-1]
        line, column = self._positions.get(probe, (None, None))
        return Location(file=self.file, line=line, column=column, field=field_name or None)


def load_yaml(text: str, file: str | None = None, limits: WorldLimits = LIMITS) -> tuple[Any, SourceMap]:
    """Parse one YAML document into plain Python values and a map of their positions, within `limits`."""
    if len(text) > limits.file_bytes:
        raise InputError(f"the file is larger than the limit of {limits.file_bytes} bytes", Location(file=file))
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as exc:
        raise InputError(f"the text is not valid Unicode (character {exc.start + 1})", Location(file=file)) from None
    builder = _Builder(file, limits)
    try:
        for event in yaml.parse(text, Loader=_LOADER):
            builder.feed(event)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        problem = " ".join(str(exc.problem or exc.context or "malformed YAML").split())
        raise InputError(f"invalid YAML: {problem}", _location(file, mark)) from None
    except yaml.reader.ReaderError as exc:
        before = text.encode("utf-8")[:exc.position].decode("utf-8", errors="ignore")
        line, column = before.count("\n") + 1, len(before) - before.rfind("\n")
        raise InputError(f"invalid YAML: {exc.reason} (character {exc.character!r})",
                         Location(file=file, line=line, column=column)) from None
    except yaml.YAMLError as exc:
        raise InputError(f"invalid YAML: {' '.join(str(exc).split())}", Location(file=file)) from None
    return builder.root, SourceMap(file, builder.positions)


def _one_line(text: str, limit: int = 80) -> str:
    """`text` on one line and cut to `limit` characters, fit to quote a user's key in a message."""
    flat = " ".join(text.split())
    return flat if len(flat) <= limit else flat[:limit - 3] + "..."


def _location(file: str | None, mark: Any) -> Location:
    if mark is None:
        return Location(file=file)
    return Location(file=file, line=mark.line + 1, column=mark.column + 1)


@dataclass
class _Frame:
    """An open list or mapping: its value, path, the values counted when it opened, its anchor."""

    value: Any
    path: Path
    opened_at: int
    anchor: str | None
    key: Any = None
    has_key: bool = False


@dataclass
class _Builder:
    """Turns parse events into values, enforcing the limits as each event arrives."""

    file: str | None
    limits: WorldLimits
    root: Any = None
    positions: dict[Path, tuple[int, int]] = field(default_factory=dict)
    count: int = 0
    documents: int = 0
    stack: list[_Frame] = field(default_factory=list)
    anchors: dict[str, tuple[Any, int]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self._resolver = Resolver()
        self._constructor = SafeConstructor()
        self._scalars: dict[tuple[Any, ...], Any] = {}

    def fail(self, message: str, mark: Any) -> InputError:
        return InputError(message, _location(self.file, mark))

    def feed(self, event: yaml.Event) -> None:
        if isinstance(event, yaml.ScalarEvent):
            self.add(self.scalar(event), event, size=1)
        elif isinstance(event, yaml.DocumentStartEvent):
            self.documents += 1
            if self.documents > 1:
                raise self.fail("a world file holds one YAML document, found a second ('---')", event.start_mark)
        elif isinstance(event, yaml.AliasEvent):
            if event.anchor not in self.anchors:
                opened = any(frame.anchor == event.anchor for frame in self.stack)
                raise self.fail(f"{'recursive' if opened else 'undefined'} alias '*{event.anchor}'",
                                event.start_mark)
            value, size = self.anchors[event.anchor]
            self.add(value, event, size=size)
        elif isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            if event.tag not in (None, "!", _COLLECTION_TAGS[type(event)]):
                raise self.fail(f"tag '{_one_line(event.tag)}' is not allowed: a world file holds plain YAML "
                                "data", event.start_mark)
            if len(self.stack) >= self.limits.yaml_depth:
                raise self.fail(f"nesting is deeper than the limit of {self.limits.yaml_depth} levels",
                                event.start_mark)
            value: Any = {} if isinstance(event, yaml.MappingStartEvent) else []
            opened_at = self.count
            path = self.add(value, event, size=1)
            self.stack.append(_Frame(value, path, opened_at, event.anchor))
        elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
            frame = self.stack.pop()
            if frame.anchor is not None:
                self.anchors[frame.anchor] = (frame.value, self.count - frame.opened_at)

    def add(self, value: Any, event: yaml.Event, size: int) -> Path:
        """Count `value` (`size` values) and attach it to the open collection; return its path."""
        self.count += size
        if self.count > self.limits.yaml_values:
            raise self.fail(f"the document has more values than the limit of {self.limits.yaml_values} "
                            "(an alias counts every value it repeats)", event.start_mark)
        position = (event.start_mark.line + 1, event.start_mark.column + 1)
        if isinstance(event, yaml.ScalarEvent) and event.anchor is not None:
            self.anchors[event.anchor] = (value, 1)
        if not self.stack:
            self.root = value
            self.positions[()] = position
            return ()
        frame = self.stack[-1]
        if isinstance(frame.value, list):
            path: Path = (*frame.path, len(frame.value))
            frame.value.append(value)
            self.positions[path] = position
            return path
        if not frame.has_key:
            self.set_key(frame, value, event)
            return (*frame.path, str(value))
        path = (*frame.path, str(frame.key))
        frame.value[frame.key] = value
        frame.has_key = False
        self.positions.setdefault(path, position)
        return path

    def set_key(self, frame: _Frame, key: Any, event: yaml.Event) -> None:
        if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)) or isinstance(key, (list, dict)):
            raise self.fail("a mapping key must be a plain value, not a list or mapping", event.start_mark)
        if key in frame.value:
            raise InputError(f"duplicate key {reprlib.repr(key)}", Location(
                file=self.file, line=event.start_mark.line + 1, column=event.start_mark.column + 1,
                field=_one_line(str(key))))
        frame.key, frame.has_key = key, True
        self.positions[(*frame.path, str(key))] = (event.start_mark.line + 1, event.start_mark.column + 1)

    def scalar(self, event: yaml.ScalarEvent) -> Any:
        """The value of a scalar: resolved and constructed once per distinct (tag, text, style)."""
        value = event.value
        if len(value) > self.limits.string_chars:
            raise self.fail(f"a value is longer than the limit of {self.limits.string_chars} characters",
                            event.start_mark)
        if event.tag is None and not event.implicit[0]:
            return value   # quoted: always a string
        memo = (event.tag, value, event.implicit)
        if memo not in self._scalars:
            self._scalars[memo] = self.construct(event)
        return self._scalars[memo]

    def construct(self, event: yaml.ScalarEvent) -> Any:
        value = event.value
        if event.tag in (None, "!"):
            tag = _CORE + "str" if event.tag == "!" else self._resolver.resolve(
                yaml.ScalarNode, value, event.implicit)
        else:
            tag = event.tag
        if tag == _CORE + "merge":
            raise self.fail("merge keys ('<<') are not supported: write the entries out", event.start_mark)
        if tag not in _SCALAR_TAGS:
            raise self.fail(f"tag '{_one_line(tag)}' is not allowed: a world file holds plain YAML data",
                            event.start_mark)
        if tag == _CORE + "str":
            return value
        if tag in _NUMBER_TAGS and len(value) > self.limits.number_chars:
            raise self.fail(f"a number is longer than the limit of {self.limits.number_chars} characters",
                            event.start_mark)
        node = yaml.ScalarNode(tag, value, event.start_mark, event.end_mark, event.style)
        try:
            return self._constructor.yaml_constructors[tag](self._constructor, node)
        except Exception:  # PyYAML's scalar constructors raise assorted errors on explicitly tagged values
            raise self.fail(f"cannot read {reprlib.repr(value)} as {tag.removeprefix(_CORE)}", event.start_mark) \
                from None
