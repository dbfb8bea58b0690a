"""Expand hand-written seed commands (data/seeds/*.yaml) into labelled `Instruction` records.

A seed is a command with its ambiguous or preference spans in square brackets and, for each span, a spec
saying which regions it may mean on the map:

- ``the <category>``: a singular definite reference ("the meeting room"); ambiguous when the category has
  several regions on this map, clear when it has one, and the seed is skipped on maps with none;
- ``any <category>``: a free choice ("any bathroom", "either meeting room"), clear, a disjunction in LTL;
- ``all <category>``: a collective reference ("both bedrooms"), clear; the LTL uses ``{i&:EXPR}``;
- ``rooms`` / ``places`` (optionally ``-id`` exclusions) or a list of ids: an open reference the robot
  cannot settle alone ("the room where I left my keys").

Seeds in a world's file run on that world; seeds in ``portable.yaml`` run on each world it lists and take
their label from the map, which gives the map-dependent pairs ("go to the meeting room" is clear in the studio and
ambiguous in the office). LTL templates name spans as ``{0}``, ``{1}``; ``{i&:F(%)}`` / ``{i|:EXPR}`` join
EXPR over a span's regions. Answers, questions and rewrites are derived from the map (names, sizes, colours)
with a generator seeded by the record id, so a rebuild is byte-identical. A seed may give ``as`` to say how a
rewrite names the chosen region ("to {the}" for "go [there]").
"""

from __future__ import annotations

import hashlib
import random
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from clarinav.datasets.augment import MARK, paraphrases, strip_marks
from clarinav.datasets.schema import Answer, Instruction, Label, Span
from clarinav.errors import InputError, Location
from clarinav.world import Region, World

CATEGORY_SYNONYMS: dict[str, tuple[str, ...]] = {
    "bathroom": ("bathroom", "restroom", "toilet", "washroom"),
    "meeting room": ("meeting room", "conference room"),
    "lab": ("lab", "laboratory"),
    "corridor": ("corridor", "hallway", "hall"),
    "office": ("office",),
    "bedroom": ("bedroom",),
}
PLURALS = {"office": "offices", "lab": "labs", "bathroom": "bathrooms", "meeting room": "meeting rooms"}
PLACEHOLDER = re.compile(r"\{(\d+)(?:([&|]):([^{}]*))?\}")
MAX_LISTED_OPTIONS = 6
MAX_ANSWERS = 4
PREFERENCE_KEYS: dict[str, tuple[str, tuple[str, ...]]] = {
    "favourite room": (
        "Which room is your favourite: {options}?",
        ("{the}, I love it there", "my favourite is {the}", "{name}", "definitely {the}"),
    ),
    "least liked room": (
        "Which room do you like the least: {options}?",
        ("{the}, I can't stand it", "I like {the} the least", "{name}", "probably {the}"),
    ),
    "reading room": (
        "Where do you usually read: {options}?",
        ("I usually read in {the}", "{the}", "mostly in {the}", "{name}, it's quiet"),
    ),
    "usual spot": (
        "Where is your usual spot: {options}?",
        ("my usual spot is {the}", "{the}", "I'm always in {the}", "{name}"),
    ),
    "my office": (
        "Which office is yours: {options}?",
        ("mine is {the}", "{name}", "I work in {the}", "{the}, that's mine"),
    ),
    "my bedroom": (
        "Which bedroom is yours: {options}?",
        ("{the} is mine", "I sleep in {the}", "{name}", "mine is {the}"),
    ),
    "favourite meeting room": (
        "Which meeting room do you prefer: {options}?",
        ("I prefer {the}", "{name}", "{the}, always", "I like {the} better"),
    ),
    "coffee spot": (
        "Where do you like to have your coffee: {options}?",
        ("{the}", "I have my coffee in {the}", "usually {the}", "{name}"),
    ),
    "lunch spot": (
        "Where do you usually have lunch: {options}?",
        ("I eat in {the}", "{the}", "usually {the}", "{name}"),
    ),
    "relaxing spot": (
        "Where do you like to relax: {options}?",
        ("I relax in {the}", "{the}", "{name}, it's calm", "mostly {the}"),
    ),
    "preferred bathroom": (
        "Which bathroom do you prefer: {options}?",
        ("{the}", "I prefer {the}", "{name}, please", "always {the}"),
    ),
    "my classroom": ("Which classroom is yours: {options}?", ("mine is {the}", "I teach in {the}", "{name}", "{the}")),
    "favourite colour": (
        "Which colour do you like best: {options}?",
        ("{the}", "I love {color}", "{color}, of course", "{the}, I like {color}"),
    ),
    "workspace": ("Where do you usually work: {options}?", ("I work in {the}", "{the}", "mostly {the}", "{name}")),
}


