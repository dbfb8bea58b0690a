"""Combinations of mission patterns: a command split into its parts, each read as one pattern, then conjoined.

Real missions ask for several patterns at once: "patrol ph0 and ph1, and never enter ph2", "visit ph0 twice,
then ph1", "Never enter ph2. Keep visiting ph0; whenever you reach ph1, go to ph3 afterwards". The readers
of single patterns (the cue rules of recognise.py, the grammar, the mission model) each read one pattern per
sentence, and on such commands they either refuse or, worse, read one pattern over all the places. Here the
lifted sentence is split into clauses at the words that join constraints (";", sentence ends, list markers
"1) 2)", ", and" / "but" / "while" before a new clause, "also", "meanwhile", "at the same time",
"throughout", a constraint said inside another between commas), each clause is read by the single-pattern
readers over the same placeholders, and the readings are conjoined. A clause joined by "then" ("visit ph0
twice, then ph1", "first X, then Y") starts once the clause before it is done: the earlier task must be one
that ends (coverage or counting), and `then` nests the later part into its last visit.

Nothing is guessed: a combination is returned only when the sentence splits into two parts or more, every
part has a place and is read with confidence, and every place of a part is used as that part says (kept out
of where the part negates it, named by its reading, no place of another part). Otherwise there is no
combination and the translator goes on (and refuses when nothing else reads the sentence). A split never
cuts a single-pattern sentence that reads right today: a boundary needs a clause on both sides ("visit ph0,
ph1, and ph2" is one list), a fragment without a place ("..., in that order", "at the same time") stays with
its clause, a later part that refers back to earlier places ("each only once", "in that order", "both") undoes
its boundary, a "then" after a condition ("if ph0, then ph1", "whenever you reach ph0, then go to ph1") is no
sequence, and the whole sentence's confident single reading goes first (embedded.py).

Why hand-written: the joins are a small closed class of English words and punctuation, and every part is read
by the project's own readers; no parsing library knows which clauses are separate robot constraints.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from itertools import permutations
from typing import TYPE_CHECKING

from clarinav.ltl import patterns
from clarinav.ltl import (
    Always,
    And,
    Atom,
    Eventually,
    Formula,
    Not,
    Or,
    Until,
    conj,
    disj,
    nnf,
)

if TYPE_CHECKING:
    from clarinav.language.translate.mission_model import MissionModel

PLACE = re.compile(r"\bph(\d+)\b")
MAX_PARTS = 6
MAX_PERMUTED = 3  # "visit ph0 and ph1, then ph2": which of the first places is visited last, at most 3! ways

_NEGATION = (r"(?:never|not|no|don'?t|do not|does not|must not|should not|cannot|can ?n[o']?t|avoid\w*|without"
             r"|under no circumstances|at no (?:point|time)|stay\w* (?:away|out|clear)|keep\w* (?:away|out|clear|off)"
             r"|steer\w* clear|refrain\w*|forbidden|prohibited|nowhere near)")
_TRIGGER = (r"(?:whenever|every ?time|each time|any ?time|if|once|when|as soon as|after each|after every|upon"
            r"|the moment|in case|should you)")
_PATROL = r"(?:keep\w*|continu\w*|patrol\w*|never stop|repeatedly|always|go on|carry on|loop\w*|circl\w*|cycl\w*)"
_WAIT = r"(?:stay\w*|remain\w*|wait\w*|linger\w*|hold\w*|do not leave|don'?t leave|never leave)"
_MODAL = (r"(?:make sure|ensure|be sure|you (?:must|should|have to|need to|are to|may|can)|the robot|it must|please"
          r"|(?:can|could|would|will) you)")
_PLACES = r"(?:the )?ph\d+(?:(?:,| and| or|, and|, or) (?:the )?ph\d+)*"
_FINITE = (r"is|are|was|be|should|must|may|might|can|cannot|could|will|would|shall|needs?|has|have|had|stays?"
           r"|remains?|gets?|comes?|requires?|becomes?|counts?|unlocks?|releases?|triggers?|means|do|does|:")
# Words that open a new constraint after a weak join (", and", "but", "while"): the clause is a task of its own.
_CLAUSE_START = re.compile(rf"^(?:also |additionally |then )?(?:{_NEGATION}|{_TRIGGER}|{_PATROL}|{_WAIT}|{_MODAL}"
                           r"|visit\w*|go\w*|head\w*|reach\w*|get|stop\w*|swing\w*|pass\w*|drop\w*|check\w*"
                           r"|return\w*|come|move\w*|travel\w*|enter\w*|tour\w*|do|make|find|be|that"
                           rf"|{_PLACES} (?:{_FINITE}))\b", re.IGNORECASE)
# Joins that are a sequence: the clause after them starts when the one before is done.
_THEN_WORDS = (r"(?:and )?(?:(?:only )?then|after that|after this|afterwards?|thereafter|next|later|finally|lastly"
               r"|last of all|to (?:finish|end|close|conclude|wrap (?:up|things up))(?: (?:off|up|with))?"
               r"|(?:second|third|fourth|fifth|next|last|final)(?: \w+)?(?=:)"
               r"|(?:step|stage|phase|stop|leg|part|task) (?:[2-9]|two|three|four|five|six|ii|iii|iv|v)(?=:)"
               r"|(?:finish(?:es|ed|ing)?|end(?:s|ed|ing)?|wrap(?:s|ped|ping)?) (?:up |off |things up |the (?:trip|route"
               r"|run|tour|day|errands?) )?(?:at|in|by|with)"
               r"|subsequently|having (?:done|completed|finished|covered|visited) (?:that|this|so|both|all \w+|them|those|these)"
               r"(?: (?:sequence|route|part|task|round|list|visits?))?|(?:and )?(?:only )?(?:once|when|after) (?:[\w']+ ){0,4}?"
               r"(?:done|finished|complete|completed|over|through)(?: with (?:that|this|it|them|those|both|all \w+))?)")
_THEN_START = re.compile(rf"^{_THEN_WORDS}\b[,:]?\s*", re.IGNORECASE)
_SUBORDINATE_START = re.compile(rf"^(?:and )?(?:{_TRIGGER}|until|till|unless|before|after|while|as long as|prior to"
                                r"|having|following|provided|given|assuming|during|on (?:each|every|any)"
                                r"|should (?:the robot|you|it|we)|at (?:every|each|any) (?:step|time|moment|point|instant)"
                                r"|(?:if|when) ever|in case|whilst|from the (?:time|moment|point|instant))\b", re.IGNORECASE)
# Leading words that only join ("Also, never enter ph2", "Meanwhile ...", "At the same time, ...").
_LEADING_JOINERS = re.compile(r"^(?:(?:um+|uh+|er+|erm|okay|ok|so|well|like|oh|right|alright|just|and|but|also|plus|meanwhile|additionally|moreover|furthermore|besides"
                              r"|in addition|at the same time|simultaneously|all the while|throughout(?: (?:the|your) "
                              r"(?:whole |entire )?(?:mission|task|route|run|job|trip|time))?|the whole time"
                              r"|while|whilst|as well|on top of (?:that|this)|beyond that|what is more|and also"
                              r"|rule \d+|\d+[).:]|[a-e][).]|first|firstly|first of all|to (?:start|begin)(?: with)?|(?:step|stage|phase|stop|leg|part|task) (?:1|one|i)(?=:)|first \w+(?=:))\b[,:]?\s*|\(?(?:\d|[a-e])[).:]\s*|[-*\u2022,:;.]\s*)+", re.IGNORECASE)
# A later part that refers back to the places of an earlier one: its boundary is not a boundary.
_REFERS_BACK = re.compile(r"\b(?:them|these|those|they|both|all (?:of )?(?:them|these|those|three|four|five|places)"
                          r"|each (?:of them|one|place|location|only|once|exactly|just|visited)|every one"
                          r"|in (?:this|that|the same|the given|the listed|the stated|the above|exactly this|exactly that)"
                          r" (?:order|sequence)|in order|in sequence|one after (?:the other|another)|respectively"
                          r"|the (?:above|previous|first|second|last) (?:ones?|places?)|the same way|apiece|no repeat\w*|once each"
                          r"|(?:no|without|never) (?:\w+ )?(?:going|coming) back|without revisit\w*|per round|in that order)\b",
                          re.IGNORECASE)

_PRONOUN = re.compile(r"\b(?:them|these|those|they|both|each of them|all of them)\b", re.IGNORECASE)

# Boundaries, strongest first: list markers and sentence ends, then semicolons, then the joins inside a sentence.
_MARKER = re.compile(r"(?:^|\s)(?:\(?\d[).:]|\(?[a-e]\)|[-*\u2022])\s+")
_SENTENCE = re.compile(r"(?<=[.!?])\s+|\s*;\s*")
_COMMA_JOIN = re.compile(r"\s*,\s*(?=(?:and |but |also |yet |while |whilst |so )?(?:also )?\S)", re.IGNORECASE)
_WORD_JOIN = re.compile(r"\s+(?=(?:and|but|while|whilst|as long as|meanwhile|at the same time|throughout"
                        r"|the whole time|all the while|yet)\s)", re.IGNORECASE)
# A constraint said inside another, between commas or brackets: "patrol ph0 and, without ever entering ph2, ph1".
_INSIDE = re.compile(rf",\s*((?:but |and |while |whilst )?(?:{_NEGATION})\b[^,()\.;!?]*?\bph\d+\b[^,()\.;!?]*?)\s*,"
                     r"(?=\s*\S)|\(\s*([^()]*?\bph\d+\b[^()]*?)\s*\)", re.IGNORECASE)


@dataclass(frozen=True)
class Part:
    """One clause of a combination, lifted (placeholders as in the whole sentence); `then`: it starts once the
    part before it is done."""

    lifted: str
    then: bool = False

    @property
    def places(self) -> frozenset[str]:
        return frozenset(f"p{i}" for i in PLACE.findall(self.lifted))


@dataclass(frozen=True)
class PartReading:
    """A part's formula over lifted atoms and who read it ("mission:patrolling", "grammar", ...)."""

    part: Part
    formula: Formula
    source: str
    confidence: float = 1.0  # the mission model's probability of this reading; 1 for the grammar and lists


