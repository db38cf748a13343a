"""The commands about one state or knot file: ``show``, ``convert``, ``identify`` and
``knots``."""

from __future__ import annotations

import sys

from ..words import count
from .common import add_format, add_state_options, emit_json, given_state, load, number


# -- show ---------------------------------------------------------------------------------
def add_show(sub) -> None:
    sp = sub.add_parser("show", help="check and explain a crossing state",
                        description="Check a knot file's states (or one --state) for "
                                    "realizability and print their segments and faces.")
    add_state_options(sp)
    add_format(sp)
    sp.set_defaults(func=cmd_show)


def cmd_show(args) -> int:
    from ..model.description import describe, render_text
    state, task, inferred = given_state(args, "show")
    if task is None:
        d = describe(state)
        d["layers_inferred"] = inferred
        if args.format == "json":
            emit_json(d)
        else:
            given = "--state" if args.state is not None else "--code"
            print(render_text(d, f"state given by {given}"
                              + (" (layers inferred by planarity)" if inferred else "")))
        return 0
    d = describe(task.initial)
    d.update({"name": task.name, "file": task.path, "description": task.description,
              "source": task.source, "knot": task.knot, "fixed": task.fixed,
              "grasped": task.grasped, "manipulators": task.manipulators,
              "goal": describe(task.goal), "via": [describe(s) for s in task.via]})
    if args.format == "json":
        emit_json(d)
        return 0
    print(f"{task.name} ({task.path})")
    if task.description:
        print(f"  {task.description.strip()}")
    print(render_text(d, "initial"))
    for i, v in enumerate(d["via"], 1):
        print(render_text(v, f"via {i}"))
    print(render_text(d["goal"], "goal"))
    print_task_extras(task)
    return 0


def print_task_extras(task) -> None:
    """The task's fixed ends, grasps and manipulators, on one line when it has any."""
    extras = []
    if task.fixed:
        extras.append(f"fixed ends: {', '.join(task.fixed)}")
    if task.grasped:
        extras.append(f"grasped: {', '.join(task.grasped)}")
    if task.manipulators is not None:
        extras.append(f"manipulators: {task.manipulators}")
    if extras:
        print("task: " + "; ".join(extras))


# -- convert ------------------------------------------------------------------------------
def add_convert(sub) -> None:
    from ..model.formats import FORMATS
    sp = sub.add_parser("convert", help="convert a knot code between formats",
                        description="Convert a code between the paper's notation and the "
                                    "codes of other knot tools: ext-gauss (pyknotid, an "
                                    "open rope, exact), gauss (regina's signed Gauss code "
                                    "of the closure), pd (KnotInfo's PD code of the "
                                    "closure), dt (the Dowker-Thistlethwaite code) and "
                                    "twisted (the 4 x 2n rope topology array of TWISTED's "
                                    "rope-knot environments, an open rope, exact).  A "
                                    "closed code is cut open in one arc (--cut).  The mappings: docs/formats.md.")
    sp.add_argument("code", help="the code, e.g. '1+c,2-c,3+c,1-c,2+c,3-c'")
    sp.add_argument("--from", dest="source", required=True, choices=FORMATS,
                    help="the code's format")
    sp.add_argument("--to", dest="target", required=True, choices=FORMATS,
                    help="the format to write")
    sp.add_argument("--cut", type=number(int, 0, 10 ** 6), metavar="K",
                    help="where a closed code is cut open: gauss and dt, before its "
                         "passage K (from 0; default 0); pd, in arc K (default: the last "
                         "arc)")
    add_format(sp)
    sp.set_defaults(func=cmd_convert)


def cmd_convert(args) -> int:
    from ..model.formats import from_code, to_code
    state = from_code(args.code, args.source, args.cut)
    out = to_code(state, args.target)
    if args.format == "json":
        emit_json({"from": args.source, "to": args.target, "code": out,
                   "state": state.notation(), "crossings": state.n})
    elif out:
        print(out)
    else:  # an empty code: no line of output, and a word on what it is
        print(f"knotasp: the {args.target} code of a state with no crossing is empty",
              file=sys.stderr)
    return 0