@dataclass(frozen=True)
class _Reference:
    """One bracketed span resolved on one map."""

    mode: str  # "the", "any", "all", "open"
    category: str | None
    regions: tuple[str, ...]

    @property
    def undecided(self) -> bool:
        return self.mode in ("the", "open") and len(self.regions) > 1


def expand_seed_file(
    data: Any, stem: str, worlds: Mapping[str, World], variants: Mapping[str, int], file: str
) -> list[Instruction]:
    """All records of one seed file: each seed on its world(s), with `variants[label]` paraphrases each."""
    if not isinstance(data, Mapping):
        raise InputError("a seed file must be a mapping", _where(file))
    portable = isinstance(data.get("world"), list)
    names: list[Any] = list(data["world"]) if portable else [data.get("world")]
    for name in names:
        if not isinstance(name, str) or name not in worlds:
            raise InputError(f"unknown world {name!r} (known: {', '.join(worlds)})", _where(file, "world"))
    records: list[Instruction] = []
    for section in ("ambiguous", "clear", "preference", "items"):
        for index, item in enumerate(data.get(section) or []):
            field = f"{section}[{index}]"
            seed = _normalise_item(item, section, file, field)
            group = f"{stem}-{hashlib.sha1(seed['text'].encode()).hexdigest()[:8]}"
            for name in names:
                records.extend(
                    _expand(seed, section, group, worlds[name], variants, file, field, skip_unresolved=portable)
                )
    return records


def _where(file: str, field: str | None = None) -> Location:
    return Location(file=file, field=field)


def _normalise_item(item: Any, section: str, file: str, field: str) -> dict[str, Any]:
    if isinstance(item, list) and len(item) == 2 and section == "clear":
        item = {"text": item[0], "ltl": item[1]}
    if not isinstance(item, Mapping) or not isinstance(item.get("text"), str):
        raise InputError("a seed needs a 'text' string", _where(file, field))
    seed = dict(item)
    seed.setdefault("spans", [])
    if len(MARK.findall(seed["text"])) != len(seed["spans"]):
        raise InputError(
            f"{len(MARK.findall(seed['text']))} bracketed spans but {len(seed['spans'])} specs",
            _where(file, f"{field}.spans"),
        )
    return seed


def _expand(
    seed: dict[str, Any],
    section: str,
    group: str,
    world: World,
    variants: Mapping[str, int],
    file: str,
    field: str,
    skip_unresolved: bool,
) -> list[Instruction]:
    resolved = [_resolve(spec, world, file, f"{field}.spans[{i}]") for i, spec in enumerate(seed["spans"])]
    references = _plausible(resolved, world, seed.get("ltl") or "")
    label = _label(seed, section, references, file, field)
    if label is None or any(not r.regions or not _fits(r, seed["text"], i) for i, r in enumerate(references)):
        if skip_unresolved:
            return []
        raise InputError(
            f"no usable record on world '{world.name}': a span matches no region, 'both'/"
            "'either' does not match two, or a preference span is not open",
            _where(file, field),
        )
    base = seed["text"]
    texts = [(base, ())] + paraphrases(base, variants[label], group)
    records = []
    for number, (marked, _) in enumerate(texts):
        record_id = f"{group}.{world.name}.{number}"
        records.append(_record(seed, marked, label, references, world, group, record_id, file, field))
    return records


