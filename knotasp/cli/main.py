"""The ``knotasp`` command line.

Exit status: 0 success, 1 no plan / nothing found (or an invalid plan, for
check-plan), 2 bad input or usage, 130 interrupted (Ctrl-C).
Bad input never shows a traceback: the message names the file, line or token.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from pathlib import Path

from .. import __version__, limits
from ..model.description import describe, render_text
from ..errors import KnotaspError, KnotaspInputError, NoPlanError, cli_spelling
from ..rules.encoding import Encoding, parse_kinds
from ..model.knotfile import load as _load_task
from ..search.networks import network, to_dot, to_graphml, write_json, write_text
from ..search.planner import MAX_STEPS, RANK_TIME, plan
from ..search.problem import default_max_crossings
from ..check.validate import check_plan, load_plans
from ..model.notation import parse_state
from ..model.planarity import infer_layers
from ..resources import bundled_knots
from ..words import count


def _number(kind, lo, hi, what: str | None = None):
    """An argparse type: a whole number (``kind=int``) or a finite number of seconds
    (``kind=float``) from ``lo`` to ``hi``; anything else is a usage error (exit 2)
    that says what was expected, never a value wrapped by clingo's 32-bit integers."""
    import math

    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"expected {'a whole number' if kind is int else 'a number'}, got "
                f"{text!r}") from None
        if kind is float and not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(
                f"expected {lo:g} to {hi:g}{' (' + what + ')' if what else ''}, got {text}")
        return value

    parse.__name__ = "number"
    return parse


def _direction(text: str) -> tuple[float, float, float]:
    """An argparse type: a direction in space, ``X,Y,Z`` or an axis ``x``, ``y``, ``z``."""
    import math
    axes = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}
    if text.strip().lower() in axes:
        return axes[text.strip().lower()]
    try:
        v = tuple(float(c) for c in text.split(","))
    except ValueError:
        v = ()
    if len(v) != 3 or not all(math.isfinite(c) for c in v) or not any(v):
        raise argparse.ArgumentTypeError(f"expected X,Y,Z (three numbers, not all 0) or "
                                         f"x, y or z, got {text!r}")
    return v


#: the command line's numbers, each checked at the boundary
_STEPS = _number(int, 0, limits.MAX_STEPS)
_CROSSINGS = _number(int, 0, limits.MAX_CROSSINGS)
_MANIPULATORS = _number(int, 0, limits.MAX_MANIPULATORS, "more means no limit: leave it out")
_PLAN_NUMBER = _number(int, 1, limits.MAX_PLANS)
_SECONDS = _number(float, 0, limits.MAX_SECONDS)


def _emit_json(obj) -> None:
    sys.stdout.write(json.dumps(obj, indent=2) + "\n")


# -- show ---------------------------------------------------------------------------------
def cmd_from_curve(args) -> int:
    from ..drawing.curve import read_points, state_from_curve
    points = read_points(args.points, args.points_format)
    state = state_from_curve(points, source=args.points, direction=args.view)
    if args.format == "json":
        # a projection of a curve in space is planar by construction: no test needed
        _emit_json({"file": args.points, "points": len(points), "state": state.notation(),
                    "crossings": state.n, "realizable": True})
    else:
        print(state.notation())
    return 0


def _given_state(args, command: str):
    """The state a command is given: a knot FILE, --state NOTATION or --code FORMAT
    CODE, exactly one of them.  Returns ``(state, task, layers_inferred)``; ``task``
    is the knot file's, or None."""
    given = [x is not None for x in (args.file, args.state, getattr(args, "code", None))]
    if sum(given) != 1:
        raise KnotaspInputError(f"{command} takes a knot FILE, --state NOTATION or --code "
                                "FORMAT CODE (one of them)", kind="usage")
    if args.file is not None:
        task = load(args.file)
        return task.initial, task, False
    if args.state is not None:
        raw = parse_state(args.state, source="--state")
        return infer_layers(raw, source="--state"), None, not raw.has_layers()
    from ..model.formats import from_code
    return from_code(args.code[1], args.code[0]), None, False


def _add_state_options(sp) -> None:
    """The arguments of :func:`_given_state`."""
    sp.add_argument("file", nargs="?", help="knot file, or the name of a bundled knot")
    sp.add_argument("--state", help="a state in paper notation, e.g. 'E_l-C1+a-C1+b-E_r'")
    sp.add_argument("--code", nargs=2, metavar=("FORMAT", "CODE"),
                    help="a knot code (docs/formats.md), e.g. --code pd "
                         "'X[1,5,2,4] X[3,1,4,6] X[5,3,6,2]'")


def cmd_draw(args) -> int:
    from ..drawing.layout import geometry
    as_json = args.format == "json" or (args.output or "").lower().endswith(".json")
    if args.output:
        _output_path(args.output, "-o", (".json",) if as_json else PICTURES)
    state, task, _ = _given_state(args, "draw")
    fixed: tuple = ()
    if task is not None:
        state = task.goal if args.goal else task.initial
        fixed = task.fixed
    elif args.goal:
        raise KnotaspInputError("--goal draws a knot file's goal state: give a knot FILE, "
                                "not --state or --code", kind="usage")
    names = state.renumbered().segments()
    for g in args.grasp or ():
        if g not in names:
            raise KnotaspInputError(f"--grasp {g}: not a segment of {state.notation()}; "
                                    f"its segments are {', '.join(names)}", kind="usage",
                                    token=g)
    geo = geometry(state)
    if as_json:
        if args.output:
            from ..output import atomic_write
            with atomic_write(args.output) as f:
                f.write(json.dumps(geo.to_json(), indent=2) + "\n")
        else:
            _emit_json(geo.to_json())
        return 0
    from ..drawing.picture import draw_state, save
    fig = draw_state(geo, segments=args.segments, grasp=args.grasp or (), fixed=fixed)
    if args.output:
        save(fig, args.output, dpi=args.dpi)
    else:
        save(fig, sys.stdout.buffer, "svg")
    return 0


