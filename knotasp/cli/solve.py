"""The ``solve`` command: the best plans of a knot file's task, printed or as JSON."""

from __future__ import annotations

import sys
import time
from dataclasses import replace

from ..errors import KnotaspInputError, NoPlanError, cli_spelling
from ..rules.encoding import Encoding
from ..search.options import MAX_STEPS, RANK_TIME, STATE_LIMIT, Limits, Method
from ..search.planner import plan
from ..search.problem import default_max_crossings
from . import progress
from .common import (CROSSINGS, MANIPULATORS, PLAN_NUMBER, SECONDS, STEPS, add_dpi_option,
                     add_format, add_ops_options, add_parallel_options, emit_json, encoding,
                     load, output_path)
from .pictures import add_rope_option
from .render import plan_text


def add_solve(sub) -> None:
    sp = sub.add_parser("solve", help="plan from the initial state to the goal",
                        description="Find a plan with the fewest transitions N_t from a knot "
                                    "file's initial state, through its via states, to its "
                                    "goal, and rank the plans by their grasps; N_t is "
                                    "proven by breadth-first search over the states "
                                    "the rules in encodings/ give (or clingo's horizon "
                                    "search), the ranking's best plans by a dynamic program over the states and "
                                    "grasps held, each graded by clingo's #minimize (or by "
                                    "#minimize alone).  Exit status 1 when there is no plan.")
    sp.add_argument("file", nargs="?", help="knot file, or the name of a bundled knot")
    sp.add_argument("--state", metavar="NOTATION",
                    help="plan from this state instead of a knot file's (no end fixed or "
                         "grasped), e.g. 'E_l-C1+a-C1+b-E_r'")
    sp.add_argument("--goal", metavar="NOTATION",
                    help="plan to this state instead of the file's goal (with --state: "
                         "default the straight rope, E_l-E_r)")
    add_ops_options(sp, "all")
    _add_limits(sp)
    sp.add_argument("--goal-knot", metavar="KNOT",
                    help="plan to any opening of this knot's table diagram instead of the "
                         "file's goal: e.g. '3_1 left', '4_1', '5_2 mirror', '3_1 any'")
    sp.add_argument("--draw", metavar="OUT", help="also write plan 1 as a storyboard (one "
                                                "panel per state, paper Fig. 7) to OUT.svg, "
                                                ".png or .pdf (the draw extra)")
    add_rope_option(sp)
    add_dpi_option(sp)
    sp.add_argument("--method", choices=("auto", "explicit", "horizon"), default="auto",
                    help="how N_t is proven: explicit (breadth-first over the states from "
                         "both ends, then grasps ranked over the shortest-path network), "
                         "horizon (iterative deepening in clingo), or auto: explicit "
                         "(leg by leg between via states) unless it grows too large "
                         "(default: auto; docs/planning.md)")
    sp.add_argument("--ranking", choices=("auto", "minimize"), default="auto",
                    help="how the grasps are ranked over the explicit search's network: "
                         "auto (a dynamic program over the states and the grasps held, "
                         "each plan graded by clingo's #minimize; #minimize over the whole "
                         "network where an extension changes the ranking's rules) or "
                         "minimize (clingo's #minimize over the whole network) (default: "
                         "auto; docs/criteria.md)")
    sp.add_argument("--state-limit", type=int, default=STATE_LIMIT, metavar="N",
                    help="with --method auto, the most states the explicit search holds "
                         "before the horizon search takes over (default: %(default)s; a "
                         "goal by knot type is not handed over: the plan stops there)")
    add_parallel_options(sp)
    sp.add_argument("-q", "--quiet", action="store_true", help="no progress indication")
    sp.add_argument("-v", "--verbose", action="store_true",
                    help="also say which encodings folder and files the plan was made with")
    add_format(sp)
    sp.set_defaults(func=cmd_solve)


def _add_limits(sp) -> None:
    """The options of :class:`~knotasp.search.options.Limits`, and ``--plans``."""
    sp.add_argument("--max-steps", type=STEPS, default=MAX_STEPS, metavar="H",
                    help=f"largest number of transitions to try (default: {MAX_STEPS})")
    sp.add_argument("--max-crossings", type=CROSSINGS, metavar="N",
                    help="no state of the plan has more than N crossings (default: the "
                         "most crossings among the initial, via and goal states)")
    sp.add_argument("--manipulators", type=MANIPULATORS, metavar="N",
                    help="available manipulators: no plan needs more at once (default: "
                         "the file's 'manipulators', else no limit)")
    sp.add_argument("--plans", type=PLAN_NUMBER, default=1, metavar="K",
                    help="print the K best plans, ranked as in paper Table 2 (default: 1)")
    sp.add_argument("--rank-time", type=SECONDS, default=RANK_TIME, metavar="SEC",
                    help="seconds for ranking plans by their grasps; past it the best "
                         "plan found is printed, marked as not proven (default: "
                         f"{RANK_TIME:g}; 0: no limit)")
    sp.add_argument("--time-limit", type=SECONDS, metavar="SEC",
                    help="a limit on the whole command: ranking stops SEC seconds after "
                         "the command started (or at --rank-time, if sooner) and the best "
                         "plan found by then is printed, marked as not proven; the proof "
                         "of N_t itself is not cut short (default: none)")


