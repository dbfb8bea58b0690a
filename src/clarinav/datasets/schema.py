"""The record type of data/instructions.jsonl and its validation.

One `Instruction` is a navigation command on one map with its label, the spans that make it ambiguous or
preference-dependent, the clarifying question and the answers a user may give. Validation is strict and
names the offending field, because other components train and test on these records.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

from clarinav.errors import InputError, Location

Label = Literal["ambiguous", "clear", "preference"]
LABELS: tuple[str, ...] = ("ambiguous", "clear", "preference")
FIELDS = ("id", "group", "world", "label", "text", "spans", "question", "answers", "ltl", "preference_key", "source")


@dataclass(frozen=True)
class Span:
    """A phrase of `text` (text[start:end]) and the regions it may refer to."""

    text: str
    start: int
    end: int
    candidates: tuple[str, ...]


@dataclass(frozen=True)
class Answer:
    """A user's reply to the question, the regions it picks (one per span) and the settled command."""

    answer: str
    regions: tuple[str, ...]
    rewrite: str
    ltl: str | None = None


@dataclass(frozen=True)
class Instruction:
    """One labelled command; `ltl` is the intended formula of a clear command (Spot syntax, region ids)."""

    id: str
    group: str
    world: str
    label: Label
    text: str
    spans: tuple[Span, ...]
    question: str | None
    answers: tuple[Answer, ...]
    ltl: str | None
    preference_key: str | None
    source: str

    def to_dict(self) -> dict[str, Any]:
        """The JSONL shape (field order fixed, `answers[i].ltl` always present)."""
        return {
            "id": self.id,
            "group": self.group,
            "world": self.world,
            "label": self.label,
            "text": self.text,
            "spans": [
                {"text": s.text, "start": s.start, "end": s.end, "candidates": list(s.candidates)} for s in self.spans
            ],
            "question": self.question,
            "answers": [
                {"answer": a.answer, "regions": list(a.regions), "rewrite": a.rewrite, "ltl": a.ltl}
                for a in self.answers
            ],
            "ltl": self.ltl,
            "preference_key": self.preference_key,
            "source": self.source,
        }


def instruction_from_dict(data: Any, file: str | None = None, line: int | None = None) -> Instruction:
    """Validate one decoded JSON object; InputError names file, line and field of the first problem."""

    def fail(message: str, field: str | None = None) -> InputError:
        return InputError(message, Location(file=file, line=line, field=field))

    if not isinstance(data, Mapping):
        raise fail(f"a record must be a JSON object, got {type(data).__name__}")
    unknown = sorted(set(data) - set(FIELDS))
    if unknown:
        raise fail(f"unknown field (allowed: {', '.join(FIELDS)})", unknown[0])
    missing = [name for name in FIELDS if name not in data]
    if missing:
        raise fail("missing field", missing[0])

    def text(name: str, value: Any, optional: bool = False) -> str | None:
        if value is None and optional:
            return None
        if not isinstance(value, str) or not value.strip():
            raise fail("must be a non-empty string" + (" or null" if optional else ""), name)
        return value

    label = data["label"]
    if label not in LABELS:
        raise fail(f"must be one of {', '.join(LABELS)}, got {label!r}", "label")
    body = text("text", data["text"])
    assert body is not None
    spans = _spans(data["spans"], body, fail)
    answers = _answers(data["answers"], fail)
    question = text("question", data["question"], optional=True)
    key = text("preference_key", data["preference_key"], optional=True)
    if label in ("ambiguous", "preference"):
        if not spans:
            raise fail(f"a {label} record needs at least one span", "spans")
        if question is None:
            raise fail(f"a {label} record needs a clarifying question", "question")
        if not answers:
            raise fail(f"a {label} record needs at least one answer", "answers")
    if (label == "preference") != (key is not None):
        raise fail("set exactly when label is 'preference'", "preference_key")
    return Instruction(
        id=text("id", data["id"]) or "",
        group=text("group", data["group"]) or "",
        world=text("world", data["world"]) or "",
        label=label,
        text=body,
        spans=spans,
        question=question,
        answers=answers,
        ltl=text("ltl", data["ltl"], optional=True),
        preference_key=key,
        source=text("source", data["source"]) or "",
    )


def _spans(value: Any, body: str, fail: Any) -> tuple[Span, ...]:
    if not isinstance(value, list):
        raise fail("must be a list", "spans")
    spans = []
    for index, item in enumerate(value):
        field = f"spans[{index}]"
        if not isinstance(item, Mapping) or set(item) != {"text", "start", "end", "candidates"}:
            raise fail("must be an object with text, start, end, candidates", field)
        start, end = item["start"], item["end"]
        if not (isinstance(start, int) and isinstance(end, int) and 0 <= start < end <= len(body)):
            raise fail(f"start/end ({start}, {end}) outside the text (length {len(body)})", f"{field}.start")
        if body[start:end] != item["text"]:
            raise fail(f"text[{start}:{end}] is {body[start:end]!r}, not {item['text']!r}", f"{field}.text")
        candidates = item["candidates"]
        if not isinstance(candidates, list) or not candidates or not all(isinstance(c, str) for c in candidates):
            raise fail("must be a non-empty list of region ids", f"{field}.candidates")
        spans.append(Span(item["text"], start, end, tuple(candidates)))
    return tuple(spans)


def _answers(value: Any, fail: Any) -> tuple[Answer, ...]:
    if not isinstance(value, list):
        raise fail("must be a list", "answers")
    answers = []
    for index, item in enumerate(value):
        field = f"answers[{index}]"
        if (
            not isinstance(item, Mapping)
            or not {"answer", "regions", "rewrite"} <= set(item)
            or not set(item) <= {"answer", "regions", "rewrite", "ltl"}
        ):
            raise fail("must be an object with answer, regions, rewrite and optional ltl", field)
        for name in ("answer", "rewrite"):
            if not isinstance(item[name], str) or not item[name].strip():
                raise fail("must be a non-empty string", f"{field}.{name}")
        regions = item["regions"]
        if not isinstance(regions, list) or not regions or not all(isinstance(r, str) for r in regions):
            raise fail("must be a non-empty list of region ids", f"{field}.regions")
        ltl = item.get("ltl")
        if ltl is not None and (not isinstance(ltl, str) or not ltl.strip()):
            raise fail("must be a non-empty string or null", f"{field}.ltl")
        answers.append(Answer(item["answer"], tuple(regions), item["rewrite"], ltl))
    return tuple(answers)