def split(lifted: str) -> list[Part]:
    """The clauses of a lifted sentence, in order; one part when it states one thing."""
    text = " ".join(lifted.split())
    inner: list[Part] = []

    def lift_out(match: re.Match[str]) -> str:
        clause = match.group(1) or match.group(2)
        rest = re.split(r"[.;!?]", match.string[match.end():], maxsplit=1)[0]
        if _opens_clause(clause) and (match.group(2) or PLACE.search(rest)):
            inner.append(Part(_clean(clause)))
            return " "
        return match.group(0)

    main = " ".join(_INSIDE.sub(lift_out, text).split())
    parts = [p for p in _parts(main) if p.lifted]
    if inner and parts:
        parts = parts + [p for p in inner if p.lifted]
    return parts if len(parts) <= MAX_PARTS else [Part(text)]


def _opens_clause(clause: str) -> bool:
    body = _LEADING_JOINERS.sub("", clause.strip())
    return bool(re.match(rf"^{_NEGATION}\b", body, re.IGNORECASE) or _CLAUSE_START.match(body)
                or _SUBORDINATE_START.match(body))


def _slices(pattern: re.Pattern[str], text: str, before: bool = False) -> list[str]:
    """`text` cut after each match of `pattern` (the separator stays with the piece before it), or, with
    `before`, at its start (a list marker opens the piece after it)."""
    cuts = sorted({0, *((m.start() if before else m.end()) for m in pattern.finditer(text)
                        if 0 < (m.start() if before else m.end()) < len(text))})
    return [text[a:b] for a, b in zip(cuts, cuts[1:] + [len(text)]) if text[a:b].strip()]