class _Version(argparse.Action):
    """``--version``: the version and the folder the rules are read from, unwrapped
    (a path must stay whole to be opened)."""

    def __call__(self, parser, namespace, values, option_string=None):
        from ..resources import encodings_location
        print(f"knotasp {__version__}\nencodings: {encodings_location()}")
        parser.exit()


#: the suffixes of the pictures knotasp writes
PICTURES = (".svg", ".png", ".pdf")


def _output_path(out: str, option: str, suffixes=PICTURES) -> str:
    """Check an output path before the work starts: its suffix is one of ``suffixes``
    and a file can be written there (bad input otherwise)."""
    from ..output import check_writable
    if not out.lower().endswith(tuple(suffixes)):
        kinds = ", ".join(suffixes[:-1]) + (" or " if len(suffixes) > 1 else "") + suffixes[-1]
        raise KnotaspInputError(f"{option} {out}: expected a {kinds} file", kind="usage",
                                token=out)
    check_writable(out, option)
    return out


def cmd_draw_plan(args) -> int:
    from ..drawing.picture import draw_plan, save
    _output_path(args.output, "-o")
    task = load(args.file)
    try:
        text = Path(args.plan_file).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise KnotaspInputError(f"no such file: {args.plan_file}", kind="missing-file",
                                source=args.plan_file) from None
    except (OSError, UnicodeDecodeError) as e:
        raise KnotaspInputError(f"cannot read the plan: {e}", kind="bad-plan",
                                source=args.plan_file) from None
    plans = load_plans(text, args.plan_file)  # the one reader of plans, as check-plan's
    if not 1 <= args.plan <= len(plans):
        raise KnotaspInputError(f"--plan {args.plan}: the file holds "
                                f"{count(len(plans), 'plan')}", kind="usage",
                                source=args.plan_file)
    p = plans[args.plan - 1]
    if p.states is None:
        raise KnotaspInputError('a plan to draw needs its "states", as knotasp solve '
                                "--format json writes them", kind="bad-plan",
                                source=args.plan_file)
    states = [infer_layers(parse_state(x, source=args.plan_file), source=args.plan_file)
              for x in p.states]
    steps = [{**(st if isinstance(st, dict) else {}), "operation": o}
             for st, o in zip(p.steps or [{}] * len(p.operations), p.operations)]
    save(draw_plan(states, steps, fixed=task.fixed, title=f"{task.name}, plan {args.plan}"),
         args.output, dpi=args.dpi)
    return 0


def cmd_convert(args) -> int:
    from ..model.formats import from_code, to_code
    state = from_code(args.code, args.source, args.cut)
    out = to_code(state, args.target)
    if args.format == "json":
        _emit_json({"from": args.source, "to": args.target, "code": out,
                    "state": state.notation(), "crossings": state.n})
    elif out:
        print(out)
    else:  # an empty code: no line of output, and a word on what it is
        print(f"knotasp: the {args.target} code of a state with no crossing is empty",
              file=sys.stderr)
    return 0


def load(path):
    """A knot file for a command; what it states that does not hold is a warning on
    stderr (e.g. a ``knot:`` that its closure is not)."""
    task = _load_task(path)
    for w in task.warnings:
        print(f"knotasp: warning: {w}", file=sys.stderr)
    return task


def cmd_explain(args) -> int:
    from ..explanation.optimality import compare, compare_text, why_optimal, why_optimal_text
    if sum((bool(args.why_optimal), args.compare is not None, args.op is not None)) != 1:
        raise KnotaspInputError("explain takes --op NAME, --why-optimal or --compare I J "
                                "(one of them)", kind="usage")
    enc = Encoding(parse_kinds(args.ops), tuple(args.encoding or ()))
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
        result = plan(task.initial, task.goals or task.goal, via=task.via, encoding=enc,
                      fixed=task.fixed, grasped=task.grasped, manipulators=manipulators,
                      plans=wanted, method=args.method, rank_time=None)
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
        _emit_json(d)
    else:
        print(text)
    return 0


def _explain_op(args, enc) -> int:
    from ..explanation.operation import explain_op, explain_op_text
    state, task, _ = _given_state(args, "explain --op")
    fixed = task.fixed if task is not None else ()
    d = explain_op(state, args.op, enc, fixed)
    if args.format == "json":
        _emit_json(d)
    else:
        print(explain_op_text(d))
    return 0


def cmd_ground(args) -> int:
    from ..explanation.operation import ground_instances
    state, task, _ = _given_state(args, "ground")
    enc = Encoding(parse_kinds(args.ops), tuple(args.encoding or ()))
    rules = ground_instances(state, enc, task.fixed if task is not None else (),
                             args.op_file)
    if args.format == "json":
        _emit_json({"state": state.notation(), "step": 0, "rules": [
            {"rule": f"{info.source}:{info.line}", "text": info.text, "ground": ground_rules}
            for info, ground_rules in rules]})
        return 0
    print(f"% the ground rules of the operation files for {state.notation()} as step t = 0:")
    print("% each rule, then its instances whose body holds")
    for info, ground_rules in rules:
        print(f"% {info.source}:{info.line}  {info.text}")
        for g in ground_rules:
            print(g)
    return 0


