"""Random small grids with random forbidden cells: the planner finds a plan exactly when brute force does.

The brute force enumerates every trace the robot can drive (start cell first, moves between connected,
allowed cells) up to a length that suffices for these formula shapes, and checks each with the trace
evaluator (on `stop_formula`: the trace, then staying in its last cell), independently of the DFA the
planner uses. These shapes all end whenever they can be satisfied, so no lasso is involved.
"""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from clarinav.ltl import evaluate, parse
from clarinav.ltl.omega import stop_formula
from clarinav.planning import plan
from clarinav.world import World, grid_world

# (template, k): a shortest satisfying trace needs at most k stretches of (component size - 1) moves
TEMPLATES = [
    ("F {a}", 1),
    ("F({a} & F {b})", 2),
    ("F {a} & G !{c}", 1),
    ("!{c} U {a}", 1),
    ("F {a} | F {b}", 1),
    ("F {a} & F {b}", 2),
    ("F({a} & F {b}) & G !{c}", 2),
    ("G !{c} & (F {a} | F {b})", 1),
    ("{a} | X F {b}", 2),
]


def _component(world: World) -> set[str]:
    seen = {world.start_region}
    frontier = [world.start_region]
    while frontier:
        for other in world.neighbours(frontier.pop()):
            if other not in seen and other not in world.forbidden:
                seen.add(other)
                frontier.append(other)
    return seen


def _brute_force(world: World, formula, max_length: int) -> bool:
    stack = [(world.start_region,)]
    while stack:
        trace = stack.pop()
        if evaluate(formula, trace):
            return True
        if len(trace) < max_length:
            stack.extend(trace + (other,) for other in world.neighbours(trace[-1]) if other not in world.forbidden)
    return False


@st.composite
def problems(draw):
    rows = draw(st.integers(1, 3))
    cols = draw(st.integers(2 if rows == 1 else 1, max(1, 6 // rows)))
    cells = [f"r{r}_c{c}" for r in range(rows) for c in range(cols)]
    forbidden = draw(st.lists(st.sampled_from(cells[1:]), unique=True, max_size=len(cells) // 2)) if len(cells) > 1 \
        else []
    template, goals = draw(st.sampled_from(TEMPLATES))
    a, b, c = (draw(st.sampled_from(cells)) for _ in range(3))
    return rows, cols, tuple(forbidden), template.format(a=a, b=b, c=c), goals


@settings(max_examples=60, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(problem=problems())
def test_feasibility_matches_brute_force(problem, assert_valid_plan) -> None:
    rows, cols, forbidden, formula, goals = problem
    world = grid_world(rows, cols, forbidden=forbidden)
    bound = 1 + goals * (len(_component(world)) - 1)
    expected = _brute_force(world, stop_formula(parse(formula)), bound)
    result = plan(world, formula, smooth=False)
    assert result.satisfiable == expected, (formula, forbidden, result.reason)
    if expected:
        assert_valid_plan(world, formula, result)
    else:
        assert result.reason
