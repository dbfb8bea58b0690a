"""Framing said around a task, rewritten into the plain wording every reader of a lifted sentence knows.

People wrap a task in words that are not the task: a polite request ("I'd be grateful if at some point you
could stop by ph0"), an order framed by its ends ("your final destination is ph0, but visit ph1 first",
"before anything else, go to ph0", "go to ph0, but first stop by ph1"), idioms with a negation word that
negate nothing ("last but not least ph2", "not only ph0 but also ph1") or that mean "avoid" ("don't bother
with ph0", "a detour to ph0 should be avoided"), a condition said before its rule ("if you haven't been to ph0, don't go into ph1", "unless
you've visited ph0, stay out of ph1"), a permission that takes back an earlier prohibition ("avoid ph0.
Actually, you may go through ph0": the prohibition is dropped), a count written as a multiplication ("ph0 x2" is
"ph0 twice"), a last sentence that only makes the task before it ongoing ("Keep it up.", "Keep doing that." are
"Repeat this forever."). The grammar, the cue rules and the learned mission model read the
plain forms ("first visit ph1, then go to ph0", "don't go into ph1 until you have been to ph0"), so the
translator reads `reframe(lifted)` instead of learning each wrapping; a rewrite never adds, drops or
reorders a place except as the framing says.

Rules, not a model: each frame is a closed class of phrasings, and a rewrite is checked by the same final
validation as any reading (every grounded place kept, every negated place kept out of).
"""

from __future__ import annotations

import re

_PH = r"ph\d+"
_SUBJECT = r"(?:you|we|it|the robot)"
# A polite request around the task: "I'd be grateful if ... you could", "it would be lovely if you would".
_REQUEST = re.compile(
    r"\b(?:i(?:'d| would| d)|we(?:'d| would| d)) (?:be |really |very |so |truly |most |much |greatly )*"
    r"(?:grateful|thankful|obliged|happy|glad|delighted|appreciate it|love it|like it)"
    r"|\bit would (?:be|mean) (?:\w+ ){0,3}?(?:great|nice|wonderful|lovely|helpful|good|fantastic|amazing|awesome"
    r"|perfect|brilliant|a lot|a great deal|the world)(?: to me| to us)?", re.IGNORECASE)
_REQUESTED = re.compile(r"\b(?:if|when)\b(?P<between>[^.;]*?)\b(?:you|the robot) (?:could|would|can|might)"
                        r"(?: (?:please|kindly|possibly|maybe|perhaps))?\b", re.IGNORECASE)
_REQUEST_END = re.compile(r",? (?:that|it) would be (?:\w+ ){0,2}?(?:great|nice|wonderful|lovely|helpful|good"
                          r"|fantastic|amazing|awesome|perfect|brilliant|appreciated)\b", re.IGNORECASE)
# "If you could find the time to make your way to ph0, that would be lovely."
_IF_COULD = re.compile(r"^\s*if (?:you|the robot) (?:could|would|can)(?: please| kindly)?"
                       r"(?: (?:find|take|spare) (?:the |a )?(?:time|moment|minute|second) to)?\b", re.IGNORECASE)

# Order framed by its first step.
_FIRST = re.compile(r"\b(?:before (?:anything|everything) else|first things first|first and foremost|first off"
                    r"|to begin with|for starters|first up|to kick things off|to kick off)\b", re.IGNORECASE)
# Formal order verbs said plainly: "initiate from ph0 and conclude at ph1" is "start from ph0 and end at ph1".
_FORMAL_ORDER = re.compile(r"\b(?:(initiat|commenc)e|(conclud)e)(s|d)?"
                           r"(?= (?:from|at|in|with|by|(?:the |your )?(?:route|trip|journey|tour) )|\s+ph\d)", re.IGNORECASE)
# Steps by number: "as a first step, visit ph0; as a second step, ph1".
_STEP_FIRST = re.compile(r"\b(?:as (?:a|the|your|my) )?(?:very )?(?:first|1st) (?:step|thing|task|order of business)"
                         r"(?: (?:is|will be|should be) to)?\b", re.IGNORECASE)
_STEP_NEXT = re.compile(r"\bas (?:a|the|your) (?:second|2nd|third|3rd|next|following|subsequent) (?:step|thing|task)\b",
                        re.IGNORECASE)
