"""Closed-class English words the grounder needs, independent of any map.

Maps supply the open-class words (names, aliases, attribute values); these lists supply the grammar around
them: determiners and quantifiers, generic place nouns, colour and size words, negation and preference cues.
They are small, fixed and easy to audit, which is why they are data here rather than a statistical model.
"""

from __future__ import annotations

from clarinav.language.text import NEGATION_CUES, NUMBER_WORDS, normalise_word

# fmt: off

DEFINITE = frozenset({"the", "this", "that", "these", "those", "your", "his", "her", "their", "its"})
INDEFINITE = frozenset({"a", "an", "any", "some", "another", "either", "whichever"})
UNIVERSAL = frozenset({"every", "each", "all", "both"})
SELF_POSSESSIVE = frozenset({"my", "our"})
# "<word> of the bedrooms": indefinite or universal choice among a plural set.
PARTITIVE = {"one": "any", "any": "any", "either": "any", "some": "any",
             "all": "collective", "both": "collective", "each": "collective", "every": "collective"}

# Nouns that name a place without naming which one: they match every room of the map.
GENERIC_PLACE_NOUNS = frozenset({
    "room", "place", "area", "space", "spot", "location", "chamber", "zone", "region", "section", "site",
    "destination", "corner", "nook", "landmark",
})
# "visit A, B and C, each landmark only once": a quantified generic noun after named places stands for them.
ANAPHORIC_PLACE_NOUNS = frozenset({"landmark", "location", "place", "destination", "spot", "site", "stop", "post",
                                   "point", "target", "goal", "waypoint", "one", "region", "area"})

# "the next place", "your first destination", "each landmark": a stop of the route, named elsewhere in the
# sentence, when only order words come before the noun (`discourse`).
LIST_PLACE_NOUNS = ANAPHORIC_PLACE_NOUNS - {"one", "area", "region", "point"}
LIST_ORDER_WORDS = frozenset({
    "next", "first", "second", "third", "fourth", "fifth", "sixth", "last", "final", "initial", "following",
    "subsequent", "previous", "preceding", "prior", "former", "latter", "same", "current", "intermediate",
    "ultimate", "eventual", "listed", "mentioned", "named", "given", "above", "chosen", "upcoming", "new",
    "original", "remaining", "particular", "specific", "certain", "said", "aforementioned", "every", "each",
})

# "the start", "your starting position", "the beginning": the robot's start region (unless the map names one).
START_WORDS = frozenset({"start", "starting", "beginning", "origin"})
START_HEADS = frozenset({"start", "beginning", "origin", "point", "position", "location", "place", "spot"})

# Shape nouns stand for a region only after a colour ("the green box", "blue square", "red rectangle").
SHAPE_NOUNS = frozenset({"box", "square", "rectangle", "block", "circle", "tile", "rectangular"})

# Nouns that clearly denote a place in buildings and grounds; one that the map lacks makes a mention unknown.
PLACE_NOUNS = GENERIC_PLACE_NOUNS | frozenset({
    "office", "bedroom", "bathroom", "kitchen", "kitchenette", "lab", "laboratory", "library", "lobby", "hall",
    "hallway", "corridor", "passage", "garage", "garden", "yard", "backyard", "pool", "gym", "gymnasium",
    "cafeteria", "canteen", "store", "shop", "classroom", "ward", "landmark", "entrance", "exit",
    "staircase", "stairwell", "stairs", "elevator", "basement", "attic", "balcony", "terrace", "patio", "porch",
    "closet", "pantry", "storeroom", "warehouse", "dock", "station", "workshop", "studio",
    "lounge", "toilet", "restroom", "washroom", "lavatory", "shower", "nursery", "den", "cellar",
    "loft", "foyer", "reception", "auditorium", "theater", "cinema", "chapel", "clinic", "pharmacy", "bay",
    "wing", "suite", "cubicle", "plaza", "courtyard", "deck", "cabin", "booth", "hangar", "barn",
    "shed", "greenhouse", "sauna", "spa", "bar", "pub", "restaurant", "cafe", "diner",
    "boardroom", "dormitory", "dorm", "playroom", "mailroom", "darkroom",
    "stockroom", "showroom", "vestibule", "atrium", "gallery", "museum", "walkway", "entryway", "doorway",
    "annex", "tower", "ballroom",
    "workspace", "workstation", "exhibition", "conservatory", "observatory", "infirmary", "surgery", "theatre",
})