def cmd_identify(args) -> int:
    from ..model.knot_names import identify, same_knot
    state, task, _ = _given_state(args, "identify")
    claimed = task.knot if task is not None else None
    from ..model.formats import to_code
    to_code(state, "pd")  # the closure must exist: same message as convert
    r = identify(state)
    if args.code is not None and args.code[0] == "dt":
        from ..model.formats import dt_readings
        readings = dt_readings(args.code[1])
        if len(readings) > 1:  # a composite diagram: each summand may be turned over
            from ..model.knot_names import knots_of_diagrams
            names = knots_of_diagrams(readings)
            if args.format == "json":
                _emit_json({**r.to_json(), "knot": None, "candidates": names,
                            "state": state.renumbered().notation(), "claimed": None,
                            "agrees": None, "dt_readings": len(readings)})
                return 0
            print("the DT code can be any of: " + ", ".join(names))
            print(f"  a DT code does not record how each summand of a composite diagram is "
                  f"turned over: {count(len(readings), 'diagram')} fit it, and their mirror "
                  "images")
            return 0
    if args.format == "json":
        _emit_json({**r.to_json(), "state": state.renumbered().notation(),
                    "claimed": claimed,
                    "agrees": None if claimed is None else same_knot(claimed, r)})
        return 0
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
    return 0


def cmd_show(args) -> int:
    state, task, inferred = _given_state(args, "show")
    if task is None:
        d = describe(state)
        d["layers_inferred"] = inferred
        if args.format == "json":
            _emit_json(d)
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
        _emit_json(d)
        return 0
    print(f"{task.name} ({task.path})")
    if task.description:
        print(f"  {task.description.strip()}")
    print(render_text(d, "initial"))
    for i, v in enumerate(d["via"], 1):
        print(render_text(v, f"via {i}"))
    print(render_text(d["goal"], "goal"))
    extras = []
    if task.fixed:
        extras.append(f"fixed ends: {', '.join(task.fixed)}")
    if task.grasped:
        extras.append(f"grasped: {', '.join(task.grasped)}")
    if task.manipulators is not None:
        extras.append(f"manipulators: {task.manipulators}")
    if extras:
        print("task: " + "; ".join(extras))
    return 0


# -- knots --------------------------------------------------------------------------------
def cmd_knots(args) -> int:
    rows = []
    for name in bundled_knots():
        t = load(name)
        rows.append({"file": f"{name}.yaml", "name": t.name, "knot": t.knot,
                     "initial_crossings": t.initial.n, "goal_crossings": t.goal.n,
                     "description": " ".join(t.description.split())})
    if args.format == "json":
        _emit_json(rows)
        return 0
    w = max(len(r["file"]) for r in rows)
    k = max(len("knot"), *(len(r["knot"] or "-") for r in rows))
    print(f"{'file':<{w}}  crossings  {'knot':<{k}}  description")
    for r in rows:
        xs = f"{r['initial_crossings']} -> {r['goal_crossings']}"
        print(f"{r['file']:<{w}}  {xs:<9}  {r['knot'] or '-':<{k}}  "
              f"{_first_words(r['description'], 60)}")
    return 0


def _first_words(text: str, width: int) -> str:
    """``text`` cut after a whole word to at most ``width`` characters, with an
    ellipsis where it was cut."""
    if len(text) <= width:
        return text
    cut = text[:width - 1].rsplit(" ", 1)[0].rstrip(",;:")
    return cut + "\u2026"


# -- progress -----------------------------------------------------------------------------
def _progress(enabled: bool, line):
    """A progress reporter for long runs: ``line(*args)`` rewritten in place on stderr,
    only when stderr is a terminal (never in pipes, files or tests)."""
    if not enabled or not sys.stderr.isatty():
        return None

    def report(*args) -> None:
        sys.stderr.write("\r  " + line(*args) + " ...\x1b[K")
        sys.stderr.flush()

    return report


def _search_progress(enabled: bool):
    """The progress line of a search: what is being proved and the time gone by,
    rewritten at least every second while clingo searches."""
    state = {"what": "", "shown": -1}

    def line(what, seconds) -> str:
        if what is not None:
            state["what"] = what
        return f"{state['what']} ({seconds:.0f} s)"

    report = _progress(enabled, line)
    if report is None:
        return None

    def tick(what, seconds) -> None:
        if what is not None or int(seconds) != state["shown"]:
            state["shown"] = int(seconds)
            report(what, seconds)

    return tick


def _clear_progress(args) -> None:
    if sys.stderr.isatty() and not args.quiet:
        sys.stderr.write("\r\x1b[K")


# -- network ------------------------------------------------------------------------------

