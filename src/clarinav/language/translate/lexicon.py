"""Wording -> grammar tokens: the many ways people say "go to", "avoid", "then" become one token each.

Normalising phrases first keeps the grammar (lifted.lark) small and lets it fail on any word it does not
know, which is how the parser signals that it is not confident and the learned model should answer.
"""

from __future__ import annotations

import re

from clarinav.language.text import NEGATED_AUXILIARIES, NEGATING_DETERMINER, VERB_NEGATORS, alternation, normalise_text

_GO = r"(?:go(?:es|ing)?|got|went|gone|move(?:s|d)?|moving|head(?:s|ed|ing)?|navigate(?:s|d)?|navigating|travel(?:s|led|ling|ing)?" \
      r"|proceed(?:s|ed|ing)?|walk(?:s|ed|ing)?|drive(?:s|ing)?|fly(?:ing)?|run(?:ning)?|get(?:ting)?|(?:make|find) (?:your|its|the|a) way|continue" \
      r"|(?:bounce|scoot|zip|nip|dash|mosey|wander|cruise|scurry|zoom)(?:s|ed|ing)?(?: on)?(?: over)?" \
      r"|(?:hop|pop|swing|roll|head on)(?:s|ped|ping|ed|ing)? over)" \
      r"(?: up| down)?"
_ENTER = r"(?:enter(?:s|ed|ing)?|visit(?:s|ed|ing)?|check(?:s|ed|ing)?(?: on| in on)?|reach(?:es|ed|ing)?|arrive(?:s|d)? (?:at|in)|arriving (?:at|in)" \
         r"|stop(?:ping)? (?:by|at)|check(?:ing)? out|pass(?:ing)? by|touch(?:ing)?|step(?:ping)? (?:in|into|on)" \
         r"|(?:pop|drop|swing|stop|call)(?:s|ping|ed|ing)? (?:by|in at|into|in on|over to|over by|round to)|make a beeline for" \
         r"|(?:make|making|do|doing) a (?:quick )?(?:pit )?stop (?:at|in)|hit(?:s|ting)?(?: up)?|see)"
_INTO = r"(?:to|into|in|inside|towards?|over to|on to|onto|up to|down to|at)"
_THROUGH = r"(?:through|thru|via|across|by way of)"
_TRAVERSE = rf"(?:(?:{_GO}|pass(?:es|ed|ing)?|cross(?:es|ed|ing)?|cut(?:ting)?) {_THROUGH}|cross(?:es|ed|ing)?|pass(?:es|ed|ing)?)"
_NEG = rf"{alternation(NEGATED_AUXILIARIES, VERB_NEGATORS, NEGATING_DETERMINER)}(?: to)?"