def _check_bounds(args, task) -> None:
    """What the numbers' own ranges (checked by argparse) do not say: the crossing
    bound is below no state of the task."""
    most = default_max_crossings(task.initial, [*task.via, task.goal])
    if args.max_crossings is not None and args.max_crossings < most:
        raise KnotaspInputError(f"--max-crossings {args.max_crossings} is below the {most} "
                                "crossings of a state of the task", kind="usage")


def encodings_used(enc: Encoding) -> dict:
    """The encodings folder and the files a plan is made with, for --verbose and JSON."""
    from ..resources import encodings_location
    return {"folder": encodings_location(),
            "files": [name for name, _, _ in enc.files(plan=True, grasps=True)]}


def _task(args):
    """The task of a knot file, or of ``--state`` (one of them), its goal replaced by
    ``--goal`` if given."""
    import yaml

    from ..model.knotfile import loads
    if (args.file is None) == (args.state is None):
        raise KnotaspInputError("solve takes a knot FILE or --state NOTATION (one of them)",
                                kind="usage")
    if args.state is not None:
        task = loads(yaml.safe_dump({"name": "state", "initial": args.state,
                                     "goal": "E_l-E_r"}), source="--state")
    else:
        task = load(args.file)
    if args.goal is None:
        return task
    from ..model.notation import parse
    return replace(task, goal=parse(args.goal, source="--goal"), goal_knot=None, goals=[])


def cmd_solve(args) -> int:
    started = time.perf_counter()
    if args.draw:
        output_path(args.draw, "--draw")
    task = _task(args)
    _check_bounds(args, task)
    enc = encoding(args)
    limits = Limits(args.max_steps, args.max_crossings,
                    args.manipulators if args.manipulators is not None else task.manipulators,
                    args.rank_time or None,
                    until=started + args.time_limit if args.time_limit else None)
    try:
        planned = task.task
        if args.goal_knot:
            from ..model.knot_names import openings
            task.goal_knot = args.goal_knot
            planned = replace(planned, goal=tuple(openings(args.goal_knot)))
        method = Method(args.method, state_limit=args.state_limit, jobs=args.jobs,
                        executor=args.executor, ranking=args.ranking)
        result = plan(planned, encoding=enc, limits=limits, method=method,
                      plans=args.plans, progress=progress.search_progress(not args.quiet))
    except NoPlanError as e:
        progress.clear(args)
        if args.format == "json":
            emit_json({"file": task.path, "plans": [], "optimal": False,
                       "reason": e.kind, "message": cli_spelling(e.message),
                       "max_steps": args.max_steps})
        print(f"knotasp: no plan: {cli_spelling(e.message)}", file=sys.stderr)
        return 1
    progress.clear(args)
    if args.draw:  # before the output: a closed pipe (| head) must not lose the picture
        from ..drawing.picture import save
        from .pictures import storyboard
        best = result.plans[0]
        save(storyboard(args, task, best.states, best.steps, f"{task.name}, plan 1"),
             args.draw, dpi=args.dpi)
    _print_result(args, task, enc, limits, result)
    return 0


def _print_result(args, task, enc: Encoding, limits: Limits, result) -> None:
    if args.format == "json":
        emit_json({"file": task.path, **result.to_json(), "ops": list(enc.kinds),
                   "encodings": encodings_used(enc), "goal_knot": task.goal_knot,
                   "max_crossings": result.max_crossings,
                   "manipulators": limits.manipulators, "fixed": task.fixed})
        return
    # the crossing bound restricts the search only if some operation adds crossings
    bounded = "crossing" in enc.kinds or bool(enc.extra)
    print(plan_text(task, result, ",".join(enc.kinds),
                    replace(limits, max_crossings=result.max_crossings if bounded else None),
                    args.plans))
    if args.verbose:
        used = encodings_used(enc)
        print(f"encodings: {used['folder']}")
        print(f"  files: {', '.join(used['files'])}")