# Storeys: an attribute under one of these keys with numbers, and the words for its highest and lowest value
# ("the upstairs kitchenette", "the office on the ground floor", "the meeting room downstairs").
LEVEL_KEYS = ("floor", "level", "storey", "story", "deck")
UPPER_LEVEL_WORDS = frozenset({"upstairs", "upstair", "upper", "top", "uppermost", "topmost", "higher", "highest"})
LOWER_LEVEL_WORDS = frozenset({"downstairs", "downstair", "ground", "lower", "bottom", "lowest", "lowermost"})

# Street-type words: "the Peet's on Elm Street" is the Peet's whose name holds "Elm" ("Peet's @ Elm St").
STREET_WORDS = frozenset({"st", "street", "ave", "avenue", "av", "rd", "road", "blvd", "boulevard", "ln", "lane",
                          "dr", "drive", "way", "pl", "place", "sq", "square", "ct", "court", "pkwy", "parkway",
                          "hwy", "highway", "ter", "terrace", "cir", "circle"})
# Heads that say only "a business of some kind": "the hardware store" is the one place whose name holds
# "hardware" ("Two Brothers Hardware") when the map names no store.
LOOSE_HEADS = frozenset({"store", "shop", "place", "spot", "joint", "outlet", "building", "business",
                         "establishment", "venue", "location", "site"})

# Nouns that follow "in the" / "to the" without naming a place: times, directions, order and amounts.
NON_PLACE_NOUNS = frozenset({
    "morning", "afternoon", "evening", "night", "noon", "midnight", "day", "week", "weekend", "moment",
    "meantime", "meanwhile", "minute", "hour", "time", "future", "past", "present", "today", "tomorrow",
    "tonight", "yesterday", "now", "soon", "later", "end", "beginning", "middle", "center", "north", "south",
    "east", "west", "top", "bottom", "front", "back", "side", "way", "order", "sequence", "rest", "one",
    "following", "list", "plan", "instruction", "process", "case", "event", "total",
    "lead", "finish", "point", "extent", "degree", "fact", "mood", "direction", "opposite",
    "checkpoint", "waypoint", "milestone", "step",  # "reach a checkpoint at X", "the next step is X"
    "object", "item", "thing", "stuff", "obstacle", "door", "wall", "window",
    # how a routine is spoken of: "in the sense that", "a maximum of 3", "each round", "in a fair manner"
    "sense", "maximum", "minimum", "limit", "circuit", "cycle", "loop", "lap", "round", "turn", "rotation",
    "schedule", "manner", "fashion", "rule",
    "convenience", "leisure", "discretion",  # "at your earliest convenience", "at your leisure"
    "visit", "route", "ordering", "count", "bounds",  # the task itself: "between the visits", "out of bounds"
})
# Verbs whose direct object is a thing being handled ("push the chair"), never the place to go.
HANDLING_VERBS = frozenset({
    "push", "pull", "move", "carry", "bring", "take", "grab", "fetch", "pick", "put", "place", "drop",
    "deliver", "lift", "hold", "collect", "get", "drag", "hand", "give", "throw", "kick", "roll", "water",
})

# Words before a place that say a motion goes there: "go to", "take me to", "head back to".
MOTION_CUES = frozenset({"go", "come", "head", "move", "walk", "drive", "navigate", "return", "back", "travel",
                         "proceed", "run", "to", "get", "take", "bring", "me"})
# Nouns for the whole building or site the map shows ("every bathroom in the house"), not a region of it.
WHOLE_MAP_NOUNS = frozenset({"building", "house", "home", "premises", "facility", "apartment", "flat", "campus",
                             "complex", "map", "property", "site", "floorplan"})

COLOURS = frozenset({
    "red", "green", "blue", "yellow", "orange", "purple", "pink", "white", "black", "gray", "brown", "beige",
    "violet", "crimson", "scarlet", "cyan", "magenta", "turquoise", "teal", "navy", "maroon", "gold", "golden",
    "silver", "indigo", "lime", "olive", "tan", "cream", "ivory", "lavender", "lilac", "amber", "azure",
    "emerald", "burgundy", "khaki", "peach", "coral", "mauve", "ochre", "aqua", "fuchsia", "rose",
})