_PATROL_SAID = re.compile(r"\b(?:keep\w*|patrol\w*|forever|endless\w*|continu\w*|over and over|again and again"
                          r"|indefinitely|non.?stop|rounds?|loop\w*|cycl\w*|repeatedly|perpetual\w*|circulat\w*)\b",
                          re.IGNORECASE)


def _weak_cuts(sentence: str) -> list[int]:
    """Where a sentence is cut: before each comma or joining word that opens a new clause, and before "then"."""
    cuts = {0}
    for pattern in (_COMMA_JOIN, _WORD_JOIN):
        for match in pattern.finditer(sentence):
            rest = _LEADING_JOINERS.sub("", sentence[match.end():])
            in_list = PLACE.search(sentence[:match.start()].split()[-1] if sentence[:match.start()].split() else "")
            if rest[:2].lower() == "ph" and (in_list or pattern is _WORD_JOIN):
                continue  # "ph2 and ph3 are closed": the list goes on
            if _THEN_START.match(rest) or _opens_clause(rest):
                cuts.add(match.start())
    if _PATROL_SAID.search(sentence):  # "patrol ph0 endlessly without ever entering ph1"
        cuts.update(m.start() for m in re.finditer(r"\s+(?=without\s)", sentence, re.IGNORECASE)
                    if _PATROL_SAID.search(sentence[:m.start()]))
    for match in _ELLIPTIC_CUT.finditer(sentence):
        if _COUNT_SAID.search(sentence[:match.start()]):
            cuts.add(match.start())
    for pattern in (_COMMA_JOIN, _WORD_JOIN):
        for match in pattern.finditer(sentence):
            if _counted_apart(sentence[max(c for c in cuts if c <= match.start()):match.start()], sentence[match.end():]):
                cuts.add(match.start())
    for match in re.finditer(r"(?:,\s*|\s+)(?:and\s+)?(?=then\s)", sentence, re.IGNORECASE):
        if not any(match.start() <= c < match.end() for c in cuts):
            cuts.add(match.start())
    return sorted(c for c in cuts if c < len(sentence))


