"""Turns that steer the conversation rather than name a task: cancel, end, position, memory, corrections.

Each is recognised on the whole utterance (after dropping "please", "ok", "robot" and punctuation), so
"stop" ends an errand but "stop by the kitchen" is an instruction; none of them reaches the grounding,
so no control word is ever read as a place. `read_command` returns None for anything else.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Literal

CommandKind = Literal["cancel", "end", "where", "set_position", "memory", "forget", "correction"]

_FILLER = re.compile(r"^(?:(?:ok|okay|alright|right|hey|robot|please|um|uh|well|so)\b[\s,]*)+|"
                     r"[\s,]*\b(?:please|thanks|thank you|robot)\b[\s.!?]*$", re.IGNORECASE)
_CANCEL = re.compile(r"^(?:cancel|stop|abort|halt|never ?mind|forget (?:it|that|about it)|scratch that|"
                     r"don'?t bother|no,? stop|stop (?:it|that|everything|the (?:errand|task))|"
                     r"cancel (?:it|that|this|the (?:errand|task|request)|everything))$")
_END = re.compile(r"^(?:exit|quit|bye|goodbye|good bye|bye bye|that'?s all|that is all|we'?re done|"
                  r"(?:end|close) (?:the )?(?:session|conversation))$")
_WHERE = re.compile(r"^(?:where are you(?: (?:now|right now|at the moment))?|where is the robot(?: now)?|"
                    r"(?:which|what) (?:room|place|region) are you (?:in|at)(?: now)?|where did you end up)$")
_SET = re.compile(r"^(?:(?:now|actually),?\s+)?(?:you are|you're|you re|youre|the robot is)\s+(?:now\s+)?"
                  r"(?:in|at|inside|standing in|back in)\s+(?P<place>.+?)(?:\s+now)?$|"
                  r"^i (?:have )?(?:moved|put|carried|took|brought|placed) you (?:to|into|in|at)\s+(?P<moved>.+?)"
                  r"(?:\s+now)?$")
_MEMORY = re.compile(r"^(?:what do you (?:remember|know) about me|what have you (?:remembered|learnt|learned)"
                     r"(?: about me)?|what are my preferences|what do you remember|list my preferences)$")
_FORGET = re.compile(r"^forget (?:about )?(?P<what>my .+|everything(?: about me)?|all about me|me|"
                     r"what i (?:told|said to) you)$")
_CORRECT = re.compile(r"^(?:(?:no|nope|wrong|not quite|oops|sorry|no no)\b[\s,.!;:-]*)?"
                      r"(?:i meant|i mean|i said|make (?:it|that)|rather|instead)\s+(?P<place>.+?)"
                      r"(?:,?\s+instead)?$|"
                      r"^(?:no\b[\s,.!;:-]*)?not (?:that|this)(?: one| room| place)?(?:[\s,.!;:-]+(?P<other>"
                      r"the other(?: one)?|another one))?$|"
                      r"^(?:no|nope|wrong)\b[\s,.!;:-]+(?P<no>.+?)(?:,?\s+instead)?$")
EVERYTHING = frozenset({"everything", "everything about me", "all about me", "me", "what i told you",
                        "what i said to you"})


@dataclass(frozen=True)
class Command:
    """`phrase`: the place (set_position, correction) or what to forget; empty when none was said."""

    kind: CommandKind
    phrase: str = ""


def _plain(text: str) -> str:
    text = " ".join(text.replace("’", "'").split()).strip()
    previous = None
    while previous != text:
        previous = text
        text = _FILLER.sub("", text).strip()
    return text.rstrip(".!?").strip()


def read_command(text: str) -> Command | None:
    """The control command the whole utterance is, or None when it is an instruction or an answer."""
    plain = _plain(text)
    lower = plain.lower()
    if not lower:
        return None
    for kind, pattern in (("cancel", _CANCEL), ("end", _END), ("where", _WHERE), ("memory", _MEMORY)):
        if pattern.match(lower):
            return Command(kind)
    match = _SET.match(lower)
    if match:
        return Command("set_position", _original(plain, match.group("place") or match.group("moved")))
    match = _FORGET.match(lower)
    if match:
        return Command("forget", _original(plain, match.group("what")))
    return None


def read_correction(text: str) -> Command | None:
    """"no, I meant the small one", "not that one", "no, the other one", "no, go to the lab instead": a
    correction of what was just said or planned; `phrase` is the replacement ("" for "not that one")."""
    plain = _plain(text)
    match = _CORRECT.match(plain.lower())
    if match is None:
        return None
    phrase = match.group("place") or match.group("no") or ""
    if match.group("other"):
        phrase = ""
    return Command("correction", _original(plain, phrase) if phrase else "")


def _original(plain: str, lowered: str) -> str:
    """The matched words in their original case (names such as "meeting room B" keep their capitals)."""
    start = plain.lower().rfind(lowered)
    return plain[start:start + len(lowered)] if start >= 0 else lowered
