"""Clipped words people say for the long words of institutional names: "chem" for "Department of Chemistry",
"admin" for "Sproul Hall (Administration)", "psych", "econ", "math", "peds", "ortho", "comp sci", "CS".

Campus and hospital maps name units in full ("Department of Psychology - Tolman Hall", "Orthopedic Surgery
Clinic"); people clip the long word. A clipping is English, not a property of one map, so it is a table of
common clippings (`CLIPPINGS`: clipped form -> the full words it stands for), and the grounding reads a said
word as the full word when the map has it (`full_word`). A clipping whose full words the map has in the
names of different places ("psych": Psychology and Psychiatry) is not read: the stem rule of
`matching.by_meaning` asks about them. Two-letter clippings ("CS", "PE", "OT") count only in upper case, so
"me", "it" and "or" stay words. Written from general knowledge; no map of the data sets was consulted.
"""

from __future__ import annotations

from collections.abc import Mapping

CLIPPINGS: dict[str, tuple[str, ...]] = {
    # departments and schools of a campus
    "admin": ("administration", "administrative"),
    "chem": ("chemistry", "chemical"),
    "biochem": ("biochemistry",),
    "bio": ("biology", "biological", "bioscience"),
    "psych": ("psychology", "psychiatry", "psychiatric"),
    "psy": ("psychology",),
    "econ": ("economics", "economic"),
    "math": ("mathematics", "mathematical"),
    "maths": ("mathematics",),
    "stat": ("statistics",),
    "stats": ("statistics",),
    "phys": ("physics", "physical"),
    "physio": ("physiotherapy", "physiology"),
    "poli": ("political", "politics"),
    "polisci": ("political",),
    "sci": ("science", "sciences"),
    "comp": ("computer", "computing"),
    "compsci": ("computer",),
    "cs": ("computer",),
    "engr": ("engineering",),
    "engg": ("engineering",),
    "eng": ("engineering", "english"),
    "engin": ("engineering",),
    "mech": ("mechanical",),
    "elec": ("electrical",),
    "civ": ("civil",),
    "aero": ("aerospace", "aeronautics", "aeronautical"),
    "astro": ("astronomy", "astrophysics"),
    "geo": ("geology", "geography", "geosciences"),
    "anthro": ("anthropology",),
    "soc": ("sociology",),
    "socio": ("sociology",),
    "philo": ("philosophy",),
    "phil": ("philosophy",),
    "hist": ("history",),
    "lit": ("literature",),
    "ling": ("linguistics",),
    "lang": ("languages", "language"),
    "journo": ("journalism",),
    "comm": ("communication", "communications"),
    "comms": ("communication", "communications"),
    "mktg": ("marketing",),
    "acct": ("accounting",),
    "fin": ("finance", "financial"),
    "biz": ("business",),
    "mgmt": ("management",),
    "ag": ("agriculture", "agricultural"),
    "hort": ("horticulture",),
    "enviro": ("environmental", "environment"),
    "env": ("environmental",),
    "kines": ("kinesiology",),
    "kin": ("kinesiology",),
    "nutri": ("nutrition",),
    "arch": ("architecture",),
    "archi": ("architecture",),
    "theo": ("theology",),
    "div": ("divinity",),
    "educ": ("education",),
    "pe": ("physical",),
    "rec": ("recreation", "recreational"),
    "intl": ("international",),
    "grad": ("graduate",),
    "undergrad": ("undergraduate",),
    "info": ("information",),
    "tech": ("technology", "technical"),
    "it": ("information",),
    "hr": ("human",),
    "ops": ("operations",),
    "maint": ("maintenance",),
    "facil": ("facilities",),
    "reg": ("registrar", "registration"),
    "lib": ("library",),
    "caf": ("cafeteria",),
    "dorm": ("dormitory",),
    "gym": ("gymnasium",),
    "uni": ("university",),
    "poly": ("polytechnic",),
    "dept": ("department",),
    "bldg": ("building",),
    "ctr": ("center",),
    "lab": ("laboratory", "laboratories"),
    "labs": ("laboratories",),
    # hospital units
    "peds": ("pediatrics", "pediatric", "paediatrics", "paediatric"),
    "paeds": ("paediatrics", "paediatric", "pediatrics", "pediatric"),
    "ortho": ("orthopedic", "orthopedics", "orthopaedic", "orthopaedics"),
    "neuro": ("neurology", "neuroscience", "neurosurgery", "neurological"),
    "derm": ("dermatology",),
    "onc": ("oncology",),
    "onco": ("oncology",),
    "cardio": ("cardiology", "cardiac", "cardiovascular"),
    "cath": ("catheterization", "catheterisation"),
    "gastro": ("gastroenterology", "gastrointestinal"),
    "rad": ("radiology",),
    "rads": ("radiology",),
    "gyn": ("gynecology", "gynaecology"),
    "obgyn": ("obstetrics",),
    "ob": ("obstetrics",),
    "ent": ("otolaryngology",),
    "ir": ("interventional",),
    "ot": ("occupational",),
    "pt": ("physical",),
    "rehab": ("rehabilitation",),
    "pharm": ("pharmacy", "pharmacology"),
    "pulm": ("pulmonary", "pulmonology"),
    "uro": ("urology",),
    "nephro": ("nephrology",),
    "endo": ("endocrinology", "endoscopy"),
    "ophtho": ("ophthalmology",),
    "ophthal": ("ophthalmology",),
    "anesth": ("anesthesia", "anesthesiology"),
    "anaesth": ("anaesthesia", "anaesthetics"),
    "heme": ("hematology",),
    "hemonc": ("hematology",),
    "peri": ("perioperative",),
    "periop": ("perioperative",),
    "preop": ("preoperative",),
    "postop": ("postoperative",),
    "med": ("medical", "medicine"),
    "meds": ("medication", "medications", "pharmacy"),
    "surg": ("surgery", "surgical"),
    "obs": ("obstetrics",),
    "vet": ("veterinary",),
    "vets": ("veterinary",),
}
_SHORT = 2  # a clipping of this many letters or fewer counts only when said in upper case


def full_word(word: str, raw: str, descriptors: Mapping[str, frozenset[str]]) -> str | None:
    """The map word `word` (a token's canonical form, written `raw`) is a clipping of, or None: the map
    must not have `word` itself, and the full words it has must all name the same places."""
    if word in descriptors or (len(word) <= _SHORT and not raw.isupper()):
        return None
    found = [full for full in CLIPPINGS.get(word, ()) if full in descriptors and full != word]
    if not found or len({descriptors[full] for full in found}) > 1:
        return None
    return found[0]