def _parts(text: str) -> list[Part]:
    """Sentences (cut at list markers, sentence ends and ";"), each cut into clauses. A sentence without a
    place, or one that refers back to the places before it ("Each of them once only."), goes with the
    sentence before it; a condition left without its main clause ("At ph0? Then ...") with the next."""
    sentences: list[str] = []
    for sentence in (s for chunk in _slices(_MARKER, text, before=True) for s in _slices(_SENTENCE, chunk)):
        body = _LEADING_JOINERS.sub("", sentence.strip())
        pronoun = _PRONOUN.search(body) and len(set(PLACE.findall(sentence))) < 2
        if sentences and (not PLACE.search(sentence) or pronoun) and _REFERS_BACK.search(body):
            # "Go to ph0. After that ph1. Only once each.": about every place of the sequence it ends
            start = max((n for n, said in enumerate(sentences)
                         if not _THEN_START.match(_LEADING_JOINERS.sub("", said.strip()))), default=0)
            sentences[start:] = [" ".join([*sentences[start:], sentence])]
        elif sentences and (not PLACE.search(sentence) or pronoun or _modified_list(body) or _dangling(sentences[-1])):
            sentences[-1] += " " + sentence
        else:
            sentences.append(sentence)
    if len(sentences) > 1 and not PLACE.search(sentences[0]):
        sentences[0:2] = [sentences[0] + " " + sentences[1]]
    groups: list[tuple[bool, str]] = []  # (joined by "then", raw text)
    for sentence in sentences:
        for is_then, clause in _sentence_parts(sentence):
            if groups and _dangling(groups[-1][1]):
                groups[-1] = (groups[-1][0], groups[-1][1] + " " + clause)
            else:
                groups.append((is_then if groups else False, clause))
    return [Part(_clean(clause), then=is_then) for is_then, clause in groups]