# Size words grouped by the attribute value they mean; comparatives and superlatives included.
SIZE_SYNONYMS = {
    "large": frozenset({"large", "big", "huge", "bigger", "larger", "biggest", "largest", "great", "spacious",
                        "vast", "giant", "enormous", "roomy", "roomier", "roomiest", "sizeable", "sizable", "ample",
                        "generous", "massive", "immense", "expansive", "oversized"}),
    "small": frozenset({"small", "little", "tiny", "smaller", "smallest", "compact", "mini", "cramped", "petite",
                        "wee", "teeny", "snug", "cozy", "cosy", "littler", "littlest", "tinier",
                        "tiniest", "poky", "pokey", "undersized", "miniature", "diminutive"}),
    "medium": frozenset({"medium", "mid", "middle", "average", "midsize", "midsized", "moderate"}),
}
SIZE_WORD = {word: canon for canon, words in SIZE_SYNONYMS.items() for word in words}
# Comparatives and superlatives compare the places said: "the larger bathroom upstairs" is the bigger of the
# bathrooms there even when it is recorded as medium.
SIZE_RANK = {"small": 0, "medium": 1, "large": 2}
RELATIVE_SIZE = {word: SIZE_WORD[word] for word in SIZE_WORD if word.endswith(("er", "est"))}

# Modifiers that hinge on what the robot cannot judge: they keep a reference open instead of narrowing it.
VAGUE_MODIFIERS = frozenset({
    "other", "next", "nearest", "closest", "same", "last", "previous", "right", "correct", "proper", "usual",
    "first", "second", "third", "former", "latter", "certain", "particular", "specific", "less", "more",
    "most", "least", "new", "old", "nice", "good", "best", "worst", "left", "far", "end", "middle",
})

FAVOURITE_WORDS = frozenset({"favorite", "preferred", "beloved", "fave", "fav"})
HABIT_WORDS = frozenset({"usual", "regular", "normal", "habitual", "customary", "typical", "everyday"})
HABIT_ADVERBS = frozenset({"usually", "always", "often", "normally", "typically", "generally", "regularly",
                           "mostly", "sometimes", "frequently"})
LIKE_VERBS = frozenset({"like", "love", "prefer", "enjoy", "adore", "fancy"})
DISLIKE_VERBS = frozenset({"dislike", "hate", "detest", "loathe"})
SUBJECT_PRONOUNS = frozenset({"i", "we", "you", "he", "she", "they"})
RELATIVE_WORDS = frozenset({"where", "that", "which", "who", "whose"})

# Words that end a noun phrase: prepositions, conjunctions, pronouns, auxiliaries and common verbs.
STOP_WORDS = frozenset({
    "to", "into", "onto", "through", "thru", "from", "in", "inside", "on", "at", "by", "of", "with", "without",
    "via", "past", "toward", "towards", "near", "beside", "behind", "between", "across", "around", "along",
    "after", "before", "until", "till", "while", "when", "once", "then", "and", "or", "but", "nor", "so", "if",
    "unless", "because", "as", "than", "where", "which", "who", "whom", "whose", "what", "how", "why",
    "i", "me", "you", "we", "us", "he", "him", "she", "it", "they", "them", "there", "here", "is", "are", "was",
    "were", "be", "been", "being", "am", "do", "does", "did", "done", "have", "has", "had", "will", "would",
    "should", "could", "can", "may", "might", "must", "shall", "not", "never", "no", "go", "goes", "going",
    "went", "move", "moving", "head", "walk", "drive", "navigate", "visit", "visiting", "enter", "entering",
    "leave", "leaving", "reach", "reaching", "pass", "passing", "avoid", "avoiding", "stay", "staying", "come",
    "return", "proceed", "travel", "get", "take", "bring", "stop", "wait", "turn", "please", "also", "just",
    "only", "always", "eventually", "finally", "afterwards", "again", "up", "down", "out",
    "away", "over", "under", "let", "make", "find", "check", "look", "see", "keep", "follow", "way",
    "too", "very", "really", "either", "neither", "any", "all", "both", "every", "each", "a", "an", "the",
    "my", "our", "your", "his", "her", "their", "its", "this", "these", "those", "dont", "cannot", "like",
    "except", "excluding", "besides",
})

ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7,
            "eighth": 8, "ninth": 9, "tenth": 10}