def cmd_network(args) -> int:
    if args.draw:
        _output_path(args.draw, "--draw")
    task = load(args.file)
    kinds = parse_kinds(args.ops)
    start = task.initial if args.start == "initial" else task.goal
    if args.max_crossings is not None and args.max_crossings < start.n:
        raise KnotaspInputError(f"--max-crossings {args.max_crossings} is below the "
                                f"{count(start.n, 'crossing')} of the {args.start} state", kind="usage")
    enc = Encoding(kinds, tuple(args.encoding or ()))
    g = network(start, enc, fixed=task.fixed, max_crossings=args.max_crossings,
                progress=_progress(not args.quiet,
                                   lambda n, m: f"{count(n, 'state')}, {count(m, 'transition')}"))
    _clear_progress(args)
    if args.draw:  # before the output: a closed pipe (| head) must not lose the picture
        from ..drawing.picture import DENSE_NETWORK, draw_network, save
        if g.number_of_nodes() > DENSE_NETWORK:
            print(f"knotasp: warning: a network of {count(g.number_of_nodes(), 'state')} and "
                  f"{count(g.number_of_edges(), 'transition')} is drawn by state numbers "
                  "and is dense to read; --max-crossings or fewer --ops give a smaller one",
                  file=sys.stderr)
        save(draw_network(g, title=f"{task.name}: {args.ops} network from the "
                                   f"{args.start} state"), args.draw, dpi=args.dpi)
    if args.format == "json":
        write_json(g, sys.stdout)
    elif args.format == "dot":
        print(to_dot(g))
    elif args.format == "graphml":
        print(to_graphml(g))
    else:
        write_text(g, sys.stdout)
    return 0


# -- solve --------------------------------------------------------------------------------
def _check_bounds(args, task) -> None:
    """What the numbers' own ranges (checked by argparse) do not say: the crossing
    bound is below no state of the task."""
    most = default_max_crossings(task.initial, [*task.via, task.goal])
    if args.max_crossings is not None and args.max_crossings < most:
        raise KnotaspInputError(f"--max-crossings {args.max_crossings} is below the {most} "
                                "crossings of a state of the task", kind="usage")


def _fmt_value(v) -> str:
    return "-" if v is None else f"{v:g}"


def _grasp_cell(step) -> str:
    """A step's grasps as in paper Table 2: ``T_c- of L_{3b,r}``; a new grasp is
    marked ``*``, a grasp held still ``hold L_x``."""
    if step.no_grasp_data:
        return "(no grasp data)"
    return " + ".join(str(g) + ("*" if g.new else "") for g in step.grasps)