_STEP_LAST = re.compile(r"\bas (?:a|the|your) (?:final|last|closing) (?:step|thing|task)\b", re.IGNORECASE)
# A motion verb after "before" / "after" names the place it goes to: "before heading to ph1" is "before ph1".
_GERUND = re.compile(r"\b(before|after|prior to|ahead of) (?:you )?(?:go|head|get|going|heading|moving|proceeding"
                     r"|travell?ing|getting|walking|driving|visiting|reaching|entering|stopping|making your way|popping"
                     r"|swinging|dropping)(?: (?:on|over|back|off|down|up))?(?: (?:to|into|at|by|in|over to))? (?=ph\d)",
                     re.IGNORECASE)
# Permissions said with a negation word or as a welcome: "it's not a problem to cross ph0" is "you may cross ph0".
_NO_PROBLEM = re.compile(r"\b(?:(?:it|that)(?: is|'s| s| would be| will be) )?(?:no|not a|not any) (?:problem|issue|big deal)"
                         r"(?: at all)? (?:if you|to|for you to|when you)\b|\byou(?: are| re|'re) (?:more than |very )?"
                         r"welcome to\b", re.IGNORECASE)
# Idioms of skipping a place: "don't bother with ph0" is "avoid ph0".
_NO_BOTHER = re.compile(r"\b(?:don't|dont|don t|do not|no need to|needn't|needn t) (?:even )?bother(?: with| going to"
                        r"| visiting| checking(?: out)?| about| stopping (?:by|at))?\b", re.IGNORECASE)
# A prohibition said in the passive: "a detour to ph0 should be avoided while you go to ph1" is "avoid ph0 while ...".
_PASSIVE_AVOID = re.compile(rf"\b(?:(?:a|any) (?:detour|trip|visit|stop|excursion|side trip) (?:to|into|through) "
                            rf"|(?:going|entering|visiting) (?:in ?to )?)?({_PH}) (?:should|must|has to|needs to|ought to"
                            rf"|is to|are to|will have to) be (?:avoided|skipped|bypassed|excluded|left out|steered clear of"
                            rf"|stayed out of|kept out of)\b", re.IGNORECASE)
# Meeting the speaker somewhere is going there: "then come see me in ph1" is "then go to ph1".
_MEET_ME = re.compile(r"\b(?:come (?:and )?(?:see|find|meet|join) (?:me|us)|(?:meet|join|find) (?:up with )?(?:me|us))"
                      r" (?:in|at) (?=ph\d)", re.IGNORECASE)
# A wish that frames the order: "then i'd like you to go up to ph1" is "then go up to ph1".
_WISH = re.compile(r"\b(?:(?:i|we)(?:'d| d| would) (?:really |very much |just |also )?(?:like|love|want)|(?:i|we) "
                   r"(?:really |just |also )?(?:want|need)) (?:you|the robot|for you) to\b\s*", re.IGNORECASE)
# A task said as a duty: "your job today is to check ph0" is "check ph0".
_DUTY = re.compile(r"\b(?:your|the robot's|the robot s) (?:job|task|mission|assignment|goal|errand|duty)"
                   r"(?: (?:for )?(?:today|tonight|this (?:morning|afternoon|evening)|now|here))? (?:is|will be) to\b",
                   re.IGNORECASE)
# "when you have finished in ph0, go to ph1": ph0 first, then the rest.
_DONE_IN = re.compile(rf"^\s*(?:once|when|after) (?:you(?:'ve| have| are| re|'re)? )?(?:finished|done|through|been)"
                      rf" (?:in|at|with) (?:the )?({_PH})\s*,\s*", re.IGNORECASE)
# "round things out in ph1" ends the route as "finish in ph1" does.
_ROUND_OUT = re.compile(r"\bround(?:s|ed|ing)? (?:things|it|everything|the (?:day|trip|tour|route)) (?:out|off)\b",
                        re.IGNORECASE)
# Idioms with a negation word that negate nothing.
_LAST = re.compile(r"\b(?:and )?last but (?:not|by no means) least\b", re.IGNORECASE)
_NOT_ONLY = re.compile(rf"\bnot (?:only|just|merely|simply) ({_PH}(?: (?:and|or|,) {_PH})*)\s*,?\s*but (?:also )?",
                       re.IGNORECASE)