# Frequent English words that are one edit away from grammar or map words ("matter" / "latter", "hobby" /
# "lobby"): never typos.
COMMON_WORDS = frozenset({
    "matter", "mind", "care", "know", "think", "sure", "maybe", "later", "letter", "better", "water", "after",
    "never", "ever", "other", "others", "mother", "father", "brother", "sister", "thing", "things", "stuff",
    "time", "times", "today", "tonight", "morning", "evening", "night", "hobby", "money", "paper", "power",
    "table", "chair", "light", "lights", "phone", "charger", "package", "parcel", "coffee", "lunch", "dinner",
    "meeting", "meetings", "people", "person", "friend", "friends", "guest", "guests", "child", "children",
    "right", "wrong", "fine", "great", "thanks", "thank", "sorry", "hello", "there", "where", "these", "those",
    "which", "while", "whole", "world", "would", "could", "should", "about", "above", "again", "along", "among",
    "because", "being", "below", "between", "bring", "carry", "clean", "close", "doing", "every", "first",
    "found", "given", "going", "house", "large", "little", "might", "often", "place", "point", "quite",
    "really", "since", "small", "start", "still", "taken", "their", "third", "three", "under", "until",
    "using", "wants", "watch", "whose", "without", "write", "years", "young", "choose", "decide",
    # places in their own right, one edit from a place noun (roof / room, desk / deck, lot / loft)
    "roof", "hill", "desk", "lot", "car", "cave", "park", "bank", "farm", "lake", "boat", "pier", "bed",
    "swing",  # "swing by the cafeteria", not a misspelt "wing"
})

# Words the typo corrector must leave alone: they are English words the grounder already understands.
CLOSED_CLASS = (STOP_WORDS | VAGUE_MODIFIERS | FAVOURITE_WORDS | HABIT_WORDS | HABIT_ADVERBS | LIKE_VERBS
                | DISLIKE_VERBS | NEGATION_CUES | frozenset(SIZE_WORD) | frozenset(ORDINALS)
                | frozenset(NUMBER_WORDS) | DEFINITE | INDEFINITE | UNIVERSAL | RELATIVE_WORDS
                | frozenset({"liked", "loved", "least", "most", "started", "start", "began", "closer", "nearer",
                             "further", "farther", "upstairs", "downstairs", "inside", "outside", "left", "right"})
                | COMMON_WORDS)

# Names people use for one another's places; a head the map lacks falls back to the others of its groups
# (a phrase may be in several groups: "lounge" is a living room at home and a break room at work).
# Verb stems of a clause that says whose place it is: "that belongs to Kai", "where Ana works", "that Tom uses".
OWNERSHIP_VERBS = ("belong", "owned", "used", "assigned", "reserved", "work", "sleep", "sit", "live", "stay", "use",
                   "occup", "own", "stud")

# Titles before a person's name ("Mr Okafor's classroom", "the office of Prof. Ito"): the name says whose place.
HONORIFICS = frozenset({"mr", "mrs", "ms", "miss", "mx", "dr", "prof", "professor", "sir", "dame", "coach"})
# Attribute keys that say whose place a region is: "the nurse's office" is not the office a map gives to Lane.
OWNER_KEYS = ("owner", "owners", "occupant", "occupants", "belongs to", "assigned to", "user", "teacher")

