"""The commands that explain from the rules: ``explain`` (--op, --why-optimal,
--compare) and ``ground`` (the ground rules clingo sees)."""

from __future__ import annotations

import sys

from ..errors import KnotaspInputError, NoPlanError, cli_spelling
from ..search.planner import plan
from ..search.options import Limits, Method
from ..words import count
from .common import (
    MANIPULATORS,
    PLAN_NUMBER,
    add_format,
    add_ops_options,
    add_state_options,
    emit_json,
    encoding,
    given_state,
    load,
)


# -- explain ------------------------------------------------------------------------------
def add_explain(sub) -> None:
    sp = sub.add_parser("explain", help="why an operation applies, why a plan is the best",
                        description="Explain from the rules: --op NAME says whether the "
                                    "operation applies to the state (a knot file's initial "
                                    "state, --state or --code), by the ground rules that "
                                    "derive it, or which precondition fails (one, else "
                                    "two), with file and line; --why-optimal gives the lower bound "
                                    "used and where it comes from, each horizon below N_t "
                                    "and how it was refuted, and the criteria of the best "
                                    "plan against the next best; --compare I J puts two "
                                    "ranked plans side by side with the criterion that "
                                    "separates them and the steps where they differ.")
    add_state_options(sp)
    sp.add_argument("--op", metavar="NAME",
                    help="an operation as plans print it, e.g. 'RO_II(C4,C5)': does it "
                         "apply, and why (or why not)")
    sp.add_argument("--why-optimal", action="store_true", help="the proof of N_t, horizon "
                                                               "by horizon")
    sp.add_argument("--compare", type=PLAN_NUMBER, nargs=2, metavar=("I", "J"),
                    help="compare ranked plans I and J")
    add_ops_options(sp, "all")
    sp.add_argument("--manipulators", type=MANIPULATORS, metavar="N",
                    help="available manipulators (default: the file's)")
    sp.add_argument("--method", choices=("auto", "explicit", "horizon"), default="auto",
                    help="how N_t is proven (default: auto)")
    add_format(sp)
    sp.set_defaults(func=cmd_explain)


def cmd_explain(args) -> int:
    from ..explanation.optimality import (
        compare,
        compare_text,
        why_optimal,
        why_optimal_text,
    )
    if sum((bool(args.why_optimal), args.compare is not None, args.op is not None)) != 1:
        raise KnotaspInputError("explain takes --op NAME, --why-optimal or --compare I J "
                                "(one of them)", kind="usage")
    enc = encoding(args)
    if args.op is not None:
        return _explain_op(args, enc)
    if args.file is None or args.state is not None or args.code is not None:
        raise KnotaspInputError("explain --why-optimal and --compare take a knot FILE "
                                "(a task with a goal)", kind="usage")
    task = load(args.file)
    manipulators = args.manipulators if args.manipulators is not None else task.manipulators
    wanted = 2 if args.why_optimal else max(args.compare)
    if args.compare and min(args.compare) < 1:
        raise KnotaspInputError("--compare takes plan numbers from 1", kind="usage")
    try:
        result = plan(task.task, encoding=enc, plans=wanted, method=Method(args.method),
                      limits=Limits(manipulators=manipulators, rank_time=None))
    except NoPlanError as e:
        print(f"knotasp: no plan: {cli_spelling(e.message)}", file=sys.stderr)
        return 1
    if args.why_optimal:
        d = why_optimal(result, task.initial, task.goal)
        text = why_optimal_text(d)
    else:
        if max(args.compare) > len(result.plans):
            raise KnotaspInputError(f"--compare {' '.join(map(str, args.compare))}: the task "
                                    f"has only {count(len(result.plans), 'plan')}",
                                    kind="usage")
        d = compare(result, *args.compare)
        text = compare_text(d)
    if args.format == "json":
        emit_json(d)
    else:
        print(text)
    return 0


def _explain_op(args, enc) -> int:
    from ..explanation.operation import explain_op, explain_op_text
    state, task, _ = given_state(args, "explain --op")
    fixed = task.fixed if task is not None else ()
    d = explain_op(state, args.op, enc, fixed)
    if args.format == "json":
        emit_json(d)
    else:
        print(explain_op_text(d))
    return 0


# -- ground -------------------------------------------------------------------------------
def add_ground(sub) -> None:
    sp = sub.add_parser("ground", help="the ground rules of the operations for a state",
                        description="What clingo sees: every rule of the operation files "
                                    "(their step, name and region parts) and its ground "
                                    "instances whose body holds, for the state (a knot "
                                    "file's initial state, --state or --code) as step 0.")
    add_state_options(sp)
    sp.add_argument("--op-file", action="append", metavar="NAME",
                    help="only this operation file, e.g. ravel_ii.lp (repeatable)")
    add_ops_options(sp, "all")
    add_format(sp)
    sp.set_defaults(func=cmd_ground)


def cmd_ground(args) -> int:
    from ..explanation.operation import file_headers, ground_instances
    state, task, _ = given_state(args, "ground")
    enc = encoding(args)
    rules = ground_instances(state, enc, task.fixed if task is not None else (), args.op_file)
    if args.format == "json":
        used = list(dict.fromkeys(info.source for info, _ in rules))
        headers = file_headers(enc)
        emit_json({"state": state.notation(), "step": 0, "rules": [
            {"rule": f"{info.source}:{info.line}", "text": info.text, "ground": ground_rules}
            for info, ground_rules in rules],
            "files": [{"file": f, "header": headers.get(f, "")} for f in used]})
        return 0
    print(f"% the ground rules of the operation files for {state.notation()} as step t = 0:")
    print("% each rule, then its instances whose body holds")
    for info, ground_rules in rules:
        print(f"% {info.source}:{info.line}  {info.text}")
        for g in ground_rules:
            print(g)
    return 0