_NO_TROUBLE = re.compile(r"\bif (?:(?:it|that|this) (?:is|'s|s) (?:(?:not|n't) (?:too much |a )?|no )"
                         r"(?:trouble|bother|problem)|you (?:do not|don't|don t) mind)\s*,?\s*", re.IGNORECASE)
# "your final destination is ph0, but visit ph1 first": the end said first is moved to the end.
_FINAL_FIRST = re.compile(rf"^\s*(?:and )?(?:your|the) (?:final|last|ultimate) (?:stop|destination|port of call)"
                          rf" (?:is|should be|will be|must be|:) (?:the )?({_PH})\s*[,;.]?\s*"
                          rf"(?:but|and|though|however)?\s*(?P<rest>.*\b{_PH}\b.*?)\s*[.!]?\s*$", re.IGNORECASE)
# "go to ph0, but first stop by ph1", "go to ph0 but stop by ph1 first": the step marked first comes first.
_FIRST_SAID_LAST = re.compile(rf"^\s*(?P<a>[^,;.]*?\b{_PH}\b[^,;.]*?)\s*,?\s*(?:but|and|though)\s*,?\s+"
                              rf"(?:first\s*,?\s*(?P<b1>[^,;.]*?\b{_PH}\b[^,;.]*?)|(?P<b2>[^,;.]*?\b{_PH}\b[^,;.]*?)"
                              rf"\s+first)\s*(?P<end>[.!]?)\s*$", re.IGNORECASE)
_BEFORE_THAT = re.compile(r"\b(?:before (?:that|then|this)|first)\b\s*,?\s*", re.IGNORECASE)

# A condition on the past said before its rule: "if you haven't been to ph0, don't go into ph1".
_REACHED = (r"(?:been (?:to|in|at|into|inside)|visited|reached|seen|gone (?:to|into)|got (?:to|into)"
            r"|made it (?:to|into)|entered|checked|stopped (?:by|at)|passed through|hit)")
_NOT_YET = (rf"(?:if|as long as|so long as|while|whilst|when) {_SUBJECT}? ?(?:have |has |had |did |do |'ve )?"
            rf"(?:not|never|n't|n t|haven't|haven t|hasn't|hasn t|didn't|didn t) (?:yet |even |already )?{_REACHED}")
_UNLESS = (rf"(?:unless|until) {_SUBJECT}? ?(?:have |has |'ve |ve |already |first )*"
           rf"(?:{_REACHED}|visit|reach|see|go to|get to)")
# The same with the place as subject: "if ph0 hasn't been visited yet, stay away from ph1".
_NOT_YET_PASSIVE = re.compile(rf"^\s*(?:please |and |also |but )?(?:if|as long as|so long as|while|whilst|when|until"
                              rf"|unless) (?:the )?({_PH}) (?:has|have|is|was)(?: not|n't| n t|nt)?(?: yet| already)? "
                              rf"(?:been )?(?:visited|reached|seen|entered|checked)(?: yet| already| first)?\s*,?\s*"
                              rf"(?:then )?(?P<rule>[^.;]*?)\s*(?P<end>[.!]?)\s*$", re.IGNORECASE)
_CONDITION_FIRST = re.compile(rf"^\s*(?:please |and |also |but )?(?:{_NOT_YET}|{_UNLESS}) (?:the )?({_PH})"
                              rf"(?: yet| first| already)?\s*,?\s*(?:then )?(?P<rule>[^.;]*?)\s*(?P<end>[.!]?)\s*$",
                              re.IGNORECASE)
_PROHIBITION = re.compile(r"\b(?:don't|dont|don t|do not|never|not|avoid|stay (?:out of|away from|clear of)"
                          r"|off[ -]limits|out of bounds|forbidden|prohibited|banned|not allowed|no[ -]go"
                          r"|keep (?:out of|away from|clear of|off)|steer clear of|no|can't|cannot|can t|may not"
                          r"|must not|mustn't|shouldn't|should not)\b", re.IGNORECASE)