def render_ranking(plans) -> list[str]:
    """The plans as rows of paper Table 2: a column per transition (headed by the
    crossing counts when every plan has the same), then max N_m, N_t, N_c and
    realizability; under each row, the operations."""
    n = max(p.N_t for p in plans)
    counts = {tuple(s.n for s in p.states) for p in plans}
    if len(counts) == 1:
        (c,) = counts
        heads = [f"{c[i]}\u2192{c[i + 1]}" for i in range(n)]
    else:
        heads = [f"step {i + 1}" for i in range(n)]
    rows = [["plan", *heads, "max N_m", "N_t", "N_c", "realizability"]]
    for i, p in enumerate(plans, 1):
        cells = [_grasp_cell(s) for s in p.steps] + [""] * (n - p.N_t)
        rows.append([str(i), *cells, _fmt_value(p.N_m), str(p.N_t), _fmt_value(p.N_c),
                     _fmt_value(p.realizability)])
        rows.append(["", *p.operations, *[""] * (n - p.N_t), "", "", "", ""])
    widths = [max(len(r[j]) for r in rows) for j in range(len(rows[0]))]
    return ["  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows]


def render_plan(task, result, ops: str, manipulators, max_crossings: int | None,
                asked: int = 1, max_steps: int = MAX_STEPS) -> str:
    """The plan as text: the operations on one line, the criteria, then the states
    with each step's grasps; with several plans, first their ranking (Table 2)."""
    p = result.plans[0]
    lines = [f"{task.name} ({task.path}): {p.states[0].n} -> {p.states[-1].n} crossings, "
             f"--ops {ops}" + (f", fixed: {', '.join(task.fixed)}" if task.fixed else "")
             + (f", grasped: {', '.join(task.grasped)}" if task.grasped else "")
             + (f", manipulators: {manipulators}" if manipulators else "")]
    bound = (f" among states of at most {count(max_crossings, 'crossing')}"
             if max_crossings else "")
    if task.goal_knot:
        from ..model.knot_names import goal_meaning
        lines.append(f"goal: {task.goal_knot}, {goal_meaning(task.goal_knot)}; reached "
                     f"{p.states[-1].notation()}")
    if asked > 1:
        lines.append(f"{count(len(result.plans), 'plan')}, best first: fewest N_t, then N_c, then "
                     f"best realizability, then fewest max N_m (* = a new grasp)")
        lines += render_ranking(result.plans)
        if len(result.plans) < asked and result.ranking_stopped:
            lines.append(f"(the {count(len(result.plans), 'plan')} ranked within "
                         "--rank-time; more may exist)")
        elif len(result.plans) < asked and all(q.proven for q in result.plans):
            lines.append(f"(only {count(len(result.plans), 'plan')} of up to "
                         f"{count(max_steps, 'transition')}"
                         + (f" through states of at most {count(max_crossings, 'crossing')}"
                            if max_crossings else "")
                         + ")")
        late = [str(i) for i, q in enumerate(result.plans, 1) if not q.proven]
        if late:
            lines.append(f"plan {', '.join(late)}: the best found within --rank-time, not "
                         f"proven to be the next best")
        lines.append("")
        lines.append("plan 1 in detail:")
    lines.append("plan: " + (" \u2192 ".join(p.operations) or "(empty: the initial state "
                                                              "is the goal)"))
    lines.append(f"N_t = {p.N_t}" + (f" (optimal: no plan has fewer transitions{bound})"
                                     if result.optimal else ""))
    if not p.graded and result.grasps_requested:
        lines.append("grasps: no grasp plan found within --rank-time; the plan of "
                     "crossing states is given alone")
    if p.graded:
        lines.append(f"N_c = {p.N_c}, max N_m = {p.N_m}, realizability = "
                     f"{_fmt_value(p.realizability)}"
                     + ("" if p.proven else "   (best found within --rank-time, not "
                                            "proven optimal)"))
    b = result.bound
    if b is not None and b.source == "derived":
        lines.append(f"crossing-count bound: no operation changes the walk by more than "
                     f"{count(b.passages, 'passage')}, derived from the rules")
    elif b is not None and b.source == "none":
        lines.append("crossing-count bound: none (the extension files' largest change was "
                     "not derived in time), so every shorter horizon was searched in full")
    if result.method == "explicit":
        lines.append("proven by the explicit search: every shorter plan refuted by "
                     "breadth-first search from both ends")
    if result.direction == "backward":
        lines.append("found backwards, as the paper plans knotting: the goal raveled down "
                     "to the initial state, then reversed")
    for i, st in enumerate(p.states):
        lines.append(f"  S{i + 1}  {st.notation()}")
        if i < len(p.steps):
            step = p.steps[i]
            alt = step.alternatives
            lines.append(f"        {step.operation}"
                         + (f"   (also: {', '.join(alt)})" if alt else ""))
            if p.graded:
                how = _grasp_cell(step)
                if step.moving:
                    how += f"   (realizability {_fmt_value(step.realizability)})"
                lines.append(f"          grasp: {how}")
            if step.region:
                lines.append("          region: " + ", ".join(f"{g} ({r})"
                                                             for r, g in step.region))
    return "\n".join(lines)


def _encodings_used(enc: Encoding) -> dict:
    """The encodings folder and the files a plan is made with, for --verbose and JSON."""
    from ..resources import encodings_location
    return {"folder": encodings_location(),
            "files": [name for name, _, _ in enc.files(plan=True, grasps=True)]}


def cmd_solve(args) -> int:
    if args.draw:
        _output_path(args.draw, "--draw")
    task = load(args.file)
    _check_bounds(args, task)
    kinds = parse_kinds(args.ops)
    enc = Encoding(kinds, tuple(args.encoding or ()))
    manipulators = args.manipulators if args.manipulators is not None else task.manipulators
    try:
        goal = task.goals or task.goal
        if args.goal_knot:
            from ..model.knot_names import openings
            task.goal_knot, goal = args.goal_knot, openings(args.goal_knot)
        result = plan(task.initial, goal, via=task.via, encoding=enc, fixed=task.fixed,
                      grasped=task.grasped, manipulators=manipulators, plans=args.plans,
                      rank_time=args.rank_time or None,
                      max_steps=args.max_steps, max_crossings=args.max_crossings,
                      method=args.method, progress=_search_progress(not args.quiet))
    except NoPlanError as e:
        _clear_progress(args)
        if args.format == "json":
            _emit_json({"file": task.path, "plans": [], "optimal": False,
                        "reason": e.kind, "message": cli_spelling(e.message),
                        "max_steps": args.max_steps})
        print(f"knotasp: no plan: {cli_spelling(e.message)}", file=sys.stderr)
        return 1
    _clear_progress(args)
    if args.draw:  # before the output: a closed pipe (| head) must not lose the picture
        from ..drawing.picture import draw_plan, save
        best = result.plans[0]
        save(draw_plan(best.states, best.steps, fixed=task.fixed,
                       title=f"{task.name}, plan 1"), args.draw, dpi=args.dpi)
    if args.format == "json":
        doc = {"file": task.path, **result.to_json(), "ops": list(kinds),
               "encodings": _encodings_used(enc),
               "goal_knot": task.goal_knot,
               "max_crossings": result.max_crossings, "manipulators": manipulators,
               "fixed": task.fixed}
        _emit_json(doc)
    else:
        # the crossing bound restricts the search only if some operation adds crossings
        bounded = "crossing" in kinds or bool(enc.extra)
        print(render_plan(task, result, ",".join(kinds), manipulators,
                          result.max_crossings if bounded else None, args.plans,
                          args.max_steps))
        if args.verbose:
            used = _encodings_used(enc)
            print(f"encodings: {used['folder']}")
            print(f"  files: {', '.join(used['files'])}")
    return 0


# -- check-plan ---------------------------------------------------------------------------
def cmd_check_plan(args) -> int:
    task = load(args.file)
    try:
        with open(args.plan, encoding="utf-8") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as e:
        raise KnotaspInputError(f"cannot read plan file: {e}", kind="missing-file",
                                source=args.plan) from None
    docs = load_plans(text, args.plan)
    if args.plan_number is not None and not 1 <= args.plan_number <= len(docs):
        raise KnotaspInputError(f"--plan {args.plan_number}: the file holds "
                                f"{count(len(docs), 'plan')}", kind="usage",
                                token=str(args.plan_number))
    chosen = ([args.plan_number] if args.plan_number is not None
              else list(range(1, len(docs) + 1)))
    enc = Encoding(parse_kinds(args.ops), tuple(args.encoding or ()))
    verdicts = []
    for i in chosen:
        doc = docs[i - 1]
        verdicts.append(check_plan(task, doc.operations, doc.states, enc, source=args.plan,
                                   grasps=doc.grasps, criteria=doc.criteria,
                                   manipulators=args.manipulators))
    valid = all(v.valid for v in verdicts)
    if args.format == "json":
        _emit_json({"valid": valid, "checked": chosen, "of": len(docs),
                    "plans": [{"plan": i, **v.to_json()} for i, v in zip(chosen, verdicts)]})
    elif len(docs) == 1:
        v = verdicts[0]
        print(("plan is " if v.valid else "plan is invalid: ") + v.message)
    else:
        for i, v in zip(chosen, verdicts):
            print(f"plan {i}: " + ("" if v.valid else "invalid: ") + v.message)
        bad = [str(i) for i, v in zip(chosen, verdicts) if not v.valid]
        which = (f"plan {chosen[0]}" if len(chosen) == 1
                 else f"all {len(chosen)} plans")
        print(f"checked {which} of {len(docs)}: "
              + ("valid" if valid else f"invalid: plan{'s' if len(bad) > 1 else ''} "
                                       f"{', '.join(bad)}"))
    return 0 if valid else 1


def _add_dpi_option(sp) -> None:
    from ..drawing.picture import DPI
    sp.add_argument("--dpi", type=_number(int, 10, 1200), default=DPI, metavar="DPI",
                    help=f"resolution of a PNG picture, dots per inch (10 to 1200, "
                         f"default: {DPI})")


def _add_ops_options(sp, default: str) -> None:
    sp.add_argument("--ops", default=default,
                    help="operation kinds: a comma list of raveling, arranging, crossing, "
                         f"or all (default: {default})")
    sp.add_argument("--encoding", action="append", metavar="FILE.lp",
                    help="load more ASP rules beside the built-in ones (repeatable); an "
                         "operation type defined there is used under its own name")


# -- parser -------------------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="knotasp",
        description="Plan rope manipulation, knotting and unknotting, over qualitative "
                    "crossing states (Wakamatsu et al.), with ASP rules solved by clingo.")
    p.add_argument("--version", action=_Version, nargs=0,
                   help="show the version and the encodings folder read, and exit")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    def fmt(sp, choices=("text", "json")):
        sp.add_argument("--format", choices=choices, default="text",
                        help="output format (default: text)")

    sp = sub.add_parser("show", help="check and explain a crossing state",
                        description="Check a knot file's states (or one --state) for "
                                    "realizability and print their segments and faces.")
    _add_state_options(sp)
    fmt(sp)
    sp.set_defaults(func=cmd_show)

    from ..model.formats import FORMATS
    sp = sub.add_parser("convert", help="convert a knot code between formats",
                        description="Convert a code between the paper's notation and the "
                                    "codes of other knot tools: ext-gauss (pyknotid, an "
                                    "open rope, exact), gauss (regina's signed Gauss code "
                                    "of the closure), pd (KnotInfo's PD code of the "
                                    "closure) and dt (the Dowker-Thistlethwaite code).  A closed code is cut open in one arc "
                                    "(--cut).  The mappings: docs/formats.md.")
    sp.add_argument("code", help="the code, e.g. '1+c,2-c,3+c,1-c,2+c,3-c'")
    sp.add_argument("--from", dest="source", required=True, choices=FORMATS,
                    help="the code's format")
    sp.add_argument("--to", dest="target", required=True, choices=FORMATS,
                    help="the format to write")
    sp.add_argument("--cut", type=_number(int, 0, 10 ** 6), metavar="K",
                    help="where a closed code is cut open: gauss and dt, before its "
                         "passage K (from 0; default 0); pd, in arc K (default: the last "
                         "arc)")
    fmt(sp)
    sp.set_defaults(func=cmd_convert)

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
    _add_state_options(sp)
    sp.add_argument("--op", metavar="NAME",
                    help="an operation as plans print it, e.g. 'RO_II(C4,C5)': does it "
                         "apply, and why (or why not)")
    sp.add_argument("--why-optimal", action="store_true", help="the proof of N_t, horizon "
                                                               "by horizon")
    sp.add_argument("--compare", type=_PLAN_NUMBER, nargs=2, metavar=("I", "J"),
                    help="compare ranked plans I and J")
    _add_ops_options(sp, "all")
    sp.add_argument("--manipulators", type=_MANIPULATORS, metavar="N",
                    help="available manipulators (default: the file's)")
    sp.add_argument("--method", choices=("auto", "explicit", "horizon"), default="auto",
                    help="how N_t is proven (default: auto)")
    fmt(sp)
    sp.set_defaults(func=cmd_explain)

    sp = sub.add_parser("ground", help="the ground rules of the operations for a state",
                        description="What clingo sees: every rule of the operation files "
                                    "(their step, name and region parts) and its ground "
                                    "instances whose body holds, for the state (a knot "
                                    "file's initial state, --state or --code) as step 0.")
    _add_state_options(sp)
    sp.add_argument("--op-file", action="append", metavar="NAME",
                    help="only this operation file, e.g. ravel_ii.lp (repeatable)")
    _add_ops_options(sp, "all")
    fmt(sp)
    sp.set_defaults(func=cmd_ground)

    sp = sub.add_parser("identify", help="name the knot a rope ties",
                        description="Name the knot type of the rope's closure (by an arc in "
                                    "the face of both ends, else above the whole rope), "
                                    "with its chirality, by its "
                                    "Jones and Alexander polynomials, from KnotInfo's table of prime knots "
                                    "of up to 10 crossings (13 with the tables extra) and "
                                    "their connected sums, no knot of more crossings than "
                                    "the simplified diagram.  When several knots fit, all "
                                    "are listed; past the table, no name is chosen.  Knot "
                                    "names: docs/formats.md.")
    _add_state_options(sp)
    fmt(sp)
    sp.set_defaults(func=cmd_identify)

    sp = sub.add_parser("draw", help="draw a state as a rope in the plane",
                        description="Draw a knot file's initial state (or its goal, or one "
                                    "--state or --code) as a smooth rope: the under strand broken at "
                                    "each crossing, crossings labelled with their types, "
                                    "the ends and fixtures marked.  Needs matplotlib "
                                    "(pip install 'knotasp[draw]').  --format json gives "
                                    "the rope as 3-D points instead (from-curve reads "
                                    "them back as the same state).")
    _add_state_options(sp)
    sp.add_argument("--goal", action="store_true", help="draw the file's goal state")
    sp.add_argument("-o", "--output", metavar="OUT", help="write OUT.svg, OUT.png or "
                                                         "OUT.pdf (default: SVG on stdout)")
    sp.add_argument("--segments", action="store_true", help="label every segment L_{x,y}")
    sp.add_argument("--grasp", action="append", metavar="SEG",
                    help="highlight segment SEG, e.g. 'L_{3b,r}' (repeatable)")
    _add_dpi_option(sp)
    sp.add_argument("--format", choices=("svg", "json"), default="svg",
                    help="svg: the picture (its kind from -o's suffix); json: the rope as "
                         "3-D points, which from-curve reads (also chosen by -o OUT.json)")
    sp.set_defaults(func=cmd_draw)

    sp = sub.add_parser("draw-plan", help="draw a plan as a storyboard",
                        description="Draw a plan (the JSON of 'knotasp solve --format json', "
                                    "or any {\"states\": [...], \"steps\": [...]}) as a "
                                    "storyboard in the style of paper Fig. 7: one panel per "
                                    "state, the operation over the next panel, the grasped "
                                    "segments and their unit motions (new grasps and grasps "
                                    "carried over in two colours).  Needs matplotlib.")
    sp.add_argument("file", help="knot file, or the name of a bundled knot (for its fixed ends)")
    sp.add_argument("plan_file", metavar="PLAN.json", help="the plan")
    sp.add_argument("-o", "--output", required=True, metavar="OUT",
                    help="write OUT.svg, OUT.png or OUT.pdf")
    sp.add_argument("--plan", type=_PLAN_NUMBER, default=1, metavar="N",
                    help="which plan of the file (default: 1)")
    _add_dpi_option(sp)
    sp.set_defaults(func=cmd_draw_plan, format="text")

    sp = sub.add_parser("from-curve", help="the crossing state of a rope given as 3-D points",
                        description="Read a rope as a polyline of 3-D points, ordered from "
                                    "E_l to E_r, and print its crossing state: the "
                                    "self-intersections of its projection to the xy-plane, "
                                    "the layer from the heights there, the type from the "
                                    "handedness (README, 'Sign convention').  Needs numpy "
                                    "(pip install 'knotasp[draw]').")
    sp.add_argument("points", help="points file: CSV (x,y,z per line), JSON "
                                   "([[x,y,z], ...], or draw --format json's object) or "
                                   "NumPy .npy; - reads standard input")
    sp.add_argument("--points-format", choices=("csv", "json", "npy"),
                    help="the file's format (default: from its suffix; for - JSON or CSV "
                         "by the text)")
    sp.add_argument("--view", type=_direction, default=(0.0, 0.0, 1.0), metavar="X,Y,Z",
                    help="the direction towards the viewer: the rope is projected along it "
                         "and what is nearer the viewer is above (default: 0,0,1, the "
                         "xy-plane seen from above; x, y and z name the axes)")
    fmt(sp)
    sp.set_defaults(func=cmd_from_curve)

    sp = sub.add_parser("network", help="generate a state transition network",
                        description="Generate the state transition network reachable from "
                                    "a knot file's initial (or goal) state (paper Fig. 6).")
    sp.add_argument("file", help="knot file, or the name of a bundled knot")
    sp.add_argument("--from", dest="start", choices=("initial", "goal"), default="initial",
                    help="the state to start from (default: initial)")
    _add_ops_options(sp, "raveling")
    sp.add_argument("--max-crossings", type=_CROSSINGS, metavar="N",
                    help="keep states of at most N crossings (required with crossing "
                         "operations)")
    sp.add_argument("--draw", metavar="OUT", help="also draw the network (paper Fig. 6) to "
                                                "OUT.svg, .png or .pdf: states in rows by "
                                                "crossings, each drawn up to 40 states")
    _add_dpi_option(sp)
    sp.add_argument("-q", "--quiet", action="store_true", help="no progress indication")
    fmt(sp, ("text", "json", "dot", "graphml"))
    sp.set_defaults(func=cmd_network)

    sp = sub.add_parser("solve", help="plan from the initial state to the goal",
                        description="Find a plan with the fewest transitions N_t from a knot "
                                    "file's initial state, through its via states, to its "
                                    "goal, and rank the plans by their grasps; N_t is "
                                    "proven by breadth-first search over the states "
                                    "the rules in encodings/ give (or clingo's horizon "
                                    "search), the ranking by clingo's optimization.  Exit status 1 when there is no plan.")
    sp.add_argument("file", help="knot file, or the name of a bundled knot")
    _add_ops_options(sp, "all")
    sp.add_argument("--max-steps", type=_STEPS, default=MAX_STEPS, metavar="H",
                    help=f"largest number of transitions to try (default: {MAX_STEPS})")
    sp.add_argument("--max-crossings", type=_CROSSINGS, metavar="N",
                    help="no state of the plan has more than N crossings (default: the "
                         "most crossings among the initial, via and goal states)")
    sp.add_argument("--manipulators", type=_MANIPULATORS, metavar="N",
                    help="available manipulators: no plan needs more at once (default: "
                         "the file's 'manipulators', else no limit)")
    sp.add_argument("--plans", type=_PLAN_NUMBER, default=1, metavar="K",
                    help="print the K best plans, ranked as in paper Table 2 (default: 1)")
    sp.add_argument("--rank-time", type=_SECONDS, default=RANK_TIME, metavar="SEC",
                    help="seconds for ranking plans by their grasps; past it the best "
                         "plan found is printed, marked as not proven (default: "
                         f"{RANK_TIME:g}; 0: no limit)")
    sp.add_argument("--goal-knot", metavar="KNOT",
                    help="plan to any opening of this knot's table diagram instead of the "
                         "file's goal: e.g. '3_1 left', '4_1', '5_2 mirror', '3_1 any'")
    sp.add_argument("--draw", metavar="OUT", help="also write plan 1 as a storyboard (one "
                                                "panel per state, paper Fig. 7) to OUT.svg, "
                                                ".png or .pdf (the draw extra)")
    _add_dpi_option(sp)
    sp.add_argument("--method", choices=("auto", "explicit", "horizon"), default="auto",
                    help="how N_t is proven: explicit (breadth-first over the states from "
                         "both ends, then grasps ranked over the shortest-path network), "
                         "horizon (iterative deepening in clingo), or auto: explicit "
                         "(leg by leg between via states) unless it grows too large "
                         "(default: auto; docs/planning.md)")
    sp.add_argument("-q", "--quiet", action="store_true", help="no progress indication")
    sp.add_argument("-v", "--verbose", action="store_true",
                    help="also say which encodings folder and files the plan was made with")
    fmt(sp)
    sp.set_defaults(func=cmd_solve)

    sp = sub.add_parser("check-plan", help="replay a plan and report the first invalid step",
                        description="Replay a plan (the JSON of 'knotasp solve', or any "
                                    "{\"operations\": [...], \"states\": [...]}) from a knot "
                                    "file's initial state with the same encodings, and "
                                    "report the first step that does not apply; its grasps and unit motions too, when the plan gives them.  Exit "
                                    "status 0 valid, 1 invalid, 2 bad input.")
    sp.add_argument("file", help="knot file, or the name of a bundled knot")
    sp.add_argument("plan", help="plan file (JSON)")
    sp.add_argument("--plan", dest="plan_number", type=_PLAN_NUMBER, metavar="N",
                    help="check only the N-th plan of the file (default: every plan)")
    _add_ops_options(sp, "all")
    sp.add_argument("--manipulators", type=_MANIPULATORS, metavar="N",
                    help="available manipulators, for checking the plan's grasps "
                         "(default: the file's 'manipulators')")
    fmt(sp)
    sp.set_defaults(func=cmd_check_plan)

    sp = sub.add_parser("knots", help="list the bundled knot files",
                        description="List the knot files shipped with knotasp.")
    fmt(sp)
    sp.set_defaults(func=cmd_knots)
    return p