def _sentence_parts(sentence: str) -> list[tuple[bool, str]]:
    """One sentence's clauses as (joined by "then", raw text). A clause without a place goes with a
    neighbour (the next when it only joins or opens a condition or a sequence, "Also,", "and once that is done,";
    else the one before); a clause that refers back to earlier places ("..., then ph2, each only once") or only
    continues a list undoes the sequence it ends ("go to ph0, then ph1, then ph2" is one clause again)."""
    cuts = _weak_cuts(sentence)
    raw = [sentence[a:b] for a, b in zip(cuts, cuts[1:] + [len(sentence)])]
    body = [_LEADING_JOINERS.sub("", r.strip()) for r in raw]
    if len(raw) < 2:
        return [(bool(_THEN_START.match(body[0])), sentence)]
    out: list[list] = []  # [joined by "then", raw text]
    carry = ""
    for piece, rest in zip(raw, body):
        after_then = _THEN_START.sub("", rest)
        if not PLACE.search(piece):
            forward = not after_then.strip(" ,") or _dangling(rest) or after_then != rest
            if forward or not out:
                carry += piece
            elif _REFERS_BACK.search(rest):
                start = max((n for n, group in enumerate(out) if not group[0]), default=0)
                out[start:] = [[out[start][0], "".join(group[1] for group in out[start:]) + piece]]
            else:
                out[-1][1] += piece
            continue
        text = carry + piece
        carry = ""
        elliptic = bool(_ELLIPTIC.match(rest)) and after_then == rest or bool(out) and _counted_apart(out[-1][1], text)
        if out and _dangling(out[-1][1]):
            out[-1][1] += text
        elif out and not elliptic and (_REFERS_BACK.search(after_then) or _modified_list(after_then)
                                       or not (_opens_clause(rest) or _THEN_START.match(rest))):
            start = max((n for n, group in enumerate(out) if not group[0]), default=0)
            out[start:] = [[out[start][0], "".join(group[1] for group in out[start:]) + text]]
        else:
            out.append([bool(_THEN_START.match(_LEADING_JOINERS.sub("", text.strip()))), text])
    if carry and out:
        out[-1][1] += carry
    if len(out) > 1 and _dangling(out[-1][1]):  # "visit ph1, after ph0": a condition with no clause after it
        out[-2:] = [[out[-2][0], out[-2][1] + out[-1][1]]]
    return [(bool(is_then), text) for is_then, text in out]


# A place said with its own count after "and", the verb left out: "visit ph0 twice and ph1 at most once".
_COUNT_WORDS = r"(?:once|twice|thrice|never|at (?:most|least)|exactly|no more|not more|up to|(?:\w+ )?times?|visits?)"
_ELLIPTIC = re.compile(rf"^(?:to |also )?(?:the )?ph\d+ (?:[\w-]+ ){{0,2}}?{_COUNT_WORDS}\b", re.IGNORECASE)
_ELLIPTIC_CUT = re.compile(rf"\s+and\s+(?=(?:to |also )?(?:the )?ph\d+ (?:[\w-]+ ){{0,2}}?{_COUNT_WORDS}\b)",
                           re.IGNORECASE)
_COUNT_SAID = re.compile(rf"\b{_COUNT_WORDS}\b", re.IGNORECASE)


def _counted_apart(before: str, rest: str) -> bool:
    """A clause that counts the visits of its one place next to a clause about other places ("go to ph0, next
    ph1, and somewhere along the way hit ph2 at least two times"; "ph0 at least twice, and ph1 at some point"):
    the count is a pattern of its own, so the two are parts even when the second opens with no verb."""
    from clarinav.language.translate.recognise import counts_a_place, sentence_words

    after = re.split(r"\s*,\s*|\s+(?:and|but|while|whilst)\s+", _LEADING_JOINERS.sub("", rest.strip()), maxsplit=1)[0]
    mine, theirs = set(PLACE.findall(before)), set(PLACE.findall(after))
    if not mine or not theirs or mine & theirs or PLACE.match(after) and PLACE.search(before.split()[-1]):
        return False  # "any of ph0, ph1, ph2 twice": one list, counted as a whole
    normalised = [sentence_words(clause).text for clause in (before, after)]
    return any(len(places) == 1 and counts_a_place(text)
               for places, text in zip((mine, theirs), normalised))


def _modified_list(clause: str) -> bool:
    """A clause that names places without a verb of its own and says more than the places ("ph2, visiting each
    exactly once", "ph1 once", "ph2, repeating forever"): what it adds is about the whole list before it."""
    stripped = _LEADING_JOINERS.sub("", clause.strip()).rstrip(" .,;:!?")
    return (bool(re.match(r"^(?:the |to |on to |over to )?ph\d+\b", stripped, re.IGNORECASE))
            and not _BARE.match(stripped) and not re.match(rf"^{_PLACES} (?:{_FINITE})\b", stripped, re.IGNORECASE))


