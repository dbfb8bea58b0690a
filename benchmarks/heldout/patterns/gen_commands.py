"""Writes commands.jsonl: hand-written frames, one use each, with places drawn from the three worlds.
Gold formulas come from templates.py (the Lang2LTL sampler's templates)."""
import json, random, re, pathlib, yaml
import spot
from templates import formula

HERE = pathlib.Path(__file__).parent
rng = random.Random(20261217)

# How people say each place: full name first, then partial forms that are still unique on the map.
SAYS = {
    "riverside_district.yaml": {
        "grand_union_hotel": ["the Grand Union", "Grand Union hotel"],
        "st_agnes_hospital": ["St. Agnes", "the children's hospital", "St Agnes hospital"],
        "seventh_ave_kessler": ["7th and Kessler", "the corner of 7th Ave and Kessler"],
        "papa_lous_pizza": ["Papa Lou's", "papa lous"],
        "riverside_library": ["the Riverside library", "the public library"],
        "three_sisters_bakery": ["Three Sisters", "the Three Sisters bakery"],
        "harbor_point_apartments": ["Harbor Point", "the Harbor Point apartments"],
        "marquette_tower": ["Marquette Tower", "the 1200 Marquette building"],
        "union_station": ["Union Station", "platform 2 at union station"],
        "kwik_fill": ["the Kwik-Fill", "Kwik Fill gas station"],
        "okafor_dental": ["Dr. Okafor's", "the dental clinic", "Dr Okafor's clinic"],
    },
    "college_town.yaml": {
        "ben_jerrys": ["Ben & Jerry's", "ben and jerry's"],
        "hillcrest_grill": ["Hillcrest", "the Hillcrest sports bar"],
        "westgate_food_court": ["the Westgate food court", "Westgate Mall"],
        "maple_fifth_garage": ["the Maple & 5th garage", "the parking garage"],
        "st_judes_church": ["St. Jude's", "St Jude's church"],
        "two_brothers_hardware": ["Two Brothers", "the hardware store"],
        "comfort_inn": ["the Comfort Inn", "Comfort Inn & Suites"],
        "laundromat_22nd": ["the laundromat", "the 22nd St laundromat"],
        "blue_heron_books": ["Blue Heron", "the Blue Heron bookshop"],
        "omalleys_pub": ["O'Malley's", "omalleys"],
        "jefferson_school": ["Jefferson Middle", "the middle school"],
        "fire_station_9": ["the fire station", "Fire Station 9"],
    },
    "waterfront.yaml": {
        "pier39_seafood": ["Pier 39 Seafood", "the seafood place on Pier 39"],
        "harborview_marriott": ["the Marriott", "Harborview Marriott"],
        "dunkin_fulton": ["Dunkin'", "the Dunkin on Fulton"],
        "walgreens_4021": ["Walgreens", "the walgreens"],
        "lofts_88_water": ["the Lofts", "88 Water St."],
        "farmers_market": ["the farmers' market", "Bayside market"],
        "post_office": ["the post office", "Station B post office"],
        "cemetery": ["the cemetery", "Saints Peter & Paul"],
        "ferry_terminal": ["the ferry terminal", "Gate 3/4"],
        "golden_dragon": ["Golden Dragon", "the noodle shop"],
    },
}
NAMES = {}
for wf in SAYS:
    doc = yaml.safe_load((HERE / wf).read_text())
    NAMES[wf] = {r["id"]: r["name"] for r in doc["regions"]}


def say(wf, rid):
    r = rng.random()
    if r < 0.55:
        return NAMES[wf][rid]
    if r < 0.72:
        return NAMES[wf][rid].lower()
    return rng.choice(SAYS[wf][rid])


def AND(p):
    return p[0] if len(p) == 1 else ", ".join(p[:-1]) + " and " + p[-1]


def AND2(p):
    return p[0] if len(p) == 1 else (f"{p[0]} and {p[1]}" if len(p) == 2 else ", ".join(p[:-1]) + ", and " + p[-1])


def OR(p):
    return p[0] if len(p) == 1 else ", ".join(p[:-1]) + " or " + p[-1]


def THEN(p):
    return ", then ".join(p)


def ARROW(p, a=" -> "):
    return a.join(p)


def SEMI(p):
    return "; ".join(p)


NUMW = {1: "once", 2: "twice", 3: "three times", 4: "four times", 5: "five times"}
CARD = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five"}

F = {}  # pattern -> list of (n, lambda p[, k]: text)

