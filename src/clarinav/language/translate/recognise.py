"""Mission-pattern recogniser: a lifted sentence ("keep visiting ph0 and ph1, never enter ph2") -> which
pattern of the catalogue (patterns.py) it states, over which places, in which order.

The lark grammar (lifted.lark) reads routes step by step; the mission patterns are said with cues that are
not steps: how often ("at least twice", "no more than three times"), for how long ("keep visiting", "never
stop"), how strictly ("only then", "each only once", "without returning"), and rules that hold all the
time ("whenever", "as soon as", "do not leave ph0 until"). These cues are few and fixed, so rules over the
normalised words are accurate and explainable; what they do not cover is left to the grammar and the
model. A reading is `generic` when no such cue was found (a plain list or sequence): the translator then
prefers the grammar's own reading when it has one.

Places are ordered by first mention, corrected by the relations the sentence states ("go to ph1 only
after ph0", "do not go to ph2 until ph1": the later place is named first).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache

from clarinav.language.text import (NEGATING_DETERMINER, NEGATION_WORDS, NOT_WORDS, VERB_NEGATORS, WITHOUT,
                                    alternation)
from clarinav.language.text import normalise_text as normalise
from clarinav.ltl import patterns
from clarinav.ltl import Atom, Formula, conj

PLACE = re.compile(r"^ph(\d+)$")
_NUMBERS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
            "nine": 9, "ten": 10, "once": 1, "twice": 2, "thrice": 3, "single": 1, "a": 1}
_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6}
NUM = r"(?:one|two|three|four|five|six|seven|eight|nine|ten|[1-9])"


def _re(pattern: str) -> re.Pattern[str]:
    return re.compile(rf"(?<![\w-])(?:{pattern})(?![\w-])")


PH = r"ph\d+"
_VISIT = (r"(?:visit\w*|go(?:es|ing)?|went|gone|head\w*|mov\w*|travel\w*|walk\w*|driv\w*|fly\w*|run\w*|reach\w*"
          r"|enter\w*|arriv\w*|get|getting|got|find\w*|pass\w*|see|seen|seeing|observ\w*|stop\w*|explor\w*"
          r"|navigat\w*|proceed\w*|frequent\w*|return\w*|touch\w*|cross\w*|make (?:your|its|the) way)")

# How long: tasks that never end.
PATROL = _re(r"keep(?:s|ing)? (?:on )?\w+ing(?= (?:\w+ ){0,2}?ph\d)|never (?:ever )?stop"
             r"|not (?:ever )?stop(?! until)|without (?:ever )?stopping|infinite\w*|continuous\w*|continual\w*"
             r"|continu\w* (?:to )?(?:visit|mov|go|stop|travel|patrol|head|walk|driv|fly|pass|check|explor|frequent|cycl)\w*|finite number|forever"
             r"|indefinite\w*|endless\w*|perpetual\w*|repeatedly|over and over|again and again|time after time"
             r"|patrol\w*|with no limits?|cycle through|cycling through|back and forth|round and round|in a loop"
             r"|on a loop|loop(?:ing)? (?:through|over|around)|periodical\w*|regularly|ceas\w*|non ?stop"
             r"|(?:at|from) any (?:point|time|moment)(?: in time)?\b.*\bat least once|always (?:keep|be|come|return)\w*"
             r"|without end|never (?:ever )?(?:cease|quit|end)|all the time|round the clock|day and night|eternal\w*"
             r"|(?:again|repeat) and repeat|time and again|on repeat|unceasing\w*|ongoing|tirelessly|nonstop"
             r"|each and every (?:time|moment)|constantly|(?:round|lap|cycle|loop|circuit) after (?:round|lap|cycle|loop"
             r"|circuit)|(?:per|each|every|the current|within a) (?:round|lap|loop|cycle|circuit)"
             r"|make the rounds|rounds|laps|loops?|circuits?|cyclic\w*|in cycles|start over|begin again|then again"
             r"|on and on|never[ -]?ending|no end|without ending|unending|surveillance|persistent\w*"
             r"|(?:then|and|keep|keeps|keeping) repeat\w*(?! (?:\w+ )?(?:once|twice|thrice|\w+ times))"
             r"|(?:shift|day|night|week|hour|beat) after (?:shift|day|night|week|hour|beat)"
             r"|until the end of time|for all time|(?:at no (?:point|time)|under no circumstances)"
             r" (?:\w+ ){0,3}?(?:stop|cease|quit)\w*")

# How strictly: no place twice before its successor.
STRICT = _re(r"(?:only|exactly|just|precisely) (?:once(?! (?:you|we|they|i|it|the|there|having|ph\d+)\b)|one time)|once (?:each|only|and only once)|one time only"
             r"|each (?:\w+ )?(?:only |just |exactly )?(?:once|one time)|a single (?:time|visit)|single visit"
             rf"|{alternation(VERB_NEGATORS, NEGATING_DETERMINER, WITHOUT, 'or', 'nor')} (?:\w+ ){{0,2}}?re ?(?:visit|enter|turn|peat)\w*"
             r"|re ?visit\w* (?:is|are) not|revisiting|repetitions?|repeated visits|without (?:going|coming) back"
             rf"|{alternation(VERB_NEGATORS, NEGATING_DETERMINER)} (?:\w+ ){{0,2}}?(?:go|come|head|get|going|coming) back"
             rf"|{alternation(VERB_NEGATORS, WITHOUT)} (?:\w+ ){{0,3}}?again"
             rf"|once you leave (?:\w+ ){{0,2}}?{alternation(VERB_NEGATORS, but=('not',))}"
             r"|no (?:second|repeat) visits?|not twice|never twice|at most once each|(?:exact|very) same"
             r"|one visit (?:each|per)|visit (?:each|every) (?:\w+ ){0,2}?once")

# Order constraints: no place before its predecessor.
ORDERED = _re(r"only then|and only then|only (?:after|once|when|if)|not (?:until|before)|until|till|unless"
              r"|(?:specific|strict|strictly|exact|particular|given|precise|fixed|right|correct|same) (?:order|sequence)"
              r"|strict(?:ly)? (?:in )?(?:this |that |the )?(?:order|sequence)|out of (?:turn|order|sequence)"
              r"|without skipping|skip\w*|in turn|successor|predecessor|preced\w*"
              rf"|{alternation(VERB_NEGATORS)} (?:\w+ ){{0,4}}?before|prior to|ahead of (?:its|their|the|schedule)"
              r"|before (?:its|their) turn|(?:reach\w*|get\w*|arriv\w*|visit\w*|hit\w*|show\w* up|turn\w* up)"
              r" (?:\w+ ){0,3}?early\b"
              r"|in the (?:order|sequence) (?:given|listed|stated|written|named)")

SEQUENCE = _re(r"then|after|afterwards?|followed by|follow(?:ed)? up|next|later|subsequently|before|finally|lastly"
               r"|first|second|third|in (?:\w+ )?(?:this|that|the|some|a|my) ?(?:\w+ )?(?:order|sequence)|in order"
               r"|in sequence|the order (?:i|you|we|they) (?:\w+ )?(?:listed|gave|said|named|wrote|mentioned)"
               r"|sequential\w*|consecutive\w*|one after (?:another|the other)|in succession|from " + PH + r" to"
               r"|eventually|ultimately|begin\w*|start\w*|initiate\w*|conclude\w*|end (?:at|in|with|up)"
               r"|thereafter|afterward|finish\w*|final destination|last stop|first stop|en route|on to|onwards?")

IN_ORDER = _re(r"in (?:\w+ )?(?:this|that|the (?:given|same|listed|following)|the|my) (?:\w+ )?(?:order|sequence)"
               r"|(?:keep\w*|stick\w*|follow\w*|respect\w*|by|per) (?:to )?(?:the|this|that|my|your) (?:\w+ )?(?:\w+ )?"
               r"(?:order|sequence)"
               r"|in order|in sequence|the order (?:i|you|we|they) (?:\w+ )?(?:listed|gave|said|named|wrote|mentioned)"
               r"|one after (?:another|the other)|sequential\w*|consecutive\w*|in succession|successively")
ANY_ORDER = _re(r"(?:any|no|whatever|arbitrary|no particular|no specific|an arbitrary|random|either|whichever)"
                r" (?:\w+ )?order|order (?:is not|does not|doesn t|isn t)|(?:not|no) (?:\w+ )?(?:important|matter)"
                r"|regardless of (?:the )?order|order is up to you|you choose the order"
                r"|not necessarily (?:in )?(?:the |this |that |any )?(?:\w+ )?(?:order|sequence)")

# Permissions that loosen an order: other or early visits in between ("detours in between are fine", "passing
# through ph1 out of turn is allowed") make a sequence, not an ordered visit; repeats ("revisits are ok") rule
# out the strict forms.
_LOOSENED = (r"(?:detours?|side trips?|early|ahead of schedule|before (?:its|their) turn|(?:other|listed) (?:places|stops|spots|locations|waypoints)|early (?:visits?|stops?"
             r"|passes|arrivals?)|(?:visits?|stops?|passes) (?:in between|in-between)|in-between visits|out of (?:turn"
             r"|order)|ahead of time|beforehand|earlier (?:visits?|passes)|(?:passing|going|passes|pass) through)")
_REPEATS = r"(?:repeats?|repeat visits|repeated visits|revisit\w*|extra visits|visiting (?:\w+ )?again|(?:going|coming) back)"
_FINE = (r"(?:fine|ok|okay|allowed|permitted|permissible|harmless|acceptable|alright|all right|no problem|not a problem"
         r"|not forbidden|not prohibited|not banned|up to you|(?:do|does) not (?:matter|count))")
_UNFINE = _re(r"not|no|never|nor|cannot|t|prohibited|forbidden|only")
_SPARED = re.compile(r"not (?:a problem|forbidden|prohibited|banned)|(?:do|does) not (?:matter|count)|no problem")


def _permitted(things: str, text: str) -> bool:
    """Whether the sentence allows `things` ("repeats are fine", "no ban on detours"), not "are not allowed"."""
    said = _re(rf"{things}(?: (?:\w+|,)){{0,8}}? {_FINE}|(?:no need to avoid|without worrying about|no ban on"
               rf"|not forbidden from|free to|(?<!not )(?<!never )(?:allowed|permitted) to)(?: \w+){{0,4}}? {things}")
    return any(not _UNFINE.search(_SPARED.sub(" ", match.group(0))) for match in said.finditer(text))


def loosened(text: str) -> tuple[bool, bool]:
    """(other or early visits are allowed, repeat visits are allowed), read from a normalised sentence."""
    return _permitted(_LOOSENED, text), _permitted(_REPEATS, text)


FAIR = _re(r"alternat\w*|equally|the same number of times|as often as|fair\w*|evenly|in turns|tak\w* turns"
           r"|turn ?taking|by turns|(?:twice|two times) in a row|back to back|back and forth|to and fro|shuttl\w* (?:between|from)")

NEG = (rf"(?:{alternation(NEGATION_WORDS)}|avoid\w*|none(?: of| among)?|stay\w* (?:away|out|clear)"
       r"|keep\w* (?:away|out|clear|off|(?:your |its |a )?distance)|steer\w* clear|bypass\w*|prohibit\w*|forbid\w*"
       r"|exclud\w*|shun\w*|refrain\w*|skip\w*|ignore|evade|dodge|hold\w* (?:off|back|fire|your horses) (?:on|with))")
_NEG_CUE = _re(NEG)
# Words that follow a negation word without negating a place: "never stop visiting", "without returning".
_NOT_PLACE_NEGATION = _re(rf"{alternation(NEGATION_WORDS, but=('cannot', 'neither', 'nor'))} (?:ever )?(?:stop\w*|ceas\w*|skip\w*|quit\w*|limits?|end\w*"
                          r"|re ?\w+|go\w* back|com\w* back|leav\w*|exit\w*|stay\w*|remain\w*|fewer|less|more"
                          r"|finite|infinite\w*|only|once(?! (?:set|enter|visit|go|step|stop|pass|walk|reach|set)\w*)|twice|just|until"
                          r"|till|before|allowed to (?:cease|stop))"
                          rf"|{alternation(NOT_WORDS, NEGATING_DETERMINER, but=('cannot',))} (?:ever )?\w+ (?:away from|outside|out of|off of)"
                          r"|prohibited from not|not allowed to (?:cease|stop|quit)|cannot (?:stop|cease)")
# "cannot" is read as the modal "can" and "not".
_AFTER_NEG = _re(r"(?:should|must|can|could|may|might|will|would|is|are|has to|have to|need to|needs to)? ?"
                 rf"{alternation(NOT_WORDS, 'no longer', but=('cannot',))} (?:\w+ ){{0,3}}?(?:visit\w*|enter\w*|reach\w*|allow\w*|permitted|true"
                 r"|hold|happen|occur|go\w*|touch\w*|approach\w*|set foot)|(?:is|are) (?:off limits|forbidden"
                 r"|prohibited|banned|not allowed|out of bounds|closed|to be avoided)|can never")
CONDITION_BEFORE = re.compile(r"\b(?:until|till|before|when|whenever|once|if|as soon as)\s*$")
CLAUSE_END = {".", "then", "but", "while", "whilst", ";", "finally", "afterwards", "thereafter", "also"}

STAY = _re(r"stay\w*|remain\w*|wait\w*|linger\w*|keep(?:ing)? (?:going on|being|standing|waiting)|hold\w*|sit"
           rf"|{alternation(VERB_NEGATORS)} (?:\w+ ){{0,2}}?(?:leave|leaving|exit\w*|depart\w*|go (?:\w+ ){{0,2}}?from"
           r"|move (?:\w+ ){0,2}?from)|releases|leave (?:\w+ )?(?:only )?(?:after|once|when)|feel free to leave"
           r"|you (?:can|may) leave|(?:go|move) (?:to )?(?:anywhere|any ?where|elsewhere|other places?)"
           r" (?:\w+ )?from")
_STAY_NOT = _re(r"stay\w* (?:away|out|clear)|keep(?:ing)? (?:away|out|clear)|remain\w* (?:away|out|clear)")
UNTILISH = _re(r"until|till|unless|before|as long as|otherwise|releases|if you do not|if (?:\w+ )?(?:is|has) not"
               r"|after|once|when")

COND_STRONG = _re(r"whenever|every time|each time|any ?time|at any (?:point|time|moment)(?: in time)?"
                  r"|in response to|for all (?:times?|time steps)|every single time|each and every time|means"
                  r"|each occasion|if ever|always (?:once|if|when|after)|upon every|on every")
COND_WEAK = _re(r"once|after|if|when|as soon as|the moment|immediately after|right after|just after|directly after"
                r"|upon|following|straight after|soon after|the instant")
# A condition on the trip towards a place, not on being there ("avoid ph0 when proceeding to ph1"): no trigger
# ("after going to ph0" is one: the trip is over).
_DURING = frozenset({"when", "whenever", "if", "every time", "each time", "any time", "anytime"})
_ON_THE_WAY_TO = re.compile(r"(?:(?:you|we|it|the robot) (?:are|is|re|s) )?(?:(?:proceed|go|head|travel|travell|mov|walk"
                            r"|driv|navigat|return|fly|run|rid|com|mak)ing (?:(?:your|its|the|our) way )?"
                            r"|(?:on|along) (?:your|its|the|our) way |en route )(?:\w+ )?(?:to|towards?|for|into)\b")
MODAL = _re(r"must|have to|has to|had to|need to|needs to|should|shall|required|ought to|got to|gotta|are to|is to"
            r"|necessary|obliged|obligated|mandatory|expected to|means")
LATER = _re(r"later|in the future|afterwards?|at some point|sometime|some time|eventually|at least once|after that"
            r"|too|also|as well|ever|happen\w*|occur\w*|observ\w*|see|seen|sees|in turn|subsequently")
PROMPT = _re(r"(?<!not )(?<!necessarily )immediately|right after|right away|as soon as|next (?:time )?(?:step|instant|moment|time instant)"
             r"|very next|nowhere (?:else )?but|anywhere (?:else )?but|no ?where (?:else )?(?:except|other than)"
             r"|directly after|straight after|straight to|without delay|instantly|at once|right to|the moment"
             r"|just after|right next|promptly|the instant|the very next|next move|directly afterwards|right then")
BOUND = _re(r"any other time|at no other time|only then|only and only|if and only if|iff|otherwise"
            r"|right before|just before|immediately before|independently|nowhere else except|only when"
            r"|exclusively|separated by|previous (?:time )?step|in the past|and only if|never otherwise"
            r"|not (?:\w+ ){0,2}?(?:at )?other times?|except (?:right )?after|only right after|only directly after"
            r"|vice versa|both ways|(?:in )?both directions|(?:in )?either direction|conversely|the other way (?:round|around)"
            r"|two ?way|bidirectional\w*|the converse|and the reverse")
STEP_APART = _re(r"next|previous|preceding|following (?:step|moment|instant)|(?:step|moment|instant) (?:before|after)"
                 r"|(?:right|just|immediately|directly) (?:before|after)|one step|a step later|later")
SAME_TIME = _re(r"at the same time|simultaneous\w*|same (?:time|moment|instant)|while (?:you are )?(?:in|at)")
NOT_AFTER_CUE = _re(r"after (?:that|this|which|those|these|it|each|every)|afterwards?")
ONLY_BEFORE = re.compile(r"(?:only|but only|not|but not|but never) $")
PERMISSION = _re(r"(?<!not )(?<!never )(?:you (?:can|may|could|are allowed to|are permitted to|are free to|re allowed to|re free to)"
                 r"(?! (?:never|not|no longer|only))|(?<!not )(?<!only )(?:allowed|permitted) (?:to|in|into|inside)"
                 r"(?! (?:never|not|only))"
                 r"|free to|it (?:is|s) (?:ok|okay|fine|alright|all right)|unlocks?|is allowed|or (?:just )?(?:stay|remain|wait)"
                 r"|(?:it (?:is|s) |that (?:is|s) )?(?:no|not a) problem (?:if|when) you|(?:is|s) (?:no|not a) problem to"
                 r"|you (?:are|re) (?:more than )?welcome to"
                 r"|is fine|(?:can|may) (?:now |then |also )?(?:go|enter|visit|proceed|continue|travel|move)"
                 r"|stay (?:\w+ ){0,4}?or (?:continue|go|proceed|move|travel|head))")
# A permission said after its place ("passing through ph1 is fine", "ph1 is allowed too").
PERMITTED_AFTER = _re(r"(?:is|are|would be|will be) (?:also |totally |perfectly |absolutely |quite )?"
                      r"(?:fine|ok|okay|alright|all right|allowed|permitted|acceptable|no problem|not a problem)")
NEGATED_CONDITION = _re(r"not|unseen|yet|remains|has not|have not|hasn t|haven t|unvisited|before")
UNLOCKS = re.compile(rf"({PH}) (?:\w+ ){{0,2}}?unlocks? ({PH})")


@dataclass(frozen=True)
class Reading:
    """A pattern over lifted atoms ('p0', ...) in mission order; `avoided` are places to keep out of for
    the whole mission, beside the pattern; `generic` says no pattern cue was found, `weak` that the cues
    were ones the grammar reads too, so a confident grammar reading comes first."""

    pattern: str
    places: tuple[str, ...]
    count: int | None = None
    avoided: tuple[str, ...] = ()
    generic: bool = False
    weak: bool = False  # read from cues the grammar also reads ("until", "before", "avoiding ... then")
    explained: bool = False  # every word is a place, a way of saying "go", a list or an order word
    listed: bool = False  # explained, and its places are one list with no order word ("ph0, ph1 and ph2")
    parts: tuple[Formula, ...] = field(default=())

    @property
    def formula(self) -> Formula:
        atoms = [Atom(p) for p in self.places]
        main = patterns.build(self.pattern, atoms, self.count) if atoms else None
        rest = [patterns.global_avoidance([Atom(p) for p in self.avoided])] if self.avoided else []
        return conj(*([main] if main is not None else []), *rest, *self.parts)


@dataclass
class _Sentence:
    """The normalised words of a lifted sentence and where its places occur."""

    words: list[str]
    text: str = ""
    occurrences: list[int] = field(default_factory=list)  # word indices of placeholders

    def __post_init__(self) -> None:
        self.text = " ".join(self.words)
        self.occurrences = [i for i, w in enumerate(self.words) if PLACE.match(w)]

    def atom(self, index: int) -> str:
        return "p" + self.words[index][2:]

    @property
    def places(self) -> list[str]:
        return list(dict.fromkeys(self.atom(i) for i in self.occurrences))

    def char_to_word(self, position: int) -> int:
        return self.text.count(" ", 0, position)

    def before(self, index: int) -> str:
        return " ".join(self.words[:index])

    def after(self, index: int) -> str:
        return " ".join(self.words[index + 1:])


def _sentence(lifted: str) -> _Sentence:
    text = re.sub(r"\bcan ?n?'?t\b|\bca n't\b", "cannot", lifted.lower())
    text = re.sub(r"\bwon'?t\b", "will not", text)
    text = normalise(text).replace("ca not", "cannot").replace("wo not", "will not")
    text = re.sub(r"\bdon t\b|\bdont\b", "do not", text)
    text = re.sub(r"\b(\w+) - (\w+)\b", r"\1 \2", text)
    text = re.sub(r"\bany more\b", "anymore", text) if " anymore " not in text else text
    return _Sentence(text.replace(",", " , ").split())


def sentence_words(lifted: str) -> _Sentence:
    """The normalised words of a lifted sentence as the cue rules read them ("don't" is "do not")."""
    return _sentence(lifted)


def negated_occurrences(sentence: _Sentence, after_only: bool = False) -> set[int]:
    """Word indices of places said to be kept out of: after a negation word in the same clause with no place
    between ("never enter ph0 or ph1", "while avoiding ph1"), or before one ("ph0 should never be
    visited"). "never stop visiting ph0" and "without returning to ph0" do not negate a place."""
    words = sentence.words
    negated: set[int] = set()
    for match in _NEG_CUE.finditer(sentence.text if not after_only else ""):
        if _NOT_PLACE_NEGATION.match(sentence.text, match.start()):
            continue
        start = sentence.char_to_word(match.end())
        index, gap = start, 0
        while index < len(words) and gap <= 5:
            word = words[index]
            if PLACE.match(word):
                through = words[index + 1:index + 3]
                if through and through[0] in ("through", "via") and len(through) > 1 and PLACE.match(through[1]):
                    negated.add(index + 2)
                    break
                negated.add(index)
                gap = 0
                index += 1
                while index < len(words) and (PLACE.match(words[index]) or words[index] in
                                              (",", "and", "or", "nor", "either", "neither", "the")):
                    if PLACE.match(words[index]):
                        negated.add(index)
                    index += 1
                break
            if word in CLAUSE_END or word in ("until", "till", "before", "unless", "after", "once", "if",
                                              "when", "whenever", "as", "to") and gap > 0 and word != "to":
                break
            gap += 1
            index += 1
    for match in _AFTER_NEG.finditer(sentence.text):
        if _places_after(sentence, sentence.char_to_word(match.end()) - 1)[:1] and any(
                PLACE.match(w) for w in words[sentence.char_to_word(match.end()):sentence.char_to_word(match.end()) + 3]):
            continue
        end = sentence.char_to_word(match.start()) - 1
        index = end
        while index >= 0 and words[index] in ("ever", "and", "or", "nor", ",", "both", "all", "of", "either"):
            index -= 1
        while index >= 0 and (PLACE.match(words[index]) or words[index] in (",", "and", "or", "nor")):
            if PLACE.match(words[index]):
                negated.add(index)
            index -= 1
    return negated


def _gated(sentence: _Sentence, negated: set[int]) -> set[int]:
    """Negated occurrences that are only held back until another place ("do not visit ph2 until ph1"):
    in a chain of three or more places these are the later goals of an ordered visit."""
    gated = set()
    for i in negated:
        following = sentence.words[i + 1:i + 4]
        if any(w in ("until", "till", "before", "unless") for w in following):
            gated.add(i)
    return gated


def _goals(sentence: _Sentence, negated: set[int]) -> tuple[list[str], list[str]]:
    """Places said at least once without negation (goals), and places only ever negated."""
    positive = [sentence.atom(i) for i in sentence.occurrences if i not in negated]
    goals = list(dict.fromkeys(positive))
    only_negated = [p for p in sentence.places if p not in goals]
    return goals, only_negated


# --- counting ------------------------------------------------------------------------------------------
_COUNT = _re(rf"(?:{NUM}|a|single) (?:\w+ )?(?:times?|visits?|occasions?|instances?|passes|passings?|trips?)"
             rf"|once|twice|thrice")
_COUNT_IS = _re(rf"(?:number|maximum|minimum|max|min|limit|total)(?: \w+){{0,5}}? (?:is|are|of|=|at) (?:exactly )?"
                rf"({NUM})")
_ORDINAL = _re(r"for (?:the|a) (first|second|third|fourth|fifth|sixth) time|(first|second|third|fourth|fifth|sixth)"
               r" (?:time|visit)")
_REPEAT = _re(rf"repeat\w*(?: this| it| that| the (?:\w+ )?)?(?: exactly| at least| at most| only)? ({NUM}|once|twice"
              rf"|thrice)( more)?(?: times?)?|({NUM}|once|twice|thrice) more times?|once (?:more|again)")
_EXACT = _re(r"exactly|precisely|only and only|no more and no less|no more or less|more or less than|more nor less"
             r"|any more or any fewer|any fewer or any more|greater or fewer|fewer or greater|more or fewer|fewer or more"
             r"|exceed or fall short|at most and at least|at least and at most|neither more nor less|not more or less"
             r"|no more no less|no less and no more|no fewer and no more|no fewer or greater|no fewer or more"
             r"|no less or more|no more and no fewer|not more and not less|not fewer and not more|just"
             r"|neither more nor fewer|neither fewer nor more|more nor fewer")
_UPPER = _re(r"at most|no more than|not more than|up to|(?:a )?maximum|max|or fewer|or less|equal (?:to )?or less"
             r"|less than or equal|fewer than or equal|at the most|tops|no greater than|not exceed\w*|lock\w*"
             rf"|no longer|{alternation(VERB_NEGATORS)} (?:\w+ ){{0,4}}?(?:again|re ?enter\w*|re ?visit\w*|come back"
             r"|go back|return)|limit\w*")
_LOWER = _re(r"at least|(?:a )?minimum|no fewer than|no less than|not less than|or more|equal (?:to )?or more"
             r"|more than or equal|at minimum|or greater|not fewer than|as many as you (?:like|want)|or higher|or above"
             r"|or over")
_CAP = _re(rf"lock\w*|no longer|{alternation(VERB_NEGATORS)} (?:\w+ ){{0,5}}?(?:again|re ?enter\w*|re ?visit\w*"
           r"|come back|go back|return\w*)")
_NEGATED = _re(rf"{alternation(VERB_NEGATORS, NEGATING_DETERMINER)}|prohibited|forbidden|disallowed")
_IMPERATIVE_EXACT = _re(r"(?:and|,) (?:then )?(?:never|do not|not|stop|no more|nothing more|don t|leave)"
                        r"|never (?:\w+ ){0,3}?(?:again|anymore|back)|(?:and|then) leave")


def _number(word: str) -> int | None:
    if word.isdigit():
        return int(word)
    return _NUMBERS.get(word)


def _is_conjunction_once(sentence: _Sentence, index: int) -> bool:
    following = sentence.words[index + 1] if index + 1 < len(sentence.words) else ""
    return bool(PLACE.match(following)) or following in {
        "you", "the", "it", "there", "reached", "visited", "arrived", "having", "we", "they", "robot", "i",
        "entering", "inside", "at", "in", "that", "this", "a", "an", "its", "your", "all", "every", "both"}


def count_reading(sentence: _Sentence, place: str) -> Reading | None:
    """Restricted avoidance: "at least twice", "no more than 3 times", "exactly three separate visits"."""
    text = sentence.text
    counts: list[tuple[int, int, int]] = []  # (n, start, end) in characters
    for match in _COUNT.finditer(text):
        first = match.group(0).split()[0]
        if first == "once" and _is_conjunction_once(sentence, sentence.char_to_word(match.start())):
            continue
        if first in ("a", "single") and not re.search(r"\b(?:single|one)\b", match.group(0)) and \
                not re.match(r"a (?:single )?(?:time|visit)", match.group(0)):
            continue
        if first == "a" and not re.match(r"a (?:single )?(?:visit|time)\b", match.group(0)):
            continue
        n = _number(first)
        if n is not None:
            counts.append((n, match.start(), match.end()))
    for match in _COUNT_IS.finditer(text):
        counts.append((_number(match.group(1)) or 0, match.start(), match.end()))
    for match in _REPEAT.finditer(text):
        word = match.group(1) or match.group(3) or "once"
        more = bool(match.group(2)) or bool(match.group(3)) or match.group(0).startswith("once")
        n = (_number(word) or 1) + (1 if more else 0)
        counts = [c for c in counts if not (match.start() <= c[1] < match.end())]
        counts.append((n, match.start(), match.end()))
    ordinal = _ORDINAL.search(text)
    if ordinal:
        counts.append((_ORDINALS[ordinal.group(1) or ordinal.group(2)], ordinal.start(), ordinal.end()))
    cap = _CAP.search(text)
    if not counts and cap is None:
        return None
    low, high, exact = None, None, False
    for n, start, end in counts:
        window = text[max(0, start - 45):end + 25]
        before = text[max(0, start - 60):start]
        if _EXACT.search(window):
            exact = True
            continue
        negated = bool(_NEGATED.search(before))
        phrase = text[start:end + 25]
        if re.match(r"\S+(?: \w+){0,3}? or (?:more|greater|above)", phrase) or re.search(
                r"(?:equal|equals) (?:to )?or more(?: than)?$", before) or re.search(r"or more than$", before):
            low, high = (low, n - 1) if negated else (n, high)
        elif re.match(r"\S+(?: \w+){0,3}? or (?:fewer|less|below)", phrase) or re.search(
                r"(?:equal|equals) (?:to )?or less(?: than)?$", before):
            low, high = (n + 1, high) if negated else (low, n)
        elif re.search(r"more than (?:\w+ )?$", before) or re.search(r"more than$", before.strip()):
            low, high = (low, n) if negated else (n + 1, high)
        elif re.search(r"(?:less|fewer) than (?:\w+ )?$", before):
            low, high = (n, high) if negated else (low, n - 1)
        elif _LOWER.search(text[max(0, start - 30):end + 15]):
            low = n
        elif _UPPER.search(text[max(0, start - 30):end + 40]):
            if _IMPERATIVE_EXACT.search(text[end:end + 40]) and _starts_with_visit(sentence):
                exact = True
            else:
                high = n
        elif cap is not None and not (_IMPERATIVE_EXACT.search(text[end:end + 40]) and _starts_with_visit(sentence)):
            high = n
        else:
            exact = True
    if not counts:
        high = 1
    if exact and low is None and high is None:
        number = counts[-1][0]
        low = high = number
    if low is not None and high is not None:
        if high < low:
            return None
        if high == low:
            return _restricted("exact_restricted_avoidance", place, low)
        return Reading("lower_restricted_avoidance", (place,), low,
                       parts=(patterns.upper_restricted_avoidance(Atom(place), high),)) if low >= 1 else \
            _restricted("upper_restricted_avoidance", place, high)
    if low is not None:
        return _restricted("lower_restricted_avoidance", place, low)
    if high is not None:
        if high == 0:
            return Reading("global_avoidance", (place,))
        return _restricted("upper_restricted_avoidance", place, high)
    return None


def _restricted(name: str, place: str, n: int) -> Reading | None:
    if not 1 <= n <= patterns.MAX_COUNT:
        return None
    if name == "lower_restricted_avoidance" and n == 1:
        return Reading("visit", (place,))
    return Reading(name, (place,), n)


def _starts_with_visit(sentence: _Sentence) -> bool:
    return bool(re.match(rf"(?:please |you (?:must|have to|need to|should) |make sure (?:to |you )?)?{_VISIT}",
                         sentence.text))


# --- order ---------------------------------------------------------------------------------------------
def mission_order(sentence: _Sentence, goals: list[str]) -> list[str]:
    """Goals in the order the sentence asks for: first mention, except where it says a place comes after
    the ones named later ("go to ph1 only after ph0", "do not visit ph2 until ph1", "before ph1, visit ph0")."""
    words = sentence.words
    before_pairs: set[tuple[str, str]] = set()
    for index, word in enumerate(words):
        phrase = " ".join(words[index:index + 2])
        is_after = word in ("after", "until", "till", "unless") or (
            word == "once" and _is_conjunction_once(sentence, index))
        if word == "after" and NOT_AFTER_CUE.match(phrase):
            continue
        if word in ("before", "prior") or is_after:
            left = _nearest_place(sentence, index, -1)
            right = _places_after(sentence, index)
            if not right:
                continue
            if is_after:
                if left is not None:
                    before_pairs |= {(r, left) for r in right if r != left}
            elif phrase in ("before that", "before this", "prior to"):
                if left is not None and phrase != "prior to":
                    before_pairs |= {(r, left) for r in right if r != left}
            else:
                clause = " ".join(words[_clause_start(sentence, index):index])
                if left is None or left in right:
                    following = _places_after(sentence, _index_of(sentence, right[-1], index))
                    before_pairs |= {(f, right[0]) for f in following if f != right[0]}
                elif _NEGATED.search(clause):
                    before_pairs |= {(r, left) for r in right if r != left}
                else:
                    before_pairs |= {(left, r) for r in right if r != left}
    return _topological(goals, {(a, b) for a, b in before_pairs if a in goals and b in goals})


def _index_of(sentence: _Sentence, atom: str, start: int) -> int:
    for i in sentence.occurrences:
        if i > start and sentence.atom(i) == atom:
            return i
    return start


def _clause_start(sentence: _Sentence, index: int) -> int:
    for i in range(index - 1, -1, -1):
        if sentence.words[i] in CLAUSE_END or sentence.words[i] == ",":
            return i + 1
    return 0


def _nearest_place(sentence: _Sentence, index: int, step: int) -> str | None:
    i = index + step
    while 0 <= i < len(sentence.words):
        if PLACE.match(sentence.words[i]):
            return sentence.atom(i)
        if sentence.words[i] in (".", ";"):
            return None
        i += step
    return None


def _places_after(sentence: _Sentence, index: int) -> list[str]:
    """The list of places that starts within a few words after `index` ("after visiting ph0 and ph1")."""
    words, found, i, gap = sentence.words, [], index + 1, 0
    while i < len(words) and gap <= 5 and not found:
        if PLACE.match(words[i]):
            break
        if words[i] in (".", ";", "then"):
            return []
        gap, i = gap + 1, i + 1
    while i < len(words) and (PLACE.match(words[i]) or words[i] in (",", "and", "or", "both", "all")):
        if PLACE.match(words[i]):
            found.append(sentence.atom(i))
        i += 1
    return list(dict.fromkeys(found))


def _topological(goals: list[str], pairs: set[tuple[str, str]]) -> list[str]:
    remaining, order = list(goals), []
    while remaining:
        ready = [g for g in remaining if not any((p, g) in pairs for p in remaining if p != g)]
        if not ready:
            return list(goals)
        order.append(ready[0])
        remaining.remove(ready[0])
    return order


# --- the rules -------------------------------------------------------------------------------------------
def wait_reading(sentence: _Sentence, places: list[str]) -> Reading | None:
    """"stay in ph0 until ph1", "do not leave ph0 until you reach ph1": ph0 U ph1."""
    if len(places) != 2 or not UNTILISH.search(sentence.text):
        return None
    for match in STAY.finditer(sentence.text):
        if _STAY_NOT.match(sentence.text, match.start()):
            continue
        word = sentence.char_to_word(match.end())
        if match.group(0) == "releases":
            held = _nearest_place(sentence, word - 1, 1)
        else:
            following = [sentence.atom(i) for i in sentence.occurrences if word <= i <= word + 3]
            held = following[0] if following else None
            if held is None:
                previous = [sentence.atom(i) for i in sentence.occurrences if word - 4 <= i < word]
                held = previous[-1] if previous and re.search(r"from$|from ph\d+$", sentence.text[:match.end()]) \
                    else None
        if held is not None:
            other = next(p for p in places if p != held)
            return Reading("wait", (held, other))
    return None


def _condition(sentence: _Sentence) -> tuple[str, re.Match[str]] | None:
    """The place a rule is conditioned on ("whenever you reach ph0"), and the cue, or None."""
    for pattern in (COND_STRONG, COND_WEAK):
        for match in pattern.finditer(sentence.text):
            cue = match.group(0)
            if ONLY_BEFORE.search(sentence.text[:match.start()]) or sentence.text[:match.start()].endswith("until "):
                continue
            if cue == "after" and NOT_AFTER_CUE.match(sentence.text, match.start()):
                continue
            word = sentence.char_to_word(match.start())
            if cue == "once" and not _is_conjunction_once(sentence, word):
                continue
            if cue in _DURING and _ON_THE_WAY_TO.match(sentence.text, match.end() + 1):
                continue
            if cue == "means":
                place = _nearest_place(sentence, word, -1)
                if place is not None:
                    return place, match
                continue
            following = _places_after(sentence, word + len(cue.split()) - 1)
            if following:
                at = _index_of(sentence, following[0], word)
                rest = []
                for w in sentence.words[at + 1:at + 6]:
                    if w in (",", ".") or PLACE.match(w) or w == "you":
                        break
                    rest.append(w)
                if cue in ("if", "when", "once") and NEGATED_CONDITION.search(" ".join(rest)):
                    continue
                return following[0], match
    return None


def trigger_reading(sentence: _Sentence, places: list[str], negated: set[int]) -> Reading | None:
    """Rules that hold all the time: "whenever ph0, go to ph1 next", "once ph0 is reached, never ph1"."""
    if len(places) != 2 or _permits_a_place(sentence):
        return None
    found = _condition(sentence)
    if found is None:
        return None
    trigger, cue = found
    if PERMISSION.search(sentence.text) and re.search(r"\bonly\b", sentence.text[:cue.start()]):
        return None
    response = next(p for p in places if p != trigger)
    response_negated = any(sentence.atom(i) == response for i in negated)
    strong = COND_STRONG.fullmatch(cue.group(0)) is not None
    text = sentence.text
    if not (strong or response_negated or MODAL.search(text) or PROMPT.search(text) or BOUND.search(text)
            or LATER.search(text.replace(cue.group(0), "", 1))):
        return None
    reading = _trigger_kind(text, trigger, response, response_negated)
    weak = reading.pattern == "delayed_reaction" and not (strong or MODAL.search(text))
    return Reading(reading.pattern, reading.places, weak=True) if weak else reading


def _trigger_kind(text: str, trigger: str, response: str, response_negated: bool) -> Reading:
    bound = BOUND.search(text) or re.search(r"(?:cannot|not|never|avoid\w*) (?:\w+ ){0,4}?(?:any|at any|every) other",
                                            text)
    if response_negated and not bound:
        return Reading("future_avoidance", (trigger, response))
    if bound:  # "if and only if", "vice versa": a delay only when a step between them is said
        delayed = PROMPT.search(text) or STEP_APART.search(text)
        return Reading("bound_reaction" if not delayed or SAME_TIME.search(text) and not PROMPT.search(text)
                       else "bound_delay", (trigger, response))
    if PROMPT.search(text) or re.search(r"\bnext\b(?! time)", text):
        return Reading("prompt_reaction", (trigger, response))
    if SAME_TIME.search(text):
        return Reading("instantaneous_reaction", (trigger, response))
    return Reading("delayed_reaction", (trigger, response))


# A condition that is a route ("but only if it takes you through ph1", "only if you go through ph1 first"): the
# grammar's via, which a data set may label as a sequence; the rule cannot tell the precedence from it, so it is weak.
_ROUTE_CONDITION = re.compile(r"\s*(?:(?:it|that|this|the (?:route|path|way)|your (?:route|path|way)|you|we|the robot)"
                              r" (?:\w+ )?(?:takes?|leads?|goes|go|pass\w*|runs?|travel\w*|mov\w*|walk\w*|head\w*|cross\w*)"
                              r"(?: you)? (?:\w+ )?)?(?:through|via|by way of|past|across|passing through)\b")


def past_reading(sentence: _Sentence, places: list[str], negated: set[int]) -> Reading | None:
    """"do not go to ph0 until you reach ph1", "you can only enter ph0 after ph1": !ph0 U ph1; when the
    gated place must also be visited ("visit ph1 only after ph0") it is an ordered visit."""
    if len(places) != 2:
        return None
    text = sentence.text
    unlocks = UNLOCKS.search(text)
    gated: str | None = None
    weak = False
    if unlocks:
        gated = "p" + unlocks.group(2)[2:]
    else:
        permitted_only = bool(PERMISSION.search(text) and re.search(r"\bonly\b", text)
                              or re.search(r"\b(?:can|may|could|allowed to|permitted to) only\b", text))
        cues = r"|after|once|when|if" if permitted_only else ""
        for match in re.finditer(r"\b(?:until|till|unless|before|prior to|only after|but only after|only once"
                                 r"|only when|only if|not until" + cues + r")\b", text):
            word = sentence.char_to_word(match.start())
            left = _nearest_place(sentence, word, -1)
            right = _places_after(sentence, word + len(match.group(0).split()) - 1)
            if not right:
                continue
            clause = " ".join(sentence.words[_clause_start(sentence, word):word])
            left_negated = left is not None and any(sentence.atom(i) == left for i in negated)
            if match.group(0) in ("before", "prior to"):
                if left is not None and left_negated:
                    gated = left
                elif left is not None and re.search(r"(?:see|seen|observ\w*)\b", clause + " " + text):
                    gated = right[0]
                elif left is None or left == right[0]:
                    gated = right[0]
                else:
                    continue
            elif match.group(0) in ("until", "till", "unless"):
                if left is None:
                    after = text[match.end():]
                    later = [sentence.atom(i) for i in sentence.occurrences if i > word]
                    if len(set(later)) == 2 and _NEG_CUE.search(after):
                        gated = later[-1]
                elif left_negated or PERMISSION.search(clause) and re.search(r"\bonly\b", clause):
                    gated = left
                elif PERMISSION.search(clause) or PERMITTED_AFTER.search(clause + " " + match.group(0)):
                    # "ph0 is fine until you have been to ph1": allowed until then, kept out of afterwards
                    return Reading("future_avoidance", (right[0], left), weak=True)
                else:
                    continue
            else:
                if left is None:
                    continue
                gated = left
            weak = match.group(0) in ("until", "till", "unless", "before", "prior to") or bool(
                _ROUTE_CONDITION.match(text, match.end()))
            break
    if gated is None:
        return None
    enabler = next(p for p in places if p != gated)
    if _required(sentence, gated, negated):
        return Reading("ordered_visit", (enabler, gated), weak=weak)
    return Reading("past_avoidance", (gated, enabler), weak=weak)


def _permits_a_place(sentence: _Sentence) -> bool:
    """A permission about a place ("you may enter ph1", "or stay in ph0"), not "any order is fine"."""
    for match in PERMISSION.finditer(sentence.text):
        following = sentence.words[sentence.char_to_word(match.end()):][:7]
        clause = following[:following.index(".")] if "." in following else following
        if re.search(r"stay|remain|wait", match.group(0)) or any(PLACE.match(w) for w in clause):
            return True
    return False


def permitted_reading(sentence: _Sentence, places: list[str], negated: set[int]) -> Reading | None:
    """"go to ph0 avoiding ph1; once there you may enter ph1": a place kept out of until a goal, then
    allowed (not required): !ph1 U ph0. Other sentences with a permission are left to the grammar."""
    if len(places) != 2 or not PERMISSION.search(sentence.text):
        return None
    match = PERMISSION.search(sentence.text)
    following = sentence.words[sentence.char_to_word(match.end()):][:7]
    allowed = list(dict.fromkeys("p" + w[2:] for w in following if PLACE.match(w)))[:1]
    kept_out = {sentence.atom(i) for i in negated if i < sentence.char_to_word(match.start())}
    if len(allowed) == 1 and allowed[0] in kept_out:
        goal = next(p for p in places if p != allowed[0])
        return Reading("past_avoidance", (allowed[0], goal), weak=True)
    return None


def _required(sentence: _Sentence, atom: str, negated: set[int]) -> bool:
    """The place is the object of an imperative or an obligation ("visit ph0", "you must go to ph0"), not
    only of a permission ("you can go to ph0") or a negation."""
    for i in sentence.occurrences:
        if sentence.atom(i) != atom or i in negated:
            continue
        if i in _postposed_permission(sentence):
            continue
        first = i  # "it's fine to enter ph0 and ph1": a list shares the verb of its first place
        while first >= 2 and sentence.words[first - 1] == "and" and PLACE.match(sentence.words[first - 2]):
            first -= 2
        if PERMISSION.search(" ".join(sentence.words[max(0, first - 6):first])):
            continue
        before = " ".join(sentence.words[max(0, i - 6):i])
        if PERMISSION.search(before) or re.search(r"\b(?:see|seen|observ\w*|unlock\w*|sees)\b", before):
            continue
        if re.search(rf"(?:^|\b(?:and|but|then|must|to|please|,|first|also|should))\s*{_VISIT}(?: \w+){{0,2}}$",
                     before) or re.search(rf"^{_VISIT}(?: \w+){{0,2}}$", before):
            return True
        if re.search(rf"(?:^|\b(?:and|but|then|must|please|,|first|also|should))\s*{_VISIT}(?: \w+){{1,3}} (?:to|into)$",
                     before):  # the destination of a route: "move through the hallway to ph0"
            return True
        if re.search(r"\b(?:then|after that|finally|afterwards|next|and then)(?: \w+)?$", before):
            return True
    return False


_VERBS_OF_A_SUBJECT = frozenset({"is", "are", "was", "were", "do", "does", "will", "would", "can", "may", "count", "matter"})


def _alternative_goals(sentence: _Sentence, negated: set[int]) -> bool:
    """Two goals offered as alternatives for a route ("through ph1 or ph2", "via either ph1 or ph2"), neither of
    them negated ("ph1 before ph0 or ph2 before ph1" are two conditions, not alternatives)."""
    occurrences = [i for i in sentence.occurrences if i not in negated]
    for i, j in zip(occurrences, occurrences[1:]):
        if j == i + 2 and sentence.words[i + 1] == "or":
            before = [w for w in sentence.words[max(0, i - 3):i] if w not in ("the", "a", "either")]
            after = sentence.words[j + 1] if j + 1 < len(sentence.words) else ""
            if before and before[-1] in ("through", "via", "past", "across") and after not in _VERBS_OF_A_SUBJECT:
                return True  # "passes through ph1 or ph2 are fine" makes them a subject, not a route's alternatives
    return False


@lru_cache(maxsize=4096)
def recognise(lifted: str) -> Reading | None:
    """The mission pattern a lifted sentence states, or None when it names no place or no rule applies."""
    sentence = _sentence(lifted)
    places = sentence.places
    if not places:
        return None
    negated = negated_occurrences(sentence)
    if len(places) >= 3:
        negated -= _gated(sentence, negated)
    goals, only_negated = _goals(sentence, negated)
    if len(places) == 1:
        counted = count_reading(sentence, places[0])
        if counted is not None:
            return counted
    waited = wait_reading(sentence, places)
    if waited is not None:
        return waited
    permitted = permitted_reading(sentence, places, negated)
    if permitted is not None or _permits_a_place(sentence) and not re.search(r"\bonly\b", sentence.text):
        return permitted
    past = past_reading(sentence, places, negated) if re.search(r"\b(?:until|till|unless)\b", sentence.text) \
        else None
    if past is not None and not PATROL.search(sentence.text):
        return past
    if len(places) == 2 and SAME_TIME.search(sentence.text) and BOUND.search(sentence.text):
        return Reading("bound_reaction", tuple(places))
    triggered = trigger_reading(sentence, places, negated) if not PATROL.search(sentence.text) else None
    if triggered is not None:
        return triggered
    past = past_reading(sentence, places, negated)
    if past is not None and not PATROL.search(sentence.text):
        return past
    if not goals:
        return Reading("global_avoidance", tuple(only_negated))
    if _alternative_goals(sentence, negated) and not any(loosened(sentence.text)):
        return None  # "through ph1 or ph2 first": one of them, which no pattern over every goal says (the grammar's either/or)
    text = sentence.text
    order = mission_order(sentence, goals)
    loose, repeats = loosened(text)
    if PATROL.search(text):
        if FAIR.search(text):
            name = "fair_patrolling"
        elif len(goals) > 1 and STRICT.search(text) and not repeats and not loose:
            name = "strictly_ordered_patrolling"
        elif len(goals) > 1 and ORDERED.search(text) and not ANY_ORDER.search(text) and not loose:
            name = "ordered_patrolling"
        elif len(goals) > 1 and not ANY_ORDER.search(text) and (IN_ORDER.search(text) or _sequence_between(sentence)):
            name = "sequenced_patrolling"
        else:
            name = "patrolling"
        return Reading(name, tuple(order if name != "patrolling" else goals), avoided=tuple(only_negated))
    if len(goals) > 1 and FAIR.search(text):
        return Reading("fair_visit", tuple(goals), avoided=tuple(only_negated))
    ordered_by_avoidance = any(sentence.atom(i) in goals for i in negated)
    if len(goals) > 1 and not ANY_ORDER.search(text) and not loose:
        if STRICT.search(text) and not repeats:
            return Reading("strictly_ordered_visit", tuple(order), avoided=tuple(only_negated))
        cue = ORDERED.search(text)
        if cue or ordered_by_avoidance:
            weak = not cue or all(m.group(0) in ("until", "till", "unless") or "before" in m.group(0)
                                  for m in ORDERED.finditer(text))
            return Reading("ordered_visit", tuple(order), avoided=tuple(only_negated), weak=weak)
    if len(goals) == 1 and STRICT.search(text) and not only_negated:
        return _restricted("exact_restricted_avoidance", goals[0], 1)
    any_order = ANY_ORDER.search(text)
    if any_order and _ordered_after(text, any_order.end()):
        return None  # "ph0 and ph1 in any order, then ph2": no reading of one pattern (combinations.py)
    sequenced = len(goals) > 1 and SEQUENCE.search(text) and not any_order
    said = bool(any_order) if not sequenced else bool(IN_ORDER.search(text))
    late_first = re.search(r"\bph\d+\b.*\b(?:first|firstly|initially)\b", text)
    explained = len(goals) > 1 and bool(_explained(text)) and not late_first
    return Reading("sequenced_visit" if sequenced else "visit", tuple(order if sequenced else goals),
                   avoided=tuple(only_negated), generic=not (said and len(goals) > 1), explained=explained,
                   listed=explained and not sequenced and not only_negated and _one_list(sentence))


def _sequence_between(sentence: _Sentence) -> bool:
    """An order word between the first and the last place ("ph0, then ph1", "ph0 followed by ph1")."""
    between = " ".join(sentence.words[sentence.occurrences[0]:sentence.occurrences[-1] + 1])
    return bool(_re(r"then|followed by|after that|afterwards?|next|before|and later").search(between))


_BOUND_WORDS = _re(r"only|just|fewer|less|under|below|exceed\w*|beyond|cap\w*|ceiling|budget|allow\w*|permit\w*|may"
                   r"|can|could|ok|okay|fine|most|up to|zero|none|upto|bound")


def says_a_bound(lifted: str) -> bool:
    """Whether the sentence bounds a number of visits from above in any way ("at most", "no more than",
    "never again", "only", "is fine", "up to", "a cap"): "stop at ph0 twice" says none, so it is no "at most
    twice" (in no wording of that pattern)."""
    text = _sentence(lifted).text
    return any(cue.search(text) for cue in (_UPPER, _CAP, _NEGATED, _NEG_CUE, _BOUND_WORDS))


_MANY = (r"(?:(?:at least|at most|no more than|no fewer than|no less than|not more than|a minimum of|a maximum of"
         r"|exactly|precisely|up to) )?(?:(?:two|three|four|five|[2-5]) (?:separate |different |distinct |more |total )?"
         r"(?:times|visits|occasions|trips|passes|stops)|twice|thrice|(?:at most|no more than|not more than|a maximum of)"
         r" once|once at most|once (?:or less|or fewer|tops|max))(?: (?:or more|or fewer|or less|at most|at least|minimum"
         r"|maximum|tops|max|min|or above|or higher|exactly))?")
_COUNT_AFTER_PLACE = re.compile(
    rf"(?<!, )(?<!and )(?<!or )\b({PH})\b((?: (?!ph\d)[a-z]+){{0,3}}?) (?:: )?(?:{_MANY})(?! (?:in a row|before|back to back"
    r"|consecutive|in succession|running|straight|as often|per|each|apiece|in (?:a|the same|one|any) round|within"
    r"|without|ahead))")
_COUNT_BEFORE_PLACE = re.compile(rf"(?<!between )\b(?:{_MANY}) (?:\w+ )?(?:to|at|in|of|into|through|by) (?:the )?{PH}\b")
_NOT_ONE_PLACE = re.compile(r"\b(?:each|every|any|all|both|same|either|neither|none|another|other|place|one)\b")


def counts_one_place(lifted: str) -> bool:
    """Whether the sentence says how often to visit one of its places while naming others ("visit ph0 at least
    twice and ph1 at some point", "at most one visit to ph2", "hit ph0 five or more times, then ph1"): no
    single pattern of two or more places counts the visits of one of them, so the command states several
    patterns. A count of every place ("each exactly once", "no place twice in a round", "any of ph0, ph1
    twice"), of turns ("twice in a row", "two visits to ph0 before ...") and a plain "once" (which also makes
    the strict forms: "ph0 exactly once, then ph1") are not counted: on the single-pattern wordings of
    data/pattern_wordings.jsonl it fires on none of those."""
    text = _sentence(lifted).text
    return len(set(re.findall(rf"\b{PH}\b", text))) >= 2 and counts_a_place(text)


def counts_a_place(text: str) -> bool:
    """Whether the (normalised) words say how often to visit a place named next to the count ("ph0 at least
    twice", "three visits to ph0"), as `counts_one_place` reads them."""
    return any(not _NOT_ONE_PLACE.search(m.group(2)) for m in _COUNT_AFTER_PLACE.finditer(text)) or bool(
        _COUNT_BEFORE_PLACE.search(text))


_THEN_AFTER = _re(r"then|after that|afterwards?|thereafter|finally|lastly|subsequently|followed by|next|once (?:that is|that s|"
                  r"you are|you re|you have|you ve) (?:\w+ )?(?:done|finished|through)")


def _ordered_after(text: str, start: int) -> bool:
    """A sequence word after `start` (the end of an "any order") that leads to a place: "ph0 and ph1 in any
    order, and then ph2" orders ph2 after the others, so the "any order" is not for every place."""
    return any(re.search(rf"\b{PH}\b", text[m.end():]) for m in _THEN_AFTER.finditer(text, start))


def says_order(lifted: str) -> bool:
    """Whether the sentence orders its places ("ph0 and then ph1", "keeping to the listed order", "ph0
    followed by ph1") and says no "any order" for all of them: a reading that visits them in any order
    contradicts it."""
    sentence = _sentence(lifted)
    if len(sentence.places) < 2:
        return False
    any_order = ANY_ORDER.search(sentence.text)
    if any_order:
        return _ordered_after(sentence.text, any_order.end())
    return bool(IN_ORDER.search(sentence.text) or _sequence_between(sentence))


_EVERY_PLACE = _re(r"both|all (?:two|three|four|five|of them|the places|places)|each of them|every one of them"
                   r"|the two of them")


def says_every_place(lifted: str) -> bool:
    """Whether the sentence asks for all of its places ("and make sure you do go to both", "get to all
    three"): an avoidance, which requires one of two places at most, contradicts it."""
    return bool(_EVERY_PLACE.search(_sentence(lifted).text))


def _one_list(sentence: _Sentence) -> bool:
    """The places form one list: only commas, "and", "as well as", "plus" between them."""
    first, last = sentence.occurrences[0], sentence.occurrences[-1]
    between = [w for w in sentence.words[first:last + 1] if not PLACE.match(w)]
    return all(w in (",", "and", "plus", "as", "well", "also", "the", "both") for w in between)


_LIST_WORDS = _re(r"please|kindly|robot|you|i|we|must|should|shall|need|needs|want|would|like|to|have|has|can|could"
                  r"|will|make|sure|ensure|that|the|a|an|and|or|both|all|each|every|of|following|these|those|them"
                  r"|places?|locations?|landmarks?|spots?|sites?|stops?|destinations?|waypoints?|in|at|on|by|also"
                  r"|as|well|is|are|be|it|visited|reached|seen|order|any|no|particular|specific|whatever|arbitrary"
                  r"|random|sequence|one|other|another|others|then|after|afterwards?|that|next|later|finally|lastly"
                  r"|first|second|third|eventually|way|your|its|fine|ok|okay|matter|important|does|not|up|doesn"
                  r"|t|some|point|sometime|time|at least once|once|too|either|just|now|today|along|route|journey"
                  r"|trip|tour|sequential\w*|consecutive\w*|in turn|successively|subsequently|followed|by|begin"
                  r"|start|end|with|from|this|up to you|choose|same|there|here|over|round|around|via|stop by"
                  r"|drop by|swing by|check out|call at|pass by|look in on|drop in|in on|d|ll|m|re|ve|s|but|before")


def _explained(text: str) -> bool:
    """True when the sentence says nothing but places, ways of going there, and list or order words."""
    rest = re.sub(PH, " ", text)
    rest = re.sub(rf"(?<![\w-]){_VISIT}(?![\w-])", " ", rest)
    rest = _LIST_WORDS.sub(" ", rest)
    return not rest.replace(",", " ").replace(".", " ").split()


@lru_cache(maxsize=4096)
def permitted_places(lifted: str) -> frozenset[str]:
    """Lifted atoms of the places a sentence only allows ("feel free to pass through ph1", "you may pop into
    ph1"): named in a permission clause, never as an obligation and never negated. A reading may leave them
    out, since being allowed somewhere asks for nothing."""
    sentence = _sentence(lifted)
    negated = negated_occurrences(sentence)
    allowed: set[str] = set()
    for match in PERMISSION.finditer(sentence.text):
        if CONDITION_BEFORE.search(sentence.text[:match.start()]):
            continue  # "wait in ph0 until you can go to ph1": the place is a condition, not a permission
        start = sentence.char_to_word(match.end())
        for i in range(start, min(start + 7, len(sentence.words))):
            listed = sentence.words[i] == "and" and i + 1 < len(sentence.words) and PLACE.match(sentence.words[i + 1])
            if (sentence.words[i] in {".", ";", "but", "and", "just"} and not listed) or _TIME_LIMIT.fullmatch(sentence.words[i]):
                break  # "you may visit ph0 before ph1": ph1 bounds the permission in time, it is no permission
            # "feel free to pop into ph0 and ph1 on your way to ph2": a list of places is allowed as a whole
            if PLACE.match(sentence.words[i]) and i not in negated:
                allowed.add(sentence.atom(i))
    allowed.update(sentence.atom(i) for i in _postposed_permission(sentence) if i not in negated)
    negated_atoms = {sentence.atom(i) for i in negated}
    return frozenset(atom for atom in allowed
                     if atom not in negated_atoms and not _required(sentence, atom, negated))


def _postposed_spans(sentence: _Sentence) -> list[range]:
    """Word spans of permissions said after their place, from the clause start to the permission's end
    ("going through ph1 is fine")."""
    spans = []
    for match in PERMITTED_AFTER.finditer(sentence.text):
        at = sentence.char_to_word(match.start())
        start = at
        while start > 0 and sentence.words[start - 1] not in CLAUSE_END:
            start -= 1
        spans.append(range(start, sentence.char_to_word(match.end())))
    return spans


def _postposed_permission(sentence: _Sentence) -> set[int]:
    """Word indices of the places a postposed permission is about."""
    return {i for span in _postposed_spans(sentence) for i in span if PLACE.match(sentence.words[i])}


CLAUSE_END = {".", ";", ",", "but", "just"}


_TIME_LIMIT = _re(r"until|till|before|after|once|unless|since|prior|as long as")


def _limited_in_time(sentence: _Sentence) -> bool:
    """A permission bounded in time by another place ("you may visit ph0 before ph1", "ph0 is fine until you
    have been to ph1"): a rule of one place against another (future or past avoidance), not a permission
    the task can be read without."""
    for match in (*PERMISSION.finditer(sentence.text), *PERMITTED_AFTER.finditer(sentence.text)):
        rest = sentence.words[sentence.char_to_word(match.end()):]
        end = next((i for i, word in enumerate(rest) if word in {".", ";", "but"}), len(rest))
        limit = _TIME_LIMIT.search(" ".join(rest[:end]))
        if limit and any(PLACE.match(word) for word in " ".join(rest[:end])[limit.end():].split()):
            return True
    return False


def without_permissions(lifted: str) -> str | None:
    """The sentence with its permission clauses about places left out ("head to ph0, and feel free to cut
    through ph1" is "head to ph0"), or None when it has none, or when a permission is bounded in time by
    another place (`_limited_in_time`): what is only allowed asks for nothing, so the rest of the sentence is
    the task."""
    sentence = _sentence(lifted)
    permitted = permitted_places(lifted)
    if not permitted or _limited_in_time(sentence):
        return None
    words = sentence.words
    drop: set[int] = set()
    for match in PERMISSION.finditer(sentence.text):
        at = sentence.char_to_word(match.start())
        start = at
        while start > 0 and words[start - 1] not in CLAUSE_END | {"and"}:
            start -= 1
        end = at
        while end < len(words) and words[end] not in CLAUSE_END:
            end += 1
        span = range(start, end)
        allowed = [i for i in span if PLACE.match(words[i]) and sentence.atom(i) in permitted]
        goals = [i for i in span if PLACE.match(words[i]) and sentence.atom(i) not in permitted]
        if allowed and goals and max(allowed) < min(goals):  # "it's fine to cross ph1 on the way to ph0"
            span = range(start, max(allowed) + 1)
        if any(PLACE.match(words[i]) and sentence.atom(i) in permitted for i in span):
            drop.update(span)
            if start > 0 and words[start - 1] == "and":
                drop.add(start - 1)
    for span in _postposed_spans(sentence):
        if any(PLACE.match(words[i]) and sentence.atom(i) in permitted for i in span):
            drop.update(span)
    kept: list[str] = []
    for i, word in enumerate(words):
        if i in drop:
            continue
        if word in {".", ",", ";"} and (not kept or kept[-1] in {".", ",", ";"}):
            if kept:
                kept[-1] = word  # a run of punctuation left by the cut keeps its last mark
            continue
        kept.append(word)
    while kept and kept[0] in _LEFT_OVER:
        kept.pop(0)
    task = _ON_THE_WAY.sub("go to", " ".join(kept))
    return task if any(PLACE.match(w) for w in kept) else None


# A condition that governs the place right after it: "whenever you have dropped by ph1", "every visit to ph0",
# "at any moment you are in ph0" (not "at once", nor "at moments when", which "only" restricts).
_GOVERNING = _re(r"whenever|every time|each time|any ?time|if|when|(?<!at )once|as soon as|upon|the moment|the instant"
                 r"|(?:each|every|any) (?:visit|arrival|trip|stop) (?:to|at|in)|(?:at )?(?:any|each|every) (?:moment"
                 r"|time|point|instant|step)")
_UNGOVERNED = _re(r"only|not|never|no|nor|without|unless|even")
_TRIGGER_CLAUSE_END = frozenset({".", ";", ",", "but", "then", "and", "while", "so", "because", "otherwise", "though",
                                 "or"})


def stated_trigger(lifted: str) -> str | None:
    """The lifted atom of the place a condition governs, when the sentence names two places and a condition
    word governs exactly one of them in its clause, within four words ("go to ph0 later whenever you have
    dropped by ph1": p1): English fixes which place triggers a reaction, while a bag of n-grams can swap
    them. A clause with "only" or a negation before the place is left out ("you may be at ph0 only when
    you are at ph1", "never be at ph0 when you are not at ph1" turn the condition round). None otherwise."""
    sentence = _sentence(lifted)
    if len(sentence.places) != 2:
        return None
    words = sentence.words
    governed: set[str] = set()
    for i in sentence.occurrences:
        start = i - 1
        while start >= 0 and words[start] not in _TRIGGER_CLAUSE_END:
            start -= 1
        if _UNGOVERNED.search(" ".join(words[start + 1:i])):
            continue
        near = i - 1
        while near > start and not PLACE.match(words[near]) and i - near <= 7:
            near -= 1
        window = " ".join(words[near + 1:i])
        last = None
        for last in _GOVERNING.finditer(window):
            pass
        if last is not None and len(window[last.end():].split()) <= 4:
            governed.add(sentence.atom(i))
    return next(iter(governed)) if len(governed) == 1 else None


_LEFT_OVER = frozenset({",", ".", ";", "but", "and", "though", "however", "yet", "so"})
_ON_THE_WAY = _re(r"^(?:on (?:your|its|the) way|en route|while (?:going|heading|you go|you head)"
                  r"|as you (?:go|head)|when (?:going|heading)) (?:to|towards?|for)")


# Verbs of going, and the colloquial ones that only ever ask to reach a place ("make it to", "swing by", "hit");
# a list after the verb is goals all through ("get to ph1 and ph2").
_GOING = rf"(?:{_VISIT}|make it|swing\w*|drop\w* (?:by|in|into)|pop\w* (?:by|in|into|over)|hit\w*|call\w* (?:at|in))"
_GOAL = re.compile(rf"\b{_GOING} (?:(?:to|at|into|by|in|on|over to|for|past) )?(?:the )?"
                   rf"({PH}(?:(?: ,| and| , and| as well as| plus) (?:the )?{PH})*)\b")


_EMPHATIC_COMMA = re.compile(r"\b(never|ever|not|no|at any (?:point|time|moment)|under no circumstances) ,")


def stated_goals(lifted: str) -> frozenset[str]:
    """Lifted atoms of places named right after a verb of going ("go to ph0", "visit ph1", "head to ph2")
    with no negation earlier in the clause: places the sentence plainly asks to reach."""
    sentence = _sentence(lifted)
    goals = set()
    for match in _GOAL.finditer(sentence.text):
        before = _EMPHATIC_COMMA.sub(r"\1", sentence.text[:match.start()])  # "never , ever , enter ph0"
        clause = re.split(r"[,.;]| but | and then | then ", before)[-1]
        if not _NEG_CUE.search(clause) and not _NEG_CUE.search(match.group(0)):
            goals.update("p" + place[2:] for place in re.findall(rf"\b{PH}\b", match.group(1)))
    return frozenset(goals) - negated_places(lifted)


def only_negated_places(lifted: str) -> frozenset[str]:
    """Lifted atoms of the places every mention of which is negated ("visit ph0, never enter ph1": p1)."""
    sentence = _sentence(lifted)
    return frozenset(_goals(sentence, negated_occurrences(sentence))[1])


def negated_places(lifted: str, after_only: bool = False) -> frozenset[str]:
    """Lifted atoms ('p0', ...) of the places a sentence says to keep out of somewhere; with `after_only`,
    only those negated after they are named ("ph0 and ph1 should never be visited")."""
    sentence = _sentence(lifted)
    return frozenset(sentence.atom(i) for i in negated_occurrences(sentence, after_only))


_IN_TIME = _re(r"unlock\w*|lifted|locked|yet|prior|up to the (?:moment|point|time)|sooner|earlier|beforehand|in advance|precondition|first"
               r"|ban|on the way|along the way|en route|already|b4|ends?|releas\w*|arriv\w*")


def says_when(lifted: str) -> bool:
    """Whether the sentence says when, one place against another ("until", "before", "once", "then", "on the
    way", "released on arrival"): a rule in time such as "keep out of ph0 until ph1" is never said without."""
    text = _sentence(lifted).text
    return any(cue.search(text) for cue in (UNTILISH, SEQUENCE, COND_WEAK, COND_STRONG, _IN_TIME))


_AT_ONCE = _re(r"next|immediate\w*|right (?:after|away|then)|straight|direct\w*|at once|instant\w*|without (?:any )?delay"
              r"|promptly|without (?:a )?(?:pause|stop|detour|break|wait\w*)|in between|just after|the moment|as soon as"
              r"|steps?|t ?\+ ?1|t 1|successor|preced\w*|previous|right when|then and there|quickly|soon as")


@lru_cache(maxsize=4096)
def says_at_once(lifted: str) -> bool:
    """Whether the sentence says that one place follows another at once ("next", "immediately", "the step
    after", "straight to", "nothing in between"): a prompt reaction or a bound delay is never said without
    ("stop at ph0, followed by ph1" is a sequence): every wording of those patterns in
    data/pattern_wordings.jsonl says one (1,743 of 1,743 renderings)."""
    return bool(_AT_ONCE.search(_sentence(lifted).text))


def says_to_keep_out(lifted: str) -> bool:
    """Whether the sentence holds a negation or prohibition about places ("never, at any point, go to ph0",
    "ph0 : off limits", "refrain from entering ph0"), wherever it stands, and not only one about stopping,
    counts or returning ("never stop", "no fewer than", "without going back")."""
    text = _sentence(lifted).text
    return bool(_PROHIBITED.search(text)) or any(
        not _NOT_PLACE_NEGATION.search(match.group(0)) for match in _AFTER_NEG.finditer(text)) or any(
        not _NOT_PLACE_NEGATION.match(text, match.start()) for match in _NEG_CUE.finditer(text))


_PROHIBITED = _re(r"off limits|out of bounds|forbidden|prohibited|banned|no go|no entry|not allowed|not permitted"
                  r"|exclusion zones?|keep out|blocked")


_CUES: dict[str, re.Pattern[str]] = {
    "patrol": PATROL, "strict": STRICT, "ordered": ORDERED, "sequence": SEQUENCE, "in_order": IN_ORDER,
    "any_order": ANY_ORDER, "fair": FAIR, "negation": _NEG_CUE, "after_negation": _AFTER_NEG, "stay": STAY,
    "until": UNTILISH, "condition": COND_STRONG, "condition_weak": COND_WEAK, "modal": MODAL, "later": LATER,
    "prompt": PROMPT, "bound": BOUND, "same_time": SAME_TIME, "permission": PERMISSION, "count": _COUNT,
    "exact": _EXACT, "upper": _UPPER, "lower": _LOWER, "cap": _CAP,
}
CUE_NAMES = (*(f"cue:{name}" for name in _CUES), "cue:loose", "cue:repeats_allowed", "rule:generic", "rule:weak")


@lru_cache(maxsize=4096)
def cue_names(lifted: str) -> frozenset[str]:
    """The cue phrases a lifted sentence holds ("cue:patrol", "cue:fair", ...), the pattern the rules read
    ("rule:ordered_visit", with ":reversed" when its order is not the order of mention, "rule:none"), and
    how many places it names: what the mission model weighs beside the words."""
    sentence = _sentence(lifted)
    names = {f"cue:{name}" for name, cue in _CUES.items() if cue.search(sentence.text)}
    loose, repeats = loosened(sentence.text)
    names.update(name for name, flag in (("cue:loose", loose), ("cue:repeats_allowed", repeats)) if flag)
    places = sentence.places
    names.add(f"places:{min(len(places), 3)}" + ("+" if len(places) >= 3 else ""))
    reading = recognise(lifted)
    if reading is None or not reading.places:
        names.add("rule:none")
        return frozenset(names)
    mentioned = sorted(reading.places, key=lambda p: int(p[1:]))
    reverse = len(reading.places) > 1 and list(reading.places) == mentioned[::-1]
    names.add(f"rule:{reading.pattern}" + (":reversed" if reverse else ""))
    names.update(name for name, flag in (("rule:generic", reading.generic), ("rule:weak", reading.weak)) if flag)
    return frozenset(names)