def _dangling(clause: str) -> bool:
    """A condition with no main clause yet ("whenever you reach ph0", "if ph0 is visited", "At ph0?")."""
    body = _THEN_START.sub("", _LEADING_JOINERS.sub("", clause.strip()))
    if body.rstrip().endswith("?") and not _opens_clause(body):
        return True
    return bool(_SUBORDINATE_START.match(body)) and not re.search(r",|\bthen\b", body.rstrip(" ,"))


_TRAILING_JOINERS = re.compile(r"(?:\s*[,;:]|\s+(?:and|but|also|while|whilst|yet|so))+\s*$", re.IGNORECASE)


_LABEL = re.compile(r"^(?:[^:\s]+\s+){0,3}?[^:\s]+:\s*(?=\S)")  # "Rule:", "Standing order:", "Rules for today:"


def _clean(clause: str) -> str:
    label = _LABEL.match(clause.strip())
    if label and not PLACE.search(label.group(0)):
        clause = clause.strip()[label.end():]
    text = _LEADING_JOINERS.sub("", clause.strip())
    text = _THEN_START.sub("", text)
    text = _TRAILING_JOINERS.sub("", text.strip().rstrip(".!?"))
    text = " ".join(text.strip(" ,;:.").split())
    if _ELLIPTIC.match(text):  # "ph1 at most once": the verb of the clause before it
        text = re.sub(r"^(?:to |also )?(?:the )?(ph\d+) never\b", r"never enter \1", text, flags=re.IGNORECASE)
        text = text if text.startswith("never") else "visit " + re.sub(r"^(?:to |also )", "", text)
    return text


# --- composition ------------------------------------------------------------------------------------------
def then(first: Formula, following: Formula) -> Formula | None:
    """`following` from the moment the task `first` is done: nested into the last visit of `first` ("visit
    ph0 twice, then ph1" = F(p0 & (p0 U (!p0 & (!p0 U F(p0 & F p1)))))). The task is the one conjunct that
    ends with a visit (a guard such as "!p1 U p0" or "never again" stays as it is); visits in any order end
    with whichever comes last (at most `MAX_PERMUTED` places). None when `first` does not end with a visit:
    a patrol, a rule, an avoidance."""
    if isinstance(first, Eventually):
        if _is_place(first.arg):
            return Eventually(conj(first.arg, following))
        if isinstance(first.arg, And):
            done = _then_one(first.arg.args, following)
            return None if done is None else Eventually(done)
        return None
    if isinstance(first, Until) and not _is_place(first.right):
        done = then(first.right, following)
        return None if done is None else Until(first.left, done)
    if isinstance(first, And):
        done = _then_one(first.args, following)
        if done is not None:
            return done
        tasks = [a for a in first.args if then(a, following) is not None]
        places = [a.arg for a in tasks if isinstance(a, Eventually) and _is_place(a.arg)]
        if len(places) != len(tasks) or not 1 < len(places) <= MAX_PERMUTED:
            return None
        rest = [a for a in first.args if a not in tasks]
        return conj(disj(*(_sequence(list(order), following) for order in permutations(places))), *rest)
    return None


def _then_one(args: Sequence[Formula], following: Formula) -> Formula | None:
    """The conjunction with its one task done before `following`; None unless exactly one conjunct is a task."""
    done = [(n, then(a, following)) for n, a in enumerate(args)]
    tasks = [(n, f) for n, f in done if f is not None]
    if len(tasks) != 1:
        return None
    index, formula = tasks[0]
    return conj(*(formula if n == index else a for n, a in enumerate(args)))


def _sequence(places: list[Formula], following: Formula) -> Formula:
    formula = Eventually(conj(places[-1], following))
    for place in reversed(places[:-1]):
        formula = Eventually(conj(place, formula))
    return formula


def _is_place(f: Formula) -> bool:
    return isinstance(f, Atom) or isinstance(f, Or) and all(isinstance(a, Atom) for a in f.args)