# A permission that lifts an earlier prohibition: "avoid ph0. actually, you may go through ph0 if you need to".
_SENTENCES = re.compile(r"(?<=[.;!?])\s+")
_ALLOWS = re.compile(r"\b(?:you (?:may|can|are allowed to|re allowed to|'re allowed to|are free to)|feel free to"
                     r"|it(?: is|'s| s) (?:ok|okay|fine|alright) to)\b(?! not| never)", re.IGNORECASE)


# When the errand fits in, said around it: "during your rounds", "at your earliest convenience". One visit at some
# point, not a patrol: the mission model would read "rounds" as one.
_WHENEVER = re.compile(r"\s*,?\s*\b(?:(?:sometime |at some point )?(?:during|on|in the course of) your (?:next |usual |daily )?"
                       r"rounds|while (?:you(?: are|'re| re) )?(?:out )?on your rounds|at your (?:earliest )?(?:convenience"
                       r"|leisure))\b\s*,?", re.IGNORECASE)


# A sentence that only says how a place is, then a task about "it" / "there": "ph0 is locked today. Avoid it." is
# "Avoid ph0." (one place before the pronoun, so it can mean nothing else).
_STATE = re.compile(rf"^\s*(?:the )?({_PH}) (?:is|are|was|were|has been|will be|s|'s|gets|got|needs|seems|looks)\b"
                    rf"(?P<state>[^.;!?]*)[.;!]\s+(?P<rest>.+)$", re.IGNORECASE)
# Counts written as multiplication: "ph0 x2", "ph0 (x2)", "ph0 ×2", "ph0 2x", "2x ph0" are "ph0 twice".
_TIMES_AFTER = re.compile(r"\b(ph\d+)\s*(?:\(\s*)?(?:[x×]\s*([1-9])|([1-9])\s*[x×])\b(?:\s*\))?", re.IGNORECASE)
_TIMES = {1: "once", 2: "twice", 3: "three times", 4: "four times", 5: "five times", 6: "six times", 7: "seven times",
          8: "eight times", 9: "nine times"}
_TIMES_BEFORE = re.compile(r"(?<![\w.])([1-9])\s*[x×]\s+(ph\d+)\b", re.IGNORECASE)
# A later sentence that only makes the task before it ongoing: "Keep it up.", "Keep doing that.", "On repeat."
_KEEP_IT_UP = re.compile(
    r"(?:(?<=[.;!?])|(?<=[.;!?] ))\s*(?:and |then |please |just )*(?:keep (?:it|that|this) (?:up|going)|keep (?:on )?doing (?:it|that|this|so)"
    r"(?: (?:again|over))?|keep at it|carry on (?:like that|doing (?:it|that|this|so))|(?:and )?so on|rinse and repeat|on repeat"
    r"|(?:do|repeat) (?:it|that|this|the (?:same|whole thing|lot))(?: (?:again|over))?(?: and again| and over)?)"
    r"(?: forever| indefinitely| endlessly| all day(?: long)?| from now on| for good| nonstop| non stop| without end"
    r"| without stopping| over and over| again and again| round the clock)?\s*(?:,?\s*please)?\s*[.!]*\s*$", re.IGNORECASE)
_IT = re.compile(r"\b(?:it|(?<=\bgo )there|(?<=\bhead )there|(?<=\bget )there)\b", re.IGNORECASE)


def _resolve_it(lifted: str) -> str:
    state = _STATE.match(lifted)
    if state is None or re.search(_PH, state.group("state")):
        return lifted
    rest = state.group("rest")
    first = re.split(r"(?<=[.;!?])\s+", rest, maxsplit=1)[0]
    pronoun = _IT.search(first)
    if pronoun is None or re.search(_PH, first[: pronoun.start()]):
        return lifted
    said = state.group(1) if pronoun.group(0).lower() == "it" else f"to {state.group(1)}"
    return rest[: pronoun.start()] + said + rest[pronoun.end():]


_SECOND_THOUGHT = re.compile(r"(?:^|(?<=[.;!?,]))\s*(?:actually|on second thoughts?|come to think of it|in fact)\s*,?\s*",
                             re.IGNORECASE)


def _lift_restriction(lifted: str) -> str:
    sentences = _SENTENCES.split(lifted)
    for n, sentence in enumerate(sentences):
        allowed = _ALLOWS.search(sentence)
        if allowed is None:
            continue
        for place in re.findall(rf"\b{_PH}\b", sentence[allowed.end():]):
            for k in range(n):
                if re.findall(rf"\b{_PH}\b", sentences[k]) == [place] and _PROHIBITION.search(sentences[k]):
                    sentences[k] = ""
    return " ".join(sentence for sentence in sentences if sentence)


