"""blind5 pattern commands, typed by hand. P: (world, pattern, places in template-role order, n, text);
C: (world, label, parts, text), a part being (pattern, places[, n]) or a raw Spot formula.
"{key}" in a text is the place's exact full map name (filled in from the world tables below, so the full names
are spelled exactly as on the map); everything else is typed as written."""
D, H = "yerba_buena_block.yaml", "st_agnes_medical.yaml"

FULL = {
    # downtown
    "hotel": "Holiday Inn Express & Suites Downtown", "atm": "Wells Fargo ATM - 5th & Mission",
    "walg": "Walgreens #4410", "bb": "Blue Bottle (Mint Plaza)", "chip": "Chipotle #1187", "amc": "AMC Metreon 16",
    "hd": "The Home Depot, Store 6218", "tj": "Trader Joe's #236", "fedex": "FedEx Office #0172",
    "stm": "St. Mary's Medical Center", "usps": "USPS - Rincon Finance Station", "fire": "SFFD Engine Co. 13",
    "lib": "Lillian Okafor Branch", "eq": "Equinox Sports Club Downtown", "park": "Impark #118 (Mission & 4th)",
    "bn": "Barnes & Noble - Yerba Buena",
    # hospital
    "cath": "Cardiac Catheterization Lab (2 West)", "ed": "Emergency Department - Ambulance Bay",
    "rx": "Inpatient Pharmacy, Basement Level B1", "mri": "Diagnostic Imaging - MRI Suite 3",
    "nicu": "Neonatal Intensive Care Unit (NICU), 4 East", "pacu": "Post-Anesthesia Care Unit (PACU)",
    "caf": "Garden Terrace Cafeteria", "dock": "Building 7 - Loading Dock C",
    "chapel": "Interfaith Chapel & Meditation Room", "blood": "Blood Bank / Transfusion Services",
    "spec": "Clinical Laboratory - Specimen Receiving (Rm 1180)", "spd": "Central Sterile Processing (SPD)",
    "mag": "Conference Room Magnolia (Admin Wing 3F)", "gift": "Auxiliary Gift Shop",
    "heli": "Rooftop Helipad - Tower B", "dial": "Outpatient Dialysis Center, Suite 210",
}
ID = {
    "hotel": "holiday_inn", "atm": "wells_fargo", "walg": "walgreens", "bb": "blue_bottle", "chip": "chipotle",
    "amc": "amc_metreon", "hd": "home_depot", "tj": "trader_joes", "fedex": "fedex_office", "stm": "st_marys",
    "usps": "usps_rincon", "fire": "engine_13", "lib": "okafor_branch", "eq": "equinox", "park": "impark_118",
    "bn": "barnes_noble",
    "cath": "cath_lab", "ed": "emergency", "rx": "pharmacy", "mri": "mri_suite", "nicu": "nicu", "pacu": "pacu",
    "caf": "cafeteria", "dock": "loading_dock", "chapel": "chapel", "blood": "blood_bank", "spec": "specimen_lab",
    "spd": "sterile_processing", "mag": "magnolia", "gift": "gift_shop", "heli": "helipad", "dial": "dialysis",
}


def times_then(a, n, rest):
    """Visit a n separate times, then the places of rest in sequence."""
    def seq(p):
        return f"F({p[0]})" if len(p) == 1 else f"F({p[0]} & {seq(p[1:])})"
    def go(k):
        return f"F({a} & {seq(rest)})" if k == 1 else f"F({a} & F(!{a} & {go(k - 1)}))"
    return go(n)


