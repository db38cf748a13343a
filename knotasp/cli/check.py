"""The ``check-plan`` command: a plan from a file replayed from a knot file's state."""

from __future__ import annotations

from ..errors import KnotaspInputError
from ..words import count
from .common import (MANIPULATORS, PLAN_NUMBER, add_format, add_ops_options, emit_json,
                     encoding, load, read_plan_file)


def add_check_plan(sub) -> None:
    sp = sub.add_parser("check-plan", help="replay a plan and report the first invalid step",
                        description="Replay a plan (the JSON of 'knotasp solve', or any "
                                    "{\"operations\": [...], \"states\": [...]}) from a knot "
                                    "file's initial state with the same encodings, and "
                                    "report the first step that does not apply; its grasps and unit motions too, when the plan gives them.  Exit "
                                    "status 0 valid, 1 invalid, 2 bad input.")
    sp.add_argument("file", help="knot file, or the name of a bundled knot")
    sp.add_argument("plan", help="plan file (JSON)")
    sp.add_argument("--plan", dest="plan_number", type=PLAN_NUMBER, metavar="N",
                    help="check only the N-th plan of the file (default: every plan)")
    add_ops_options(sp, "all")
    sp.add_argument("--manipulators", type=MANIPULATORS, metavar="N",
                    help="available manipulators, for checking the plan's grasps "
                         "(default: the file's 'manipulators')")
    add_format(sp)
    sp.set_defaults(func=cmd_check_plan)


def cmd_check_plan(args) -> int:
    from ..check.validate import check_plan, load_plans
    task = load(args.file)
    docs = load_plans(read_plan_file(args.plan), args.plan)
    if args.plan_number is not None and not 1 <= args.plan_number <= len(docs):
        raise KnotaspInputError(f"--plan {args.plan_number}: the file holds "
                                f"{count(len(docs), 'plan')}", kind="usage",
                                token=str(args.plan_number))
    chosen = ([args.plan_number] if args.plan_number is not None
              else list(range(1, len(docs) + 1)))
    enc = encoding(args)
    verdicts = []
    for i in chosen:
        doc = docs[i - 1]
        verdicts.append(check_plan(task, doc.operations, doc.states, enc, source=args.plan,
                                   grasps=doc.grasps, criteria=doc.criteria,
                                   manipulators=args.manipulators))
    valid = all(v.valid for v in verdicts)
    if args.format == "json":
        emit_json({"valid": valid, "checked": chosen, "of": len(docs),
                   "plans": [{"plan": i, **v.to_json()} for i, v in zip(chosen, verdicts)]})
    else:
        _print_verdicts(chosen, verdicts, len(docs))
    return 0 if valid else 1


def _print_verdicts(chosen, verdicts, of: int) -> None:
    if of == 1:
        v = verdicts[0]
        print(("plan is " if v.valid else "plan is invalid: ") + v.message)
        return
    for i, v in zip(chosen, verdicts):
        print(f"plan {i}: " + ("" if v.valid else "invalid: ") + v.message)
    bad = [str(i) for i, v in zip(chosen, verdicts) if not v.valid]
    which = f"plan {chosen[0]}" if len(chosen) == 1 else f"all {len(chosen)} plans"
    print(f"checked {which} of {of}: "
          + ("valid" if not bad else f"invalid: plan{'s' if len(bad) > 1 else ''} "
                                     f"{', '.join(bad)}"))
