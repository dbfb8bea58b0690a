"""The embedded clarifier: short questions that name the map's options, and rewrites that name the region.

Questions follow the span's own words ("Which meeting room do you mean: meeting room A or meeting room
B?"); a rewrite replaces the span by the chosen region's name, as in the paper's Table II ("Go to the
room and then pass by the red room" + "the green room" -> "Go to the green room and then ...").
"""

from __future__ import annotations

from collections.abc import Sequence

from clarinav.dialog.events import Question
from clarinav.dialog.issues import Issue
from clarinav.dialog.phrases import DEICTIC, words
from clarinav.language import describe
from clarinav.world import World

MAX_NAMED_OPTIONS = 6
_PREPOSITIONS = frozenset({"to", "into", "through", "past", "by", "in", "at", "from", "via", "of", "near",
                           "towards", "toward", "inside", "onto", "around", "across", "beside", "avoid",
                           "enter", "visit", "reach", "leave", "out"})
_PRONOUNS = {"i": "you", "me": "you", "my": "your", "mine": "yours", "we": "you", "us": "you", "our": "your",
             "i'm": "you're", "myself": "yourself", "am": "are", "was": "were"}
_PREFERENCE_ADJECTIVES = frozenset({"favourite", "favorite", "preferred", "usual", "regular", "least"})


def _options_text(options: Sequence[str], world: World) -> str:
    if len(options) <= MAX_NAMED_OPTIONS:
        return describe(options, world)
    shown = describe(options[:MAX_NAMED_OPTIONS - 1], world).replace(" or ", ", ")
    return f"{shown} or one of the other {len(options) - MAX_NAMED_OPTIONS + 1} places"


def _second_person(text: str) -> str:
    return " ".join(_PRONOUNS.get(w.lower(), w) for w in text.split())


def _apology(world: World, named_outside: Sequence[str]) -> str:
    """The start of a follow-up: what was wrong with the last answer."""
    if named_outside:
        names = describe(named_outside, world).replace(" or ", " and ")
        verb = "is" if len(named_outside) == 1 else "are"
        return f"{names[:1].upper()}{names[1:]} {verb} not one of the options."
    return "Sorry, I did not get that."


def clarify_question(issue: Issue, world: World, options: Sequence[str] | None = None,
                     follow_up: bool = False, named_outside: Sequence[str] = ()) -> Question:
    """"Which meeting room do you mean: ...?", or for a place the map lacks "I don't know a place called ..."."""
    options = tuple(options or issue.candidates)
    listed = _options_text(options, world)
    if issue.status == "unknown" and not follow_up:
        return Question(f"I don't know a place called '{issue.text}' here. Do you mean {listed}?", "clarify",
                        options)
    head = issue.head
    said, named = [w.lower() for w in words(issue.text)], [w.lower() for w in words(head)]
    plain = said in (named, ["the", *named])
    if follow_up:
        text = f"{_apology(world, named_outside)} Which one do you mean: {listed}?"
    elif not head:
        text = f"Where do you mean by '{issue.text}': {listed}?"
    elif plain:
        text = f"Which {head} do you mean: {listed}?"
    else:
        text = f"Which {head} do you mean by '{issue.text}': {listed}?"
    return Question(text, "clarify", options)


def preference_question(issue: Issue, world: World, options: Sequence[str] | None = None,
                        follow_up: bool = False, named_outside: Sequence[str] = ()) -> Question:
    """"Which room is your favourite: ...?"; "Which place is where you usually read: ...?"."""
    options = tuple(options or issue.candidates)
    listed = _options_text(options, world)
    phrase = _second_person(issue.text)
    words = phrase.split()
    if follow_up:
        text = f"{_apology(world, named_outside)} Which one is {phrase}: {listed}?"
    elif len(words) >= 3 and words[0].lower() == "your" and words[1].lower() in _PREFERENCE_ADJECTIVES:
        text = f"Which {' '.join(words[2:])} is your {words[1]}: {listed}?"
    elif words and words[0].lower() == "your":
        text = f"Which is {phrase}: {listed}?"
    else:
        text = f"Which place is {phrase}: {listed}?"
    return Question(text, "preference", options)


def region_phrase(regions: Sequence[str], world: World) -> str:
    """How a rewrite names the chosen region(s): "the green room", "meeting room A"."""
    return describe(regions, world)


def embedded_rewrite(text: str, issue: Issue, regions: Sequence[str], world: World) -> str:
    """The instruction with the span replaced by the chosen region's name ("there" -> "to the kitchen")."""
    name = region_phrase(regions, world)
    before = text[:issue.start]
    previous = next(reversed(words(before)), "").lower()
    first = next(iter(words(issue.text)), "").lower()
    if first in DEICTIC and previous not in _PREPOSITIONS:
        name = f"to {name}"
    if issue.text[:1].isupper() and not before.strip():
        name = name[:1].upper() + name[1:]
    return before + name + text[issue.end:]