def _plausible(references: Sequence[_Reference], world: World, template: str) -> list[_Reference]:
    """Drop readings no user means: regions the robot cannot reach (forbidden, or only through forbidden
    ones), a region another span of the command names on its own ("avoid [the room I dislike] and go to
    [the kitchen]"), and the start region for a span the command avoids (false from the first step)."""
    reachable = world.reachable()
    named = {r.regions[0] for r in references if len(r.regions) == 1 and r.mode in ("the", "open")}
    avoided = {int(i) for i in re.findall(r"!\s*\(?\{(\d+)\}", template)}
    result = []
    for index, reference in enumerate(references):
        keep = [r for r in reference.regions if r in reachable]
        if len(keep) > 1:
            keep = [r for r in keep if r not in named] or keep
        if index in avoided:
            keep = [r for r in keep if r != world.start_region]
        result.append(_Reference(reference.mode, reference.category, tuple(keep)))
    return result


def _fits(reference: _Reference, marked: str, index: int) -> bool:
    """'both'/'either' need exactly two regions; collectives need at least two."""
    words = MARK.findall(marked)[index].lower().split()
    if {"both", "either"} & set(words):
        return len(reference.regions) == 2
    return reference.mode != "all" or len(reference.regions) >= 2


def _label(
    seed: Mapping[str, Any], section: str, references: Sequence[_Reference], file: str, field: str
) -> str | None:
    undecided = any(r.undecided for r in references)
    if section == "preference" or seed.get("key"):
        if seed.get("key") not in PREFERENCE_KEYS:
            raise InputError(f"unknown preference key {seed.get('key')!r}", _where(file, f"{field}.key"))
        # The first span is the preference; a map where another span is ambiguous too is left out, since
        # such a command would need disambiguation before the preference question.
        settled = all(not r.undecided for r in references[1:])
        return "preference" if references[0].undecided and settled else None
    if section == "ambiguous":
        if not undecided:
            raise InputError("an ambiguous seed needs a span with several candidates", _where(file, field))
        return "ambiguous"
    if section == "clear" and undecided:
        raise InputError("a clear seed has a span with several candidates", _where(file, field))
    return "ambiguous" if undecided else "clear"


def _resolve(spec: Any, world: World, file: str, field: str) -> _Reference:
    if isinstance(spec, list):
        for region_id in spec:
            if not world.has(region_id):
                raise InputError(f"unknown region {region_id!r} in world '{world.name}'", _where(file, field))
        return _Reference("open", None, tuple(spec))
    if not isinstance(spec, str):
        raise InputError("a span spec is a string or a list of region ids", _where(file, field))
    words = spec.split()
    head, rest = words[0], words[1:]
    if head in ("rooms", "places"):
        pool = [r.id for r in (world.rooms if head == "rooms" else world.places)]
        excluded = {w[1:] for w in rest if w.startswith("-")}
        for region_id in excluded:
            if not world.has(region_id):
                raise InputError(f"unknown region {region_id!r} in world '{world.name}'", _where(file, field))
        return _Reference("open", None, tuple(r for r in pool if r not in excluded and r not in world.forbidden))
    if head in ("the", "any", "all") and rest:
        category = " ".join(rest)
        return _Reference(head, category, tuple(r.id for r in world.places if matches_category(r, category)))
    raise InputError(f"bad span spec {spec!r}", _where(file, field))


def matches_category(region: Region, category: str) -> bool:
    """Whether a region is a `category` ("room", "bathroom", "meeting room"...).

    By kind for "room"; otherwise by its type attribute, its name (or the name's last words: "west
    restroom") or an alias equal to the category or one of its synonyms. Aliases do not match by suffix:
    "sports hall" is a gym, not a corridor.
    """
    if category == "room":
        return region.kind == "room"
    words = CATEGORY_SYNONYMS.get(category, (category,))
    kind = str(region.attributes.get("type", "")).lower()
    name = region.name.lower()
    aliases = [alias.lower() for alias in region.aliases]
    return any(kind == w or name == w or name.endswith(" " + w) or w in aliases for w in words)


