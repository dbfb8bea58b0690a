"""blind4 referring commands on alder_creek_school.yaml, typed by hand one at a time.

R rows: (kind, text, gold) where gold is a Spot formula, a (formula, ltl_alt) pair, or ASK.
"""
W = "alder_creek_school.yaml"
ASK = "ASK"

SECOND_FLOOR = ["lab_upper", "art_room", "library", "counselor_office", "principal_office", "restroom_upper",
                "teachers_lounge", "computer_lab"]


def every(ids):
    return " & ".join(f"F {i}" for i in ids)


R = [
    # ---------------- colour_extended (12, 2 ask)
    ("colour_extended", "Go to the mustard classroom.", "F class_yellow"),
    ("colour_extended", "Head over to the cobalt classroom, please.", "F class_blue"),
    ("colour_extended", "Take me to the tangerine room.", "F art_room"),
    ("colour_extended", "Visit the charcoal room upstairs.", "F computer_lab"),
    ("colour_extended", "Please stop by the grass-green lab on the ground floor.", "F lab_ground"),
    ("colour_extended", "Go to the snow-white room.", "F health_room"),
    ("colour_extended", "Avoid the scarlet lounge and go to the library.", "G !teachers_lounge & F library"),
    ("colour_extended", "Drive to the royal-blue room on the second floor.", "F library"),
    ("colour_extended", "the bubblegum-pink restroom downstairs, go there", "F restroom_ground"),
    ("colour_extended", "Go to the lemon-yellow room that is large.", "F cafeteria"),
    ("colour_extended", "Go to the emerald lab.", ASK),
    ("colour_extended", "Visit the crimson room.", ASK),
    # ---------------- colour_after_noun (12, 2 ask)
    ("colour_after_noun", "Go to the classroom painted yellow.", "F class_yellow"),
    ("colour_after_noun", "Go to the classroom that's blue, then the cafeteria.", "F(class_blue & F cafeteria)"),
    ("colour_after_noun", "Head to the lab in grey.", "F computer_lab"),
    ("colour_after_noun", "Visit the restroom in pink on the second floor.", "F restroom_upper"),
    ("colour_after_noun", "Please go to the office with a purple theme that belongs to Dr. Brooks.", "F principal_office"),
    ("colour_after_noun", "Stay out of the room bathed in orange.", "G !art_room"),
    ("colour_after_noun", "Go to the lab that is green, the one upstairs.", "F lab_upper"),
    ("colour_after_noun", "Find the room of a white hue.", "F health_room"),
    ("colour_after_noun", "Go to the lounge that's red.", "F teachers_lounge"),
    ("colour_after_noun", "Visit the gym in grey and then the music room in red.", "F(gym & F music_room)"),
    ("colour_after_noun", "Go to the classroom painted green.", ASK),
    ("colour_after_noun", "Take me to the restroom that's blue.", ASK),
    # ---------------- synonym (12, 2 ask)
    ("synonym", "Go to the lunchroom.", "F cafeteria"),
    ("synonym", "Head to the gymnasium.", "F gym"),
    ("synonym", "Please go to the infirmary.", "F health_room"),
    ("synonym", "Visit the staff room.", "F teachers_lounge"),
    ("synonym", "Go to the band room.", "F music_room"),
    ("synonym", "Go to the art studio and then the media center.", "F(art_room & F library)"),
    ("synonym", "Take me to the headteacher's office.", "F principal_office"),
    ("synonym", "Go to the guidance office.", "F counselor_office"),
    ("synonym", "Never enter the canteen.", "G !cafeteria"),
    ("synonym", "Go to the computer room.", "F computer_lab"),
    ("synonym", "Go to the washroom.", ASK),
    ("synonym", "Go to the chem lab.", ASK),
    # ---------------- attribute (12, 2 ask)
    ("attribute", "Go to the large lab upstairs.", "F lab_upper"),
    ("attribute", "Go to Mr. Haddad's office.", "F counselor_office"),
    ("attribute", "Visit Ms. Reyes's room.", "F art_room"),
    ("attribute", "Go to the medium-sized grey room.", "F computer_lab"),
    ("attribute", "Go to the big yellow room.", "F cafeteria"),
    ("attribute", "Go to the small yellow room.", "F class_yellow"),
    ("attribute", "Visit the restroom on the ground floor.", "F restroom_ground"),
    ("attribute", "Go to Nurse Patel's room.", "F health_room"),
    ("attribute", "Go to the science lab downstairs, then the one upstairs.", "F(lab_ground & F lab_upper)"),
    ("attribute", "Avoid the large red room.", "G !music_room"),
    ("attribute", "Go to the small room on the ground floor.", ASK),
    ("attribute", "Go to the large classroom.", ASK),
    # ---------------- quantifier (12, 1 ask)
    ("quantifier", "Visit both restrooms.", "F restroom_ground & F restroom_upper"),
    ("quantifier", "Check every room on the second floor.", every(SECOND_FLOOR)),
    ("quantifier", "Avoid all the purple rooms.", "G !counselor_office & G !principal_office"),
    ("quantifier", "Go to either classroom.", "F(class_blue | class_yellow)"),
    ("quantifier", "Stay out of every grey room and go to the library.", "G !gym & G !computer_lab & F library"),
    ("quantifier", "Go to the red ones.", "F music_room & F teachers_lounge"),
    ("quantifier", "Visit each science lab.", "F lab_ground & F lab_upper"),
    ("quantifier", "Go to one of the offices.", "F(counselor_office | principal_office)"),
    ("quantifier", "Visit all the yellow rooms.", "F class_yellow & F cafeteria"),
    ("quantifier", "Go to every large room upstairs.", "F lab_upper & F art_room & F library"),
    ("quantifier", "Avoid both labs on the second floor.", "G !lab_upper & G !computer_lab"),
    ("quantifier", "Visit every classroom upstairs.", ASK),
    # ---------------- permission (10)
    ("permission", "You may go into the gym if you like, but you must go to the library.", "F library"),
    ("permission", "Feel free to explore the art room and the library, but your task is to go to the health room.", "F health_room"),
    ("permission", "It's fine to enter the restrooms. Go to Mr. Haddad's office.", "F counselor_office"),
    ("permission", "You're allowed into the cafeteria on the way; the destination is the music room.", "F music_room"),
    ("permission", "Go to the computer lab; the teachers' lounge is fine to enter too.", "F computer_lab"),
    ("permission", "Feel free to stop by the yellow classroom. Never enter the principal's office.", "G !principal_office"),
    ("permission", "You can use the stairs. Go to the science lab upstairs.", "F lab_upper"),
    ("permission", "Visit the gym and then the cafeteria; you may also peek into the music room.", "F(gym & F cafeteria)"),
    ("permission", "No need to avoid the staff room. Just go to the art room.", "F art_room"),
    ("permission", "You are permitted to enter the blue classroom, but do not enter the library.", "G !library"),
    # ---------------- non_place (10)
    ("non_place", "Avoid any interaction with the music room and go to the library.", "G !music_room & F library"),
    ("non_place", "Make a beeline for the cafeteria.", "F cafeteria"),
    ("non_place", "A detour to the gym should be excluded; head to the art room.", "G !gym & F art_room"),
    ("non_place", "Give the teachers' lounge a wide berth.", "G !teachers_lounge"),
    ("non_place", "Pay a quick visit to the health room.", "F health_room"),
    ("non_place", "Go to the computer lab without any stop at the restroom upstairs.",
     ("F computer_lab & G !restroom_upper", "!restroom_upper U computer_lab")),
    ("non_place", "Steer clear of any contact with the principal's office.", "G !principal_office"),
    ("non_place", "Take a trip over to the blue classroom and then make your way to the library.", "F(class_blue & F library)"),
    ("non_place", "Do not make any stopover in the cafeteria.", "G !cafeteria"),
    ("non_place", "Run an errand to the counselor's office.", "F counselor_office"),
    # ---------------- order (10, 1 ask)
    ("order", "Begin with the cafeteria, follow up with the library, and conclude in the art room.", "F(cafeteria & F(library & F art_room))"),
    ("order", "Your first stop is the gym; thereafter proceed to the teachers' lounge.", "F(gym & F teachers_lounge)"),
    ("order", "Your final destination is the principal's office; before that, swing by the health room.", "F(health_room & F principal_office)"),
    ("order", "Initiate your route from the music room, then lead on to the computer lab.", "F(music_room & F computer_lab)"),
    ("order", "After you have visited the yellow classroom, go to the blue classroom.", "F(class_yellow & F class_blue)"),
    ("order", "Go to the library, but first go to the science lab on the ground floor.", "F(lab_ground & F library)"),
    ("order", "Start at the art room, continue to the counselor's office, and end in the upstairs restroom.", "F(art_room & F(counselor_office & F restroom_upper))"),
    ("order", "Find yourself in the gym and thereafter head to the cafeteria.", "F(gym & F cafeteria)"),
    ("order", "First the music room, second the library, and last of all the health room.", "F(music_room & F(library & F health_room))"),
    ("order", "Begin in the lab, then finish in the cafeteria.", ASK),
    # ---------------- colloquial (10, 2 ask)
    ("colloquial", "yo go check out the gym then hit the lunchroom", "F(gym & F cafeteria)"),
    ("colloquial", "gotta swing by ms reyes's room real quick", "F art_room"),
    ("colloquial", "skip the pink restroom upstairs, just go to the library", "G !restroom_upper & F library"),
    ("colloquial", "can u pop over to the nurse's office", "F health_room"),
    ("colloquial", "no way you're going in the principal's office lol, go to the music room", "G !principal_office & F music_room"),
    ("colloquial", "hit up the big green lab downstairs then the computer lab", "F(lab_ground & F computer_lab)"),
    ("colloquial", "pls go to the blue classroom thx", "F class_blue"),
    ("colloquial", "ok so like go to the staff room and then the caf", "F(teachers_lounge & F cafeteria)"),
    ("colloquial", "go to the purple room pls", ASK),
    ("colloquial", "go to the bathroom real quick", ASK),
]