_P = [
    # ---------------- visit
    (D, "visit", "walg fedex", None, "Please stop by {walg} and {fedex}."),
    (D, "visit", "bn chip usps", None, "I need you to get to {bn}, {chip}, and {usps} at some point — order doesn't matter."),
    (D, "visit", "walg atm", None, "swing by the pharmacy and the bank"),
    (D, "visit", "hotel eq lib fire", None, "Go find the hotel, the gym, the library and the fire station, whatever order suits you."),
    (H, "visit", "caf", None, "Visit {caf}."),
    (H, "visit", "spd blood gift", None, "Make sure {spd}, {blood} and {gift} all get a visit before the end of your shift."),
    (H, "visit", "nicu chapel", None, "could you check in on the NICU and the chapel"),
    (H, "visit", "dial heli mag pacu gift", None, "Head to dialysis, the helipad, Magnolia, the PACU and the gift shop, any order."),
    # ---------------- sequenced visit
    (D, "sequenced_visit", "amc tj", None, "Go to {amc}, then {tj}."),
    (D, "sequenced_visit", "lib hotel stm", None, "First {lib}. After that, {hotel}. Then finish at {stm}."),
    (D, "sequenced_visit", "bb walg park", None, "blue bottle -> walgreens -> impark"),
    (D, "sequenced_visit", "usps fedex", None, "Would you head to the post office and then, once that's done, to the copy shop?"),
    (H, "sequenced_visit", "dock spd cath", None, "Go to {dock}, then to {spd}, then to {cath}, in that order."),
    (H, "sequenced_visit", "ed mri", None, "Start at {ed}. Next, {mri}."),
    (H, "sequenced_visit", "rx nicu chapel", None, "um, go to the pharmacy, then the— uh, the NICU, and after that the chapel"),
    (H, "sequenced_visit", "blood spec", None, "Proceed to the blood bank and afterwards to specimen receiving."),
    # ---------------- ordered visit
    (D, "ordered_visit", "hd eq", None, "Visit {hd} and then {eq}, but don't set foot in {eq} before you've been to {hd}."),
    (D, "ordered_visit", "chip bb bn", None, "Reach {chip}, {bb} and {bn} in that sequence; none of them may be entered ahead of the one listed before it."),
    (D, "ordered_visit", "fire lib", None, "Go to the firehouse, then the library — and the library is off-limits until the firehouse is done."),
    (D, "ordered_visit", "amc tj fedex", None, "Rule: AMC before TJ's before FedEx. Don't enter a later one early."),
    (H, "ordered_visit", "heli ed", None, "Go to {heli} and then {ed}; do not enter {ed} until {heli} has been visited."),
    (H, "ordered_visit", "mag caf chapel", None, "I'd like you to visit {mag}, {caf} and {chapel}, in that order, making sure you never arrive at any of them before the one that precedes it in the list."),
    (H, "ordered_visit", "cath pacu", None, "Go to the PACU, but only after you've been to the cath lab."),
    (H, "ordered_visit", "spd dock rx mri", None, "Would you visit sterile processing, then the loading dock, then the pharmacy, then the MRI suite — without reaching any of them ahead of its turn?"),
    # ---------------- strictly ordered visit
    (D, "strictly_ordered_visit", "usps atm", None, "Visit {usps}, then {atm}, in strictly this order, each only once."),
    (D, "strictly_ordered_visit", "tj walg park", None, "Go to {tj}, {walg} and {park}, in exactly that order, entering each one only a single time."),
    (D, "strictly_ordered_visit", "atm chip amc", None, "Hit the ATM, then Chipotle, then the cinema — strictly in that order, and only once apiece."),
    (D, "strictly_ordered_visit", "hotel lib", None, "hotel then okafor branch, one visit each, strict order"),
    (H, "strictly_ordered_visit", "nicu gift", None, "Visit {nicu} and then {gift}, strictly in that order, going into each only once."),
    (H, "strictly_ordered_visit", "blood spec dial", None, "Your route: {blood}, then {spec}, then {dial}. Strict order, and no place entered twice."),
    (H, "strictly_ordered_visit", "ed mri", None, "Could you go to the ER, then imaging, each just once, in precisely that order?"),
    (H, "strictly_ordered_visit", "chapel caf heli spd", None, "chapel -> caf -> helipad -> SPD, strictly, once each"),
    # ---------------- fair visit
    (D, "fair_visit", "bb eq", None, "Visit {bb} and {eq}, and never return to one of them before you've been to the other."),
    (D, "fair_visit", "fire stm bn", None, "Go to {fire}, {stm} and {bn}, fairly: no repeat visit to any of them until the next one in the list (wrapping around to the first) has had its turn."),
    (D, "fair_visit", "bn park", None, "visit the bookstore and the parking lot, taking turns — don't go back to either one until you've hit the other"),
    (D, "fair_visit", "walg fedex usps", None, "Please visit Walgreens, FedEx and the post office evenly, so that you never revisit one before the next in that rotation."),
    (H, "fair_visit", "pacu rx", None, "Visit {pacu} and {rx}, alternating fairly — don't go back into one before visiting the other."),
    (H, "fair_visit", "mag dock heli", None, "Fair visit of {mag}, {dock} and {heli}: no returning to a place until the following one (and from the last, the first) has been visited."),
    (H, "fair_visit", "cath dial", None, "go see the cath lab and dialysis but take turns, no double visits to one before the other"),
    (H, "fair_visit", "gift blood caf", None, "Please visit the gift shop, the blood bank and the caf fairly, never going back to one of them before the next one in that cycle has been seen."),
    # ---------------- patrolling
    (D, "patrolling", "hd amc", None, "Keep visiting {hd} and {amc}, forever."),
    (D, "patrolling", "atm hotel chip tj", None, "Patrol {atm}, {hotel}, {chip} and {tj} continuously."),
    (D, "patrolling", "fire", None, "Never stop making rounds past the fire station."),
    (D, "patrolling", "eq lib bn", None, "ok so just keep cycling through equinox, the library and the bookstore, no end to it"),
    (H, "patrolling", "ed nicu", None, "Patrol {ed} and {nicu} indefinitely."),
    (H, "patrolling", "spd spec blood rx dock", None, "Standing order: {spd}, {spec}, {blood}, {rx} and {dock} must each be visited again and again, without end."),
    (H, "patrolling", "chapel", None, "keep going back to the chapel"),
    (H, "patrolling", "heli gift", None, "I'd like you to continuously patrol the helipad and, um, the cafeteria — no wait, the gift shop, over and over."),
    # ---------------- sequenced patrolling
    (D, "sequenced_patrolling", "usps walg", None, "Forever: go to {usps}, then {walg}, then repeat."),
    (D, "sequenced_patrolling", "park bb stm", None, "Patrol {park}, {bb} and {stm} in that sequence, over and over."),
    (D, "sequenced_patrolling", "hotel atm chip amc", None, "Loop forever: the hotel, then the ATM, then Chipotle, then the cinema."),
    (D, "sequenced_patrolling", "tj hd", None, "keep doing the grocery store then the hardware store, on repeat"),
    (H, "sequenced_patrolling", "cath mri", None, "Continuously go from {cath} to {mri}, again and again."),
    (H, "sequenced_patrolling", "caf mag chapel", None, "Run this circuit without end: {caf}, then {mag}, then {chapel}."),
    (H, "sequenced_patrolling", "ed dial blood", None, "Keep patrolling in sequence: the ER, dialysis, the blood bank."),
    (H, "sequenced_patrolling", "spd dock", None, "over and over: SPD then dock C"),
    # ---------------- ordered patrolling
    (D, "ordered_patrolling", "lib fire", None, "Patrol {lib} and {fire} in that order, forever, and never go to {fire} ahead of {lib}."),
    (D, "ordered_patrolling", "tj fedex bn", None, "Keep cycling {tj}, {fedex}, {bn} in exactly this order, never reaching a place before the one that comes before it in the cycle."),
    (D, "ordered_patrolling", "bb walg", None, "Patrol the coffee shop then the pharmacy, in order, and the pharmacy never gets visited before the coffee shop."),
    (D, "ordered_patrolling", "eq hotel stm park", None, "rounds in order: gym, hotel, St. Mary's, parking lot. no skipping ahead."),
    (H, "ordered_patrolling", "gift heli", None, "Patrol {gift} and then {heli}, in order, again and again; {heli} must never be visited before {gift}."),
    (H, "ordered_patrolling", "pacu nicu spec", None, "Keep visiting {pacu}, {nicu} and {spec} in this order forever, never entering a later one before an earlier one in each round."),
    (H, "ordered_patrolling", "caf chapel", None, "Make rounds through the cafeteria, then the chapel, in order, never the chapel ahead of the cafeteria."),
    (H, "ordered_patrolling", "cath mri rx", None, "patrol in order: cath lab, MRI, pharmacy. dont jump ahead"),
    # ---------------- strictly ordered patrolling
    (D, "strictly_ordered_patrolling", "amc chip", None, "Patrol {amc} and {chip} in strictly this order, each only once per round, forever."),
    (D, "strictly_ordered_patrolling", "walg usps atm", None, "Forever cycle through {walg}, {usps} and {atm}, strictly in this order, with exactly one visit to each per lap."),
    (D, "strictly_ordered_patrolling", "hd lib park", None, "Could you patrol Home Depot, then the library, then Impark, strictly in that order and without visiting any of them twice in one lap?"),
    (D, "strictly_ordered_patrolling", "bn fire", None, "strict order patrol, once each per loop: the bookstore, the firehouse"),
    (H, "strictly_ordered_patrolling", "blood rx", None, "Patrol {blood} then {rx}, strictly in this order, only once each per circuit, indefinitely."),
    (H, "strictly_ordered_patrolling", "dock spd mag caf", None, "Keep patrolling {dock}, {spd}, {mag} and {caf} in strictly that order, one visit to each per round, never ending."),
    (H, "strictly_ordered_patrolling", "nicu dial", None, "Strictly ordered patrol, one visit apiece per round: the NICU, then dialysis."),
    (H, "strictly_ordered_patrolling", "ed heli gift", None, "patrol the ER then the helipad then the gift shop, strict order, each once a lap, forever"),
    # ---------------- fair patrolling
    (D, "fair_patrolling", "eq bb", None, "Patrol {eq} and {bb} fairly: never go back to one before you've been to the other."),
    (D, "fair_patrolling", "hotel stm tj", None, "Keep visiting {hotel}, {stm} and {tj} forever, taking turns fairly so none of them is revisited before the next one in the rotation."),
    (D, "fair_patrolling", "fedex usps", None, "patrol fedex and the post office forever, strictly taking turns so neither gets two visits in a row"),
    (D, "fair_patrolling", "atm chip amc park", None, "Fair patrol of the ATM, Chipotle, the cinema and the parking lot: nobody gets a repeat visit until the next one in line has had one."),
    (H, "fair_patrolling", "chapel mri", None, "Patrol {chapel} and {mri} fairly, forever; don't revisit one of them until the other has been visited."),
    (H, "fair_patrolling", "spec cath pacu", None, "I'd like an endless, fair patrol of {spec}, {cath} and {pacu}: each place gets its next visit only after the one after it in this rotation has been visited."),
    (H, "fair_patrolling", "heli dock", None, "keep visiting the helipad and the loading dock fairly — no going back to either before the other"),
    (H, "fair_patrolling", "blood mag caf", None, "Patrol the blood bank, Magnolia and the caf in a fair rotation, without revisiting any of them ahead of the next in line."),
    # ---------------- past avoidance [avoided, lifts it]
    (D, "past_avoidance", "tj atm", None, "Don't go into {tj} until you've been to {atm}."),
    (D, "past_avoidance", "amc usps", None, "Stay out of {amc} until after you've visited {usps}."),
    (D, "past_avoidance", "chip atm", None, "no chipotle until you've stopped at the bank"),
    (D, "past_avoidance", "hotel walg", None, "You're not allowed in the hotel before you've gone to the pharmacy."),
    (H, "past_avoidance", "nicu rx", None, "Do not enter {nicu} until you have visited {rx}."),
    (H, "past_avoidance", "heli ed", None, "Avoid {heli} until you've been to {ed}."),
    (H, "past_avoidance", "cath spd", None, "keep out of the cath lab till you've been to sterile processing"),
    (H, "past_avoidance", "gift chapel", None, "Until you've stopped by the chapel, the gift shop is off-limits."),
    # ---------------- global avoidance
    (D, "global_avoidance", "stm", None, "Never enter {stm}."),
    (D, "global_avoidance", "park eq fire", None, "Under no circumstances should you go into {park}, {eq} or {fire}."),
    (D, "global_avoidance", "bn lib", None, "stay away from the bookstore and the library"),
    (D, "global_avoidance", "walg fedex tj", None, "Forbidden locations: Walgreens, the copy shop, TJ's."),
    (H, "global_avoidance", "mag spec", None, "Avoid {mag} and {spec} at all times."),
    (H, "global_avoidance", "pacu", None, "{pacu} is off-limits, always."),
    (H, "global_avoidance", "nicu pacu mri blood", None, "dont go in the NICU or the PACU or the MRI suite or the blood bank"),
    (H, "global_avoidance", "dial", None, "Please never set foot in dialysis."),
    # ---------------- future avoidance [trigger, avoided after it]
    (D, "future_avoidance", "hd bn", None, "Once you've been to {hd}, never enter {bn} after that."),
    (D, "future_avoidance", "lib hotel", None, "After visiting {lib}, you may no longer go into {hotel}."),
    (D, "future_avoidance", "eq bb", None, "once u hit the gym dont go to blue bottle after"),
    (D, "future_avoidance", "fire park", None, "If you ever reach the fire station, stay out of the parking lot from then on."),
    (H, "future_avoidance", "caf ed", None, "As soon as you've visited {caf}, {ed} is forbidden for the rest of the run."),
    (H, "future_avoidance", "dock cath", None, "Once {dock} has been visited, never go into {cath} afterwards."),
    (H, "future_avoidance", "blood gift", None, "after you've been to the blood bank, never go to the gift shop again"),
    (H, "future_avoidance", "chapel heli", None, "Rule: after the chapel, no more helipad."),
    # ---------------- at least N
    (D, "lower_restricted_avoidance", "chip", 3, "Visit {chip} at least three times."),
    (D, "lower_restricted_avoidance", "walg", 2, "Go to {walg} on at least two separate occasions."),
    (D, "lower_restricted_avoidance", "atm", 4, "hit the ATM at least 4 times"),
    (D, "lower_restricted_avoidance", "usps", 5, "Make no fewer than five separate trips to the post office."),
    (H, "lower_restricted_avoidance", "blood", 1, "Visit {blood} at least once."),
    (H, "lower_restricted_avoidance", "spd", 4, "{spd} needs at least four separate visits from you."),
    (H, "lower_restricted_avoidance", "caf", 2, "I want you in the cafeteria at least twice, leaving in between."),
    (H, "lower_restricted_avoidance", "mri", 3, "go to imaging three or more times"),
    # ---------------- at most N
    (D, "upper_restricted_avoidance", "amc", 2, "Visit {amc} at most twice."),
    (D, "upper_restricted_avoidance", "bb", 3, "Don't go to {bb} more than three times."),
    (D, "upper_restricted_avoidance", "hotel", 1, "the hotel: once at most."),
    (D, "upper_restricted_avoidance", "eq", 4, "you can go to equinox, but no more than 4 times"),
    (H, "upper_restricted_avoidance", "heli", 1, "Enter {heli} no more than once."),
    (H, "upper_restricted_avoidance", "gift", 5, "Limit your visits to {gift} to at most five."),
    (H, "upper_restricted_avoidance", "ed", 3, "Go into the ER at most three times, please."),
    (H, "upper_restricted_avoidance", "dock", 2, "max two trips to the loading dock"),
    # ---------------- exactly N
    (D, "exact_restricted_avoidance", "usps", 2, "Visit {usps} exactly twice."),
    (D, "exact_restricted_avoidance", "lib", 4, "Go to {lib} exactly four separate times — no more, no fewer."),
    (D, "exact_restricted_avoidance", "tj", 3, "exactly 3 visits to TJ's"),
    (D, "exact_restricted_avoidance", "park", 1, "Could you go to the parking lot exactly once?"),
    (H, "exact_restricted_avoidance", "chapel", 3, "Visit {chapel} exactly three times."),
    (H, "exact_restricted_avoidance", "nicu", 5, "I need exactly five separate visits to {nicu}."),
    (H, "exact_restricted_avoidance", "pacu", 2, "go to the PACU exactly two times"),
    (H, "exact_restricted_avoidance", "mag", 1, "Visit Magnolia precisely once, not more."),
    # ---------------- instantaneous reaction [trigger, response]
    (D, "instantaneous_reaction", "stm fire", None, "Whenever you are at {stm}, you must be at {fire} too."),
    (D, "instantaneous_reaction", "bn hd", None, "Any time you're in {bn}, be in {hd} at that same moment."),
    (D, "instantaneous_reaction", "amc tj", None, "if you're at the cinema, you should also be at the grocery store, right then"),
    (D, "instantaneous_reaction", "fedex walg", None, "Invariant: being at FedEx implies being at Walgreens."),
    (H, "instantaneous_reaction", "spec blood", None, "Whenever you find yourself at {spec}, you have to be at {blood} at the same time."),
    (H, "instantaneous_reaction", "dial mri", None, "Each time you are in {dial}, you must simultaneously be in {mri}."),
    (H, "instantaneous_reaction", "caf chapel", None, "whenever ur at the caf u have to be at the chapel too, same instant"),
    (H, "instantaneous_reaction", "heli ed", None, "Rule: at the helipad implies at the ER."),
    # ---------------- delayed reaction
    (D, "delayed_reaction", "eq bb", None, "Whenever you visit {eq}, go to {bb} at some point afterwards."),
    (D, "delayed_reaction", "hotel atm", None, "Every time you pass through {hotel}, you must eventually get to {atm}."),
    (D, "delayed_reaction", "chip walg", None, "make sure you get to the pharmacy at some point afterwards, any time you've been to chipotle"),
    (D, "delayed_reaction", "lib bn", None, "Any visit to the library must be followed, sooner or later, by a visit to the bookstore."),
    (H, "delayed_reaction", "rx pacu", None, "Whenever you go to {rx}, you must later go to {pacu}."),
    (H, "delayed_reaction", "cath spd", None, "Each time {cath} is visited, {spd} has to be visited eventually afterwards."),
    (H, "delayed_reaction", "gift nicu", None, "every time you're at the gift shop, head to the NICU at some point after"),
    (H, "delayed_reaction", "dock mag", None, "Rule: loading dock -> eventually Magnolia."),
    # ---------------- prompt reaction
    (D, "prompt_reaction", "park usps", None, "Whenever you are at {park}, go to {usps} immediately afterwards."),
    (D, "prompt_reaction", "tj chip", None, "As soon as you reach {tj}, your very next stop has to be {chip}."),
    (D, "prompt_reaction", "amc hd", None, "every time you're at the cinema go straight to home depot next"),
    (D, "prompt_reaction", "hotel stm", None, "Timing rule: the moment you're at the hotel, the next place must be St. Mary's."),
    (H, "prompt_reaction", "ed cath", None, "Whenever you're in {ed}, go to {cath} right after."),
    (H, "prompt_reaction", "mri nicu", None, "Each time you visit {mri}, the very next place you enter must be {nicu}."),
    (H, "prompt_reaction", "dial rx", None, "any time you're at dialysis, go directly to the pharmacy next"),
    (H, "prompt_reaction", "spd dock", None, "SPD -> immediately the loading dock, every time."),
    # ---------------- bound reaction
    (D, "bound_reaction", "lib fedex", None, "Be at {fedex} exactly when you are at {lib}."),
    (D, "bound_reaction", "walg eq", None, "You are in {walg} if and only if you are in {eq}."),
    (D, "bound_reaction", "atm eq", None, "the bank iff the gym"),
    (D, "bound_reaction", "bb usps", None, "Being at the coffee shop and being at the post office must always go together: one exactly when the other."),
    (H, "bound_reaction", "chapel gift", None, "You must be in {chapel} if and only if you're in {gift}."),
    (H, "bound_reaction", "heli dock", None, "Whenever you are at {heli} you must be at {dock}, and whenever you are at {dock} you must be at {heli}."),
    (H, "bound_reaction", "dial blood", None, "be at the blood bank exactly when you're at dialysis, and never otherwise"),
    (H, "bound_reaction", "cath pacu", None, "Invariant: cath lab <-> PACU."),
    # ---------------- bound delay
    (D, "bound_delay", "hd amc", None, "You are at {hd} exactly when your next stop is {amc}."),
    (D, "bound_delay", "fire stm", None, "Be at {fire} if and only if you go to {stm} at the very next step."),
    (D, "bound_delay", "atm hotel", None, "Timing rule: the ATM <-> next the hotel."),
    (D, "bound_delay", "park bn", None, "at the parking lot iff the next place is the bookstore"),
    (H, "bound_delay", "spec rx", None, "You may be at {spec} only when your next step is {rx}, and every time your next step is {rx}, you must be at {spec} right now."),
    (H, "bound_delay", "mag caf", None, "Being in {mag} holds exactly when the following step is {caf}."),
    (H, "bound_delay", "nicu chapel", None, "you're in the NICU exactly when the next place you go is the chapel"),
    (H, "bound_delay", "ed mri", None, "ER iff next the MRI suite"),
    # ---------------- wait [stay, until]
    (D, "wait", "hotel lib", None, "Stay at {hotel} until you go to {lib}."),
    (D, "wait", "bb fedex", None, "Remain inside {bb} until it's time to head to {fedex}."),
    (D, "wait", "fire stm", None, "wait at the fire station till you can go to the hospital"),
    (D, "wait", "tj chip", None, "Could you hang around Trader Joe's until you head over to Chipotle?"),
    (H, "wait", "dock spd", None, "Wait in {dock} until you go to {spd}."),
    (H, "wait", "ed heli", None, "Do not leave {ed} until you reach {heli}."),
    (H, "wait", "chapel caf", None, "stay put in the chapel until you're heading for the cafeteria"),
    (H, "wait", "blood cath", None, "Hold at the pharmacy — um, no, at the blood bank — until you go to the cath lab."),
]