def compose(readings: Sequence[PartReading]) -> Formula | int:
    """The conjunction of the parts, each "then" part nested into the task before it; when a "then" follows a
    task that does not end, the index of that part instead."""
    formulas: list[Formula] = []
    for index, reading in enumerate(readings):
        if reading.part.then and formulas:
            done = then(formulas[-1], reading.formula)
            if done is None:
                return index
            formulas[-1] = done
        else:
            formulas.append(reading.formula)
    return conj(*formulas)


# --- checking a part --------------------------------------------------------------------------------------
def kept_out(formula: Formula) -> frozenset[str]:
    """Atoms that occur negated in the negation normal form: the places a reading keeps out of somewhere."""
    return frozenset(node.arg.name for node in nnf(formula).subformulas()
                     if isinstance(node, Not) and isinstance(node.arg, Atom))


def part_problem(reading: PartReading, negated: frozenset[str]) -> str | None:
    """Why a part's reading does not use its places as the part says: it must name every place of the part and
    no other, and keep out of the places the part negates."""
    atoms = frozenset(a for a in reading.formula.atoms() if PLACE.fullmatch("ph" + a[1:]) and a.startswith("p"))
    if atoms != reading.part.places:
        return f"the reading of '{reading.part.lifted}' names other places than the part"
    if not negated <= kept_out(reading.formula):
        return f"the reading of '{reading.part.lifted}' does not keep out of the places it negates"
    return None


ReadPart = Callable[[Part], list[PartReading]]


def combination(lifted: str, read_part: ReadPart, negated: Callable[[str], frozenset[str]],
                permitted: frozenset[str] = frozenset()) -> tuple[Formula, tuple[PartReading, ...]] | None:
    """The combined formula of a lifted sentence and its parts' readings, or None when the sentence is one
    part, a part is not read with confidence, or a place is not used as its part says. `read_part` gives a
    part's confident readings, best first; `negated` the places (lifted atoms) a part's text negates;
    `permitted`: places the sentence only allows, whose parts ask for nothing and are left out (unless they
    limit the visits: "you may enter ph2 at most once"). A "then" after a task that does not end ("cycle ph0,
    then ph1 forever") is no sequence of parts: the two are read again as one."""
    parts = [p for p in split(lifted) if not (p.places <= permitted and not _COUNTED.search(p.lifted))]
    while len(parts) >= 2:
        chosen: list[PartReading] = []
        for part in parts:
            kept = negated(part.lifted)
            reading = next((r for r in read_part(part) if part_problem(r, kept) is None), None)
            if reading is None:
                return None
            chosen.append(reading)
        chosen = [before_then(r) if n + 1 < len(chosen) and chosen[n + 1].part.then else r
                  for n, r in enumerate(chosen)]
        formula = compose(chosen)
        if not isinstance(formula, int):
            return (formula, tuple(chosen)) if len(chosen) > 1 else None
        joined = Part(f"{parts[formula - 1].lifted}, then {parts[formula].lifted}", parts[formula - 1].then)
        parts = [*parts[:formula - 1], joined, *parts[formula + 1:]]
    return None


_COUNTED = re.compile(r"\b(?:once|twice|thrice|times?|visits?|at most|no more than|not more than|up to|maximum)\b",
                      re.IGNORECASE)


# --- reading a part ---------------------------------------------------------------------------------------
PART_MIN_PROBABILITY = 0.4  # as MISSION_MIN_PROBABILITY: the mission model reads a part alone from this probability
PART_RULE_AGREEMENT = 0.3  # a cue rule's reading of a part is taken when the mission model gives it this much
_BARE = re.compile(r"^(?:(?:the|and|or|,|go to|visit|head to|get to|reach|stop by|over to|on to|to)\s*)*"
                   r"ph\d+(?:\s*(?:,|and|as well as|plus|the)\s*(?:the\s+)?ph\d+)*$", re.IGNORECASE)
_EXACT = re.compile(r"\b(?:exactly|precisely|only|just|no more|not more|never again|and no more|not again"
                    r"|and then (?:never|stop|leave)|no less)\b", re.IGNORECASE)