F["visit"] = [
    (1, lambda p: f"Go to {p[0]}."),
    (2, lambda p: f"Please stop by {p[0]} and {p[1]}."),
    (3, lambda p: f"I need you to visit {AND(p)}, in whatever order works for you."),
    (4, lambda p: f"Hit {AND(p)} today, order doesn't matter."),
    (5, lambda p: f"Could you swing by each of these: {SEMI(p)}."),
    (1, lambda p: f"head over to {p[0]} pls"),
    (2, lambda p: f"Would you kindly make your way to both {p[0]} and {p[1]} at some point?"),
    (3, lambda p: f"Your errands today: {', '.join(p)}. Any order is fine."),
    (2, lambda p: f"Make sure you end up passing through {p[0]} as well as {p[1]}, whichever comes first."),
    (4, lambda p: f"eventually reach {AND(p)}"),
    (1, lambda p: f"I'd like you to pay a visit to {p[0]} at some point this afternoon, whenever it suits you."),
    (5, lambda p: f"Visit {AND2(p)}; I don't care about the sequence."),
    (3, lambda p: f"Drop by {p[0]}, {p[1]} and also {p[2]}."),
    (2, lambda p: f"Can you check on {p[0]} and {p[1]} for me?"),
    (4, lambda p: f"Your job is simple: get to {AND(p)}, any order you like."),
]
F["sequenced_visit"] = [
    (2, lambda p: f"Go to {p[0]}, then {p[1]}."),
    (3, lambda p: f"First {p[0]}, then {p[1]}, and finally {p[2]}."),
    (2, lambda p: f"Visit {p[0]} and after that head to {p[1]}."),
    (4, lambda p: f"Please go to {AND(p)}, in this order."),
    (3, lambda p: f"Make your first stop {p[0]}, your second {p[1]} and your last {p[2]}."),
    (5, lambda p: ARROW(p)),
    (2, lambda p: f"Head to {p[0]} first and then to {p[1]}."),
    (3, lambda p: f"Could you go to {p[0]}, then to {p[1]}, and then on to {p[2]}, please?"),
    (4, lambda p: f"Visit {p[0]}. After that, {p[1]}. Next, {p[2]}. Lastly, {p[3]}."),
    (2, lambda p: f"get to {p[0]} and then {p[1]}"),
    (3, lambda p: f"Go to {p[0]}, follow up with {p[1]}, and conclude at {p[2]}."),
    (5, lambda p: f"In sequence, please: {', '.join(p)}."),
    (2, lambda p: f"Your first destination is {p[0]}; after you're done there, proceed to {p[1]}."),
    (3, lambda p: f"Go by {p[0]}, afterwards {p[1]}, and eventually {p[2]}."),
    (4, lambda p: f"Would you visit {p[0]} and then {p[1]}, and after that {p[2]}, ending with {p[3]}?"),
]
F["ordered_visit"] = [
    (2, lambda p: f"Go to {p[1]}, but don't set foot in it before you've been to {p[0]}."),
    (2, lambda p: f"Reach {p[1]} eventually, only after visiting {p[0]}: never {p[1]} before {p[0]}."),
    (3, lambda p: f"Visit {AND(p)} in that order, and don't enter a later one before the earlier ones."),
    (3, lambda p: f"Don't go to {p[1]} until you've visited {p[0]}, and don't go to {p[2]} until you've visited {p[1]}; {p[2]} is the goal."),
    (2, lambda p: f"Avoid {p[1]} until you've reached {p[0]}, and then go to {p[1]}."),
    (4, lambda p: f"Visit {AND(p)} in order, never reaching any of them ahead of the one listed before it."),
    (2, lambda p: f"{p[1]} must not be visited before {p[0]}, but you do need to get to {p[1]}."),
    (3, lambda p: f"Make your way to {p[2]} eventually; {p[1]} is off limits until you've seen {p[0]}, and {p[2]} is off limits until you've seen {p[1]}."),
    (5, lambda p: f"Go through {AND(p)}, in order; none may be entered before its predecessor has been visited."),
    (2, lambda p: f"hold off on {p[1]} till you've hit {p[0]}, then go to {p[1]}"),
    (4, lambda p: f"Ordered visit, please: {', '.join(p)}. Never get ahead of the order."),
    (3, lambda p: f"I want you to end up at {p[2]}. You're not allowed into {p[1]} before {p[0]}, nor into {p[2]} before {p[1]}."),
    (2, lambda p: f"Wait to visit {p[1]} until after {p[0]}, and do eventually visit it."),
    (4, lambda p: f"Reach {p[3]}, but only after {p[2]}, which only after {p[1]}, which only after {p[0]}."),
    (5, lambda p: f"Do {AND(p)} in this order, and never visit one before the one preceding it."),
]
F["strictly_ordered_visit"] = [
    (2, lambda p: f"Go to {p[0]}, then {p[1]}; just one visit to each."),
    (3, lambda p: f"Go to {', '.join(p)} strictly in this order, without going back to any place you've already left."),
    (2, lambda p: f"First {p[0]}, then {p[1]}, and don't return to {p[0]} once you've left it, before getting to {p[1]}."),
    (4, lambda p: f"Visit {AND(p)} in strict order, visiting each exactly once."),
    (3, lambda p: f"Go to {', '.join(p)}; no place twice, no skipping ahead."),
    (5, lambda p: f"Strictly ordered visit: {', '.join(p)}. Never revisit a stop."),
    (2, lambda p: f"Stop at {p[0]} a single time, then go on to {p[1]}, and don't double back to {p[0]} on the way."),
    (3, lambda p: f"Please visit {THEN(p)}, and don't go back to a location once you've moved on from it."),
    (4, lambda p: f"go to {' then '.join(p)}, strictly in that order, one visit each"),
    (2, lambda p: f"I need {p[0]} and then {p[1]}, in strictly this order; once you leave {p[0]}, don't re-enter it before reaching {p[1]}."),
    (3, lambda p: f"Hit {AND(p)} in exactly that order, only once apiece."),
    (5, lambda p: f"Visit, in strictly this order and only once each: {AND2(p)}."),
    (2, lambda p: f"{p[0]} first and {p[1]} second, only once each and never out of order."),
    (4, lambda p: f"Could you tour {AND(p)}, strictly in sequence, without ever revisiting a place?"),
    (3, lambda p: f"Make a single pass: {THEN(p)}, never doubling back."),
]
F["fair_visit"] = [
    (2, lambda p: f"Visit {p[0]} and {p[1]}, alternating fairly: don't go back to either one until you've been to the other."),
    (3, lambda p: f"Visit {AND(p)} fairly: after leaving one, don't return to it before you've visited the next one in the list, wrapping around."),
    (2, lambda p: f"Go to {p[0]} and {p[1]}, but never visit the same one twice in a row."),
    (4, lambda p: f"Take turns among {AND(p)}: no place gets a second visit before the next one on the list has had one."),
    (3, lambda p: f"Visit {AND(p)}, giving each an equal share of visits, never a repeat visit to one before the next has been visited."),
    (2, lambda p: f"fair visit {p[0]} and {p[1]}"),
    (5, lambda p: f"Visit {AND(p)} in a fair rotation; after each stop, the next place in the list must come before you go back."),
    (2, lambda p: f"Please visit both {p[0]} and {p[1]}, and keep it fair: once you've left {p[0]}, see {p[1]} before {p[0]} again, and once you've left {p[1]}, see {p[0]} before {p[1]} again."),
    (3, lambda p: f"Round-robin between {AND(p)}, visiting each at least once, and don't return to a place until its successor in the list has been visited."),
    (4, lambda p: f"Make sure {AND(p)} all get visited, evenly: the visit counts should never differ by more than one."),
    (2, lambda p: f"Visit {p[0]} and {p[1]} equally often, alternating between the two."),
    (3, lambda p: f"go to {AND(p)} fairly, no favourites, no doubling up on one before the next"),
    (5, lambda p: f"Every one of {AND(p)} should be visited, and fairly: don't go back anywhere before visiting the place that follows it in this list (after the last comes the first)."),
    (4, lambda p: f"Visit {AND(p)}, alternating fairly among them."),
    (2, lambda p: f"Alternate fairly between {p[0]} and {p[1]} while making sure both are visited."),
]
F["patrolling"] = [
    (1, lambda p: f"Patrol {p[0]} indefinitely."),
    (2, lambda p: f"Keep an eye on {p[0]} and {p[1]} by going back to each of them again and again."),
    (3, lambda p: f"Patrol {AND(p)}, over and over, in any order."),
    (1, lambda p: f"Return to {p[0]} infinitely often."),
    (4, lambda p: f"Circulate among {AND(p)} without ever stopping."),
    (2, lambda p: f"Never stop checking on {p[0]} and {p[1]}."),
    (5, lambda p: f"Your standing job: keep visiting {AND2(p)}, repeatedly, forever."),
    (1, lambda p: f"loop by {p[0]} forever"),
    (3, lambda p: f"Please patrol {AND(p)} continuously; the order doesn't matter."),
    (2, lambda p: f"Go to {p[0]} and {p[1]} infinitely many times each."),
    (4, lambda p: f"Make rounds of {AND(p)}, again and again, for as long as you're running."),
    (1, lambda p: f"I want you to keep checking {p[0]}, again and again, with no end."),
    (5, lambda p: f"Continuously patrol these spots, any order: {', '.join(p)}."),
    (3, lambda p: f"Repeatedly visit {AND(p)}, and don't ever stop."),
    (2, lambda p: f"Keep swinging by {p[0]} and {p[1]} indefinitely."),
]
F["sequenced_patrolling"] = [
    (2, lambda p: f"Go to {p[0]}, then {p[1]}, and repeat that forever."),
    (3, lambda p: f"Patrol {', '.join(p)} in that order, over and over."),
    (4, lambda p: f"Keep doing the loop {ARROW(p, ' → ')}, indefinitely."),
    (2, lambda p: f"Shuttle from {p[0]} to {p[1]}, again and again, endlessly."),
    (5, lambda p: f"Forever cycle through {p[0]}, then {p[1]}, then {p[2]}, then {p[3]}, then {p[4]}."),
    (3, lambda p: f"Repeatedly visit {p[0]}, followed by {p[1]}, followed by {p[2]}, without end."),
    (2, lambda p: f"patrol {p[0]} then {p[1]}, in a loop"),
    (4, lambda p: f"Please run a continuous circuit: {THEN(p)}, and start again."),
    (3, lambda p: f"Visit {THEN(p)}, and keep repeating this sequence forever."),
    (2, lambda p: f"Again and again: first {p[0]}, after that {p[1]}."),
    (5, lambda p: f"Loop forever through {AND(p)} in this order."),
    (3, lambda p: f"Make endless rounds: {', '.join(p)}, in sequence."),
    (4, lambda p: f"I'd like you to keep going from {' to '.join(p)}, over and over, for as long as you're on duty."),
    (2, lambda p: f"Over and over, visit {p[0]} and then {p[1]}."),
    (3, lambda p: f"Do {p[0]}, {p[1]} and then {p[2]}, then do it all again, forever."),
]
F["ordered_patrolling"] = [
    (2, lambda p: f"Patrol {p[0]} and {p[1]} in order, forever; never reach {p[1]} before {p[0]}, and after each visit to {p[1]}, go back to {p[0]} before {p[1]} again."),
    (3, lambda p: f"Keep patrolling {AND(p)} in this order, never visiting a place before the one preceding it in the list."),
    (2, lambda p: f"Loop {p[0]} then {p[1]} forever, respecting the order: no {p[1]} until {p[0]} has been visited (again)."),
    (4, lambda p: f"Ordered patrol: {', '.join(p)}. Repeat forever and never skip ahead."),
    (5, lambda p: f"Endlessly go around {AND(p)} in this order, never getting to a place ahead of its predecessor."),
    (3, lambda p: f"Patrol {', '.join(p)} over and over; {p[1]} never before {p[0]}, {p[2]} never before {p[1]}, every single round."),
    (2, lambda p: f"keep visiting {p[0]} and {p[1]} in order, no {p[1]} without a fresh {p[0]} first"),
    (4, lambda p: f"Patrol {AND(p)} in sequence, forever, and never visit one of them out of turn."),
    (3, lambda p: f"Repeatedly tour {AND(p)} in that order, and don't go to any of them before its predecessor in each round."),
    (2, lambda p: f"Forever patrol from {p[0]} to {p[1]}; you may not visit {p[1]} again until you've returned to {p[0]}."),
    (5, lambda p: f"Keep patrolling {THEN(p)}, and never get ahead of that order."),
    (3, lambda p: f"Go round {AND(p)}, in order, every round, forever, never out of order."),
    (4, lambda p: f"I want an ordered patrol of {AND(p)}: each round in this sequence, no place before the one that precedes it."),
    (2, lambda p: f"Patrol {p[0]} and {p[1]} forever; {p[1]} only ever comes after a visit to {p[0]}."),
    (3, lambda p: f"Cycle through {AND(p)} in order, indefinitely, never jumping ahead."),
]
F["strictly_ordered_patrolling"] = [
    (2, lambda p: f"Patrol {p[0]} and {p[1]} in strict order forever: never {p[1]} before {p[0]}, and never {p[0]} twice without {p[1]} in between."),
    (3, lambda p: f"Strictly ordered patrol of {AND(p)}: repeat forever, no place out of order and no place twice in a row."),
    (4, lambda p: f"Forever visit {AND(p)} in strictly this order, each exactly once per round."),
    (2, lambda p: f"Alternate strictly between {p[0]} and {p[1]}, starting with {p[0]}, forever."),
    (5, lambda p: f"Cycle through {AND(p)} in strict order, forever: one visit to each per lap, never out of sequence."),
    (3, lambda p: f"Keep patrolling {', '.join(p)} strictly in that order; don't revisit any place before moving on to the next."),
    (2, lambda p: f"loop {p[0]} -> {p[1]} forever, strictly, no repeats out of turn"),
    (4, lambda p: f"Patrol {AND(p)}, in strictly this order, every lap, without ever visiting a spot twice in one lap."),
    (3, lambda p: f"Go round {THEN(p)}, again and again, strictly in order and once per round each."),
    (2, lambda p: f"Forever go from {p[0]} to {p[1]} and back to {p[0]}, never visiting either twice in a row and never {p[1]} first."),
    (5, lambda p: f"I'd like a strict patrol: {', '.join(p)}, that order, each once per circuit, repeated endlessly."),
    (3, lambda p: f"Patrol {AND(p)} strictly in sequence forever, no skipping ahead, no going back."),
    (4, lambda p: f"Repeat forever: {', '.join(p)}, strictly ordered, one visit each per round."),
    (2, lambda p: f"Strictly alternate {p[0]} and {p[1]} forever, {p[0]} first."),
    (3, lambda p: f"Endlessly visit {AND(p)} in strict order, never returning to a place before reaching the next one."),
]
F["fair_patrolling"] = [
    (2, lambda p: f"Patrol {p[0]} and {p[1]} fairly, forever: never visit one twice before visiting the other."),
    (3, lambda p: f"Keep visiting {AND(p)} forever, fairly: don't return to one before you've visited the next one in the list (the last is followed by the first)."),
    (4, lambda p: f"Fair patrol over {AND(p)}, indefinitely."),
    (2, lambda p: f"Keep alternating fairly between {p[0]} and {p[1]}, forever."),
    (5, lambda p: f"Patrol {AND(p)} without end, sharing the visits out evenly among them."),
    (3, lambda p: f"Forever round-robin among {AND(p)}, with no place getting a repeat visit ahead of the next place on the list."),
    (2, lambda p: f"patrol {p[0]} and {p[1]} forever, fair share to each"),
    (4, lambda p: f"Continuously patrol {AND(p)}; visit counts should stay even, never differing by more than one."),
    (3, lambda p: f"I want you to keep visiting {AND(p)} for good, evenly and in rotation."),
    (2, lambda p: f"Go back and forth between {p[0]} and {p[1]} forever, giving both equal attention, never the same one twice running."),
    (5, lambda p: f"Fairly and endlessly patrol {AND2(p)}."),
    (3, lambda p: f"Keep patrolling {AND(p)} forever, and keep it fair: no repeat visit to a place until its successor in this list has been visited."),
    (4, lambda p: f"Without stopping, keep visiting {AND(p)}, each getting its fair turn."),
    (2, lambda p: f"Patrol {p[0]} and {p[1]} endlessly, and be fair about it."),
    (3, lambda p: f"Patrol {AND(p)} evenly, forever."),
]
# past avoidance: p[0] is avoided until p[1] is reached
F["past_avoidance"] = [
    (2, lambda p: f"Don't go to {p[0]} until you've been to {p[1]}."),
    (2, lambda p: f"Stay away from {p[0]} until you reach {p[1]}."),
    (2, lambda p: f"Avoid {p[0]} before visiting {p[1]}."),
    (2, lambda p: f"You may not enter {p[0]} before you've visited {p[1]}, and {p[1]} must be reached."),
    (2, lambda p: f"go to {p[1]}, and no {p[0]} before that"),
    (2, lambda p: f"Keep out of {p[0]} until after you've made it to {p[1]}."),
    (2, lambda p: f"Please hold off on visiting {p[0]} until you've reached {p[1]}."),
    (2, lambda p: f"Until {p[1]} has been visited, {p[0]} is off limits."),
    (2, lambda p: f"Get to {p[1]} without passing through {p[0]} on the way."),
    (2, lambda p: f"Under no circumstances enter {p[0]} before you have gotten to {p[1]}."),
    (2, lambda p: f"Make it to {p[1]} first; steer clear of {p[0]} till then."),
    (2, lambda p: f"Reach {p[1]}, and avoid {p[0]} until you do."),
    (2, lambda p: f"Before you've been to {p[1]}, don't go anywhere near {p[0]}."),
    (2, lambda p: f"{p[0]} is forbidden until you reach {p[1]}."),
    (2, lambda p: f"Head to {p[1]} while avoiding {p[0]} along the way."),
]
F["global_avoidance"] = [
    (1, lambda p: f"Never go to {p[0]}."),
    (2, lambda p: f"Stay out of {p[0]} and {p[1]} at all times."),
    (3, lambda p: f"Under no circumstances visit {AND(p)}."),
    (1, lambda p: f"avoid {p[0]}"),
    (4, lambda p: f"Keep away from {AND(p)}, always."),
    (2, lambda p: f"Don't ever set foot in {p[0]} or {p[1]}."),
    (5, lambda p: f"Avoid all of these, no matter what: {', '.join(p)}."),
    (1, lambda p: f"Please make sure you never enter {p[0]}."),
    (3, lambda p: f"You are not allowed to go into {OR(p)}, ever."),
    (2, lambda p: f"Steer clear of {p[0]}, and of {p[1]} too, the whole time."),
    (4, lambda p: f"Never visit any of {AND(p)}."),
    (1, lambda p: f"Whatever you do, stay away from {p[0]}."),
    (3, lambda p: f"stay out of {AND(p)}"),
    (5, lambda p: f"At no point should you enter {AND2(p)}."),
    (2, lambda p: f"{p[0]} and {p[1]} are both off limits."),
]
F["future_avoidance"] = [
    (2, lambda p: f"After you go to {p[0]}, never go to {p[1]}."),
    (2, lambda p: f"Once you've visited {p[0]}, stay away from {p[1]} for good."),
    (2, lambda p: f"If you ever reach {p[0]}, you must avoid {p[1]} from then on."),
    (2, lambda p: f"After a visit to {p[0]}, {p[1]} is off limits forever."),
    (2, lambda p: f"visited {p[0]}? then no more {p[1]}, ever"),
    (2, lambda p: f"From the moment you enter {p[0]}, never again go to {p[1]}."),
    (2, lambda p: f"Should you pass through {p[0]}, do not visit {p[1]} at any later time."),
    (2, lambda p: f"Once {p[0]} has been visited, {p[1]} must never be visited afterwards."),
    (2, lambda p: f"Whenever you've been to {p[0]}, keep out of {p[1]} permanently after that."),
    (2, lambda p: f"Going to {p[0]} means you can't go to {p[1]} anymore afterwards."),
    (2, lambda p: f"Please avoid {p[1]} for the rest of the mission once you've been in {p[0]}."),
    (2, lambda p: f"after {p[0]}, never {p[1]}"),
    (2, lambda p: f"As soon as you get to {p[0]}, {p[1]} becomes permanently forbidden."),
    (2, lambda p: f"You can't go into {p[1]} at any point after you have visited {p[0]}."),
    (2, lambda p: f"Once you've stopped at {p[0]}, don't ever head to {p[1]} afterwards."),
]
# restricted avoidance: n is the count N, one place
F["upper_restricted_avoidance"] = [
    (1, lambda p: f"Visit {p[0]} at most once."),
    (2, lambda p: f"Don't go to {p[0]} more than twice."),
    (3, lambda p: f"You may enter {p[0]} up to three times, no more."),
    (4, lambda p: f"Go to {p[0]} no more than 4 times."),
    (5, lambda p: f"Limit your visits to {p[0]} to five at most."),
    (1, lambda p: f"Enter {p[0]} once at most."),
    (2, lambda p: f"{p[0]}: two visits max."),
    (3, lambda p: f"Never visit {p[0]} on more than three separate occasions."),
    (1, lambda p: f"You can go to {p[0]} at most one time."),
    (4, lambda p: f"Please visit {p[0]} at most four times."),
    (2, lambda p: f"No more than 2 visits to {p[0]}, please."),
    (5, lambda p: f"Cap the number of trips into {p[0]} at 5."),
    (3, lambda p: f"visit {p[0]} three times tops"),
    (2, lambda p: f"You're allowed into {p[0]} twice at the very most."),
    (1, lambda p: f"Don't enter {p[0]} more than a single time."),
]
F["lower_restricted_avoidance"] = [
    (1, lambda p: f"Visit {p[0]} at least once."),
    (2, lambda p: f"Go to {p[0]} two or more times."),
    (3, lambda p: f"Make sure you visit {p[0]} at least three times."),
    (4, lambda p: f"Stop by {p[0]} a minimum of four times."),
    (5, lambda p: f"Visit {p[0]} no fewer than five times."),
    (2, lambda p: f"Hit {p[0]} at least twice."),
    (3, lambda p: f"I need at least 3 separate visits to {p[0]}."),
    (1, lambda p: f"Go to {p[0]} one or more times."),
    (4, lambda p: f"At least four times, please go into {p[0]}."),
    (2, lambda p: f"You must enter {p[0]} on at least two separate occasions."),
    (5, lambda p: f"Visit {p[0]} a minimum of 5 times."),
    (3, lambda p: f"visit {p[0]} 3+ times"),
    (1, lambda p: f"Make at least one visit to {p[0]}."),
    (2, lambda p: f"Visit {p[0]} twice or more."),
    (4, lambda p: f"Go to {p[0]} at least 4 different times."),
]
F["exact_restricted_avoidance"] = [
    (1, lambda p: f"Visit {p[0]} exactly once."),
    (2, lambda p: f"Go to {p[0]} exactly twice."),
    (3, lambda p: f"Visit {p[0]} precisely three times, not more, not less."),
    (4, lambda p: f"Enter {p[0]} exactly 4 times."),
    (5, lambda p: f"Make exactly five visits to {p[0]}."),
    (1, lambda p: f"Go to {p[0]} one time only, no more, no less."),
    (2, lambda p: f"Visit {p[0]} two times, no more and no fewer."),
    (3, lambda p: f"Stop at {p[0]} on exactly three separate occasions."),
    (1, lambda p: f"visit {p[0]} once and only once"),
    (4, lambda p: f"I need exactly four visits to {p[0]}."),
    (2, lambda p: f"Enter {p[0]} exactly 2 times."),
    (5, lambda p: f"You must visit {p[0]} five times exactly."),
    (3, lambda p: f"Go into {p[0]} 3 times, exactly."),
    (2, lambda p: f"Visit {p[0]} twice, and only twice."),
    (1, lambda p: f"Go to {p[0]} a single time, exactly."),
]
F["instantaneous_reaction"] = [
    (2, lambda p: f"Whenever you are at {p[0]}, you must also be at {p[1]}."),
    (2, lambda p: f"Any time {p[0]} is observed, {p[1]} has to hold at that same moment."),
    (2, lambda p: f"Every time you visit {p[0]}, be at {p[1]} at the same time."),
    (2, lambda p: f"Being in {p[0]} requires being in {p[1]} simultaneously."),
    (2, lambda p: f"If you're at {p[0]}, you're at {p[1]} too, always."),
    (2, lambda p: f"{p[0]} always implies {p[1]}, at the very same step."),
    (2, lambda p: f"At every moment, if you're in {p[0]} then you're also in {p[1]}."),
    (2, lambda p: f"Whenever {p[0]} is visited, {p[1]} must be visited at that same instant."),
    (2, lambda p: f"whenever at {p[0]}, also at {p[1]}"),
    (2, lambda p: f"Make sure that whenever you find yourself at {p[0]}, you are simultaneously at {p[1]}."),
    (2, lambda p: f"Each time you reach {p[0]}, you must be in {p[1]} at exactly that moment as well."),
    (2, lambda p: f"Visiting {p[0]} is only allowed while you are also visiting {p[1]}."),
    (2, lambda p: f"Be at {p[1]} whenever you're at {p[0]}."),
    (2, lambda p: f"It must always hold that being at {p[0]} means being at {p[1]} at the same time."),
    (2, lambda p: f"Every moment you spend at {p[0]} has to be a moment at {p[1]} too."),
]
F["delayed_reaction"] = [
    (2, lambda p: f"Every time you visit {p[0]}, go to {p[1]} at some point afterwards."),
    (2, lambda p: f"Whenever you pass {p[0]}, make sure you eventually get to {p[1]}."),
    (2, lambda p: f"If you ever go to {p[0]}, you have to visit {p[1]} later."),
    (2, lambda p: f"Each visit to {p[0]} must be followed, sooner or later, by a visit to {p[1]}."),
    (2, lambda p: f"after every visit to {p[0]}, eventually {p[1]}"),
    (2, lambda p: f"Any time {p[0]} is visited, {p[1]} needs to be visited at some later point."),
    (2, lambda p: f"Whenever you've stopped at {p[0]}, you owe a trip to {p[1]} afterwards."),
    (2, lambda p: f"Respond to each visit to {p[0]} by eventually heading to {p[1]}."),
    (2, lambda p: f"Should you go to {p[0]}, be sure to reach {p[1]} at some time after that, every time."),
    (2, lambda p: f"Visits to {p[0]} always have to be followed by a visit to {p[1]} eventually."),
    (2, lambda p: f"when you see {p[0]}, go to {p[1]} eventually, every single time"),
    (2, lambda p: f"Every time {p[0]} gets a visit, {p[1]} must get one at some point later."),
    (2, lambda p: f"Each time you reach {p[0]}, make your way to {p[1]} at some point thereafter."),
    (2, lambda p: f"A visit to {p[0]} obliges you to visit {p[1]} later on, always."),
    (2, lambda p: f"Whenever you end up at {p[0]}, go on to {p[1]} sometime after."),
]
F["prompt_reaction"] = [
    (2, lambda p: f"Whenever you visit {p[0]}, go to {p[1]} at the very next step."),
    (2, lambda p: f"Every time you're at {p[0]}, your next move must be into {p[1]}."),
    (2, lambda p: f"Right after each visit to {p[0]}, immediately go to {p[1]}."),
    (2, lambda p: f"After {p[0]}, always go straight to {p[1]} next, no stops in between."),
    (2, lambda p: f"each time at {p[0]}, next step {p[1]}"),
    (2, lambda p: f"If you reach {p[0]}, the very next place you visit has to be {p[1]}."),
    (2, lambda p: f"Any time {p[0]} is visited, {p[1]} must be visited immediately afterwards."),
    (2, lambda p: f"Whenever you find yourself at {p[0]}, proceed directly to {p[1]} at the next time step."),
    (2, lambda p: f"Visiting {p[0]} must always be followed at once by visiting {p[1]}."),
    (2, lambda p: f"Go from {p[0]} straight into {p[1]}, every time you're at {p[0]}."),
    (2, lambda p: f"The step right after any visit to {p[0]} has to be {p[1]}."),
    (2, lambda p: f"As soon as you leave {p[0]}, you must be in {p[1]}, without any detour."),
    (2, lambda p: f"Promptly after every stop at {p[0]}, go to {p[1]}."),
    (2, lambda p: f"when at {p[0]}, immediately next go to {p[1]}"),
    (2, lambda p: f"Each time you enter {p[0]}, make {p[1]} your very next location."),
]
F["bound_reaction"] = [
    (2, lambda p: f"Be at {p[1]} if and only if you are at {p[0]}, at every moment."),
    (2, lambda p: f"You are at {p[0]} exactly when you are at {p[1]}."),
    (2, lambda p: f"At all times, visit {p[1]} when, and only when, you visit {p[0]}."),
    (2, lambda p: f"{p[0]} and {p[1]} must always go together: one holds exactly when the other does."),
    (2, lambda p: f"Whenever you're at {p[0]}, be at {p[1]}, and be at {p[1]} only when you're at {p[0]}."),
    (2, lambda p: f"always: at {p[0]} iff at {p[1]}"),
    (2, lambda p: f"At each step, being in {p[0]} and being in {p[1]} must coincide."),
    (2, lambda p: f"Visit {p[1]} whenever you visit {p[0]}, and never visit {p[1]} at any other time."),
    (2, lambda p: f"Make sure {p[1]} is visited at precisely the moments {p[0]} is visited, and at no others."),
    (2, lambda p: f"You can be at {p[0]} if and only if you're at {p[1]} at that same moment."),
    (2, lambda p: f"being at {p[0]} <-> being at {p[1]}, the whole time"),
    (2, lambda p: f"It must always be the case that you are in {p[0]} exactly when you're in {p[1]}."),
    (2, lambda p: f"Occupy {p[1]} at the same time as {p[0]}, and only then."),
    (2, lambda p: f"Treat {p[0]} and {p[1]} as a pair: at any moment you're in both or in neither."),
    (2, lambda p: f"Each time you're at {p[0]}, you're at {p[1]}; each time you're at {p[1]}, you're at {p[0]}."),
]
F["bound_delay"] = [
    (2, lambda p: f"Go to {p[1]} at the next step if and only if you are at {p[0]} now."),
    (2, lambda p: f"Visit {p[1]} right after {p[0]}, and only right after {p[0]}."),
    (2, lambda p: f"The next step is {p[1]} exactly when the current step is {p[0]}."),
    (2, lambda p: f"Every visit to {p[0]} is followed immediately by {p[1]}, and {p[1]} is only ever entered straight after {p[0]}."),
    (2, lambda p: f"at {p[0]} now iff at {p[1]} next"),
    (2, lambda p: f"Enter {p[1]} at the following step precisely when you're in {p[0]}; at no other time."),
    (2, lambda p: f"Whenever you're at {p[0]}, be at {p[1]} one step later, and be at {p[1]} only one step after being at {p[0]}."),
    (2, lambda p: f"{p[1]} must come immediately after {p[0]}, and nothing but {p[0]} may come immediately before {p[1]}."),
    (2, lambda p: f"Always: you are in {p[0]} exactly when your next location is {p[1]}."),
    (2, lambda p: f"One step after {p[0]} you must be at {p[1]}, and you may only be at {p[1]} one step after {p[0]}."),
    (2, lambda p: f"Make {p[1]} your next stop if and only if you are currently at {p[0]}."),
    (2, lambda p: f"Step into {p[1]} immediately after {p[0]}, and only ever right after {p[0]}."),
    (2, lambda p: f"visiting {p[0]} now <-> visiting {p[1]} next step, always"),
    (2, lambda p: f"Be at {p[1]} at the next time step if, and only if, you're at {p[0]} at the current one."),
    (2, lambda p: f"Immediately after {p[0]} comes {p[1]}; {p[1]} never comes at any other time than right after {p[0]}."),
]
F["wait"] = [
    (2, lambda p: f"Stay at {p[0]} until you get to {p[1]}."),
    (2, lambda p: f"Remain in {p[0]} until {p[1]}."),
    (2, lambda p: f"Wait at {p[0]} until you can go to {p[1]}."),
    (2, lambda p: f"Keep yourself inside {p[0]} till you move to {p[1]}."),
    (2, lambda p: f"Hang out at {p[0]} until it's time to head to {p[1]}."),
    (2, lambda p: f"stay in {p[0]} till {p[1]}"),
    (2, lambda p: f"Wait in {p[0]}, then go to {p[1]}; don't go anywhere else in between."),
    (2, lambda p: f"You should be in {p[0]} the whole time until you end up in {p[1]}."),
    (2, lambda p: f"Remain at {p[0]} up to the point you reach {p[1]}."),
    (2, lambda p: f"Hold your position at {p[0]} until you go to {p[1]}."),
    (2, lambda p: f"Stay put at {p[0]} until moving on to {p[1]}."),
    (2, lambda p: f"Be at {p[0]} continuously until you arrive at {p[1]}."),
    (2, lambda p: f"Linger at {p[0]} until you proceed to {p[1]}."),
    (2, lambda p: f"Don't go anywhere but {p[0]} until you're at {p[1]}."),
    (2, lambda p: f"Keep waiting at {p[0]}, and only leave it to go to {p[1]}."),
]