def _error_json(kind: str, message: str, source=None, line=None) -> None:
    """An error under ``--format json``: ``{"error": {...}}`` on stdout as well."""
    _emit_json({"error": {"kind": kind, "message": message, "file": source, "line": line}})


class _Parser(argparse.ArgumentParser):
    """argparse, with usage errors as JSON too when the command line asks for JSON."""

    def error(self, message):
        argv = sys.argv[1:] if _ARGV is None else _ARGV
        if "json" in argv and any(a == "--format" or a.startswith("--format=")
                                  for a in argv):
            _error_json("usage", message)
        super().error(message)


#: the arguments being parsed (for _Parser.error)
_ARGV: list[str] | None = None


def _parse(parser: argparse.ArgumentParser, argv):
    """The arguments; an unknown option is reported with the usage of its own command
    (``knotasp solve --frobnicate`` shows solve's usage, not the top level's)."""
    args, unknown = parser.parse_known_args(argv)
    if unknown:
        sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
        sub.choices[args.command].error(f"unrecognized arguments: {' '.join(unknown)}")
    return args


def _quiet_stdout() -> None:
    """After the reader of stdout has gone (``| head``): send what is left to
    /dev/null, so that Python's own flush at exit does not fail once more."""
    import os
    with contextlib.suppress(OSError, ValueError):
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())


def main(argv: list[str] | None = None) -> int:
    global _ARGV
    parser = build_parser()
    _ARGV = argv
    args = _parse(parser, argv)
    as_json = getattr(args, "format", "text") == "json"
    try:
        code = args.func(args)
        sys.stdout.flush()
        return code
    except KnotaspInputError as e:
        print(f"knotasp: error: {e}", file=sys.stderr)
        if as_json:
            _error_json(e.kind, e.message, e.source, e.line)
        return 2
    except KnotaspError as e:
        print(f"knotasp: {e}", file=sys.stderr)
        if as_json:
            _error_json(getattr(e, "kind", "error"), str(e))
        return 1
    except BrokenPipeError:  # e.g. piped into head: what was asked for was read
        _quiet_stdout()
        return 0
    except OSError as e:  # the output cannot be written: a full disk, a closed terminal
        _quiet_stdout()
        print(f"knotasp: error: cannot write the output: {e.strerror or e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("knotasp: interrupted", file=sys.stderr)
        if argv is None:  # the program itself: end now, without freeing what the
            import os     # interrupted work built (a large network takes seconds) or
            sys.stderr.flush()  # waiting for a grounding left in its thread (control.py)
            os._exit(130)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