# (pattern, token); earlier patterns win, so longer phrases come first.
LEXICON: tuple[tuple[str, str], ...] = (
    ((rf"(?:(?:(?:{_GO}|pass(?:ing)?|cross(?:ing)?) )?(?:only )?(?:{_THROUGH}|using|use)|{_GO} {_INTO}|{_ENTER}) "
      r"(?:the |a |any |only )?(?:rooms? )?(?:that|which) (?:is|are) not"), "AVOID"),
    ((r"(?:then )?you (?:can|may|are (?:free|allowed|permitted|welcome) to)(?: then| now| also)?|feel free to"
      r"|it is (?:ok|okay|fine|alright) to|(?:it is )?(?:no|not a) problem (?:if|when) you"
      r"|it is (?:no|not a) problem to"), "PERMIT"),
    (r"(?:only )?if|as soon as|provided(?: that)?", "IF"),
    (r"or (?:just |simply )?(?:stay(?: put| there| here)?|remain(?: there)?|be done|stop(?: there)?|wait(?: there)?)",
     "ORSTAY"),
    (r"and (?:then )?stop(?: there)?", "FILLER"),
    (r"(?:just )?(?:stay|remain|wait)(?: put| there| here)", "STAYPUT"),
    (r"on (?:your|its|the) way (?:to|towards?)|en route to", "ONWAY"),
    ((r"(?:and )?(?:on|along) (?:the|your|its) way(?: there)?(?: ,)? (?:please )?(?:stop|pass|drop|swing|call|look)"
      r"(?:ping|ing)?(?: by| at| in| through| into| past)?"), "PTHROUGH"),
    (r"on (?:your|its|the) way|along the way|en route", "FILLER"),
    (r"(?:leave|leaving|exit|exiting|get out of|getting out of) (?:from )?", "LEAVE"),
    (r"(?:which|that) (?:will )?leads? (?:you )?(?:in)?to|leading (?:you )?(?:in)?to", "TO"),
    (r"(?:follow|take|find|use) (?:the |a )?(?:shortest |quickest |fastest )?(?:path|route|way) (?:to|into|towards?)", "VISIT"),
    (rf"{_NEG} first (?:{_TRAVERSE}|{_ENTER}|{_GO} {_INTO}|{_GO})|without first (?:{_TRAVERSE}|{_ENTER}|{_GO})", "NOTFIRST"),
    ((r"(?:travell?ing|going|passing|moving|heading|cutting|walking|driving|flying|navigating) (?:through|thru|via|across|by way of)"
      r"|by (?:way of|(?:going|passing|travell?ing|moving|cutting) (?:through|thru|via|across))"), "PTHROUGH"),
    (rf"(?:{_GO}) (?:to|into) or (?:through|via)|(?:{_GO}) (?:through|via) or (?:to|into)", "VISIT"),
    ((r"(?:push|move|bring|take|carry|drag|get|put|shove)(?:s|ed|ing)? (?:the |a |an |that |this )?(?:[a-z]+ ){0,2}?"
      r"(?:chair|object|item|thing|box|block|it)(?: (?:back|over|up|out))*(?: (?:in)?to| towards?| in)"), "DELIVER"),
    (r"in (?:any|whatever|no particular|an arbitrary|either) order|(?:the )?order (?:does not|doesn t) matter", "ANYORDER"),
    (r"(?:come|coming|go|going|get|head|move|fly|drive) back(?: (?:to|into|in))?|return(?:s|ing)?(?: (?:to|into))?", "RETURN"),
    ((rf"(?:stay(?:s|ing)?|remain(?:s|ing)?|keep(?:ing)?|be|stick(?:ing)?) (?:away from|out of|clear of|outside(?: of)?)"
      rf"|steer(?:ing)? clear of|(?:by )?avoid(?:s|ed|ing)?(?: (?:{_ENTER}|{_GO} {_INTO}|{_TRAVERSE}))?|keep(?:ing)? off"), "AVOID"),
    ((rf"(?:{_NEG}|without) (?:ever )?(?:leave|leaving|exit|exiting|(?:go(?:ing)?|mov(?:e|ing)|step(?:ping)?|get(?:ting)?"
      r"|travel(?:l?ing)?|wander(?:ing)?|fly(?:ing)?|driv(?:e|ing)|navigat(?:e|ing))"
      r" (?:out|outside|away)(?: of| from)?)"), "STAY"),
    ((r"(?:by )?only (?:navigat|mov|stepp|travell?|stay|go|driv|fly|walk)(?:e|ing)(?: around)? (?:with)?in(?:side)?(?: of)?"
      r"|only (?:move|travel|stay|go|navigate) (?:with)?in(?:side)?(?: of)?"), "STAY"),
    # A condition on the past is "until": "keep out of ph0 as long as you have not visited ph1", "while you
    # haven't yet been to ph1" (the "not" is about ph1 not having been reached, not a ban on it).
    ((r"(?:(?:as|so) long as|while|whilst) (?:you |we |it |the robot )?(?:have |has |had |did |do )?(?:not|never) (?:yet )?"
      rf"(?:been (?:to|in|at|into|inside)|{_ENTER}|gone {_INTO}|got {_INTO}|made it {_INTO})"), "UNTIL"),
    (rf"{_NEG} (?:{_GO} {_INTO}|{_TRAVERSE}|{_ENTER}|{_GO}|take|use|using|taking|{_THROUGH})", "NOTGO"),
    # Colloquial "not yet" ("hold your horses on ph0 until ...", "hold off on ph0") and "visit each of"
    # ("gimme a lap of the upstairs rooms", "give me a quick tour of ph0").
    (r"hold(?:s|ing)? (?:your horses|off|back|fire) (?:on|with)(?: (?:going to|visiting|entering))?", "NOTGO"),
    (r"(?:give me|gimme|do|take|make|run)(?: us)? (?:a|one) (?:quick |little |full )?(?:lap|round|tour)"
     r" (?:of|around|round|through)", "VISIT"),
    (rf"without (?:ever )?(?:{_TRAVERSE}|{_ENTER}|{_GO} {_INTO}|{_GO}|being (?:at|in|inside)|setting foot (?:in|into|on))",
     "WITHOUT"),
    (r"(?:stay(?:s|ing)?|remain(?:s|ing)?|keep(?:ing)?|be) (?:with)?in(?:side)?(?: of)?|(?:stay(?:s|ing)?|remain(?:s|ing)?) on", "STAY"),
    (rf"(?:{_GO}) {_THROUGH}|{_TRAVERSE}|{_THROUGH}", "THROUGH"),
    (r"until|till|unless", "UNTIL"),
    # Framing a route by its ends ("start off in ph0 and finish up in ph1", "your final destination is ph1"):
    # each end is a step, in the order said; "first" / "then" / "after" words order them as usual.
    ((r"(?:(?:your |the )?(?:trip|journey|route|tour|day|mission|run) )?(?:start|begin|initiate|commence|kick)"
      r"(?:s|ed|ning|ing)?(?: off| out| things off| it off| your (?:trip|journey|route|tour|day|mission))?"
      r" (?:in|at|with|from|by (?:visiting|going to|heading to))"
      r"|(?:your |the )?(?:very )?first (?:stop|destination|port of call) (?:is|should be|will be|being|:)"), "VISIT"),
    ((r"(?:(?:your |the )?(?:trip|journey|route|tour|day|mission|run) )?(?:finish|end|conclude|wrap|round)"
      r"(?:es|s|ed|ing)?(?: up| off| things(?: up| off)?| it(?: up| off)?| your (?:trip|journey|route|tour|day|mission))?"
      r" (?:in|at|with|by (?:visiting|going to|heading to))"
      r"|(?:your |the )?(?:final|last|ultimate) (?:stop|destination|port of call) (?:is|should be|will be|being|:)"), "VISIT"),
    (r"and then|, then|then|thereafter|after that|afterwards|next|subsequently|followed by|and later|later", "THEN"),
    (r"finally|lastly|at last|in the end|at the end", "FINALLY"),
    (r"first of all|firstly|first|to start(?: with)?|start by|begin by|initially", "FIRST"),
    (r"before|prior to|ahead of", "BEFORE"),
    (r"after|once", "AFTER"),
    (r"from", "FROM"),
    (rf"(?:{_GO}) {_INTO}|{_ENTER}|(?:{_GO})", "VISIT"),
    (r"either|one of", "EITHER"),
    (r"only|whichever(?: one)?(?: you (?:like|prefer|want))?(?: is (?:closer|nearer|quicker))?", "FILLER"),
    (r"both|all of|each of|every one of", "BOTH"),
    (r"always|at all times|ever|at any time|at any point|all the time", "ALWAYS"),
    (r"while|whilst|as you|when you", "WHILE"),
    (r"but|however|though", "BUT"),
    (r"and|as well as|plus|also", "AND"),
    (r"or", "OR"),
    (r"to|into|in|towards?|toward|at|on", "TO"),
    ((r"please|robot|can you|could you|would you|i want you to|i would like you to|i need you to|you should|you must"
      r"|you need to|you have to|should|must|need to|have to|mak(?:e|ing) sure(?: to| that you| you| that)?|be sure to"
      r"|being careful(?: to)?|try to|kindly|yo|hey|pls|plz|(?:you )?(?:gotta|wanna)|could ya|can ya"
      r"|the|a|an|you|now|just|directly|straight|quickly|eventually|will|can|could|go ahead and"
      r"|real (?:quick|fast)|right (?:now|away)|asap|for me|for a (?:sec|second|minute|bit)|when you get a chance"
      r"|if you (?:can|could|would)|cheers|thanks|thank you"
      r"|you have (?:been|gone)|have been|been|has been|have|are|is|there|here|it|way|your|ll|ve|s|t"), "FILLER"),
)

