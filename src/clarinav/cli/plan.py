"""`clarinav plan`: a path through a world map that satisfies an LTL formula over its region ids."""

from __future__ import annotations

import argparse

from clarinav.cli.common import (
    EXIT_INFEASIBLE,
    EXIT_OK,
    add_json_flag,
    add_world_option,
    load_world_arg,
    print_json,
    report_error,
    report_warning,
)

METHOD_CHOICES = ("discrete", "gcs")


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "plan", help="plan a path that satisfies an LTL formula",
        description="Plan a path through the map that satisfies an LTL formula (Spot syntax) whose atoms are "
                    "region ids. A task that can end is planned to stop inside its last goal; one that never "
                    "ends (patrolling, trigger rules) gets a lasso: a prefix, then a cycle repeated forever. "
                    "Exit 0 with a plan, 2 on bad input, 3 when no plan exists.")
    add_world_option(parser)
    parser.add_argument("--ltl", required=True, metavar="FORMULA",
                        help='e.g. "F(red_room & F green_room) & G !blue_room"')
    parser.add_argument("--method", choices=METHOD_CHOICES, default="discrete",
                        help="discrete: DFA x map search, then a smooth curve through the chosen regions "
                             "(default); gcs: full Graph-of-Convex-Sets solve, which also reports a lower bound")
    parser.add_argument("--no-smooth", action="store_true",
                        help="return the polyline through door midpoints instead of a smooth trajectory")
    parser.add_argument("--start", metavar="REGION",
                        help="start in this region (at its centre, or at --start-point) instead of the map's start")
    parser.add_argument("--start-point", metavar="X,Y", type=_point,
                        help="start at this point (in --start, or in the region containing it)")
    parser.add_argument("--plot", metavar="out.png", help="also draw the map and the path (.png or .svg)")
    parser.add_argument("--export", nargs=2, metavar=("FORMAT", "DIR"),
                        help="also write the plan for a robot: 'nav2 DIR' writes path.yaml, waypoints.yaml, "
                             "keepout.yaml and send_to_nav2.py into DIR (see docs/robot.md)")
    parser.add_argument("--mcap", action="store_true", help="with --export nav2, also write DIR/plan.mcap")
    add_json_flag(parser)
    parser.set_defaults(handler=_plan)


def _point(text: str) -> tuple[float, float]:
    parts = text.split(",")
    try:
        x, y = (float(part) for part in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y (two numbers), got '{text}'") from None
    return x, y


def _plan(args: argparse.Namespace) -> int:
    from clarinav.errors import InputError
    from clarinav.planning import plan, plot_plan
    from clarinav.planning.spec import resolve_formula

    if args.plot and not args.plot.lower().endswith((".png", ".svg")):
        raise InputError(f"--plot must end in .png or .svg, got '{args.plot}'")
    if args.export and args.export[0] != "nav2":
        raise InputError(f"--export supports 'nav2', got '{args.export[0]}'")
    world = load_world_arg(args.world, warn=False)   # map warnings are `clarinav world show`'s business
    formula = resolve_formula(world, args.ltl)   # the one reading of the text: the plan and the export share it
    result = plan(world, formula, method=args.method, smooth=not args.no_smooth, start_region=args.start,
                  start_point=args.start_point)
    for message in result.warnings:
        report_warning(message)
    if args.plot:
        plot_plan(world, result, args.plot)
    exported = None
    if args.export and result.satisfiable:
        from clarinav.ros import export_nav2

        exported = export_nav2(world, result, args.export[1], formula=formula, mcap=args.mcap)
    if args.json:
        print_json(result.to_json())
    elif result.satisfiable:
        print(f"plan for {result.ltl}")
        print(f"  regions: {' -> '.join(result.regions)}")
        bound = "" if result.lower_bound is None else f" (lower bound {result.lower_bound:.2f} m)"
        print(f"  cost: {result.cost:.2f} m{bound}, {len(result.waypoints)} waypoints")
        if result.cycle:
            print(f"  then forever: {' -> '.join(result.cycle)}")
            print(f"  cycle cost: {result.cycle_cost:.2f} m per lap, {len(result.cycle_waypoints)} waypoints")
        print(f"  planner: {result.planner}, {result.dfa_states} DFA states, {result.time_ms['total']:.0f} ms")
        if args.plot:
            print(f"  wrote {args.plot}")
        if exported is not None:
            print(f"  wrote {', '.join(exported.files)} to {exported.directory}"
                  + (f" (keepout: {', '.join(exported.kept_out)})" if exported.kept_out else ""))
    if not result.satisfiable:
        if not args.json:
            report_error(f"no plan: {result.reason}")
        return EXIT_INFEASIBLE
    return EXIT_OK
