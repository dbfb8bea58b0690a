"""References to the conversation: the robot's places, earlier errands and earlier answers.

- Places of the trail, said as words of the instruction and replaced by the region's name before the
  instruction is grounded: "here" (where the robot is), "where you started" (the first place of the
  session, not the map's start once the robot has moved), "where you were" (the place before the last
  errand), and "go back" / "come back" without a destination (back to where the robot is now when the
  instruction went somewhere first, "go to the kitchen and come back"; else to where it was before).
- Whole-turn follow-ups: "do the same for meeting room B" (the last errand with its last goal of the same
  kind replaced), "again" (the last errand once more), "and then the lab" / "then the lab" (a new errand).
- Phrases the map leaves open, settled from what was said: "the other one" / "the other meeting room"
  (the one of the alternatives of the last place named that is not it), "there", "the same room", "it"
  (the last place named that fits). When they settle the phrase nothing is asked.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence

from clarinav.dialog.conversation import Choice, Errand, Place, mentioned
from clarinav.dialog.issues import Issue
from clarinav.language import Grounding, describe
from clarinav.language.text import tokenize
from clarinav.world import World

Grounder = Callable[[str], Grounding]

_START = re.compile(r"\b(?:where (?:you|we|i) (?:first )?(?:started|began|set off|started off|were at first)"
                    r"(?: from)?|(?:your|our|the robot's) (?:starting|start) (?:point|place|position)|"
                    r"the place (?:where )?(?:you|we) started(?: from)?)", re.IGNORECASE)
_PREVIOUS = re.compile(r"\b(?:where (?:you|we) (?:just )?(?:were|have been|came from|had been)"
                       r"(?: (?:before|earlier|last|just now|a moment ago|previously))?|"
                       r"(?:your|the robot's) (?:previous|last|earlier) (?:place|position|room|spot)|"
                       r"the place (?:where )?you (?:were|came from)(?: before)?)", re.IGNORECASE)
_HERE = re.compile(r"\bhere\b", re.IGNORECASE)
_AFTERWARDS = re.compile(r"\s*,?\s*\band\s+(?:then\s+)?(?P<verb>(?:go|come|head|get|return|move)\w*\s+back\b.*?|"
                         r"return\w*\b.*?|(?:go|come|head)\w*\s+(?:to\s+)?here\b.*?)"
                         r"\s*,?\s+(?:afterwards|after that|afterward|later|when you are done)\s*(?P<end>[.!]?)$",
                         re.IGNORECASE)
_BACK = re.compile(r"\b(?:go|come|head|get|move|drive|walk|run|hurry|turn)(?:s|ing)?\s+back\b"
                   r"(?!\s+(?:to|into|towards?|in|inside|here|there|where|from)\b)", re.IGNORECASE)
_RETURN = re.compile(r"\breturn(?:s|ing)?\b(?=\s*(?:$|[,.;!]|\b(?:and|then|afterwards|after that|later|"
                     r"again|once)\b))", re.IGNORECASE)
_SAME_FOR = re.compile(r"^(?:(?:and|now|ok|okay|then|next)[\s,]+)*(?:do|repeat)\s+(?:the\s+same|that|it|this)"
                       r"(?:\s+(?:thing|again))?\s+(?:for|with|in|at|to|but for|but with)\s+(?P<place>.+?)"
                       r"(?:\s+(?:too|as well|now|instead))?[.!]?$", re.IGNORECASE)
_AGAIN = re.compile(r"^(?:(?:and|now|ok|okay|then)[\s,]+)*(?:(?:do|repeat)\s+(?:it|that|the same)"
                    r"(?:\s+(?:thing\s+)?again)?|again|once more|one more time)[.!]?$", re.IGNORECASE)
_THEN = re.compile(r"^(?:(?:and|ok|okay|now)[\s,]+)*(?:then|after that|afterwards|next)\b[\s,]*(?P<rest>.+)$",
                   re.IGNORECASE)
_PLACE_START = re.compile(r"^(?:the|my|our|a|an|your|meeting|room)\b", re.IGNORECASE)
_OTHER = re.compile(r"\b(?:other|another|different)\b", re.IGNORECASE)
_SAME = re.compile(r"^(?:(?:to|in|at|into)\s+)?(?:there|it|that one|this one|that (?:room|place|area)|"
                   r"the same(?: \w+)?|same (?:room|place))$", re.IGNORECASE)


def name_of(region: str, world: World) -> str:
    return describe((region,), world)


def places_in_words(text: str, trail: Sequence[Place], world: World) -> str:
    """The instruction with the trail's places named: "come back here" -> "come back to the lobby"."""
    here = trail[-1].region
    before = trail[-2].region if len(trail) > 1 else here
    text = _AFTERWARDS.sub(lambda m: f", then {m.group('verb')}{m.group('end')}", text)
    text = _START.sub(lambda _: name_of(trail[0].region, world), text)
    text = _PREVIOUS.sub(lambda _: name_of(before, world), text)

    def back(match: re.Match[str]) -> str:
        went_first = bool(re.search(r"\b(?:to|into|through|visit|reach|past|by)\b", text[:match.start()],
                                    re.IGNORECASE))
        return f"{match.group(0)} to {name_of(here if went_first else before, world)}"

    text = _BACK.sub(back, text)
    text = _RETURN.sub(lambda m: f"{m.group(0)} to {name_of(here, world)}", text)
    return _HERE.sub(lambda m: _here_words(text, m, here, world), text)


