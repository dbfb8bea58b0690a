"""blind3 referring commands on maplewood_clinic.yaml, typed by hand one at a time.

(kind, text, gold) where gold is a Spot formula over region ids, or ASK (two or more rooms fit, or none fits all
that was said), or (gold, ltl_alt).
Colour words were judged by the nearest world colour in CIELAB (XKCD values), among the rooms the noun allows.
"""
ASK = "ask"
W = "maplewood_clinic.yaml"
WEST = ["office_kim", "office_ruiz", "consult_large", "staff_lounge", "consult_small", "restroom_west"]
EAST = ["exam_blue", "exam_yellow", "xray", "restroom_east", "lab", "dispensary"]


def each(ids, op="F"):
    return " & ".join(f"{op} {i}" if op == "F" else f"G !{i}" for i in ids)


R = [
    # ---------------- colour_extended
    ("colour_extended", "Go to the crimson room.", "F staff_lounge"),
    ("colour_extended", "Head to the royal blue exam room.", "F exam_blue"),
    ("colour_extended", "Visit the mustard exam room, then the scarlet lounge.", "F(exam_yellow & F staff_lounge)"),
    ("colour_extended", "Please avoid the rose restroom.", ASK),
    ("colour_extended", "Take me to the emerald waiting room.", "F waiting_room"),
    ("colour_extended", "Stop by the tangerine consultation room.", ASK),
    ("colour_extended", "Go to the charcoal room.", "F xray"),
    ("colour_extended", "Never enter the snow-white room.", "G !lab"),
    ("colour_extended", "Go to the lilac office.", ASK),
    ("colour_extended", "Visit the cherry-red room and the canary-yellow room.", "F staff_lounge & F exam_yellow"),
    ("colour_extended", "Go to the sea-green room.", ASK),
    ("colour_extended", "Go to the sand-coloured reception.", "F reception"),
    # ---------------- colour_after_noun
    ("colour_after_noun", "Go to the exam room painted yellow.", "F exam_yellow"),
    ("colour_after_noun", "Visit the exam room that's blue.", "F exam_blue"),
    ("colour_after_noun", "Head to the room in red.", "F staff_lounge"),
    ("colour_after_noun", "Never go into the exam room with a cornflower theme.", "G !exam_blue"),
    ("colour_after_noun", "Go to the office in purple.", ASK),
    ("colour_after_noun", "Go to the room that is white, then the room that is grey.", "F(lab & F xray)"),
    ("colour_after_noun", "Go to the exam room painted green.", ASK),
    ("colour_after_noun", "Visit the restroom of pink hue in the east wing.", "F restroom_east"),
    ("colour_after_noun", "Move to the waiting room bathed in green.", "F waiting_room"),
    ("colour_after_noun", "Go to the dispensary, the one in green.", "F dispensary"),
    ("colour_after_noun", "Avoid the lounge that's red and go to the room that's yellow.", "G !staff_lounge & F exam_yellow"),
    ("colour_after_noun", "Visit the X-ray room, the grey-toned one.", "F xray"),
    # ---------------- synonym
    ("synonym", "Go to the bathroom in the west wing.", "F restroom_west"),
    ("synonym", "Visit the pharmacy.", "F dispensary"),
    ("synonym", "Head to the front desk.", "F reception"),
    ("synonym", "Go to the laboratory.", "F lab"),
    ("synonym", "Go to the radiology room.", "F xray"),
    ("synonym", "Visit the break room.", "F staff_lounge"),
    ("synonym", "Go to the examination room that's yellow.", "F exam_yellow"),
    ("synonym", "Go over to the waiting area.", "F waiting_room"),
    ("synonym", "Go to the washroom.", ASK),
    ("synonym", "Visit the imaging suite, then the medicine room.", "F(xray & F dispensary)"),
    ("synonym", "Never enter the toilet in the east wing.", "G !restroom_east"),
    ("synonym", "Go to the staff room.", "F staff_lounge"),
    # ---------------- attribute
    ("attribute", "Go to Dr. Ruiz's room.", "F office_ruiz"),
    ("attribute", "Visit the larger consultation room.", "F consult_large"),
    ("attribute", "Go to the restroom in the east wing.", "F restroom_east"),
    ("attribute", "Go to the large room in the east wing.", "F xray"),
    ("attribute", "Go to the small room in the west wing.", ASK),
    ("attribute", "Go to the medium-sized room in the east wing.", "F lab"),
    ("attribute", "Visit Dr. Kim's room, then the west restroom.", "F(office_kim & F restroom_west)"),
    ("attribute", "Go to the big green room.", "F waiting_room"),
    ("attribute", "Go to the small green room.", "F dispensary"),
    ("attribute", "Go to the large exam room.", ASK),
    ("attribute", "Keep out of the room that belongs to the staff.", "G !staff_lounge"),
    ("attribute", "Go to the office in the east wing.", ASK),
    # ---------------- quantifier (rooms only, never the corridors)
    ("quantifier", "Visit both exam rooms.", "F exam_blue & F exam_yellow"),
    ("quantifier", "Avoid all the restrooms.", "G !restroom_west & G !restroom_east"),
    ("quantifier", "Check every room in the east wing.", each(EAST)),
    ("quantifier", "Go to either consultation room.", "F(consult_large | consult_small)"),
    ("quantifier", "Visit all the purple rooms.", "F office_kim & F office_ruiz"),
    ("quantifier", "Never enter any of the orange rooms.", "G !consult_large & G !consult_small"),
    ("quantifier", "Go to each of the green rooms.", "F waiting_room & F dispensary"),
    ("quantifier", "Visit one of the restrooms, then the lab.", "F((restroom_west | restroom_east) & F lab)"),
    ("quantifier", "Visit all the large rooms.", "F consult_large & F reception & F xray & F waiting_room"),
    ("quantifier", "Visit every office.", "F office_kim & F office_ruiz"),
    ("quantifier", "Avoid every room in the west wing and go to the dispensary.", each(WEST, "G") + " & F dispensary"),
    ("quantifier", "Visit the rooms that are pink.", "F restroom_west & F restroom_east"),
    # ---------------- permission (adds nothing)
    ("permission", "Go to the lab; feel free to pass through the waiting room.", "F lab"),
    ("permission", "You may enter the staff lounge, but go to the X-ray room.", "F xray"),
    ("permission", "Visit the reception. It's fine to enter the dispensary on the way.", "F reception"),
    ("permission", "Feel free to explore the orange rooms, but you must visit the yellow exam room.", "F exam_yellow"),
    ("permission", "Deliver this to Dr. Ruiz's office; you're allowed to use the west restroom.", "F office_ruiz"),
    ("permission", "Go to the lab and never enter the X-ray room; the restrooms are okay to enter.", "F lab & G !xray"),
    ("permission", "If you want, you can stop by the staff lounge. Your goal is the blue exam room.", "F exam_blue"),
    ("permission", "Going through reception is allowed. Head to the dispensary, then Dr. Kim's office.", "F(dispensary & F office_kim)"),
    ("permission", "You are permitted to visit the waiting room. Avoid the lab.", "G !lab"),
    ("permission", "Go wherever you like in the east wing as long as you end up in the waiting room.", "F waiting_room"),
    # ---------------- non_place
    ("non_place", "Avoid any contact with the X-ray room and go to the lab.", "G !xray & F lab"),
    ("non_place", "Make a beeline for the dispensary.", "F dispensary"),
    ("non_place", "A detour to the staff lounge should be avoided; go to reception.", "G !staff_lounge & F reception"),
    ("non_place", "Go to the lab without any stop at the restroom in the east wing.", ("F lab & G !restroom_east", "!restroom_east U lab")),
    ("non_place", "Take a quick look at the waiting room.", "F waiting_room"),
    ("non_place", "Pay a visit to Dr. Kim's office.", "F office_kim"),
    ("non_place", "Bring the test results to the lab, then report at reception.", "F(lab & F reception)"),
    ("non_place", "Keep your distance from the X-ray room at all times.", "G !xray"),
    ("non_place", "Make your way to the exam room in yellow by the shortest route.", "F exam_yellow"),
    ("non_place", "Run a quick errand at the dispensary and stay away from the staff lounge.", "F dispensary & G !staff_lounge"),
    # ---------------- order
    ("order", "Your journey should begin at the lab and end at reception.", "F(lab & F reception)"),
    ("order", "Start with the X-ray room; thereafter proceed to the dispensary.", "F(xray & F dispensary)"),
    ("order", "Your first stop is the waiting room, and your final destination is Dr. Ruiz's office.", "F(waiting_room & F office_ruiz)"),
    ("order", "Go to the staff lounge after you visit the lab.", "F(lab & F staff_lounge)"),
    ("order", "Before heading to the yellow exam room, stop at the blue exam room.", "F(exam_blue & F exam_yellow)"),
    ("order", "Follow up a visit to the dispensary with one to the reception.", "F(dispensary & F reception)"),
    ("order", "Conclude at the waiting room, having first visited the lab and then the X-ray room.", "F(lab & F(xray & F waiting_room))"),
    ("order", "First the small consultation room, next the big one.", "F(consult_small & F consult_large)"),
    ("order", "Initiate from the restroom in the west wing, then lead on to Dr. Kim's office.", "F(restroom_west & F office_kim)"),
    ("order", "Visit reception once you're done at the lab, and only after that the grey room.", "F(lab & F(reception & F xray))"),
    # ---------------- colloquial
    ("colloquial", "yo, swing by the red room real quick", "F staff_lounge"),
    ("colloquial", "you gotta see the big orange room", "F consult_large"),
    ("colloquial", "hold off on the X-ray room till you've been to the lab", "!xray U lab"),
    ("colloquial", "just pop into the lab n then the waiting room", "F(lab & F waiting_room)"),
    ("colloquial", "don't you dare go in the staff lounge", "G !staff_lounge"),
    ("colloquial", "go check out the yellow exam room and steer clear of the X-ray room", "F exam_yellow & G !xray"),
    ("colloquial", "the restroom pls", ASK),
    ("colloquial", "lemme get to Dr. Kim's then Dr. Ruiz's", "F(office_kim & F office_ruiz)"),
    ("colloquial", "head over to the purple room, ty", ASK),
    ("colloquial", "hit up the dispensary, grab meds, then bounce to reception", "F(dispensary & F reception)"),
]