def part_readings(part: Part, mission: MissionModel | None, min_probability: float = PART_MIN_PROBABILITY,
                  agreement: float = PART_RULE_AGREEMENT) -> list[PartReading]:
    """A part's confident readings, best first: the mission model when it reads one pattern with at least
    `min_probability` (a plain visit only of places the part names right after a verb of going: "do a little
    dance beside ph1" is no visit); the cue rules' reading when it rests on a cue and the model gives it at least
    `agreement`; the grammar when it parses the part with one meaning; a bare list of places ("then ph1 and
    ph2") is a visit."""
    from clarinav.language.translate.mission_model import reading_label
    from clarinav.language.translate.parser import parse_lifted
    from clarinav.language.translate.recognise import recognise, stated_goals

    text = part.lifted
    readings: list[PartReading] = []
    if _BARE.match(text):
        places = [Atom(f"p{i}") for i in dict.fromkeys(PLACE.findall(text))]
        return [PartReading(part, patterns.visit(places), "list")]
    probabilities = mission.probabilities(text) if mission is not None else {}
    learned = mission.read(text, probabilities) if probabilities else None
    if learned is not None and learned.probability >= min_probability and (
            learned.pattern != "visit" or {f"p{i}" for i in PLACE.findall(text)} <= stated_goals(text)):
        readings.append(PartReading(part, learned.formula, f"mission:{learned.pattern}", learned.probability))
    rule = recognise(text)
    agreed = probabilities.get(reading_label(rule.pattern, rule.places) or "", 0.0) if rule is not None else 0.0
    if rule is not None and not rule.generic and agreed >= agreement:
        readings.append(PartReading(part, rule.formula, f"pattern:{rule.pattern}", agreed))
    parsed = parse_lifted(text)
    if parsed.confident and parsed.formula is not None:
        readings.append(PartReading(part, parsed.formula, "grammar"))
    return readings


def before_then(reading: PartReading) -> PartReading:
    """A count said plainly before "then" ("visit ph0 twice, then ph1") is that many visits before the next
    part: at least that many, as "exactly" would forbid visits the sentence does not speak of."""
    name = reading.source.split(":")[-1]
    if name != "exact_restricted_avoidance" or _EXACT.search(reading.part.lifted):
        return reading
    from clarinav.language.translate.mission_model import read_count

    count = read_count(reading.part.lifted, "lower_restricted_avoidance")
    places = sorted(reading.part.places)
    if count is None or len(places) != 1:
        return reading
    formula = patterns.build("lower_restricted_avoidance", [Atom(places[0])], count) if count > 1 else \
        patterns.visit([Atom(places[0])])
    return PartReading(reading.part, formula, reading.source.replace("exact", "lower"), reading.confidence)


_NEGATION_CUE = re.compile(rf"\b{_NEGATION}\b|\bno\b|\bnor\b|\bnone\b|\bneither\b|\boff.limits\b|\bout of bounds\b"
                           r"|\bno.go\b|\bbanned\b|\bclosed\b|\bexclud\w*|\bskip\w*|\bbypass\w*", re.IGNORECASE)


def unnegated(readings: Sequence[PartReading]) -> frozenset[str]:
    """Places named only in parts with no negation word at all: whatever a cue in another clause seemed to
    scope over ("patrol ph0 and, without ever entering ph2, ph1": not ph1), these are not kept out of."""
    negating = {place for r in readings if _NEGATION_CUE.search(r.part.lifted) for place in r.part.places}
    return frozenset(place for r in readings for place in r.part.places) - negating


def read_combination(lifted: str, mission: MissionModel | None,
                     min_probability: float = PART_MIN_PROBABILITY) -> tuple[Formula, tuple[PartReading, ...]] | None:
    """`combination` with the project's readers: each part read by `part_readings`, its negated places those
    the cue rules and the grammar's avoid words find in the part's own words."""
    from clarinav.language.translate.parser import avoided_places
    from clarinav.language.translate.recognise import negated_places, permitted_places

    return combination(lifted, lambda part: part_readings(part, mission, min_probability),
                       lambda text: negated_places(text) | avoided_places(text), permitted_places(lifted))


__all__ = ["Part", "PartReading", "combination", "compose", "part_problem", "part_readings", "read_combination", "unnegated", "split", "then"]
