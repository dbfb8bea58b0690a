"""Deterministic paraphrasing of navigation commands whose marked spans must survive intact.

A command is written with its spans in square brackets, e.g. ``"Go to [the room] and then come back"``.
Every transformation here (politeness wrappers, clause reordering, synonym swaps, typos, casing) leaves the
bracketed text untouched, so the span offsets can be recomputed afterwards with `strip_marks`. Each takes a
`random.Random` so a paraphrase is reproducible from its seed; each returns None when it does not apply.
General paraphrasing libraries (nlpaug, textattack) pull in torch and word-vector models and cannot protect
spans, and these rules are short, so they are written here.
"""

from __future__ import annotations

import random
import re
from collections.abc import Callable

MARK = re.compile(r"\[([^\[\]]+)\]")

GERUNDS = {
    "go": "going",
    "head": "heading",
    "visit": "visiting",
    "stop": "stopping",
    "swing": "swinging",
    "pass": "passing",
    "make": "making",
    "come": "coming",
    "return": "returning",
    "check": "checking",
    "drop": "dropping",
    "move": "moving",
    "navigate": "navigating",
    "proceed": "proceeding",
    "drive": "driving",
    "run": "running",
    "get": "getting",
    "take": "taking",
    "wait": "waiting",
    "pop": "popping",
    "cross": "crossing",
    "enter": "entering",
    "leave": "leaving",
    "look": "looking",
    "inspect": "inspecting",
    "patrol": "patrolling",
    "roll": "rolling",
    "travel": "travelling",
    "walk": "walking",
    "bring": "bringing",
    "deliver": "delivering",
    "pick": "picking",
    "grab": "grabbing",
    "tour": "touring",
    "explore": "exploring",
    "find": "finding",
}
IMPERATIVES = frozenset(GERUNDS) | {
    "avoid",
    "stay",
    "keep",
    "never",
    "don't",
    "do",
    "first",
    "start",
    "begin",
    "please",
    "be",
    "remain",
    "circle",
    "end",
    "finish",
    "steer",
}
STARTERS = IMPERATIVES | {
    "before",
    "after",
    "once",
    "when",
    "then",
    "without",
    "while",
    "if",
    "on",
    "whatever",
    "whichever",
    "either",
    "both",
    "all",
    "every",
    "until",
    "from",
    "in",
    "at",
    "to",
    "i",
    "i'm",
    "i'd",
    "i've",
    "we",
    "let's",
    "it",
    "there",
    "my",
    "your",
    "the",
    "a",
    "an",
    "could",
    "can",
    "would",
    "will",
    "hey",
    "ok",
    "okay",
    "robot",
    "right",
    "now",
    "next",
    "quickly",
    "also",
    "time",
    "just",
    "kindly",
    "so",
    "as",
    "only",
}

NEGATIVE = frozenset({"never", "don't", "do"})

# Interchangeable phrasings that keep the temporal meaning; each class is matched as whole words.
SYNONYMS: tuple[tuple[str, ...], ...] = (
    ("go to", "head to", "make your way to", "proceed to", "navigate to", "move to", "get to"),
    ("visit", "stop by", "swing by", "drop by", "pop into"),
    ("and then", ", then", "and after that", "and afterwards", ", and after that"),
    ("come back to", "return to", "head back to", "go back to"),
    ("come back", "return", "head back", "go back"),
    ("never enter", "never go into", "do not enter", "don't go into", "stay out of"),
    ("avoid", "stay away from", "keep out of", "steer clear of"),
    ("finally", "at the end", "lastly", "last of all"),
    ("first,", "to begin with,", "first of all,", "before anything else,"),
)

POLITE_ANY = (
    "Please, {s}.",
    "{S}, please.",
    "Hey robot, {s}.",
    "Robot, {s}.",
    "{S}, thanks!",
    "{S}. Thank you.",
    "When you have a moment, {s}.",
    "Okay, {s}.",
    "Right, {s}.",
    "{S}, if you don't mind.",
)
POLITE_IMPERATIVE = (
    "Could you please {s}?",
    "Can you {s}?",
    "Please {s}.",
    "I'd like you to {s}.",
    "Would you {s}?",
    "Kindly {s}.",
    "I need you to {s}.",
    "Could you {s} for me?",
    "Can you please {s}?",
    "I want you to {s}.",
    "Hey, could you {s}?",
)
CONNECTIVES = re.compile(r"(?:,\s*and then|\s+and then|,\s*then|\s+then|,\s*and after that|\s+and after that)\s+")
NEARBY_KEYS = {
    "a": "sq",
    "b": "vn",
    "c": "xv",
    "d": "sf",
    "e": "wr",
    "f": "dg",
    "g": "fh",
    "h": "gj",
    "i": "uo",
    "j": "hk",
    "k": "jl",
    "l": "k",
    "m": "n",
    "n": "bm",
    "o": "ip",
    "p": "o",
    "q": "w",
    "r": "et",
    "s": "ad",
    "t": "ry",
    "u": "yi",
    "v": "cb",
    "w": "qe",
    "x": "zc",
    "y": "tu",
    "z": "x",
}


