"""blind6 pattern commands, hand-written. P: (world, pattern, places in role order, n, text);
C: (world, label, parts, text) where a part is (pattern, places[, n]) or a raw Spot formula.
A `{id}` in a text is replaced by that place's exact full map name."""
import sys, pathlib
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
from make_worlds import AIRPORT, CITY  # noqa: E402

FW, AT = "fenwick_heights.yaml", "lindqvist_terminal_c.yaml"
NAMES = dict(CITY) | dict(AIRPORT)


def times_then(a, n, b):
    """visit a n times (leaving in between), then b"""
    f = f"F({b})"
    for i in range(n):
        f = f"F({a} & {f})" if i == 0 else f"F({a} & F(!{a} & {f}))"
    return f


def _fill(t):
    return t.format(**NAMES)


_P = [
 # visit
 (FW, "visit", ["rosas", "greenleaf"], None, "Stop by {rosas} and {greenleaf}."),
 (FW, "visit", ["kwik_fuel", "lucky_seven", "st_brendans"], None, "The robot should visit {kwik_fuel}, {lucky_seven} and {st_brendans} at some point, any order is fine."),
 (FW, "visit", ["hundred_oaks", "pine_hollow_lib"], None, "swing past the dog run and the library sometime today"),
 (FW, "visit", ["two_rivers_vet", "dollar_mart", "bus_stop", "kings_boxing"], None, "Could you get to the vet, Dollar-Mart, the bus stop, and King's? Order doesn't matter."),
 (AT, "visit", ["food_court", "info_desk"], None, "Please make your way to {food_court} and also to {info_desk}."),
 (AT, "visit", ["first_aid", "customs", "cargo_4"], None, "Go to {first_aid}, {customs}, and {cargo_4}; whichever order suits you."),
 (AT, "visit", ["lost_found", "duty_free"], None, "hit lost and found and duty free"),
 (AT, "visit", ["fuel_farm", "rental_return", "tsa_checkpoint"], None, "I need you to check on the fuel farm, rental car return and security at some point during your shift."),
 # sequenced_visit
 (FW, "sequenced_visit", ["ps_118", "three_sisters"], None, "Go to {ps_118}, then to {three_sisters}."),
 (FW, "sequenced_visit", ["oakmont", "harbor_fcu", "station_9"], None, "First {oakmont}. After that {harbor_fcu}. Finally {station_9}."),
 (FW, "sequenced_visit", ["lucky_seven", "rosas"], None, "laundromat first, then rosa's"),
 (FW, "sequenced_visit", ["st_brendans", "hundred_oaks", "kwik_fuel"], None, "The robot should head to the church, then on to the park, and after that to the gas station."),
 (AT, "sequenced_visit", ["baggage_claim", "ground_transport"], None, "Visit {baggage_claim} and afterwards {ground_transport}."),
 (AT, "sequenced_visit", ["gate_c14", "skyline_lounge", "food_court"], None, "{gate_c14} -> {skyline_lounge} -> {food_court}"),
 (AT, "sequenced_visit", ["customs", "info_desk"], None, "Would you go through customs and then on to the info desk, please?"),
 (AT, "sequenced_visit", ["cargo_4", "fuel_farm", "aocc"], None, "Start at cargo, continue to the fuel farm, and end up at ops."),
 # ordered_visit
 (FW, "ordered_visit", ["greenleaf", "two_rivers_vet"], None, "Visit {greenleaf} and then {two_rivers_vet}, and do not go to {two_rivers_vet} before {greenleaf}."),
 (FW, "ordered_visit", ["bus_stop", "dollar_mart", "pine_hollow_lib"], None, "Go to {bus_stop}, {dollar_mart} and {pine_hollow_lib} in exactly that order; none of them may be reached ahead of the one listed before it."),
 (FW, "ordered_visit", ["kings_boxing", "three_sisters"], None, "Hit King's and then the bakery, but the bakery must not come first."),
 (FW, "ordered_visit", ["station_9", "oakmont", "rosas"], None, "fire station, then the Oakmont, then the taqueria. dont reach any of them out of order"),
 (AT, "ordered_visit", ["duty_free", "gate_c14"], None, "Go to {duty_free} and then to {gate_c14}, never reaching {gate_c14} first."),
 (AT, "ordered_visit", ["tsa_checkpoint", "skyline_lounge", "gate_c14"], None, "The robot should visit {tsa_checkpoint}, then {skyline_lounge}, then {gate_c14}, and must not enter a later one before an earlier one."),
 (AT, "ordered_visit", ["nursing_room", "first_aid"], None, "Check the mothers' room and after it first aid. Don't go into first aid before the mothers' room."),
 (AT, "ordered_visit", ["rental_return", "ground_transport", "lost_found"], None, "Rental car return, then ground transportation, then lost and found, in this order, with no skipping ahead."),
 # strictly_ordered_visit
 (FW, "strictly_ordered_visit", ["pine_hollow_lib", "ps_118"], None, "Visit {pine_hollow_lib} and then {ps_118}; do not go to {ps_118} first, and go to {pine_hollow_lib} only once before {ps_118}."),
 (FW, "strictly_ordered_visit", ["dollar_mart", "kwik_fuel", "harbor_fcu"], None, "Go to {dollar_mart}, then {kwik_fuel}, then {harbor_fcu}, in strict order: no place before the previous one, and no return to a place before moving on to the next."),
 (FW, "strictly_ordered_visit", ["three_sisters", "lucky_seven"], None, "Bakery then laundromat. Only one trip to the bakery before the laundromat, and the laundromat not before the bakery."),
 (FW, "strictly_ordered_visit", ["hundred_oaks", "st_brendans", "station_9"], None, "Please go to Hundred Oaks, St. Brendan's and Station 9 in that order, each reached before the next and visited a single time before you move on."),
 (AT, "strictly_ordered_visit", ["info_desk", "lost_found"], None, "Go to {info_desk}, then {lost_found}. Do not visit {lost_found} before {info_desk}, and visit {info_desk} just once before {lost_found}."),
 (AT, "strictly_ordered_visit", ["aocc", "cargo_4", "fuel_farm"], None, "Strict order: {aocc}, {cargo_4}, {fuel_farm}. Never arrive somewhere early and never go back to a place before the next one."),
 (AT, "strictly_ordered_visit", ["food_court", "nursing_room"], None, "food court then nursing room, strictly - no second trip to the food court before the nursing room, nursing room never first"),
 (AT, "strictly_ordered_visit", ["baggage_claim", "customs", "rental_return"], None, "The robot is to visit baggage claim, then customs, then the rental car return, strictly in sequence, entering each one only once before heading to the next."),
 # fair_visit
 (FW, "fair_visit", ["rosas", "kings_boxing"], None, "Visit {rosas} and {kings_boxing}, and never return to one of them without having been to the other in between."),
 (FW, "fair_visit", ["oakmont", "greenleaf", "bus_stop"], None, "Go to {oakmont}, {greenleaf} and {bus_stop}, and be fair: after visiting one, don't go back to it until you've been to the next."),
 (FW, "fair_visit", ["two_rivers_vet", "pine_hollow_lib"], None, "Get to the vet and the library, alternating fairly - no going to either twice in a row."),
 (FW, "fair_visit", ["dollar_mart", "st_brendans", "three_sisters"], None, "Take in Dollar-Mart, the church and Three Sisters, giving them equal turns: don't revisit any of the three before the next one has had its visit."),
 (AT, "fair_visit", ["skyline_lounge", "duty_free"], None, "Visit {skyline_lounge} and {duty_free} fairly: do not visit either one a second time until the other has been visited."),
 (AT, "fair_visit", ["gate_c14", "first_aid", "info_desk"], None, "Could you visit {gate_c14}, {first_aid} and {info_desk}, taking them in turn so that none gets a repeat visit before the one after it?"),
 (AT, "fair_visit", ["ground_transport", "baggage_claim"], None, "taxi stand and baggage claim, take turns, don't double up on either"),
 (AT, "fair_visit", ["tsa_checkpoint", "cargo_4", "lost_found"], None, "The robot should visit TSA, Building 4 and lost and found, fairly, without going back to one before it has been to the next."),
 # patrolling
 (FW, "patrolling", ["harbor_fcu", "station_9"], None, "Keep patrolling {harbor_fcu} and {station_9}."),
 (FW, "patrolling", ["ps_118", "hundred_oaks", "lucky_seven"], None, "The robot should visit {ps_118}, {hundred_oaks}, and {lucky_seven} again and again, forever."),
 (FW, "patrolling", ["kwik_fuel", "dollar_mart"], None, "patrol the gas station and dollar-mart indefinitely"),
 (FW, "patrolling", ["three_sisters", "rosas", "two_rivers_vet", "greenleaf"], None, "Keep an eye on the bakery, the taqueria, the vet and the drugstore: go by each of them over and over, with no end."),
 (AT, "patrolling", ["aocc", "fuel_farm"], None, "Patrol {aocc} and {fuel_farm} continuously."),
 (AT, "patrolling", ["food_court", "gate_c14", "customs"], None, "Please keep returning to {food_court}, {gate_c14} and {customs} for as long as you run."),
 (AT, "patrolling", ["skyline_lounge", "rental_return"], None, "Would you patrol the lounge and rental car return, please, and keep at it?"),
 (AT, "patrolling", ["nursing_room", "first_aid", "lost_found"], None, "Round after round, check the nursing room, first aid and lost & found. Never stop."),
 # sequenced_patrolling
 (FW, "sequenced_patrolling", ["bus_stop", "oakmont"], None, "Go from {bus_stop} to {oakmont}, over and over, forever."),
 (FW, "sequenced_patrolling", ["st_brendans", "pine_hollow_lib", "kings_boxing"], None, "Repeatedly do this loop: {st_brendans}, then {pine_hollow_lib}, then {kings_boxing}."),
 (FW, "sequenced_patrolling", ["greenleaf", "kwik_fuel"], None, "Loop forever: the drugstore, then the gas station."),
 (FW, "sequenced_patrolling", ["lucky_seven", "three_sisters", "hundred_oaks"], None, "Keep cycling laundromat, bakery, dog run, in that order, again and again."),
 (AT, "sequenced_patrolling", ["tsa_checkpoint", "gate_c14"], None, "Continuously go to {tsa_checkpoint} and then to {gate_c14}, repeating the pair forever."),
 (AT, "sequenced_patrolling", ["cargo_4", "aocc", "fuel_farm"], None, "Patrol in sequence, endlessly: {cargo_4}, {aocc}, {fuel_farm}."),
 (AT, "sequenced_patrolling", ["duty_free", "food_court"], None, "duty free then food court, on repeat"),
 (AT, "sequenced_patrolling", ["info_desk", "baggage_claim", "ground_transport"], None, "The robot should keep doing rounds that go info desk, then carousel 5, then the taxi stand, without ever stopping."),
 # ordered_patrolling
 (FW, "ordered_patrolling", ["rosas", "ps_118"], None, "Patrol {rosas} then {ps_118}, forever, and never reach {ps_118} before {rosas}."),
 (FW, "ordered_patrolling", ["harbor_fcu", "dollar_mart", "two_rivers_vet"], None, "Keep visiting {harbor_fcu}, {dollar_mart} and {two_rivers_vet} in that order, indefinitely; a later one is never reached ahead of an earlier one."),
 (FW, "ordered_patrolling", ["station_9", "st_brendans"], None, "Patrol the fire station and the church in order, fire station first each time, and the church never ahead of it."),
 (FW, "ordered_patrolling", ["oakmont", "kwik_fuel", "bus_stop"], None, "Over and over: Oakmont, Kwik Fuel, bus stop. Keep that order on every round; don't get to one before the one that precedes it."),
 (AT, "ordered_patrolling", ["lost_found", "info_desk"], None, "Patrol {lost_found} and {info_desk} in this order, repeatedly, never getting to {info_desk} before {lost_found}."),
 (AT, "ordered_patrolling", ["rental_return", "customs", "nursing_room"], None, "The robot must keep visiting {rental_return}, {customs}, then {nursing_room}, over and over, always in that order."),
 (AT, "ordered_patrolling", ["fuel_farm", "cargo_4"], None, "Patrol fuel farm, then cargo, in order, for good; cargo never before the fuel farm."),
 (AT, "ordered_patrolling", ["skyline_lounge", "duty_free", "food_court"], None, "Endless rounds of the Skyline Club, duty free and the food court, ordered that way, with no place reached out of turn."),
 # strictly_ordered_patrolling
 (FW, "strictly_ordered_patrolling", ["hundred_oaks", "lucky_seven"], None, "Patrol {hundred_oaks} and {lucky_seven} in strict order, forever: {lucky_seven} never before {hundred_oaks}, and no place visited twice before the next."),
 (FW, "strictly_ordered_patrolling", ["pine_hollow_lib", "greenleaf", "three_sisters"], None, "Strictly ordered patrol of {pine_hollow_lib}, {greenleaf} and {three_sisters}: keep that order, and do not return to any of them before going on to the next."),
 (FW, "strictly_ordered_patrolling", ["kings_boxing", "rosas"], None, "keep going King's then Rosa's, strictly in that order, no double visits to either before the other"),
 (FW, "strictly_ordered_patrolling", ["two_rivers_vet", "station_9", "harbor_fcu"], None, "The robot should loop the vet, the fire station and the credit union forever in that exact order, never reaching a place early and never going back to a place before the next one."),
 (AT, "strictly_ordered_patrolling", ["first_aid", "gate_c14"], None, "Patrol {first_aid} and then {gate_c14}, repeatedly and strictly: never {gate_c14} before {first_aid}, and never the same place twice before the other."),
 (AT, "strictly_ordered_patrolling", ["ground_transport", "rental_return", "baggage_claim"], None, "Forever patrol {ground_transport}, {rental_return}, {baggage_claim}, in strict order, with no repeat visit to a place before the next is reached."),
 (AT, "strictly_ordered_patrolling", ["aocc", "tsa_checkpoint"], None, "Strict patrol: the AOCC, then security. Never security first, never one of them twice in a row."),
 (AT, "strictly_ordered_patrolling", ["info_desk", "nursing_room", "lost_found"], None, "Please cycle the info desk, the nursing room and lost and found, forever and strictly in that order, visiting each just once per round."),
 # fair_patrolling
 (FW, "fair_patrolling", ["dollar_mart", "oakmont"], None, "Patrol {dollar_mart} and {oakmont} forever, and never revisit one before you have been to the other."),
 (FW, "fair_patrolling", ["kwik_fuel", "ps_118", "st_brendans"], None, "Keep patrolling {kwik_fuel}, {ps_118} and {st_brendans}, fairly: no place gets a second visit until the next one has had its turn."),
 (FW, "fair_patrolling", ["bus_stop", "three_sisters"], None, "patrol the bus stop and the bakery for ever, fair turns"),
 (FW, "fair_patrolling", ["greenleaf", "hundred_oaks", "kings_boxing"], None, "I'd like you to keep patrolling Greenleaf, the park and the boxing gym, and to share your visits fairly between them."),
 (AT, "fair_patrolling", ["customs", "baggage_claim"], None, "Patrol {customs} and {baggage_claim} indefinitely, alternating fairly between them."),
 (AT, "fair_patrolling", ["cargo_4", "gate_c14", "duty_free"], None, "Keep visiting {cargo_4}, {gate_c14}, and {duty_free}, never returning to one of them before you have visited the next."),
 (AT, "fair_patrolling", ["food_court", "first_aid"], None, "Patrol the food court and first aid, taking turns, forever."),
 (AT, "fair_patrolling", ["skyline_lounge", "fuel_farm", "ground_transport"], None, "Endlessly patrol the lounge, the fuel farm and ground transportation. Be even-handed: no second visit to any of them before the next one."),
 # past_avoidance [avoided, lifter]
 (FW, "past_avoidance", ["three_sisters", "harbor_fcu"], None, "Do not go into {three_sisters} until you have been to {harbor_fcu}."),
 (FW, "past_avoidance", ["pine_hollow_lib", "bus_stop"], None, "Stay out of {pine_hollow_lib} until after you have visited {bus_stop}."),
 (FW, "past_avoidance", ["lucky_seven", "kwik_fuel"], None, "no laundromat till you've hit the gas station"),
 (FW, "past_avoidance", ["station_9", "two_rivers_vet"], None, "The robot may not enter the fire station before it has reached the vet."),
 (AT, "past_avoidance", ["skyline_lounge", "tsa_checkpoint"], None, "Avoid {skyline_lounge} until you've passed through {tsa_checkpoint}."),
 (AT, "past_avoidance", ["rental_return", "info_desk"], None, "Until you have visited {info_desk}, keep away from {rental_return}."),
 (AT, "past_avoidance", ["gate_c14", "duty_free"], None, "Don't go to the gate before you've been to duty free."),
 (AT, "past_avoidance", ["fuel_farm", "aocc"], None, "Fuel farm is off limits until you check in at ops."),
 # global_avoidance
 (FW, "global_avoidance", ["kings_boxing"], None, "Never enter {kings_boxing}."),
 (FW, "global_avoidance", ["rosas", "dollar_mart"], None, "Under no circumstances go to {rosas} or {dollar_mart}."),
 (FW, "global_avoidance", ["ps_118", "hundred_oaks"], None, "stay away from the school and the park, always"),
 (FW, "global_avoidance", ["oakmont", "st_brendans", "greenleaf"], None, "Forbidden locations: the Oakmont, St. Brendan's, Greenleaf."),
 (AT, "global_avoidance", ["customs"], None, "You must never go into {customs}."),
 (AT, "global_avoidance", ["fuel_farm", "cargo_4"], None, "Keep out of {fuel_farm} and {cargo_4} at all times."),
 (AT, "global_avoidance", ["nursing_room"], None, "Please don't ever enter the mothers' room."),
 (AT, "global_avoidance", ["aocc", "skyline_lounge", "first_aid"], None, "avoid the AOCC, the lounge and first aid"),
 # future_avoidance [trigger, avoided]
 (FW, "future_avoidance", ["greenleaf", "three_sisters"], None, "Once you have visited {greenleaf}, never go to {three_sisters} again."),
 (FW, "future_avoidance", ["hundred_oaks", "ps_118"], None, "After you reach {hundred_oaks}, {ps_118} is off limits for the rest of the run."),
 (FW, "future_avoidance", ["kwik_fuel", "rosas"], None, "if u go to the gas station, skip rosa's from then on"),
 (FW, "future_avoidance", ["pine_hollow_lib", "lucky_seven"], None, "As soon as the robot has been to the library it must stay away from the laundromat forever after."),
 (AT, "future_avoidance", ["baggage_claim", "tsa_checkpoint"], None, "After visiting {baggage_claim}, do not go to {tsa_checkpoint} anymore."),
 (AT, "future_avoidance", ["duty_free", "skyline_lounge"], None, "Once you've been in {duty_free}, you must avoid {skyline_lounge} from that point on."),
 (AT, "future_avoidance", ["ground_transport", "gate_c14"], None, "Having reached ground transportation, never head back to the gate."),
 (AT, "future_avoidance", ["first_aid", "food_court"], None, "Rule: after first aid, no more food court."),
 # lower_restricted_avoidance
 (FW, "lower_restricted_avoidance", ["two_rivers_vet"], 3, "Visit {two_rivers_vet} at least three times."),
 (FW, "lower_restricted_avoidance", ["station_9"], 2, "Go to {station_9} no fewer than 2 times."),
 (FW, "lower_restricted_avoidance", ["dollar_mart"], 4, "hit dollar-mart 4 times minimum"),
 (FW, "lower_restricted_avoidance", ["oakmont"], 2, "The robot should stop at the apartments at least twice, leaving in between."),
 (AT, "lower_restricted_avoidance", ["lost_found"], 5, "Visit {lost_found} at least five separate times."),
 (AT, "lower_restricted_avoidance", ["info_desk"], 2, "Make a minimum of two visits to {info_desk}."),
 (AT, "lower_restricted_avoidance", ["customs"], 3, "Go through customs 3 or more times."),
 (AT, "lower_restricted_avoidance", ["rental_return"], 1, "Get to rental car return at least once."),
 # upper_restricted_avoidance
 (FW, "upper_restricted_avoidance", ["kings_boxing"], 2, "Visit {kings_boxing} at most twice."),
 (FW, "upper_restricted_avoidance", ["bus_stop"], 1, "Don't go to {bus_stop} more than once."),
 (FW, "upper_restricted_avoidance", ["st_brendans"], 3, "no more than 3 visits to the church"),
 (FW, "upper_restricted_avoidance", ["lucky_seven"], 4, "The laundromat may be visited four times at the most."),
 (AT, "upper_restricted_avoidance", ["food_court"], 3, "Go into {food_court} three times at most."),
 (AT, "upper_restricted_avoidance", ["tsa_checkpoint"], 1, "Enter {tsa_checkpoint} no more than one time."),
 (AT, "upper_restricted_avoidance", ["duty_free"], 2, "Limit yourself to two trips to duty free, tops."),
 (AT, "upper_restricted_avoidance", ["baggage_claim"], 5, "Please visit carousel 5 at most 5 times."),
 # exact_restricted_avoidance
 (FW, "exact_restricted_avoidance", ["three_sisters"], 2, "Visit {three_sisters} exactly twice."),
 (FW, "exact_restricted_avoidance", ["harbor_fcu"], 3, "Go to {harbor_fcu} exactly 3 times, no more and no fewer."),
 (FW, "exact_restricted_avoidance", ["greenleaf"], 1, "go to the drugstore once and only once"),
 (FW, "exact_restricted_avoidance", ["pine_hollow_lib"], 4, "The robot should make precisely four visits to the library."),
 (AT, "exact_restricted_avoidance", ["gate_c14"], 2, "Go to {gate_c14} exactly two times."),
 (AT, "exact_restricted_avoidance", ["skyline_lounge"], 1, "Visit {skyline_lounge} exactly once."),
 (AT, "exact_restricted_avoidance", ["first_aid"], 3, "First aid: three visits, exactly."),
 (AT, "exact_restricted_avoidance", ["cargo_4"], 2, "Could you visit Building 4 exactly twice - not once, not three times?"),
 # instantaneous_reaction [trigger, response]
 (FW, "instantaneous_reaction", ["rosas", "oakmont"], None, "Whenever you are at {rosas}, you must also be at {oakmont}."),
 (FW, "instantaneous_reaction", ["ps_118", "kwik_fuel"], None, "At every moment that you are in {ps_118}, be in {kwik_fuel} as well."),
 (FW, "instantaneous_reaction", ["hundred_oaks", "two_rivers_vet"], None, "any time you're at the dog run you have to be at the vet at the same time"),
 (FW, "instantaneous_reaction", ["station_9", "dollar_mart"], None, "Being at the fire station always means being at Dollar-Mart too."),
 (AT, "instantaneous_reaction", ["info_desk", "customs"], None, "If you are at {info_desk}, you must at that same moment be at {customs}."),
 (AT, "instantaneous_reaction", ["lost_found", "aocc"], None, "Always: being in {lost_found} implies being in {aocc}."),
 (AT, "instantaneous_reaction", ["nursing_room", "food_court"], None, "Whenever the robot is in the nursing room it must simultaneously be in the food court."),
 (AT, "instantaneous_reaction", ["fuel_farm", "rental_return"], None, "each time you're at the fuel farm, be at rental car return right then too"),
 # delayed_reaction
 (FW, "delayed_reaction", ["lucky_seven", "greenleaf"], None, "Every time you visit {lucky_seven}, go to {greenleaf} at some point afterwards."),
 (FW, "delayed_reaction", ["bus_stop", "st_brendans"], None, "Whenever you reach {bus_stop}, you have to eventually get to {st_brendans}."),
 (FW, "delayed_reaction", ["three_sisters", "hundred_oaks"], None, "after each trip to the bakery, head to the park sooner or later"),
 (FW, "delayed_reaction", ["kings_boxing", "pine_hollow_lib"], None, "If the robot goes to King's, it should sooner or later end up at the library, every single time."),
 (AT, "delayed_reaction", ["gate_c14", "lost_found"], None, "Each time you go to {gate_c14}, eventually visit {lost_found}."),
 (AT, "delayed_reaction", ["tsa_checkpoint", "first_aid"], None, "Whenever you are at {tsa_checkpoint}, make your way to {first_aid} at some later point."),
 (AT, "delayed_reaction", ["cargo_4", "fuel_farm"], None, "Cargo visit? Then the fuel farm at some point after. Every time."),
 (AT, "delayed_reaction", ["customs", "baggage_claim"], None, "Any time the robot passes through customs, it must afterwards reach baggage claim."),
 # prompt_reaction
 (FW, "prompt_reaction", ["harbor_fcu", "kwik_fuel"], None, "Whenever you are at {harbor_fcu}, go to {kwik_fuel} at the very next step."),
 (FW, "prompt_reaction", ["oakmont", "two_rivers_vet"], None, "Every visit to {oakmont} must be followed immediately by {two_rivers_vet}."),
 (FW, "prompt_reaction", ["dollar_mart", "station_9"], None, "after dollar-mart, go straight to the fire station, right away, every time"),
 (FW, "prompt_reaction", ["rosas", "ps_118"], None, "Each time the robot is at the taqueria, its very next stop must be the elementary school."),
 (AT, "prompt_reaction", ["duty_free", "info_desk"], None, "Whenever you're in {duty_free}, be in {info_desk} at the next moment."),
 (AT, "prompt_reaction", ["ground_transport", "rental_return"], None, "Immediately after each visit to {ground_transport}, go to {rental_return}."),
 (AT, "prompt_reaction", ["aocc", "gate_c14"], None, "Ops, then directly gate C14 - at once, whenever you're at ops."),
 (AT, "prompt_reaction", ["first_aid", "nursing_room"], None, "If you end up in first aid, the nursing room has to be your next step."),
 # bound_reaction
 (FW, "bound_reaction", ["kwik_fuel", "lucky_seven"], None, "Be at {kwik_fuel} if and only if you are at {lucky_seven}."),
 (FW, "bound_reaction", ["st_brendans", "rosas"], None, "You are in {st_brendans} exactly when you are in {rosas}."),
 (FW, "bound_reaction", ["greenleaf", "bus_stop"], None, "drugstore iff bus stop"),
 (FW, "bound_reaction", ["hundred_oaks", "harbor_fcu"], None, "The robot is at the park when, and only when, it is at the credit union."),
 (AT, "bound_reaction", ["baggage_claim", "duty_free"], None, "Be in {baggage_claim} if and only if you're in {duty_free}."),
 (AT, "bound_reaction", ["food_court", "skyline_lounge"], None, "At all times, being at {food_court} and being at {skyline_lounge} go together: one exactly when the other."),
 (AT, "bound_reaction", ["customs", "cargo_4"], None, "customs if and only if cargo"),
 (AT, "bound_reaction", ["tsa_checkpoint", "ground_transport"], None, "You should be at security precisely when you're at ground transportation."),
 # bound_delay
 (FW, "bound_delay", ["pine_hollow_lib", "station_9"], None, "Be at {pine_hollow_lib} if and only if your next step is {station_9}."),
 (FW, "bound_delay", ["two_rivers_vet", "three_sisters"], None, "You are in {two_rivers_vet} exactly when you will be in {three_sisters} at the following step."),
 (FW, "bound_delay", ["oakmont", "kings_boxing"], None, "oakmont iff next king's"),
 (FW, "bound_delay", ["ps_118", "dollar_mart"], None, "The robot is at the school exactly at those moments right before it's at Dollar-Mart."),
 (AT, "bound_delay", ["rental_return", "aocc"], None, "Be at {rental_return} if and only if you are at {aocc} at the next step."),
 (AT, "bound_delay", ["lost_found", "fuel_farm"], None, "Being in {lost_found} now happens exactly when the next step is {fuel_farm}."),
 (AT, "bound_delay", ["info_desk", "first_aid"], None, "info desk iff next first aid"),
 (AT, "bound_delay", ["gate_c14", "nursing_room"], None, "You're at the gate precisely when your next position will be the nursing room."),
 # wait [stay, until]
 (FW, "wait", ["greenleaf", "hundred_oaks"], None, "Stay at {greenleaf} until you go to {hundred_oaks}."),
 (FW, "wait", ["lucky_seven", "pine_hollow_lib"], None, "Remain in {lucky_seven} until it is time to head to {pine_hollow_lib}."),
 (FW, "wait", ["bus_stop", "kwik_fuel"], None, "wait at the bus stop till you go to the gas station"),
 (FW, "wait", ["st_brendans", "ps_118"], None, "The robot should hold at the church, then move to the school."),
 (AT, "wait", ["info_desk", "tsa_checkpoint"], None, "Wait at {info_desk} until you go to {tsa_checkpoint}."),
 (AT, "wait", ["skyline_lounge", "gate_c14"], None, "Stay in {skyline_lounge} until you proceed to {gate_c14}."),
 (AT, "wait", ["baggage_claim", "customs"], None, "Hang around baggage claim until you head over to customs."),
 (AT, "wait", ["duty_free", "skyline_lounge"], None, "Keep waiting at the food court - um, no, I mean at duty free - until you go to the lounge."),
]