def _here_words(text: str, match: re.Match[str], here: str, world: World) -> str:
    previous = tokenize(text[:match.start()])
    needs_to = not previous or previous[-1].lower not in ("to", "into", "from", "in", "at", "through", "by",
                                                          "near", "leave", "reach", "visit", "past", "avoid")
    return f"{'to ' if needs_to else ''}{name_of(here, world)}"


def follow_up(text: str, errands: Sequence[Errand], world: World, ground: Grounder) -> str:
    """A turn that continues the conversation, as a whole instruction; the text itself otherwise. `ground`
    grounds a text on `world` (the session's, which grounds each text once)."""
    last = next((e for e in reversed(errands) if e.outcome in ("plan", "infeasible")), None)
    if last is not None:
        if _AGAIN.match(text):
            return last.text
        match = _SAME_FOR.match(text)
        if match:
            return _same_for(last, match.group("place"), world, ground)
    match = _THEN.match(text)
    if match:
        rest = match.group("rest").strip()
        return f"Go to {rest}" if _PLACE_START.match(rest) else rest[:1].upper() + rest[1:]
    return text


def _same_for(errand: Errand, place: str, world: World, ground: Grounder) -> str:
    """The errand's text with the goal most like `place` replaced by it (the last goal when none is)."""
    goals = [m for m in ground(errand.text).mentions if m.status == "resolved" and not m.negated and m.candidates]
    if not goals:
        return errand.text
    wanted = ground(place)
    region = next((m.candidates[0] for m in wanted.mentions if m.status == "resolved" and m.candidates), None)
    similar = [m for m in goals if region is not None and m.candidates[0] in alternatives(region, world)]
    target = (similar or goals)[-1]
    if not re.match(r"^(?:the|my|our|a|an)\b", place, re.IGNORECASE) and re.match(
            r"^(?:the|my|our|a|an)\b", target.text, re.IGNORECASE) and region is not None:
        place = name_of(region, world)
    return errand.text[:target.start] + place + errand.text[target.end:]


def _name_words(name: str) -> list[str]:
    return [token.norm for token in tokenize(name)]


def alternatives(region: str, world: World) -> tuple[str, ...]:
    """The places one would call "the other one" of `region`: its kind of place on this map, the regions
    whose names end in the same noun ("Ana's office", "Ben's office") or differ only in their last word
    ("meeting room A", "meeting room B"), itself included."""
    name = _name_words(world.region(region).name)
    found = []
    for other in world.regions:
        words = _name_words(other.name)
        if other.kind != world.region(region).kind or not words:
            continue
        same_noun = words[-1] == name[-1] and len(words) > 1 and len(name) > 1
        same_stem = len(words) == len(name) > 1 and words[:-1] == name[:-1]
        if other.id == region or same_noun or same_stem:
            found.append(other.id)
    return tuple(found)


def recall(issue: Issue, errands: Sequence[Errand], world: World) -> Choice | None:
    """The region the conversation settles an unclear phrase with, or None (then the robot asks)."""
    history = mentioned(list(errands))
    if not history or issue.kind != "clarify" or issue.negated:
        return None
    options = set(issue.candidates) | set(issue.avoided)
    phrase = issue.text.strip()
    if _OTHER.search(phrase):
        for region, choice in history[:1]:
            pool = choice.options if choice is not None else alternatives(region, world)
            rest = [r for r in pool if r != region and r in options]
            if len(rest) != 1 and region in options:
                rest = [r for r in options if r != region] if len(options) == 2 else rest
            if len(rest) == 1:
                return Choice("discourse", issue.text, issue.head, tuple(pool), rest[0])
        return None
    if _SAME.match(phrase):
        for region, _ in history:
            if region in options:
                return Choice("discourse", issue.text, issue.head, tuple(issue.candidates), region)
    return None
