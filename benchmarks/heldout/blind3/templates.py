"""Gold formulas (Spot infix) for the 22 Menghi et al. (2019) robotic mission patterns.

Main gold = the published templates as the Lang2LTL formula sampler writes them (the catalogue implementation
peer NL-to-LTL work uses), with issue 10's two overrides: future avoidance is G(a -> X G !b), and counted
visits (at least / at most / exactly N) are separate visits, leaving the place in between.
`alt()` gives the PsALM-site form (with X) for the five order/fairness patterns whose two published
writings differ only in whether the robot may stay several steps in a place; the scorer accepts either.
"""
import spot


def F(x): return f"F({x})"
def G(x): return f"G({x})"
def AND(xs): return " & ".join(f"({x})" for x in xs)


def seq(p):
    return f"F({p[0]})" if len(p) == 1 else f"F({p[0]} & {seq(p[1:])})"


def not_before(p):                      # (!l2 U l1) & (!l3 U l2) ...
    return [f"!{b} U {a}" for a, b in zip(p, p[1:])]


def no_repeat_before(a, b):             # after a, no new visit of a before b (staying in a allowed)
    return f"G({a} -> ({a} W (!{a} & (!{a} W {b}))))"


def strict3(a, b):                      # !a U (a U (!a U b))
    return f"!{a} U ({a} U (!{a} U {b}))"


def at_least(a, n):
    return f"F({a})" if n == 1 else f"F({a} & F(!{a} & {at_least(a, n - 1)}))"


def cyc(p): return list(zip(p, p[1:] + p[:1]))
def cons(p): return list(zip(p, p[1:]))


def gold(pattern, p, n=None):
    p = list(p)
    if pattern == "visit":
        f = AND([f"F {x}" for x in p])
    elif pattern == "sequenced_visit":
        f = seq(p)
    elif pattern == "ordered_visit":
        f = AND([seq(p)] + not_before(p))
    elif pattern == "strictly_ordered_visit":
        f = AND([seq(p)] + not_before(p) + [strict3(a, b) for a, b in cons(p)])
    elif pattern == "fair_visit":
        f = AND([f"F {x}" for x in p] + [no_repeat_before(a, b) for a, b in cyc(p)])
    elif pattern == "patrolling":
        f = AND([f"G F {x}" for x in p])
    elif pattern == "sequenced_patrolling":
        f = G(seq(p))
    elif pattern == "ordered_patrolling":
        f = AND([G(seq(p))] + not_before(p) + [no_repeat_before(b, a) for a, b in cons(p)])
    elif pattern == "strictly_ordered_patrolling":
        f = AND([gold("ordered_patrolling", p)] + [no_repeat_before(a, b) for a, b in cons(p)])
    elif pattern == "fair_patrolling":
        f = AND([f"G F {x}" for x in p] + [no_repeat_before(a, b) for a, b in cyc(p)])
    elif pattern == "past_avoidance":
        f = f"!{p[0]} U {p[1]}"
    elif pattern == "global_avoidance":
        f = AND([f"G !{x}" for x in p])
    elif pattern == "future_avoidance":
        f = f"G({p[0]} -> X G !{p[1]})"
    elif pattern == "lower_restricted_avoidance":
        f = at_least(p[0], n)
    elif pattern == "upper_restricted_avoidance":
        f = f"!({at_least(p[0], n + 1)})"
    elif pattern == "exact_restricted_avoidance":
        f = AND([at_least(p[0], n), f"!({at_least(p[0], n + 1)})"])
    else:
        a, b = p
        f = {"instantaneous_reaction": f"G({a} -> {b})", "delayed_reaction": f"G({a} -> F {b})",
             "prompt_reaction": f"G({a} -> X {b})", "bound_reaction": f"G({a} <-> {b})",
             "bound_delay": f"G({a} <-> X {b})", "wait": f"{a} U {b}"}[pattern]
    return str(spot.formula(f))


def _x_after(a, b):                     # G(a -> X(!a U b))
    return f"G({a} -> X(!{a} U {b}))"


def alt(pattern, p, n=None):
    """PsALM-style writing with X (the robot leaves a place at the next step); None when identical."""
    p = list(p)
    if pattern == "exact_restricted_avoidance":   # the published template ends in G !a: the robot leaves after the last visit
        return str(spot.formula(f"({gold(pattern, p, n)}) & F G !{p[0]}"))
    if len(p) < 2:
        return None
    if pattern == "strictly_ordered_visit":
        f = AND([seq(p)] + not_before(p) + [f"!{a} U ({a} & X(!{a} U {b}))" for a, b in cons(p)])
    elif pattern == "fair_visit":
        f = AND([f"F {x}" for x in p] + [f"G({a} -> X(!{a} W {b}))" for a, b in cyc(p)])
    elif pattern == "ordered_patrolling":
        f = AND([G(seq(p))] + not_before(p) + [_x_after(b, a) for a, b in cyc(p)])
    elif pattern == "strictly_ordered_patrolling":
        f = AND([alt("ordered_patrolling", p)] + [_x_after(a, b) for a, b in cyc(p)])
    elif pattern == "fair_patrolling":
        f = AND([f"G F {x}" for x in p] + [_x_after(a, b) for a, b in cyc(p)])
    else:
        return None
    g = spot.formula(f)
    return None if spot.are_equivalent(g, spot.formula(gold(pattern, p, n))) else str(g)