def phrase(region: Region) -> str:
    """How a rewrite names a region: 'the red room', "the principal's office", 'meeting room A', "Ana's office"."""
    if re.match(r"[A-Z][\w-]*'s ", region.name) or re.search(r" [A-Z0-9]+$", region.name):
        return region.name
    return f"the {region.name}"


def _record(
    seed: Mapping[str, Any],
    marked: str,
    label: str,
    references: Sequence[_Reference],
    world: World,
    group: str,
    record_id: str,
    file: str,
    field: str,
) -> Instruction:
    text, offsets = strip_marks(marked)
    text = text[:1].upper() + text[1:] if marked[:1] != "[" else text
    rng = random.Random(record_id)
    open_spans = [i for i, r in enumerate(references) if r.undecided]
    spans = tuple(
        Span(text[offsets[i][0] : offsets[i][1]], offsets[i][0], offsets[i][1], references[i].regions)
        for i in open_spans
    )
    template = seed.get("ltl")
    if label == "clear":
        formula = _fill(template, references, {}, world, file, field) if template else None
        return Instruction(record_id, group, world.name, "clear", text, (), None, (), formula, None, "ours")
    question = _question(seed, spans, references, open_spans, world)
    answers = _answers(seed, text, offsets, references, open_spans, world, rng, template, file, field)
    unclear: Label = "preference" if label == "preference" else "ambiguous"
    return Instruction(
        record_id, group, world.name, unclear, text, spans, question, tuple(answers), None, seed.get("key"), "ours"
    )


def _fill(
    template: str, references: Sequence[_Reference], chosen: Mapping[int, str], world: World, file: str, field: str
) -> str:
    def one(match: re.Match[str]) -> str:
        index = int(match.group(1))
        if index >= len(references):
            raise InputError(f"placeholder {{{index}}} has no span", _where(file, f"{field}.ltl"))
        reference = references[index]
        regions = (chosen[index],) if index in chosen else reference.regions
        if match.group(2):
            joiner = " & " if match.group(2) == "&" else " | "
            return "(" + joiner.join(match.group(3).replace("%", r) for r in regions) + ")"
        if len(regions) > 1 and reference.mode != "any":
            raise InputError(
                f"placeholder {{{index}}} of a collective span needs {{{index}&:EXPR}}", _where(file, f"{field}.ltl")
            )
        return regions[0] if len(regions) == 1 else "(" + " | ".join(regions) + ")"

    simple = PLACEHOLDER.sub(
        lambda m: one(m) if m.group(2) is None else m.group(0), template.replace("{start}", world.start_region)
    )
    return PLACEHOLDER.sub(one, simple)


def _options(regions: Iterable[Region]) -> str | None:
    names = [phrase(r) for r in regions]
    if len(names) > MAX_LISTED_OPTIONS:
        return None
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " or " + names[-1]


def _question(
    seed: Mapping[str, Any],
    spans: Sequence[Span],
    references: Sequence[_Reference],
    open_spans: Sequence[int],
    world: World,
) -> str:
    parts = []
    for span, index in zip(spans, open_spans, strict=True):
        reference = references[index]
        regions = [world.region(r) for r in reference.regions]
        options = _options(regions)
        if seed.get("key"):
            template = seed.get("question") or PREFERENCE_KEYS[seed["key"]][0]
        elif seed.get("question"):
            template = seed["question"]
        elif reference.mode == "the":
            template = f"Which {reference.category} do you mean: {{options}}?"
        else:
            noun = "room" if all(r.kind == "room" for r in regions) else "place"
            template = f'Which {noun} do you mean by "{{span}}": {{options}}?'
        question = template.replace("{span}", span.text)
        if options is None:
            question = re.sub(r"[:,]? ?\{options\}", "", question)
        parts.append(question.replace("{options}", options or ""))
    return " Also, ".join([parts[0]] + [p[:1].lower() + p[1:] for p in parts[1:]])


