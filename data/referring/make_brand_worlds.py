"""Write the brand-block, high-street, airport, mall and hospital maps of the kind benchmark (data/referring/worlds/).

    python data/referring/make_brand_worlds.py

Names are written as mapping services give them (brand, branch, store number, street), with no aliases and no
`type`: people name these places by what they are ("the pharmacy", "the gym") or by a brand's nickname.
Each map is a row-major grid of 6 m boxes; the regions and their names are the data, the layout is not.
Written for session 9 before the lexicon was extended (docs/grounding.md, "Places named by their kind").
"""

from __future__ import annotations

from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent / "worlds"
SIDE = 6
PER_ROW = 6

WORLDS: dict[str, tuple[str, list[tuple[str, str]]]] = {
    "dayton_street_block": ("A US downtown block of chain stores, names as a mapping service gives them.", [
        ("courtyard", "Courtyard by Marriott Dayton Street"),
        ("hilton_garden", "Hilton Garden Inn Downtown - 5th Ave"),
        ("wells_atm", "Wells Fargo ATM - Dayton & 5th"),
        ("walgreens", "Walgreens #04471"),
        ("dunkin", "Dunkin' - 5th St"),
        ("chipotle", "Chipotle - Dayton St."),
        ("amc", "AMC Dayton 12"),
        ("ace", "Ace - Dayton Street #1182"),
        ("trader_joes", "Trader Joe's #552"),
        ("fedex_office", "FedEx Office #2231"),
        ("planet_fitness", "Planet Fitness - Downtown Dayton"),
        ("laz", "LAZ - 5th Street Garage"),
        ("booksamillion", "Books-A-Million #310"),
        ("verizon", "Verizon - Cellular Sales"),
        ("chevron", "Chevron #90211"),
        ("target", "Target - Dayton Downtown"),
        ("mcdonalds", "McDonald's - 5th & Dayton"),
        ("jersey_mikes", "Jersey Mike's - Dayton St"),
        ("sherwin", "Sherwin-Williams Paint Store #3391"),
        ("gnc", "GNC - Dayton Street"),
        ("ulta", "Ulta Beauty"),
        ("supercuts", "Supercuts - Dayton"),
        ("bofa", "Bank of America Financial Center"),
        ("ross", "Ross Dress for Less"),
    ]),
    "mercy_general": ("A teaching hospital whose units have long institutional names.", [
        ("adult_ed", "Emergency Department - Adult (Level I Trauma)"),
        ("peds_ed", "Pediatric Emergency Department"),
        ("cath_lab", "Cardiac Catheterization Laboratory"),
        ("micu", "Medical Intensive Care Unit"),
        ("nicu", "Neonatal Intensive Care Unit - Level III"),
        ("pt_rehab", "Department of Physical Therapy & Rehabilitation Services"),
        ("main_or", "Main Operating Rooms - Perioperative Services"),
        ("admitting", "Patient Admitting & Registration"),
        ("imaging", "Department of Diagnostic Imaging"),
        ("outpatient_rx", "Outpatient Pharmacy - Tower B"),
        ("gift_shop", "Auxiliary Gift Shop"),
        ("cafeteria", "Mercy Bistro Cafeteria"),
        ("l_and_d", "Labor & Delivery Unit - 4 West"),
        ("sleep_center", "Sleep Disorders Center"),
        ("infusion", "Outpatient Infusion Center"),
        ("admin", "Hospital Administration Offices"),
        ("chapel", "Interfaith Chapel"),
        ("garage_b", "Visitor Parking Garage B"),
        ("lobby", "Main Lobby - Pavilion Entrance"),
        ("blood_bank", "Blood Bank & Transfusion Services"),
        ("endoscopy", "Gastroenterology & Endoscopy Suite"),
        ("dialysis", "Outpatient Hemodialysis Unit"),
        ("medical_records", "Health Information Management"),
        ("security", "Department of Public Safety - Dispatch"),
    ]),
    "bayside_university": ("A university campus whose buildings and offices have long institutional names.", [
        ("rsf", "Recreational Sports Facility"),
        ("admissions", "Office of Undergraduate Admissions"),
        ("chemistry", "Department of Chemistry - Hildebrand Hall"),
        ("union", "Martin Luther King Jr. Student Union"),
        ("sproul", "Sproul Hall (Administration)"),
        ("doe", "Doe Memorial Library"),
        ("bechtel", "Bechtel Engineering Center"),
        ("psychology", "Department of Psychology - Tolman Hall"),
        ("haas", "Haas School of Business"),
        ("tang", "University Health Services - Tang Center"),
        ("crossroads", "Crossroads Residential Dining"),
        ("ucpd", "University Police Department"),
        ("career", "Career Center"),
        ("finaid", "Financial Aid & Scholarships Office"),
        ("registrar", "Office of the Registrar"),
        ("soda", "Soda Hall - Electrical Engineering & Computer Sciences"),
        ("evans", "Evans Hall - Department of Mathematics"),
        ("greek", "Hearst Greek Theatre"),
        ("stadium", "California Memorial Stadium"),
        ("student_store", "Cal Student Store"),
        ("ihouse", "International House"),
        ("music", "Department of Music - Morrison Hall"),
        ("biology", "Valley Life Sciences Building"),
        ("economics", "Department of Economics - Evans Annex"),
        ("parking", "Parking & Transportation Office"),
    ]),
    "st_brendan_regional": ("A regional hospital whose units have long institutional names.", [
        ("ed", "Emergency Department"),
        ("icu", "Surgical Intensive Care Unit"),
        ("ccu", "Coronary Care Unit"),
        ("pacu", "Post-Anesthesia Care Unit"),
        ("ortho", "Orthopedic Surgery Clinic"),
        ("neuro", "Neurology & Neurosurgery"),
        ("derm", "Dermatology Associates"),
        ("peds", "Pediatrics Unit - 3 North"),
        ("ob", "Obstetrics & Gynecology Clinic"),
        ("ent", "Otolaryngology (Ear, Nose & Throat)"),
        ("ir", "Interventional Radiology Suite"),
        ("mri", "MRI Center"),
        ("lab", "Clinical Laboratory - Specimen Drop-off"),
        ("rx", "Inpatient Pharmacy"),
        ("ot", "Occupational Therapy"),
        ("wound", "Wound Care Center"),
        ("cafe", "Courtyard Cafe"),
        ("gift", "Volunteer Gift Shop"),
        ("registration", "Patient Registration - Main Building"),
        ("records", "Medical Records Department"),
        ("volunteer", "Volunteer Services Office"),
        ("chapel", "Pastoral Care & Chapel"),
    ]),
    "kingsway_high_street": ("A British high street of chain shops, names as a mapping service gives them.", [
        ("premier_inn", "Premier Inn London Kingsway"),
        ("travelodge", "Travelodge Kingsway Central"),
        ("natwest", "NatWest - Kingsway"),
        ("hsbc", "HSBC UK Kingsway"),
        ("boots", "Boots - 45 Kingsway"),
        ("pret", "Pret A Manger - Kingsway"),
        ("greggs", "Greggs"),
        ("costa", "Costa - Holborn"),
        ("tesco_express", "Tesco Express - Kingsway"),
        ("sainsburys", "Sainsbury's Local"),
        ("screwfix", "Screwfix Holborn"),
        ("waterstones", "Waterstones Kingsway"),
        ("vue", "Vue West End"),
        ("puregym", "PureGym London Holborn"),
        ("specsavers", "Specsavers - Kingsway"),
        ("nandos", "Nando's Holborn"),
        ("wagamama", "wagamama kingsway"),
        ("ncp", "NCP Car Park London Kingsway"),
        ("post_office", "Kingsway Post Office"),
        ("ee", "EE - Kingsway"),
        ("superdrug", "Superdrug"),
        ("timpson", "Timpson"),
        ("wetherspoon", "The Shakespeare's Head - JD Wetherspoon"),
        ("mands", "M&S Simply Food - Holborn"),
    ]),
    "pinecrest_airport": ("An airport terminal of concessions, lounges and counters with brand names.", [
        ("hudson", "Hudson - Concourse A"),
        ("starbucks", "Starbucks - Gate A12"),
        ("sky_club", "Delta Sky Club - Concourse A"),
        ("centurion", "The Centurion Lounge"),
        ("tsa_a", "TSA Checkpoint A"),
        ("hertz", "Hertz - Rental Car Center"),
        ("enterprise", "Enterprise - Rental Car Center"),
        ("auntie_annes", "Auntie Anne's - Concourse B"),
        ("chilis", "Chili's Too - Gate B4"),
        ("popeyes", "Popeyes Louisiana Kitchen - Concourse B"),
        ("brookstone", "Brookstone"),
        ("inmotion", "InMotion Entertainment"),
        ("marriott", "Pinecrest Airport Marriott"),
        ("spirit_counter", "Spirit Airlines Ticket Counter"),
        ("baggage_1", "Baggage Claim 1"),
        ("uber_zone", "Rideshare Pickup - Level 1"),
        ("economy_lot", "Economy Lot C"),
        ("mother", "Mamava Lactation Pod"),
        ("xpresspa", "XpresSpa - Concourse A"),
        ("chase_atm", "Chase ATM - Ticketing Level"),
        ("usb", "Travelex Currency Exchange"),
        ("shake_shack", "Shake Shack - Concourse B"),
    ]),
    "lakeside_mall": ("A shopping mall of national chains and a food court.", [
        ("macys", "Macy's"),
        ("jcpenney", "JCPenney"),
        ("apple", "Apple Lakeside"),
        ("best_buy", "Best Buy Mobile"),
        ("gamestop", "GameStop"),
        ("foot_locker", "Foot Locker"),
        ("hm", "H&M"),
        ("sephora", "Sephora"),
        ("bath_body", "Bath & Body Works"),
        ("pandora", "Pandora"),
        ("claires", "Claire's"),
        ("build_a_bear", "Build-A-Bear Workshop"),
        ("lenscrafters", "LensCrafters"),
        ("auntie_annes", "Auntie Anne's"),
        ("panda", "Panda Express"),
        ("sbarro", "Sbarro"),
        ("chick_fil_a", "Chick-fil-A"),
        ("cinnabon", "Cinnabon"),
        ("regal", "Regal Lakeside"),
        ("dicks", "DICK'S Sporting Goods"),
        ("tmobile", "T-Mobile"),
        ("att", "AT&T"),
        ("barnes", "Barnes & Noble"),
        ("kay", "Kay Jewelers"),
        ("bjs", "BJ's Restaurant & Brewhouse"),
        ("food_court", "Lakeside Dining Pavilion"),
    ]),
}


def world(name: str, description: str, regions: list[tuple[str, str]]) -> dict:
    rows = (len(regions) + PER_ROW - 1) // PER_ROW
    out = []
    for k, (rid, label) in enumerate(regions):
        x, y = (k % PER_ROW) * SIDE, (k // PER_ROW) * SIDE
        out.append({"id": rid, "name": label, "shape": {"box": [[x, y], [x + SIDE, y + SIDE]]}})
    return {"name": name.replace("_", " "), "description": description,
            "bounds": [[0, 0], [PER_ROW * SIDE, rows * SIDE]], "start": regions[0][0], "regions": out}


def main() -> None:
    for name, (description, regions) in WORLDS.items():
        text = yaml.safe_dump(world(name, description, regions), sort_keys=False, allow_unicode=True)
        (HERE / f"{name}.yaml").write_text(f"# {description}\n# Written by data/referring/make_brand_worlds.py.\n"
                                           + text, encoding="utf-8")


if __name__ == "__main__":
    main()
