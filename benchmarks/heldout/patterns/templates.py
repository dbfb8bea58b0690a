"""Gold formulas for the Menghi et al. mission patterns, written the way the Lang2LTL formula sampler
(h2r/Lang2LTL, formula_sampler.py, the version with all 22 pattern types) writes them: Spot prefix
notation, parsed with spot.parse_prefix_ltl and printed in Spot infix.  Re-implemented here from the
published templates (no code copied)."""
import spot


def _finals(p):
    return f"F {p[0]}" if len(p) == 1 else f"& F {p[0]} " + _finals(p[1:])


def _seq(p):
    return f"F {p[0]}" if len(p) == 1 else f"F & {p[0]} " + _seq(p[1:])


def _ordered(p):
    return f"F {p[0]}" if len(p) == 1 else f"& U ! {p[1]} {p[0]} " + _ordered(p[1:])


def _pairs_and(pairs, fn):
    out = fn(*pairs[-1])
    for a, b in reversed(pairs[:-1]):
        out = f"& {fn(a, b)} {out}"
    return out


def _consecutive(p):
    return list(zip(p[:-1], p[1:]))


def _cyclic(p):
    return list(zip(p, p[1:] + p[:1]))


def _no_repeat_before(a, b):      # G(a -> (a W (!a & (!a W b))))
    return f"G i {a} W {a} & ! {a} W ! {a} {b}"


def _strict3(a, b):               # !a U (a U (!a U b))
    return f"U ! {a} U {a} U ! {a} {b}"


def _utils(p):
    return _pairs_and(_consecutive(p), lambda a, b: f"U ! {b} {a}")


def _lower(a, n):
    if n == 1:
        return f"F {a}"
    return f"F & {a} U {a} & ! {a} U ! {a} {_lower(a, n - 1)}"


def _exact(a, n):                 # the sampler's exact_restricted_avoid_fixed, as published
    if n == 1:
        return f"U ! {a} & {a} U {a} G ! {a}"
    return f"U ! {a} & {a} U {a} {_exact(a, n - 1)}"


def _exact_counted(a, n):         # exactly n separate visits (left in between): the intended meaning
    if n == 1:
        return f"U ! {a} & {a} U {a} G ! {a}"
    return f"U ! {a} & {a} U {a} & ! {a} {_exact_counted(a, n - 1)}"


def prefix(pattern, p, n=None):
    p = list(p)
    if pattern == "visit":
        return _finals(p)
    if pattern == "sequenced_visit":
        return _seq(p)
    if pattern == "ordered_visit":
        return _ordered(p)
    if pattern == "strictly_ordered_visit":
        f = _ordered(p)
        return f if len(p) == 1 else f"& {f} {_pairs_and(_consecutive(p), _strict3)}"
    if pattern == "fair_visit":
        f = _finals(p)
        return f if len(p) == 1 else f"& {f} {_pairs_and(_cyclic(p), _no_repeat_before)}"
    if pattern == "patrolling":
        return _pairs_and([(x, None) for x in p], lambda a, _: f"G F {a}")
    if pattern == "sequenced_patrolling":
        return "G " + _seq(p)
    if pattern == "ordered_patrolling":
        f = "G " + _seq(p)
        if len(p) == 1:
            return f
        c3 = _pairs_and(_consecutive(p), lambda a, b: _no_repeat_before(b, a))
        return f"& & {f} {_utils(p)} {c3}"
    if pattern == "strictly_ordered_patrolling":
        f = prefix("ordered_patrolling", p)
        return f if len(p) == 1 else f"& {f} {_pairs_and(_consecutive(p), _no_repeat_before)}"
    if pattern == "fair_patrolling":
        f = "G " + _finals(p)
        return f if len(p) == 1 else f"& {f} {_pairs_and(_cyclic(p), _no_repeat_before)}"
    if pattern == "past_avoidance":
        a, b = p
        return f"U ! {a} {b}"
    if pattern == "global_avoidance":
        return _pairs_and([(x, None) for x in p], lambda a, _: f"G ! {a}")
    if pattern == "future_avoidance":
        a, b = p
        return f"G i {a} G ! {b}"
    if pattern == "upper_restricted_avoidance":
        return f"! {_lower(p[0], n + 1)}"
    if pattern == "lower_restricted_avoidance":
        return _lower(p[0], n)
    if pattern == "exact_restricted_avoidance":
        return _exact(p[0], n)
    if pattern == "exact_restricted_avoidance_counted":
        return _exact_counted(p[0], n)
    a, b = p
    return {
        "instantaneous_reaction": f"G i {a} {b}",
        "delayed_reaction": f"G i {a} F {b}",
        "prompt_reaction": f"G i {a} X {b}",
        "bound_reaction": f"G e {a} {b}",
        "bound_delay": f"G e {a} X {b}",
        "wait": f"U {a} {b}",
    }[pattern]


def formula(pattern, p, n=None):
    parsed = spot.parse_prefix_ltl(prefix(pattern, p, n))
    assert not parsed.errors, (pattern, p, n)
    return str(parsed.f)


if __name__ == "__main__":
    for pat in ["visit", "sequenced_visit", "ordered_visit", "strictly_ordered_visit", "fair_visit",
                "patrolling", "sequenced_patrolling", "ordered_patrolling", "strictly_ordered_patrolling",
                "fair_patrolling", "global_avoidance"]:
        print(pat, "|", formula(pat, "ab"), "|", formula(pat, "abc"))
    for pat in ["past_avoidance", "future_avoidance", "instantaneous_reaction", "delayed_reaction",
                "prompt_reaction", "bound_reaction", "bound_delay", "wait"]:
        print(pat, "|", formula(pat, "ab"))
    for pat in ["upper_restricted_avoidance", "lower_restricted_avoidance", "exact_restricted_avoidance",
                "exact_restricted_avoidance_counted"]:
        print(pat, "|", formula(pat, "a", 1), "|", formula(pat, "a", 2))