def _answers(
    seed: Mapping[str, Any],
    text: str,
    offsets: Sequence[tuple[int, int]],
    references: Sequence[_Reference],
    open_spans: Sequence[int],
    world: World,
    rng: random.Random,
    template: str | None,
    file: str,
    field: str,
) -> list[Answer]:
    pools = [list(references[i].regions) for i in open_spans]
    picks: list[tuple[str, ...]] = []
    first = pools[0][:]
    rng.shuffle(first)
    for region_id in first[:MAX_ANSWERS]:
        combo_list = [region_id]
        for pool in pools[1:]:
            choices = [r for r in pool if r not in combo_list] or pool
            combo_list.append(rng.choice(choices))
        picks.append(tuple(combo_list))
    answers = []
    for combo in picks:
        chosen = dict(zip(open_spans, combo, strict=True))
        replies = [
            _reply(world.region(r), [world.region(c) for c in references[i].regions], seed, rng)
            for i, r in zip(open_spans, combo, strict=True)
        ]
        reply = replies[0] if len(replies) == 1 else ", and ".join(replies)
        rewrite = _rewrite(text, offsets, chosen, world, seed.get("as", "{the}"))
        formula = _fill(template, references, chosen, world, file, field) if template else None
        answers.append(Answer(reply, combo, rewrite, formula))
    return answers


def _rewrite(
    text: str, offsets: Sequence[tuple[int, int]], chosen: Mapping[int, str], world: World, pattern: str
) -> str:
    """The command with each open span replaced by `pattern` ("{the}", or "to {the}" for "there")."""
    result = text
    for index in sorted(chosen, key=lambda i: -offsets[i][0]):
        start, end = offsets[index]
        region = world.region(chosen[index])
        name = _format(pattern, {"the": phrase(region), "name": region.name})
        if start == 0 or re.search(r"[.!?]\s*$", result[:start]):
            name = name[:1].upper() + name[1:]
        result = result[:start] + name + result[end:]
    return result


def _reply(region: Region, candidates: Sequence[Region], seed: Mapping[str, Any], rng: random.Random) -> str:
    """A natural reply picking `region` among `candidates`: 'the big one', 'B', 'meeting room A'..."""
    values = {key: str(value) for key, value in region.attributes.items()}
    values.update({"the": phrase(region), "name": region.name, "color": str(region.attributes.get("color", ""))})
    if seed.get("replies"):
        return _format(rng.choice(seed["replies"]), values)
    if seed.get("key"):
        options = [t for t in PREFERENCE_KEYS[seed["key"]][1] if "{color}" not in t or values["color"]]
        return _format(rng.choice(options), values)
    styles = [values["the"], region.name, f"I meant {values['the']}", f"{values['the']}, please"]
    others = [c for c in candidates if c.id != region.id]
    for attribute, wording in (("color", "the {} one"), ("size", "the {} one")):
        value = region.attributes.get(attribute)
        if value is not None and all(c.attributes.get(attribute) != value for c in others):
            word = {"large": "big", "small": "small"}.get(str(value), str(value))
            styles += [wording.format(word)] * 2
    suffix = re.search(r" ([A-Z0-9]+)$", region.name)
    if suffix and all(not c.name.endswith(" " + suffix.group(1)) for c in others):
        styles += [suffix.group(1), f"{suffix.group(1)}, please"]
    unique_aliases = [
        a for a in region.aliases if all(a.lower() not in (label.lower() for label in c.labels) for c in others)
    ]
    if unique_aliases:
        alias = rng.choice(unique_aliases)
        styles.append(alias if "'s" in alias or re.fullmatch(r"[A-Z0-9&]+", alias) else f"the {alias}")
    return rng.choice(styles)


def _format(template: str, values: Mapping[str, str]) -> str:
    result = template
    for key, value in values.items():
        result = result.replace("{" + key + "}", value)
    return result