# -- identify -----------------------------------------------------------------------------
def add_identify(sub) -> None:
    sp = sub.add_parser("identify", help="name the knot a rope ties",
                        description="Name the knot type of the rope's closure (by an arc in "
                                    "the face of both ends, else above the whole rope), "
                                    "with its chirality, by its "
                                    "Jones and Alexander polynomials, from KnotInfo's tables of prime knots "
                                    "of up to 13 crossings (shipped with knotasp) and "
                                    "their connected sums, no knot of more crossings than "
                                    "the simplified diagram.  When several knots fit, all "
                                    "are listed; past the table, no name is chosen.  Knot "
                                    "names: docs/formats.md.")
    add_state_options(sp)
    add_format(sp)
    sp.set_defaults(func=cmd_identify)


def cmd_identify(args) -> int:
    from ..model.formats import to_code
    from ..model.knot_names import identify, same_knot
    state, task, _ = given_state(args, "identify")
    claimed = task.knot if task is not None else None
    to_code(state, "pd")  # the closure must exist: same message as convert
    r = identify(state)
    if args.code is not None and args.code[0] == "dt" and _composite_dt(args, r, state):
        return 0
    if args.format == "json":
        emit_json({**r.to_json(), "state": state.renumbered().notation(),
                   "claimed": claimed,
                   "agrees": None if claimed is None else same_knot(claimed, r)})
        return 0
    _print_identification(r)
    return 0


def _composite_dt(args, r, state) -> bool:
    """A DT code of a composite diagram: every knot it can be, printed (True), since
    a DT code does not record how each summand is turned over; False otherwise."""
    from ..model.formats import dt_readings
    readings = dt_readings(args.code[1])
    if len(readings) <= 1:
        return False
    from ..model.knot_names import knots_of_diagrams
    names = knots_of_diagrams(readings)
    if args.format == "json":
        emit_json({**r.to_json(), "knot": None, "candidates": names,
                   "state": state.renumbered().notation(), "claimed": None,
                   "agrees": None, "dt_readings": len(readings)})
        return True
    print("the DT code can be any of: " + ", ".join(names))
    print(f"  a DT code does not record how each summand of a composite diagram is "
          f"turned over: {count(len(readings), 'diagram')} fit it, and their mirror "
          "images")
    return True


def _print_identification(r) -> None:
    top = r.table_crossings
    if r.knot:
        print(r.knot)
    elif r.candidates and not r.beyond_table:
        print("ambiguous: " + ", ".join(r.candidates))
    elif r.candidates:
        print("one of: " + ", ".join(r.candidates) + ", or a knot beyond the table")
    else:
        print(f"not in the table (prime knots of up to {top} crossings, and their "
              "connected sums)")
    if r.beyond_table:
        print(f"  a diagram of {count(r.bound, 'crossing')} was found, more than the "
              f"table's {top}: a knot beyond the table may share these polynomials")
    print(f"  Jones polynomial: {r.invariants['jones']}")
    print(f"  Alexander polynomial: {r.invariants['alexander']}")


# -- knots --------------------------------------------------------------------------------
def add_knots(sub) -> None:
    sp = sub.add_parser("knots", help="list the bundled knot files",
                        description="List the knot files shipped with knotasp.")
    add_format(sp)
    sp.set_defaults(func=cmd_knots)


def cmd_knots(args) -> int:
    from ..resources import bundled_knots
    rows = []
    for name in bundled_knots():
        t = load(name)
        rows.append({"file": f"{name}.yaml", "name": t.name, "knot": t.knot,
                     "initial_crossings": t.initial.n, "goal_crossings": t.goal.n,
                     "fixed": list(t.fixed), "grasped": list(t.grasped),
                     "manipulators": t.manipulators,
                     "description": " ".join(t.description.split())})
    if args.format == "json":
        emit_json(rows)
        return 0
    w = max(len(r["file"]) for r in rows)
    k = max(len("knot"), *(len(r["knot"] or "-") for r in rows))
    print(f"{'file':<{w}}  crossings  {'knot':<{k}}  description")
    for r in rows:
        xs = f"{r['initial_crossings']} -> {r['goal_crossings']}"
        print(f"{r['file']:<{w}}  {xs:<9}  {r['knot'] or '-':<{k}}  "
              f"{first_words(r['description'], 60)}")
    return 0


def first_words(text: str, width: int) -> str:
    """``text`` cut after a whole word to at most ``width`` characters, with an
    ellipsis where it was cut."""
    if len(text) <= width:
        return text
    cut = text[:width - 1].rsplit(" ", 1)[0].rstrip(",;:")
    return cut + "\u2026"