COUNTED = {"upper_restricted_avoidance", "lower_restricted_avoidance", "exact_restricted_avoidance"}
WORLDS = list(SAYS)


def cap(s):
    return s[0].upper() + s[1:] if s and s[0].islower() and not s.startswith(("the ", "a ")) else s


rows = []
for pattern, frames in F.items():
    for i, (n, frame) in enumerate(frames):
        wf = WORLDS[(len(rows) + i) % len(WORLDS)]
        ids = list(SAYS[wf])
        k = 1 if pattern in COUNTED else n
        chosen = rng.sample(ids, k)
        words = [say(wf, r) for r in chosen]
        text = re.sub(r'\.\.(?=[\s"]|$)', '.', frame(words))
        # sentence-initial place names keep their case; otherwise leave the frame's own case
        row = {"world": wf, "pattern": pattern, "text": text,
               "ltl": formula(pattern, chosen, n if pattern in COUNTED else None),
               "places": chosen}
        if pattern in COUNTED:
            row["n"] = n
        if pattern == "exact_restricted_avoidance" and n > 1:
            row["ltl_alt"] = formula("exact_restricted_avoidance_counted", chosen, n)
        rows.append(row)

env = spot.default_environment.instance()
for r in rows:
    for key in ("ltl", "ltl_alt"):
        if key in r:
            f = spot.formula(r[key])          # raises on a parse error
            atoms = {str(a) for a in spot.atomic_prop_collect(f)}
            assert atoms == set(r["places"]), (r, atoms)

with open(HERE / "commands.jsonl", "w") as fh:
    for r in rows:
        fh.write(json.dumps(r, ensure_ascii=False) + "\n")
print(len(rows), "commands")
