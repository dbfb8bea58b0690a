"""Write data/referring/kinds_brands.jsonl (calibration) and kinds_brands_check.jsonl (held-out).

    python data/referring/build_kind_brands.py

One record per phrase: a place named by its kind, a short form of a long institutional name or a brand's
nickname, on the maps of make_brand_worlds.py; gold `resolved` (the place a person means), `ask` (several
fit: the robot must offer them) or `unknown` (nothing on the map is one). The sentence around each phrase is
drawn, with a fixed seed, from frames in four styles. Both files were written before the session-9 lexicon
changes; the calibration maps' failures were read while changing it, the held-out maps' were not.
"""

from __future__ import annotations

import json
import random
from pathlib import Path

HERE = Path(__file__).resolve().parent
FRAMES = {
    "terse": ["go to {p}", "{P}.", "visit {p}", "{p} please", "head to {p}"],
    "polite": ["Could you take me to {p}, please?", "Would you mind heading over to {p}?",
               "Please go to {p} when you get a chance.", "Can you bring this to {p}?"],
    "verbose": ["Your task is to navigate to {p}; nothing else is needed.",
                "I need you to make your way over to {p} and wait for me there.",
                "When you're ready, the destination is {p}, so go there directly."],
    "colloquial": ["swing by {p} real quick", "yo head over to {p}", "can u hit up {p} for me",
                   "just roll over to {p} ok", "gotta get to {p} asap"],
}