_COMPILED = tuple((re.compile(rf"\b(?:{pattern})\b"), token) for pattern, token in LEXICON)
_PLACEHOLDER = re.compile(r"\bph\d+\b")


def tokens(lifted: str, skip_unknown: bool = False) -> list[str] | None:
    """The token sequence of a lifted sentence, or None when a word is not in the lexicon (with
    `skip_unknown`, each such word becomes the token UNKNOWN instead)."""
    text = normalise_text(lifted)
    out: list[str] = []
    position = 0
    while position < len(text):
        if text[position] == " ":
            position += 1
            continue
        placeholder = _PLACEHOLDER.match(text, position)
        if placeholder:
            out.append(placeholder.group(0))
            position = placeholder.end()
            continue
        if text[position] in ",.":
            out.append("COMMA" if text[position] == "," else "PERIOD")
            position += 1
            continue
        for pattern, token in _COMPILED:
            match = pattern.match(text, position)
            if match:
                if token != "FILLER":
                    out.append(token)
                position = match.end()
                break
        else:
            if not skip_unknown:
                return None
            out.append("UNKNOWN")
            space = text.find(" ", position)
            position = len(text) if space < 0 else space
    while out and out[-1] in ("PERIOD", "COMMA"):
        out.pop()
    return out


_FOLDS: tuple[tuple[tuple[str, ...], tuple[str, ...]], ...] = (
    (("COMMA", "COMMA"), ("COMMA",)),
    (("COMMA", "AND", "THEN"), ("THEN",)), (("PERIOD", "THEN"), ("THEN",)), (("COMMA", "THEN"), ("THEN",)),
    (("AND", "THEN"), ("THEN",)), (("THEN", "FINALLY"), ("THEN",)), (("COMMA", "AND", "FINALLY"), ("THEN",)),
    (("AND", "FINALLY"), ("THEN",)), (("COMMA", "FINALLY"), ("THEN",)), (("FINALLY",), ("THEN",)),
    (("COMMA", "BEFORE"), ("BEFORE",)), (("PERIOD", "BEFORE"), ("BEFORE",)),
    (("COMMA", "AND", "WHILE"), ("WHILE",)), (("COMMA", "WHILE"), ("WHILE",)), (("AND", "WHILE"), ("WHILE",)),
    (("COMMA", "BUT"), ("WHILE",)), (("BUT",), ("WHILE",)), (("COMMA", "AND"), ("AND",)),
    (("COMMA", "OR"), ("OR",)),
)
_STEP_STARTS = frozenset({"VISIT", "THROUGH", "RETURN"})


def simplify(sequence: list[str]) -> list[str]:
    """Fold tokens that do not change the meaning: "always" (every constraint here is global), "first"
    opening a sentence, "you can" opening the instruction, and the many spellings of "then" and of "and". A "first" inside a
    sentence ("go to a but through b first") is kept: it moves its step to the front."""
    out: list[str] = []
    for index, token in enumerate(sequence):
        following = sequence[index + 1] if index + 1 < len(sequence) else None
        if token == "ALWAYS":
            continue
        at_start = not out or out[-1] == "PERIOD"
        if (token == "PERMIT" and not out) or (at_start and token == "FIRST" and (
                following in _STEP_STARTS or (following or "").startswith("ph"))):
            continue
        out.append(token)
        for pattern, replacement in _FOLDS:
            if tuple(out[-len(pattern):]) == pattern:
                out[-len(pattern):] = replacement
                break
    return out
