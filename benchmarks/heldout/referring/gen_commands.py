"""Writes commands.jsonl for the referring-expression set on family_house.yaml (hand-written, blind)."""
import json, pathlib
import spot

HERE = pathlib.Path(__file__).parent
W = "family_house.yaml"
ROOMS = ["living_room", "kitchen", "dining_room", "bathroom_yellow", "study",
         "bedroom_green", "bedroom_pink", "bathroom_red", "playroom", "laundry_room"]
UP = ["bedroom_green", "bedroom_pink", "bathroom_red", "playroom", "laundry_room"]
DOWN = ["living_room", "kitchen", "dining_room", "bathroom_yellow", "study"]
ALLF = lambda ids: " & ".join(f"F {i}" for i in ids)
NEVER = lambda ids: " & ".join(f"G !{i}" for i in ids)
ASK = None

C = [
    # colours beyond the basic names
    ("colour_extended", "Go to the emerald bedroom.", "F bedroom_green"),
    ("colour_extended", "Head to the crimson washroom, please.", "F bathroom_red"),
    ("colour_extended", "Pop into the mustard-colored lavatory for a sec.", "F bathroom_yellow"),
    ("colour_extended", "Visit the rosy bedroom and then the kitchen.", "F(bedroom_pink & F kitchen)"),
    ("colour_extended", "Could you check the scarlet bathroom?", "F bathroom_red"),
    ("colour_extended", "I'd appreciate it if you would make your way over to the lemon-yellow bathroom.", "F bathroom_yellow"),
    ("colour_extended", "Go to the salmon-pink bedroom, then to the navy study.", "F(bedroom_pink & F study)"),
    ("colour_extended", "you gotta see the forest-green bedroom", "F bedroom_green"),
    ("colour_extended", "Drop by the tangerine dining room.", "F dining_room"),
    ("colour_extended", "Never set foot in the cherry-red bathroom.", "G !bathroom_red"),
    ("colour_extended", "Would you mind visiting the blush bedroom, and after that the canary bathroom?", "F(bedroom_pink & F bathroom_yellow)"),
    ("colour_extended", "charcoal laundry room, then ivory kitchen", "F(laundry_room & F kitchen)"),
    ("colour_extended", "Go to the cobalt playroom.", "F playroom"),
    # colour after the noun
    ("colour_after_noun", "Go to the bedroom painted pink.", "F bedroom_pink"),
    ("colour_after_noun", "Visit the bathroom in yellow.", "F bathroom_yellow"),
    ("colour_after_noun", "Head for the bedroom that's green.", "F bedroom_green"),
    ("colour_after_noun", "Check the bathroom with a red theme.", "F bathroom_red"),
    ("colour_after_noun", "I'd like you to go to the bedroom bathed in rose tones.", "F bedroom_pink"),
    ("colour_after_noun", "Stay out of the bathroom of a reddish hue.", "G !bathroom_red"),
    ("colour_after_noun", "Go to the room painted orange and then to the bedroom done in green.", "F(dining_room & F bedroom_green)"),
    ("colour_after_noun", "Visit the washroom that is yellow, and keep away from the bedroom in pink.", "F bathroom_yellow & G !bedroom_pink"),
    ("colour_after_noun", "Go to the playroom that's blue.", "F playroom"),
    ("colour_after_noun", "the bedroom, the green one, please", "F bedroom_green"),
    # synonyms of room types
    ("synonym", "Go to the sleeping quarters that are pink.", "F bedroom_pink"),
    ("synonym", "Visit the eating area.", "F dining_room"),
    ("synonym", "Head to the sitting room, then the cooking area.", "F(living_room & F kitchen)"),
    ("synonym", "Make your way to the loo upstairs.", "F bathroom_red"),
    ("synonym", "Go to the downstairs WC.", "F bathroom_yellow"),
    ("synonym", "Please go and wait in the home office.", "F study"),
    ("synonym", "Check on the utility room.", "F laundry_room"),
    ("synonym", "Visit the toy room, then the family room.", "F(playroom & F living_room)"),
    ("synonym", "Avoid the lavatory on the ground floor at all costs.", "G !bathroom_yellow"),
    # other attributes: size, owner, floor
    ("attribute", "Go to the big bedroom.", "F bedroom_green"),
    ("attribute", "Go to Mia's room.", "F bedroom_pink"),
    ("attribute", "Visit Tom's bedroom and then Priya's study.", "F(bedroom_green & F study)"),
    ("attribute", "Go to the smaller bathroom.", "F bathroom_yellow"),
    ("attribute", "Go to the upstairs bathroom.", "F bathroom_red"),
    ("attribute", "Visit the bathroom on the ground floor, then the larger bedroom.", "F(bathroom_yellow & F bedroom_green)"),
    ("attribute", "Stay out of the little bedroom.", "G !bedroom_pink"),
    ("attribute", "Go to the blue room downstairs.", "F study"),
    ("attribute", "Go to the blue room on the upper floor.", "F playroom"),
    # quantifiers over places
    ("quantifier", "Check out all the rooms.", ALLF(ROOMS)),
    ("quantifier", "Visit both bathrooms.", "F bathroom_yellow & F bathroom_red"),
    ("quantifier", "Go to either bathroom.", "F(bathroom_yellow | bathroom_red)"),
    ("quantifier", "Visit the blue ones.", "F study & F playroom"),
    ("quantifier", "Avoid all the bedrooms.", NEVER(["bedroom_green", "bedroom_pink"])),
    ("quantifier", "Go to every room upstairs.", ALLF(UP)),
    ("quantifier", "Don't enter any room that's blue.", NEVER(["study", "playroom"])),
    ("quantifier", "Visit each bedroom, then the kitchen.",
     "F(bedroom_green & F(bedroom_pink & F kitchen)) | F(bedroom_pink & F(bedroom_green & F kitchen))"),
    ("quantifier", "Go to one of the green rooms, whichever.", "F(living_room | bedroom_green)"),
    ("quantifier", "Please visit all of the rooms on the ground floor.", ALLF(DOWN)),
    ("quantifier", "Go to the green rooms, both of them.", "F living_room & F bedroom_green"),
    ("quantifier", "Go to any one of the bathrooms, your pick.", "F(bathroom_yellow | bathroom_red)"),
    ("quantifier", "Hit every single bedroom in the house, but keep out of both bathrooms.",
     "F bedroom_green & F bedroom_pink & G !bathroom_yellow & G !bathroom_red"),
    # order framing words
    ("order_framing", "Your trip should begin at the kitchen and then take you on to the playroom.", "F(kitchen & F playroom)"),
    ("order_framing", "Make the study your first stop; thereafter proceed to the laundry room.", "F(study & F laundry_room)"),
    ("order_framing", "Kick things off in the dining room, follow up with the pink bedroom, and conclude in the living room.",
     "F(dining_room & F(bedroom_pink & F living_room))"),
    ("order_framing", "Your final destination is the playroom, but first swing by the kitchen.", "F(kitchen & F playroom)"),
    ("order_framing", "Start with the lounge. After that, the red bathroom.", "F(living_room & F bathroom_red)"),
    ("order_framing", "Find your way into the laundry room first and afterwards make your way to the emerald bedroom.",
     "F(laundry_room & F bedroom_green)"),
    ("order_framing", "Before anything else, the study; the yellow bathroom comes last.", "F(study & F bathroom_yellow)"),
    # permission is not a goal
    ("permission", "Go to the kitchen; feel free to pass through the dining room.", "F kitchen"),
    ("permission", "Head to the playroom. You may pop into the laundry room if you want.", "F playroom"),
    ("permission", "Visit the study. It's fine to enter the living room on the way, but never the kitchen.", "F study & G !kitchen"),
    ("permission", "Feel free to wander through the blue rooms, but your actual job is to reach the pink bedroom.", "F bedroom_pink"),
    ("permission", "You're allowed to use the yellow bathroom; just make sure you get to Tom's bedroom.", "F bedroom_green"),
    # nouns that are not places
    ("non_place_noun", "Go to the kitchen and steer clear of any contact with the laundry room.", "F kitchen & G !laundry_room"),
    ("non_place_noun", "Make a beeline for the study.", "F study"),
    ("non_place_noun", "A detour into the dining room is not allowed; go to the living room.", "F living_room & G !dining_room"),
    ("non_place_noun", "Pay a quick visit to the pink bedroom, and no trips into the red bathroom at all.", "F bedroom_pink & G !bathroom_red"),
    ("non_place_noun", "Take a stroll to the playroom, and make zero stops in the study.", "F playroom & G !study"),
    # genuinely ambiguous on this map: ask
    ("ambiguous", "Go to the bathroom.", ASK),
    ("ambiguous", "Visit the bedroom, then the kitchen.", ASK),
    ("ambiguous", "Go to the green room.", ASK),
    ("ambiguous", "Head to the blue room.", ASK),
    ("ambiguous", "Could you check on the washroom for me?", ASK),
    ("ambiguous", "Head over to the sleeping quarters.", ASK),
    ("ambiguous", "Go to the emerald one.", ASK),
    ("ambiguous", "Stay out of the navy room.", ASK),
    # contradictory: no place has everything that was said: ask
    ("contradictory", "Go to the yellow bedroom.", ASK),
    ("contradictory", "Visit the bathroom painted green.", ASK),
    ("contradictory", "Go to Tom's bathroom.", ASK),
    ("contradictory", "Head to the small bathroom upstairs.", ASK),
    ("contradictory", "Go to the bedroom downstairs.", ASK),
    ("contradictory", "Go to Mia's study.", ASK),
    ("contradictory", "Visit the orange playroom.", ASK),
    ("contradictory", "Go to the large bedroom that's pink.", ASK),
]

ids = set(ROOMS) | {"hall", "stairs", "landing"}
with open(HERE / "commands.jsonl", "w") as fh:
    for kind, text, ltl in C:
        row = {"world": W, "kind": kind, "text": text}
        if ltl is None:
            row["expect"] = "ask"
        else:
            f = spot.formula(ltl)
            assert {str(a) for a in spot.atomic_prop_collect(f)} <= ids, text
            row["ltl"] = str(f)
        fh.write(json.dumps(row, ensure_ascii=False) + "\n")
print(len(C), "commands")