R, A, U = "resolved", "ask", "unknown"
CALIBRATION = {
    "dayton_street_block": [
        ("the pharmacy", R, ["walgreens"]), ("the drugstore", R, ["walgreens"]), ("the gym", R, ["planet_fitness"]),
        ("the copy shop", R, ["fedex_office"]), ("the print shop", R, ["fedex_office"]),
        ("the shipping store", R, ["fedex_office"]), ("the hardware store", R, ["ace"]),
        ("the paint store", R, ["sherwin"]), ("the bookstore", R, ["booksamillion"]),
        ("the movie theater", R, ["amc"]), ("the cinema", R, ["amc"]), ("the coffee shop", R, ["dunkin"]),
        ("the donut place", R, ["dunkin"]), ("the burrito place", R, ["chipotle"]),
        ("the Mexican place", R, ["chipotle"]), ("the grocery store", R, ["trader_joes"]),
        ("the supermarket", R, ["trader_joes"]), ("the ATM", R, ["wells_atm"]),
        ("the bank", A, ["wells_atm", "bofa"]), ("the hotel", A, ["courtyard", "hilton_garden"]),
        ("the Marriott", R, ["courtyard"]), ("the gas station", R, ["chevron"]),
        ("the phone store", R, ["verizon"]), ("the parking garage", R, ["laz"]),
        ("the sub shop", R, ["jersey_mikes"]), ("the sandwich place", R, ["jersey_mikes"]),
        ("the burger joint", R, ["mcdonalds"]), ("Mickey D's", R, ["mcdonalds"]),
        ("the golden arches", R, ["mcdonalds"]), ("BofA", R, ["bofa"]), ("Dunkin Donuts", R, ["dunkin"]),
        ("the vitamin store", R, ["gnc"]), ("the beauty store", R, ["ulta"]), ("the barber", R, ["supercuts"]),
        ("the hair salon", R, ["supercuts"]), ("the clothing store", R, ["ross"]),
        ("the department store", R, ["target"]), ("the pet store", U, []), ("the laundromat", U, []),
        ("the post office", A, ["fedex_office"]), ("the Y", U, []), ("the pizza place", U, []),
        ("the park", U, []), ("the library", U, []),
    ],
    "bayside_university": [
        ("the rec center", R, ["rsf"]), ("the gym", R, ["rsf"]), ("admissions", R, ["admissions"]),
        ("the chem building", R, ["chemistry"]), ("chem", R, ["chemistry"]), ("the union", R, ["union"]),
        ("the student union", R, ["union"]), ("admin", R, ["sproul"]), ("the admin building", R, ["sproul"]),
        ("the library", R, ["doe"]), ("the engineering building", A, ["bechtel", "soda"]),
        ("the psych building", R, ["psychology"]), ("psych", R, ["psychology"]),
        ("the business school", R, ["haas"]), ("health services", R, ["tang"]),
        ("the health center", R, ["tang"]), ("the dining hall", R, ["crossroads"]),
        ("campus police", R, ["ucpd"]), ("the cops", R, ["ucpd"]), ("career services", R, ["career"]),
        ("financial aid", R, ["finaid"]), ("the registrar", R, ["registrar"]),
        ("the CS building", R, ["soda"]), ("comp sci", R, ["soda"]), ("the math building", R, ["evans"]),
        ("math", R, ["evans"]), ("the theater", R, ["greek"]), ("the stadium", R, ["stadium"]),
        ("the bookstore", R, ["student_store"]), ("I-House", R, ["ihouse"]), ("the music building", R, ["music"]),
        ("the bio building", R, ["biology"]), ("econ", R, ["economics"]), ("the parking office", R, ["parking"]),
        ("the pool", U, []), ("the art museum", U, []),
    ],
    "mercy_general": [
        ("the ER", A, ["adult_ed", "peds_ed"]), ("the adult ER", R, ["adult_ed"]),
        ("the pediatric ER", R, ["peds_ed"]), ("the peds ER", R, ["peds_ed"]), ("the ED", A, ["adult_ed", "peds_ed"]),
        ("the cath lab", R, ["cath_lab"]), ("the ICU", A, ["micu", "nicu"]), ("the MICU", R, ["micu"]),
        ("the NICU", R, ["nicu"]), ("PT", R, ["pt_rehab"]), ("rehab", R, ["pt_rehab"]),
        ("physical therapy", R, ["pt_rehab"]), ("the OR", R, ["main_or"]), ("surgery", R, ["main_or"]),
        ("admitting", R, ["admitting"]), ("admissions", R, ["admitting"]), ("registration", R, ["admitting"]),
        ("X-ray", R, ["imaging"]), ("radiology", R, ["imaging"]), ("imaging", R, ["imaging"]),
        ("the pharmacy", R, ["outpatient_rx"]), ("L&D", R, ["l_and_d"]), ("labor and delivery", R, ["l_and_d"]),
        ("maternity", R, ["l_and_d"]), ("the gift shop", R, ["gift_shop"]), ("the cafeteria", R, ["cafeteria"]),
        ("admin", R, ["admin"]), ("administration", R, ["admin"]), ("the chapel", R, ["chapel"]),
        ("the sleep lab", R, ["sleep_center"]), ("chemo", R, ["infusion"]), ("the infusion center", R, ["infusion"]),
        ("the lobby", R, ["lobby"]), ("the parking garage", R, ["garage_b"]), ("the blood bank", R, ["blood_bank"]),
        ("GI", R, ["endoscopy"]), ("endoscopy", R, ["endoscopy"]), ("dialysis", R, ["dialysis"]),
        ("medical records", R, ["medical_records"]), ("security", R, ["security"]), ("the morgue", U, []),
    ],
}
HELD_OUT = {
    "st_brendan_regional": [
        ("the ER", R, ["ed"]), ("the ED", R, ["ed"]), ("the ICU", R, ["icu"]), ("the SICU", R, ["icu"]),
        ("the CCU", R, ["ccu"]), ("PACU", R, ["pacu"]), ("recovery", R, ["pacu"]), ("ortho", R, ["ortho"]),
        ("neuro", R, ["neuro"]), ("derm", R, ["derm"]), ("peds", R, ["peds"]), ("OB/GYN", R, ["ob"]),
        ("the OB clinic", R, ["ob"]), ("ENT", R, ["ent"]), ("IR", R, ["ir"]), ("the MRI", R, ["mri"]),
        ("the lab", R, ["lab"]), ("the pharmacy", R, ["rx"]), ("OT", R, ["ot"]), ("wound care", R, ["wound"]),
        ("the cafe", R, ["cafe"]), ("the gift shop", R, ["gift"]), ("registration", R, ["registration"]),
        ("medical records", R, ["records"]), ("the chapel", R, ["chapel"]), ("the NICU", U, []),
        ("the cath lab", U, []), ("dialysis", U, []),
    ],
    "kingsway_high_street": [
        ("the hotel", A, ["premier_inn", "travelodge"]), ("the bank", A, ["natwest", "hsbc"]),
        ("the chemist", R, ["boots"]), ("the pharmacy", R, ["boots"]), ("the bakery", R, ["greggs"]),
        ("the sandwich shop", R, ["pret"]), ("the coffee shop", R, ["costa"]),
        ("the supermarket", A, ["tesco_express", "sainsburys", "mands"]), ("the DIY shop", R, ["screwfix"]),
        ("the bookshop", R, ["waterstones"]), ("the cinema", R, ["vue"]), ("the pictures", R, ["vue"]),
        ("the gym", R, ["puregym"]), ("the opticians", R, ["specsavers"]), ("the chicken place", R, ["nandos"]),
        ("the noodle bar", R, ["wagamama"]), ("the car park", R, ["ncp"]), ("the post office", R, ["post_office"]),
        ("the phone shop", R, ["ee"]), ("the pub", R, ["wetherspoon"]), ("Spoons", R, ["wetherspoon"]),
        ("Maccies", U, []), ("Marks and Sparks", R, ["mands"]), ("the cash machine", A, ["natwest", "hsbc"]),
        ("the petrol station", U, []), ("the launderette", U, []), ("the dentist", U, []),
    ],
    "pinecrest_airport": [
        ("the newsstand", R, ["hudson"]), ("the coffee shop", R, ["starbucks"]),
        ("the lounge", A, ["sky_club", "centurion"]), ("security", R, ["tsa_a"]),
        ("the rental car counter", A, ["hertz", "enterprise"]), ("the pretzel place", R, ["auntie_annes"]),
        ("the chicken place", R, ["popeyes"]), ("the burger place", R, ["shake_shack"]),
        ("the electronics store", A, ["brookstone", "inmotion"]), ("the hotel", R, ["marriott"]),
        ("the ticket counter", R, ["spirit_counter"]), ("baggage claim", R, ["baggage_1"]),
        ("the Uber pickup", R, ["uber_zone"]), ("the parking lot", R, ["economy_lot"]),
        ("the lactation room", R, ["mother"]), ("the spa", R, ["xpresspa"]), ("the ATM", R, ["chase_atm"]),
        ("the pharmacy", U, []), ("the gym", U, []), ("the chapel", U, []),
    ],
    "lakeside_mall": [
        ("the department store", A, ["macys", "jcpenney"]), ("the Apple store", R, ["apple"]),
        ("the electronics store", A, ["apple", "best_buy"]), ("the video game store", R, ["gamestop"]),
        ("the shoe store", R, ["foot_locker"]), ("the makeup store", R, ["sephora"]),
        ("the jewelry store", A, ["pandora", "kay"]), ("the toy store", R, ["build_a_bear"]),
        ("the eye doctor", R, ["lenscrafters"]), ("the pretzel stand", R, ["auntie_annes"]),
        ("the Chinese place", R, ["panda"]), ("the pizza place", R, ["sbarro"]),
        ("the chicken place", R, ["chick_fil_a"]), ("the cinnamon roll place", R, ["cinnabon"]),
        ("the movie theater", R, ["regal"]), ("the sporting goods store", R, ["dicks"]),
        ("the sports store", R, ["dicks"]), ("the phone store", A, ["tmobile", "att"]),
        ("the bookstore", R, ["barnes"]), ("the brewery", R, ["bjs"]), ("the food court", R, ["food_court"]),
        ("Penney's", R, ["jcpenney"]), ("Dick's", R, ["dicks"]), ("the pharmacy", U, []),
        ("the grocery store", U, []),
    ],
}


def records(maps: dict, rng: random.Random) -> list[dict]:
    out = []
    styles = list(FRAMES)
    for world, items in maps.items():
        for k, (phrase, status, regions) in enumerate(items, 1):
            style = styles[(k + len(world)) % len(styles)]
            frame = rng.choice(FRAMES[style])
            text = frame.replace("{p}", phrase).replace("{P}", phrase[:1].upper() + phrase[1:])
            gold = {"status": status}
            if status == R:
                gold["regions"] = regions
            elif status == A:
                gold["offers"] = regions
            form = "kind" if phrase.lower().startswith("the ") else "short"
            out.append({"id": f"kinds_brands.{world}.{k}", "world": world, "style": style, "kind": "kind_noun",
                        "form": form, "phrase": phrase, "text": text, "mention": gold})
    return out


def main() -> None:
    rng = random.Random(9)
    for name, maps in (("kinds_brands.jsonl", CALIBRATION), ("kinds_brands_check.jsonl", HELD_OUT)):
        lines = [json.dumps(r, ensure_ascii=False) for r in records(maps, rng)]
        (HERE / name).write_text("\n".join(lines) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