_C = [
 # city
 (FW, "patrol + avoid", [("patrolling", ["rosas", "greenleaf"]), ("global_avoidance", ["kings_boxing"])],
  "Patrol {rosas} and {greenleaf} forever, and never go into {kings_boxing}."),
 (FW, "patrol + avoid", [("patrolling", ["bus_stop", "station_9"]), ("global_avoidance", ["dollar_mart"])],
  "keep going back and forth between the bus stop and the fire station. dont go in dollar-mart"),
 (FW, "at_least_then_visit", [times_then("three_sisters", 2, "pine_hollow_lib")],
  "Visit {three_sisters} twice, then go to {pine_hollow_lib}."),
 (FW, "at_least_then_visit", [times_then("kwik_fuel", 3, "oakmont")],
  "Stop at the gas station three times. After that, go to the Oakmont."),
 (FW, "trigger + visit", [("delayed_reaction", ["lucky_seven", "hundred_oaks"]), ("visit", ["ps_118"])],
  "Go to {ps_118}. Also, whenever you visit {lucky_seven}, go to {hundred_oaks} at some point afterwards."),
 (FW, "trigger + visit", [("prompt_reaction", ["two_rivers_vet", "rosas"]), ("visit", ["st_brendans", "harbor_fcu"])],
  "Make sure you get to the church and the credit union. And any time you're at the vet, go straight to Rosa's next."),
 (FW, "sequence then sequence", [("sequenced_visit", ["greenleaf", "dollar_mart", "station_9", "kings_boxing"])],
  "First go to the drugstore and then Dollar-Mart. Once that's done, head to the fire station, and after it, King's."),
 (FW, "sequence + avoid", [("sequenced_visit", ["oakmont", "pine_hollow_lib"]), ("global_avoidance", ["three_sisters"])],
  "Go to {oakmont}, then {pine_hollow_lib}, and stay out of {three_sisters} the whole time."),
 (FW, "visit + past avoidance", [("visit", ["kwik_fuel", "bus_stop"]), ("past_avoidance", ["kwik_fuel", "harbor_fcu"])],
  "Visit the gas station and the bus stop, but don't go to the gas station until you've been to the credit union."),
 (FW, "exactly N + avoid", [("exact_restricted_avoidance", ["two_rivers_vet"], 2), ("global_avoidance", ["hundred_oaks"])],
  "Go to the vet exactly two times and never set foot in the park."),
 (FW, "wait + avoid", [("wait", ["ps_118", "st_brendans"]), ("global_avoidance", ["rosas"])],
  "Stay at {ps_118} until you go to {st_brendans}. Never visit {rosas}."),
 (FW, "patrol + at most N", [("patrolling", ["lucky_seven", "greenleaf"]), ("upper_restricted_avoidance", ["station_9"], 1)],
  "patrol the laundromat and greenleaf, and go to the fire station once at most"),
 # airport
 (AT, "fair patrol + avoid", [("fair_patrolling", ["gate_c14", "info_desk"]), ("global_avoidance", ["fuel_farm"])],
  "Patrol {gate_c14} and {info_desk} fairly, never visiting one twice before the other, and never go into {fuel_farm}."),
 (AT, "patrol + avoid", [("patrolling", ["baggage_claim", "customs", "ground_transport"]), ("global_avoidance", ["cargo_4"])],
  "Keep circling baggage claim, customs and the taxi stand. Cargo is off limits."),
 (AT, "at_least_then_visit", [times_then("food_court", 2, "nursing_room")],
  "Go to the food court twice and then to the nursing room."),
 (AT, "at_least_then_visit", [times_then("lost_found", 4, "aocc")],
  "Visit {lost_found} 4 times, then {aocc}."),
 (AT, "visit then patrol", [("visit", ["tsa_checkpoint"]), ("patrolling", ["duty_free", "skyline_lounge"])],
  "Go to {tsa_checkpoint} first, then patrol {duty_free} and {skyline_lounge} forever."),
 (AT, "trigger + visit", [("delayed_reaction", ["first_aid", "info_desk"]), ("visit", ["rental_return"])],
  "Visit rental car return. Whenever you go to first aid, stop by the info desk later on."),
 (AT, "sequence then sequence", [("sequenced_visit", ["customs", "baggage_claim", "ground_transport"])],
  "Go through {customs}, then {baggage_claim}. After that, make your way to {ground_transport}."),
 (AT, "at least N + patrol", [("lower_restricted_avoidance", ["fuel_farm"], 2), ("patrolling", ["cargo_4", "aocc"])],
  "Patrol Building 4 and the AOCC, and visit the fuel farm at least twice."),
 (AT, "future avoidance + visit", [("visit", ["gate_c14", "food_court"]), ("future_avoidance", ["gate_c14", "duty_free"])],
  "Visit the gate and the food court; once you've been to the gate, stay out of duty free."),
 (AT, "ordered visit + avoid", [("ordered_visit", ["info_desk", "lost_found"]), ("global_avoidance", ["customs"])],
  "Visit the info desk and then lost and found, never lost and found first, and do not go through customs."),
 (AT, "past avoidance + patrol", [("past_avoidance", ["skyline_lounge", "tsa_checkpoint"]), ("patrolling", ["skyline_lounge", "gate_c14"])],
  "Patrol the lounge and Gate C14, but don't enter the lounge until you have cleared security."),
 (AT, "sequenced patrol + avoid", [("sequenced_patrolling", ["rental_return", "ground_transport"]), ("global_avoidance", ["nursing_room", "first_aid"])],
  "Loop {rental_return}, then {ground_transport}, forever, and keep clear of {nursing_room} and {first_aid}."),
]

P = [(w, p, pl, n, _fill(t)) for w, p, pl, n, t in _P]
C = [(w, lab, parts, _fill(t)) for w, lab, parts, t in _C]