def _reframe_request(lifted: str) -> str:
    frame = _REQUEST.search(lifted)
    if frame is not None:
        asked = _REQUESTED.search(lifted, frame.end())
        if asked is not None and not re.search(r"[.;!?]", lifted[frame.end():asked.start()]):
            between = asked.group("between").strip(" ,")
            lifted = f"{lifted[:frame.start()]}{between + ' ' if between else ''}{lifted[asked.end():]}"
    if _IF_COULD.search(lifted) and _REQUEST_END.search(lifted):
        lifted = _REQUEST_END.sub("", _IF_COULD.sub("", lifted, count=1), count=1)
    return lifted


def _reframe_first(lifted: str) -> str:
    said = _FIRST_SAID_LAST.match(lifted)
    if said is None or re.search(r"\b(?:first|then|after|before|not|never|avoid)\b", said.group("a"), re.IGNORECASE):
        return lifted
    return f"first {said.group('b1') or said.group('b2')} , then {said.group('a')}{said.group('end')}"


def _reframe_condition(lifted: str) -> str:
    condition = _CONDITION_FIRST.match(lifted) or _NOT_YET_PASSIVE.match(lifted)
    if condition is None or not _PROHIBITION.search(condition.group("rule")) or re.search(
            rf"\b{condition.group(1)}\b", condition.group("rule")):
        return lifted
    return f"{condition.group('rule')} until you have been to {condition.group(1)}{condition.group('end')}"


def _reframe_final(lifted: str) -> str:
    final = _FINAL_FIRST.match(lifted)
    if final is None:
        return lifted
    rest = _BEFORE_THAT.sub("", final.group("rest")).strip(" ,;")
    return f"{rest} , then finally go to {final.group(1)}"


def reframe(lifted: str) -> str:
    """The lifted sentence with its framing said plainly (module doc); unchanged when it has none."""
    reframed = _resolve_it(_WHENEVER.sub(" ", lifted))
    reframed = _lift_restriction(_reframe_request(_SECOND_THOUGHT.sub(" ", _NO_TROUBLE.sub("", reframed))))
    reframed = _STEP_LAST.sub("finally", _STEP_NEXT.sub("then", _STEP_FIRST.sub("first", reframed)))
    reframed = _FIRST.sub("first", reframed)
    reframed = _FORMAL_ORDER.sub(lambda m: ("start" if m.group(1) else "end") + {"s": "s", "d": "ed"}.get(m.group(3) or "", ""),
                                 reframed)
    reframed = _GERUND.sub(lambda m: f"{m.group(1)} ", reframed)
    if _DUTY.search(reframed):  # "... is to check ph0 , and to stay out of ph1": each duty said as an order
        reframed = re.sub(r"\b(and|then) to (?!ph\d)", r"\1 ", _DUTY.sub("", reframed))
    reframed = _NO_BOTHER.sub("avoid", _ROUND_OUT.sub("finish", reframed))
    reframed = _PASSIVE_AVOID.sub(lambda m: f"avoid {m.group(1)}", reframed)
    reframed = _MEET_ME.sub("go to ", reframed)
    reframed = _WISH.sub("", reframed)
    reframed = _DONE_IN.sub(lambda m: f"first go to {m.group(1)} , then ", reframed)
    reframed = _NO_PROBLEM.sub("you may", reframed)
    reframed = _LAST.sub("and finally", reframed)
    reframed = _NOT_ONLY.sub(lambda m: f"{m.group(1)} and ", reframed)
    reframed = _reframe_first(_reframe_final(reframed))
    reframed = _reframe_condition(reframed)
    reframed = _TIMES_AFTER.sub(lambda m: f"{m.group(1)} {_TIMES[int(m.group(2) or m.group(3))]}", reframed)
    reframed = _TIMES_BEFORE.sub(lambda m: f"{m.group(2)} {_TIMES[int(m.group(1))]}", reframed)
    reframed = _KEEP_IT_UP.sub(" Repeat this forever.", reframed)
    return " ".join(reframed.split())