def strip_marks(marked: str) -> tuple[str, list[tuple[int, int]]]:
    """Remove the brackets; return the plain text and the (start, end) of each span in order."""
    pieces: list[str] = []
    spans: list[tuple[int, int]] = []
    cursor = 0
    length = 0
    for match in MARK.finditer(marked):
        before = marked[cursor : match.start()]
        pieces.append(before)
        length += len(before)
        spans.append((length, length + len(match.group(1))))
        pieces.append(match.group(1))
        length += len(match.group(1))
        cursor = match.end()
    pieces.append(marked[cursor:])
    return "".join(pieces), spans


def _free_segments(marked: str) -> list[tuple[str, bool]]:
    """Split into (text, is_span) pieces; only the free pieces may be edited."""
    segments: list[tuple[str, bool]] = []
    cursor = 0
    for match in MARK.finditer(marked):
        segments.append((marked[cursor : match.start()], False))
        segments.append((match.group(0), True))
        cursor = match.end()
    segments.append((marked[cursor:], False))
    return segments


def _edit_free(marked: str, edit: Callable[[str], str]) -> str:
    return "".join(text if is_span else edit(text) for text, is_span in _free_segments(marked))


def _first_word(text: str) -> str:
    match = re.match(r"\W*([\w']+)", text)
    return match.group(1).lower() if match else ""


def _core(marked: str) -> str:
    return marked.strip().rstrip(".!?").strip()


def _lower_first(text: str) -> str:
    index = 1 if text.startswith("[") else 0
    if _first_word(text) in STARTERS and _first_word(text) != "i":
        return text[:index] + text[index : index + 1].lower() + text[index + 1 :]
    return text


def _upper_first(text: str) -> str:
    index = 1 if text.startswith("[") else 0
    return text[:index] + text[index : index + 1].upper() + text[index + 1 :]


def is_imperative(marked: str) -> bool:
    """Whether the command starts with a verb, so "could you ..." can wrap it."""
    return _first_word(marked) in IMPERATIVES and _first_word(marked) not in {"please", "first", *NEGATIVE}


def politeness(marked: str, rng: random.Random) -> str | None:
    """Wrap the command in a polite or chatty frame ("could you please ...?", "..., thanks!")."""
    core = _core(marked)
    if _first_word(core) in {"please", "could", "can", "would", "hey", "kindly"}:
        return None
    if is_imperative(core):
        frames = POLITE_ANY + POLITE_IMPERATIVE
    elif _first_word(core) in NEGATIVE:
        frames = (*POLITE_ANY, "Please {s}.")  # "could you never ...?" reads as a question about ability
    else:
        frames = POLITE_ANY
    frame = rng.choice(frames)
    return frame.format(s=_lower_first(core), S=_upper_first(core))


def reorder(marked: str, rng: random.Random) -> str | None:
    """Turn "A and then B" into "After A-ing, B" or "Before B-ing, A" (and back); meaning is kept."""
    core = _core(marked)
    after = re.match(r"(?i)^(after|before)\s+(\w+ing)\b(.*?),\s+(.+)$", core)
    if after:
        return _undo_reorder(after)
    matches = list(CONNECTIVES.finditer(core))
    if len(matches) != 1 or MARK.search(core[matches[0].start() : matches[0].end()]):
        return None
    first, second = core[: matches[0].start()], core[matches[0].end() :]
    verb_a, verb_b = _first_word(first), _first_word(second)
    if verb_a not in GERUNDS or verb_b not in GERUNDS or "," in first or re.search(r"\b(it|there|them)\b", second):
        return None
    rest_a = first.strip()[len(verb_a) :]
    rest_b = second.strip()[len(verb_b) :]
    if rng.random() < 0.5:
        return f"After {GERUNDS[verb_a]}{rest_a}, {_lower_first(second.strip())}."
    return f"Before {GERUNDS[verb_b]}{rest_b}, {_lower_first(first.strip())}."


def _undo_reorder(match: re.Match[str]) -> str | None:
    word, gerund, rest, main = match.groups()
    verb = next((v for v, g in GERUNDS.items() if g == gerund.lower()), None)
    if verb is None:
        return None
    clause = f"{verb}{rest}"
    if word.lower() == "after":
        return f"{_upper_first(clause)}, and then {_lower_first(main)}."
    return f"{_upper_first(_lower_first(main))}, and then {clause}."


