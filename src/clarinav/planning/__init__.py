"""LTL motion planning: DFA x region-graph search, then a smooth trajectory through convex regions (Drake)."""

from clarinav.planning.planner import METHODS, plan
from clarinav.planning.plot import plot_plan
from clarinav.planning.result import Plan

__all__ = ["METHODS", "Plan", "plan", "plot_plan"]