_C = [
    # ---------------- downtown
    (D, "patrol + never enter", [("patrolling", "bb walg"), ("global_avoidance", "stm")],
     "Patrol {bb} and {walg}, and never enter {stm}."),
    (D, "patrol + never enter", [("patrolling", "eq lib"), ("global_avoidance", "park")],
     "keep circling between the gym and the, uh, the bookstore — no, the library — and don't ever go into the parking lot"),
    (D, "at_least_then_visit", ["TT atm 2 hotel"], "Hit the ATM twice, then go to the hotel."),
    (D, "at_least_then_visit", ["TT usps 3 fedex tj"], "Visit {usps} three times, then {fedex} and then {tj}."),
    (D, "patrol + delayed reaction", [("patrolling", "chip amc"), ("delayed_reaction", "amc tj")],
     "Keep patrolling Chipotle and the cinema, and whenever you're at the cinema, get to the grocery store at some point after."),
    (D, "sequence + avoid", [("sequenced_visit", "hd fire lib"), ("global_avoidance", "walg")],
     "Go to the hardware store, then the firehouse, then the library; stay out of Walgreens the whole time."),
    (D, "ordered visit + avoid", [("ordered_visit", "eq hotel"), ("global_avoidance", "amc")],
     "Visit {eq} and then {hotel}, not entering {hotel} before {eq}, and never go into {amc}."),
    (D, "wait + avoid", [("wait", "bb bn"), ("global_avoidance", "atm")],
     "Wait at blue bottle until you go to the bookstore, and don't go near the ATM."),
    (D, "exactly N + avoid", [("exact_restricted_avoidance", "stm", 2), ("global_avoidance", "fire")],
     "Go to St. Mary's exactly twice and never to the fire station."),
    (D, "past avoidance + sequence", [("past_avoidance", "usps atm"), ("sequenced_visit", "atm usps fedex")],
     "Don't enter the post office until you've been to the bank. Go to the bank, then the post office, then FedEx."),
    (D, "visit + future avoidance", [("visit", "lib tj"), ("future_avoidance", "tj chip")],
     "Visit {lib} and {tj}, and once you've been to {tj}, never enter {chip} after that."),
    (D, "past avoidance + patrol", [("past_avoidance", "eq walg"), ("past_avoidance", "hd walg"), ("patrolling", "eq hd")],
     "patrol equinox and home depot, but only after you've been to the pharmacy"),
    # ---------------- hospital
    (H, "fair patrol + avoid", [("fair_patrolling", "chapel caf"), ("global_avoidance", "mag")],
     "Patrol {chapel} and {caf} fairly, never revisiting one before the other, and never enter {mag}."),
    (H, "sequenced patrol + avoid", [("sequenced_patrolling", "ed cath"), ("global_avoidance", "heli")],
     "over and over: the ER, then the cath lab. never the helipad."),
    (H, "visit then patrol", [("visit", "rx blood"), ("patrolling", "nicu pacu")],
     "Visit the pharmacy and the blood bank, then patrol the NICU and the PACU."),
    (H, "visit then patrol + avoid", [("visit", "dock"), ("patrolling", "spd spec"), ("global_avoidance", "gift")],
     "Go to {dock} first. After that, keep visiting {spd} and {spec}. Never enter {gift}."),
    (H, "visit + patrol + avoid", [("visit", "dial"), ("patrolling", "chapel"), ("global_avoidance", "mri")],
     "go to dialysis, keep checking on the chapel, and stay out of the MRI suite"),
    (H, "at most N + visit", [("upper_restricted_avoidance", "gift", 2), ("visit", "mag")],
     "Go to the gift shop no more than twice, and make sure you visit Magnolia."),
    (H, "patrol + at least N", [("patrolling", "heli ed"), ("lower_restricted_avoidance", "blood", 3)],
     "Patrol {heli} and {ed}, and visit {blood} at least three times."),
    (H, "strict visit + avoid", [("strictly_ordered_visit", "spd dock"), ("global_avoidance", "cath")],
     "Visit SPD, then the loading dock, strictly in that order and only once each, and never go into the cath lab."),
    (H, "patrol + prompt reaction", [("patrolling", "nicu rx"), ("prompt_reaction", "rx pacu")],
     "keep patrolling the NICU and the pharmacy; whenever you're at the pharmacy, go straight to the PACU next"),
    (H, "delayed reaction + avoid", [("delayed_reaction", "mri dial"), ("global_avoidance", "nicu")],
     "Whenever you visit {mri}, go to {dial} at some point afterwards, and never enter {nicu}."),
    (H, "at_least_then_visit", ["TT caf 3 chapel"],
     "Go to the caf twice — wait, no, make it three times — then the chapel."),
    (H, "past avoidance + patrol", [("past_avoidance", "caf spd"), ("past_avoidance", "dock spd"), ("patrolling", "caf dock")],
     "Patrol the cafeteria and dock C, but only after you've been to sterile processing."),
]


def _ids(keys):
    return [ID[k] for k in keys.split()]


def _part(p):
    if isinstance(p, str):
        _, a, n, *rest = p.split()
        return times_then(ID[a], int(n), [ID[r] for r in rest])
    pat, keys, *n = p
    return (pat, _ids(keys), *n)


P = [(w, pat, _ids(keys), n, text.format_map(FULL)) for w, pat, keys, n, text in _P]
C = [(w, label, [_part(p) for p in parts], text.format_map(FULL)) for w, label, parts, text in _C]