def synonym(marked: str, rng: random.Random) -> str | None:
    """Swap one phrase for an interchangeable one from `SYNONYMS`, outside the spans."""
    free = " ".join(text for text, is_span in _free_segments(marked) if not is_span)
    choices = [(group, phrase) for group in SYNONYMS for phrase in group if _phrase_pattern(phrase).search(free)]
    if not choices:
        return None
    group, phrase = rng.choice(choices)
    replacement = rng.choice([p for p in group if p != phrase])
    pattern = _phrase_pattern(phrase)
    done = False

    def swap(text: str) -> str:
        nonlocal done
        match = None if done else pattern.search(text)
        if match is None:
            return text
        done = True
        found = match.group(0)
        new = replacement
        if found.strip()[:1].isupper():
            new = new[:1].upper() + new[1:]
        if not new.startswith(",") and (match.start() > 0 or found[:1].isspace()):
            new = " " + new
        return text[: match.start()] + new + text[match.end() :]

    result = _edit_free(marked, swap)
    return result if result != marked else None


def _phrase_pattern(phrase: str) -> re.Pattern[str]:
    """Whole-word match of `phrase`, not before a gerund ("avoid going" stays); a leading comma eats space."""
    body = r"\s+".join(re.escape(word) for word in phrase.lstrip(",").split())
    if phrase.startswith(","):
        return re.compile(rf"(?i)\s*,\s*{body}(?![\w'])(?!\s+\w+ing\b)")
    return re.compile(rf"(?i)\s*(?<![\w']){body}(?![\w'])(?!\s+\w+ing\b)")


def typo(marked: str, rng: random.Random) -> str | None:
    """Inject one or two human typos (swapped, dropped, doubled or mistyped letters) outside the spans."""
    words = [
        (i, m)
        for i, (text, is_span) in enumerate(_free_segments(marked))
        if not is_span
        for m in re.finditer(r"[A-Za-z]{4,}", text)
    ]
    if not words:
        return None
    segments = _free_segments(marked)
    picks = rng.sample(words, k=min(len(words), rng.choice((1, 1, 2))))
    edits: dict[int, list[re.Match[str]]] = {}
    for index, match in picks:
        edits.setdefault(index, []).append(match)
    pieces = []
    for index, (text, _) in enumerate(segments):
        for match in sorted(edits.get(index, []), key=lambda m: -m.start()):
            text = text[: match.start()] + _misspell(match.group(0), rng) + text[match.end() :]
        pieces.append(text)
    result = "".join(pieces)
    return result if result != marked else None


def _misspell(word: str, rng: random.Random) -> str:
    i = rng.randrange(1, len(word) - 1)
    kind = rng.choice(("swap", "drop", "double", "key"))
    if kind == "swap":
        return word[:i] + word[i + 1] + word[i] + word[i + 2 :]
    if kind == "drop":
        return word[:i] + word[i + 1 :]
    if kind == "double":
        return word[:i] + word[i] + word[i:]
    near = NEARBY_KEYS.get(word[i].lower())
    return word[:i] + (rng.choice(near) if near else word[i]) + word[i + 1 :]


def casual(marked: str, rng: random.Random) -> str | None:
    """Chat style: lower case, no final full stop (spans keep their case)."""
    core = _core(marked)
    result = _edit_free(core, str.lower)
    if result.startswith("["):
        result = "[" + result[1:2].lower() + result[2:]
    if rng.random() < 0.3:
        result += " pls"
    return result if result != marked else None


TRANSFORMS: dict[str, Callable[[str, random.Random], str | None]] = {
    "polite": politeness,
    "reorder": reorder,
    "synonym": synonym,
    "typo": typo,
    "casual": casual,
}
RECIPES: tuple[tuple[str, ...], ...] = (
    ("polite",),
    ("synonym",),
    ("reorder",),
    ("synonym", "polite"),
    ("reorder", "polite"),
    ("casual",),
    ("reorder", "synonym"),
    ("synonym", "casual"),
    ("synonym", "synonym"),
    ("reorder", "casual"),
)
TYPO_RATE = 0.15


def paraphrases(marked: str, count: int, seed: str) -> list[tuple[str, tuple[str, ...]]]:
    """Up to `count` distinct paraphrases of `marked`, each with the names of the transforms applied.

    The same (marked, count, seed) always gives the same list, whatever the process or platform.
    """
    rng = random.Random(seed)
    recipes = list(RECIPES)
    rng.shuffle(recipes)
    seen = {_normal(marked)}
    results: list[tuple[str, tuple[str, ...]]] = []
    for recipe in recipes * 2:
        if len(results) >= count:
            break
        text: str | None = marked
        if rng.random() < TYPO_RATE:
            recipe = (*recipe, "typo")
        for name in recipe:
            text = TRANSFORMS[name](text, rng) if text is not None else None
        if text is None or _normal(text) in seen:
            continue
        seen.add(_normal(text))
        results.append((_tidy(text), recipe))
    return results


def _normal(text: str) -> str:
    return re.sub(r"\W+", " ", text.lower()).strip()


def _tidy(text: str) -> str:
    text = re.sub(r"\s+", " ", text).strip()
    text = re.sub(r"\s+([,.!?])", r"\1", text)
    text = re.sub(r",,+", ",", text)
    return re.sub(r"\.\.+$", ".", text)