SYNONYM_GROUPS = (
    ("corridor", "hallway", "hall", "passage", "passageway", "walkway"),
    ("bathroom", "restroom", "toilet", "washroom", "lavatory", "wc", "loo", "water closet", "powder room",
     "bath room", "washrooms", "comfort room", "latrine", "privy", "potty", "little boys room",
     "little girls room", "ladies room", "mens room", "gents", "bathroom area"),
    ("kitchen", "kitchenette", "cooking area", "cookhouse", "cooking room", "galley", "cookery", "kitchen area"),
    ("lab", "laboratory"),
    ("bedroom", "sleeping quarters", "sleeping area", "sleeping room", "bedchamber", "bed chamber", "bunk room",
     "sleeping chamber", "sleeping space", "boudoir", "nap room", "bed area", "sleep room", "sleeping spot"),
    ("sunroom", "sun room", "conservatory", "solarium", "sun porch", "garden room"),
    ("master bedroom", "main bedroom", "primary bedroom", "principal bedroom", "master suite", "primary suite",
     "main suite", "master bed room"),
    ("dining room", "eating area", "dining area", "eating room", "dining hall", "dinette", "dining space",
     "eating space", "mess hall", "meal room", "breakfast room"),
    ("living room", "sitting room", "lounge", "family room", "tv room", "front room", "parlor", "drawing room",
     "living area", "sitting area", "lounge room", "great room", "living space", "den", "rec room",
     "television room"),
    ("study", "home office", "workroom", "den", "reading room", "writing room", "work room"),
    ("laundry room", "utility room", "washing room", "laundry", "laundry area", "wash house", "washhouse",
     "laundromat"),
    ("closet", "wardrobe", "cupboard", "walk in closet"),
    ("entrance", "entryway", "foyer", "vestibule", "entrance hall", "mudroom", "front entrance"),
    ("meeting room", "conference room", "boardroom", "huddle room"),
    ("break room", "staff room", "staff lounge", "lounge", "rest area"),
    ("storage room", "storeroom", "store room", "stockroom", "storage", "supply closet", "supply room",
     "supplies room", "storage closet", "stock room"),
    ("garage", "carport"),
    ("garden", "yard", "backyard"),
    ("server room", "data center", "computer room", "it room", "server closet", "data room", "network room"),
    ("reception", "front desk", "reception desk", "reception area", "welcome desk", "check in desk"),
    ("mail room", "mailroom", "post room", "postroom", "mail area"),
    ("copy room", "print room", "photocopy room", "printer room"),
    ("stairwell", "staircase", "stairs", "stairway"),
    ("cinema", "movie theater", "movie house"),
    ("pub", "bar", "tavern", "saloon"),
    ("pantry", "larder", "food store", "food storage", "buttery", "provisions room"),
    ("guest room", "guest bedroom", "spare room", "spare bedroom", "guestroom", "visitor room", "visitors room",
     "spare bed room"),
    ("nursery", "baby room", "babys room", "infant room", "baby nursery"),
    ("playroom", "play room", "games room", "game room", "rumpus room", "play area", "toy room"),
    ("gym", "home gym", "gymnasium", "fitness room", "workout room", "exercise room", "weight room",
     "fitness studio", "training room", "gross motor room", "motor room", "movement room"),
    ("terrace", "patio", "deck", "veranda", "verandah"),
    ("attic", "loft", "garret"),
    ("basement", "cellar"),
    ("library", "book room", "reading room"),
    ("office", "workroom", "work room", "home office", "study"),
    # schools, daycares and libraries (session 11)
    ("art room", "art studio", "arts and crafts room", "craft room", "crafts room", "art classroom", "arts room",
     "art and craft room", "arts and crafts"),
    ("music room", "band room", "music studio", "rehearsal room", "practice room", "choir room", "orchestra room"),
    ("first aid room", "health room", "nurse's office", "nurse office", "nurse's room", "sick bay", "sickbay",
     "infirmary", "sick room", "medical room", "health office"),
    ("reading corner", "reading nook", "book nook", "reading area", "reading spot", "story corner"),
    ("periodicals room", "periodicals", "magazine room", "newspaper room", "magazine section",
     "periodicals section"),
    ("children's library", "children's section", "kids section", "kids' section", "children's area",
     "kids library", "kids' library", "children's department"),
)


def _words(phrase: str) -> tuple[str, ...]:
    return tuple(normalise_word(word)[0] for word in phrase.split())


SYNONYMS: dict[tuple[str, ...], frozenset[tuple[str, ...]]] = {}
for _group in SYNONYM_GROUPS:
    for _phrase in _group:
        SYNONYMS[_words(_phrase)] = SYNONYMS.get(_words(_phrase), frozenset()) | {
            _words(other) for other in _group if _words(other) != _words(_phrase)}
# How many groups two names share: "home office" and "study" are both a study and an office (2), "home
# office" and "den" only a study (1), so on a map with a study and a den the home office is the study.
SYNONYM_KINSHIP: dict[tuple[tuple[str, ...], tuple[str, ...]], int] = {}
for _group in SYNONYM_GROUPS:
    for _phrase in _group:
        for _other in _group:
            if _words(_other) != _words(_phrase):
                _key = (_words(_phrase), _words(_other))
                SYNONYM_KINSHIP[_key] = SYNONYM_KINSHIP.get(_key, 0) + 1
# The last word of every synonym is a place noun: "the sleeping quarters" is a phrase about a place.
SYNONYM_HEADS = frozenset(words[-1] for words in SYNONYMS)
SYNONYM_WORDS = frozenset(word for words in SYNONYMS for word in words)
# fmt: on
