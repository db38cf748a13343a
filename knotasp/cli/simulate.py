"""The ``simulate`` command: a plan executed on a physical rope (the sim extra)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..errors import KnotaspInputError
from ..words import count
from . import progress
from .common import (PLAN_NUMBER, add_format, emit_json, load, number, output_path,
                     plan_step, read_plan_file)


def add_simulate(sub) -> None:
    sp = sub.add_parser("simulate", help="execute a plan on a physical rope and check each step",
                        description="Execute a plan on a physical rope (MuJoCo's cable: "
                                    "bending, twisting and self-contact, on a table) and "
                                    "read the rope's shape back after each step: the step "
                                    "is reached when the rope's crossing state is the "
                                    "plan's next state.  Without PLAN.json, the plan solve "
                                    "finds.  Exit status 0 when every step is reached, 1 "
                                    "when one is not (the run stops there), 2 for bad "
                                    "input.  Needs the sim extra (pip install "
                                    "'knotasp[sim]'); docs/simulation.md.")
    sp.add_argument("file", help="knot file, or the name of a bundled knot")
    sp.add_argument("plan_file", metavar="PLAN.json", nargs="?",
                    help="the plan (solve --format json); default: the plan solve finds")
    sp.add_argument("--plan", type=PLAN_NUMBER, default=1, metavar="N",
                    help="which plan of the file (default: 1)")
    sp.add_argument("-o", "--output", metavar="RUN.json",
                    help="write the run: per step the planned and reached states, each "
                         "hand's grasp point and trajectory (the waypoints), the largest "
                         "tension and the rope's curve")
    sp.add_argument("--movie", metavar="OUT",
                    help="also write a movie of the rope through the plan, OUT.gif (or "
                         ".mp4, with ffmpeg): the hands, the fixtures and each step's "
                         "operation on every frame")
    sp.add_argument("--seed", type=number(int, 0, 2 ** 31 - 1), default=0, metavar="S",
                    help="the rope run: 0, the model as drawn (default); else the initial "
                         "rope perturbed and its friction, stiffness and damping drawn "
                         "within 25%% of the model's by this seed, unknown to the motion "
                         "search")
    sp.add_argument("--motion", choices=("search", "rule"), default="search",
                    help="search: each step's motion (grasp point, reach, direction, "
                         "height, an anchoring hand where one is free) is searched on "
                         "model variants before it runs (default); rule: each step by "
                         "its motion rule")
    sp.add_argument("--corners", action="store_true",
                    help="the motion search's two model variants beside the model are "
                         "the springiest and the stickiest rope within 25%% of it, not "
                         "drawn (docs/simulation.md)")
    sp.add_argument("--replans", type=number(int, 0, 1000), default=6, metavar="N",
                    help="closed loop: after a step the rope did not execute, plan again "
                         "from the state it reached, at most N times (0: open loop; "
                         "default: 6); with --loop model, where the model refuses a step")
    sp.add_argument("--loop", choices=("closed", "model"), default="closed",
                    help="closed: replan from what the rope reached (default); model: "
                         "never plan from the rope's reading, which only scores each "
                         "step; plan again only where the motion search finds no motion "
                         "that executes the step on every model variant, which is then "
                         "not run (open loop on the rope, closed on its model)")
    sp.add_argument("--realizability", default="paper", metavar="TABLE",
                    help="the realizability table the plan and its replans are ranked "
                         "by: paper, measured (on the rope model, knotasp calibrate) or a "
                         "file of realizability/6 facts (default: paper)")
    sp.add_argument("--ties", default="measured", metavar="TABLE",
                    help="the order among equally good plans, the plan's and the "
                         "replans': by their realizability under this table, as the "
                         "grasp rules grade it (default: measured, the table measured "
                         "on the rope model; none: the ranking's own order)")
    sp.add_argument("-q", "--quiet", action="store_true", help="no progress indication")
    add_format(sp)
    sp.set_defaults(func=cmd_simulate)


def _plan_of(args, task):
    """The states and steps to execute: the plan file's N-th plan, checked against the
    task, or the plan solve finds."""
    from ..model.notation import parse
    if args.plan_file is None:
        from ..search.planner import solve
        from ..search.replan import RANKED
        ranked = solve(task, realizability=args.realizability,
                       plans=1 if args.ties == "none" else RANKED).plans
        best = _ordered(args, task, ranked, groups=1)[0]
        return best.states, best.steps
    from ..check.validate import check_plan, load_plans
    plans = load_plans(read_plan_file(args.plan_file), args.plan_file)
    if not 1 <= args.plan <= len(plans):
        raise KnotaspInputError(f"--plan {args.plan}: the file holds "
                                f"{count(len(plans), 'plan')}", kind="usage",
                                source=args.plan_file)
    doc = plans[args.plan - 1]
    if doc.states is None or doc.steps is None or any(
            not isinstance(st, dict) or not st.get("grasps") or "region" not in st
            for st in doc.steps):
        raise KnotaspInputError('a plan to simulate needs its "states" and each step\'s '
                                '"region" and "grasps", as knotasp solve --format json '
                                "writes them", kind="bad-plan", source=args.plan_file)
    verdict = check_plan(task, doc.operations, doc.states, source=args.plan_file,
                         grasps=doc.grasps)
    if not verdict.valid:
        raise KnotaspInputError(f"the plan is not a plan of {task.name}: {verdict.message}",
                                kind="bad-plan", source=args.plan_file)
    return ([parse(s, source=args.plan_file) for s in doc.states],
            [plan_step(st, args.plan_file) for st in doc.steps])


def cmd_simulate(args) -> int:
    from ..sim import available
    if not available():
        raise KnotaspInputError("simulate needs the sim extra: pip install 'knotasp[sim]'",
                                kind="missing-extra")
    from ..sim.run import simulate
    if args.output:
        output_path(args.output, "-o", (".json",))
    if args.movie:
        output_path(args.movie, "--movie", (".gif", ".mp4"))
    if args.loop == "model" and args.motion != "search":
        raise KnotaspInputError("--loop model plans again where the motion search refuses "
                                "a step: it needs --motion search", kind="usage")
    task = load(args.file)
    if args.ties != "none":
        from ..rules.encoding import Encoding
        Encoding(realizability=args.ties).table()   # a table that is not one: bad input
    states, steps = _plan_of(args, task)
    tell = progress.reporter(not args.quiet,
                             lambda i, n, op: f"step {i + 1} of {n}: {op}")
    from ..rules.executor import executor
    # the motion search's workers: closed after the run, killed if it is interrupted
    with executor(jobs=0 if args.motion == "search" else 1) as ex:
        search, replan = _closed_loop(args, task, steps, ex)
        run = simulate(states, steps, task.fixed, seed=args.seed, progress=tell,
                       frames=bool(args.movie), search=search, replan=replan,
                       budget=args.replans, read=args.loop == "closed",
                       goal=task.task.goal if args.plan_file is None else None)
    progress.clear(args)
    if args.movie:
        from ..sim.movie import movie
        movie(run, args.movie, task.fixed)
    doc = {"file": task.path, **run.to_json()}
    if args.output:
        from ..output import atomic_write
        with atomic_write(args.output) as f:
            f.write(json.dumps(doc) + "\n")
    if args.format == "json":
        emit_json(doc)
    else:
        _print_run(task, run, len(steps))
    return 0 if run.goal_reached else 1


def _ordered(args, task, plans, groups=None, grasped=None):
    """``plans`` with equally good ones ordered by ``--ties`` (``none``: as ranked)."""
    if args.ties == "none":
        return plans
    from ..check.ties import order_ties
    return order_ties(plans, args.ties, task.fixed,
                      task.grasped if grasped is None else grasped, task.manipulators,
                      groups=groups)


def _closed_loop(args, task, steps, ex):
    """The motion search (``--motion search``, its candidates run on ``ex``) and the
    replanner (``--replans N``)."""
    search = replan = None
    if args.motion == "search":
        from ..sim.search import MotionSearch
        most = max((len(s.grasps) for s in steps), default=0)
        free = 1 if task.manipulators is None else max(0, task.manipulators - most)
        search = MotionSearch(free_hands=min(free, 2), executor=ex, corners=args.corners)
    if args.replans:
        from ..rules.encoding import KINDS, Encoding
        from ..search.options import Limits
        from ..search.replan import replanner
        replan = replanner(task.task.goal, task.fixed,
                           encoding=Encoding(KINDS, realizability=args.realizability),
                           limits=Limits(manipulators=task.manipulators),
                           order=lambda plans: _ordered(args, task, plans, grasped=()))
    return search, replan


def _print_run(task, run, planned: int) -> None:
    print(f"{task.name} ({task.path}): {count(planned, 'step')} on a rope of "
          f"{_rope_length(run):.2f} m")
    print(f"  S1  {run.initial.notation()}  (the rope as drawn, settled)")
    for s in run.steps:
        grasps = ", ".join(f"{h.motion or 'hold'} of {h.segment}" for h in s.hands
                           if not h.anchor)
        anchor = "".join(f", anchor on {h.segment}" for h in s.hands if h.anchor)
        if s.refused:
            print(f"        {s.operation}: not run, {s.reason}")
            continue
        print(f"        {s.operation}: {grasps}{anchor}   (max tension {s.tension:.2f} N)")
        if s.ok:
            print(f"  S{s.index + 1}  {s.reached.notation()}  reached")
        elif s.detour:
            print(f"  S{s.index + 1}  {s.reached.notation()}  a detour: not the planned "
                  f"{s.planned.notation()}, but the goal is as near from here")
        else:
            print(f"  S{s.index + 1}  {s.planned.notation()}  NOT reached: {s.reason}")
    run_steps = sum(not s.refused for s in run.steps)
    if run.replans or run.failures:
        print(f"{count(run_steps, 'step')} run, {count(run.replans, 'replan')}, "
              f"{count(len(run.failures), 'failure')}")
    if run.stopped:
        print(f"the closed loop stopped: {run.stopped}")
    if run.goal_reached:
        print("every step reached" if not run.failures else "the goal reached")
    else:
        done = sum(s.ok for s in run.steps)
        print(f"the goal not reached: {done} of {count(max(planned, len(run.steps)), 'step')}"
              " reached")
    if run.fault:
        print("the run stopped at a simulation fault: the physical rope did what no rope "
              "can, so its result is not a result about the plan")
    sys.stdout.flush()


def _rope_length(run) -> float:
    from ..sim.shape import Shape
    return Shape.of(run.initial_curve).length


def add_calibrate(sub) -> None:
    try:
        from ..sim.calibrate import Calibration
    except ImportError:   # no sim extra: the command is there, and says what it needs
        sp = sub.add_parser("calibrate", help="measure the realizability table on the rope "
                                              "model (needs the sim extra)",
                            description="Needs the sim extra: pip install 'knotasp[sim]'.")
        add_format(sp)
        sp.set_defaults(func=cmd_calibrate)   # which says that the sim extra is missing
        return
    d = Calibration()
    sp = sub.add_parser("calibrate", help="measure the realizability table on the rope model",
                        description="Try the realizability table's grasps on the rope model "
                                    "(the sim extra): random states laid on ropes of "
                                    "several seeds, every operation the rules find there "
                                    "performed by the grasp sets the table has an entry "
                                    "for, alone and with a hand anchoring the rope; write "
                                    "the measured table as ASP facts in the format of "
                                    "grasp/realizability.lp, for --realizability FILE "
                                    "(docs/criteria.md).")
    sp.add_argument("--states", type=number(int, 1, 10000), default=d.states, metavar="N",
                    help=f"random states (default: {d.states})")
    sp.add_argument("--crossings", default=f"{d.crossings[0]}-{d.crossings[1]}",
                    metavar="LO-HI", help="their crossings, in turn (default: "
                                          f"{d.crossings[0]}-{d.crossings[1]})")
    sp.add_argument("--seeds", type=number(int, 1, 1000), default=d.seeds, metavar="S",
                    help=f"ropes per state, seeds 1 to S (default: {d.seeds})")
    sp.add_argument("--trials", type=number(int, 1, 10000), default=d.trials, metavar="K",
                    help="grasp sets tried per rope, chosen at random, each alone and "
                         f"anchored (default: {d.trials})")
    sp.add_argument("--ops", default="raveling",
                    help="operation kinds tried: a comma list of raveling, arranging, "
                         "crossing, or all (default: raveling)")
    sp.add_argument("--types", metavar="TYPES",
                    help="operation types tried: a comma list of I, II, III, IV "
                         "(default: every type)")
    sp.add_argument("--every", action="store_true",
                    help="try the entries of value 0 too (default: only the grasp sets "
                         "the table allows)")
    sp.add_argument("--first", type=number(int, 0, 1000000), default=d.first, metavar="K",
                    help="the first random state's number: states K to K+N-1 are drawn "
                         f"(default: {d.first})")
    sp.add_argument("--add", metavar="TABLE.lp",
                    help="add the trials to those of a table calibrate wrote before "
                         "(take other states, with --first)")
    sp.add_argument("--jobs", type=number(int, 0, 1024), default=0, metavar="N",
                    help="processes (default: 0, one per core)")
    sp.add_argument("-o", "--output", metavar="TABLE.lp",
                    help="write the table there (default: standard output)")
    sp.add_argument("-q", "--quiet", action="store_true", help="no progress indication")
    add_format(sp)
    sp.set_defaults(func=cmd_calibrate)


def _crossings(text: str) -> tuple[int, int]:
    lo, sep, hi = text.partition("-")
    try:
        pair = (int(lo), int(hi if sep else lo))
    except ValueError:
        pair = None
    if pair is None or not 1 <= pair[0] <= pair[1] <= 12:
        raise KnotaspInputError(f"--crossings {text}: expected LO-HI, 1 <= LO <= HI <= 12, "
                                "e.g. 3-6", kind="usage", token=text)
    return pair


#: the operation types a realizability table grades
TYPES = ("I", "II", "III", "IV")


def _types(text: str | None) -> tuple[str, ...] | None:
    if text is None:
        return None
    types = tuple(t.strip() for t in text.split(","))
    bad = next((t for t in types if t not in TYPES), None)
    if bad is not None:
        raise KnotaspInputError(f"--types {text}: unknown operation type {bad!r}; expected "
                                "a comma list of I, II, III, IV", kind="usage", token=bad)
    return types


def _earlier_table(path: str) -> str:
    """The text of the table ``--add`` names: one that calibrate wrote."""
    from ..sim.calibrate import table_commands
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise KnotaspInputError(f"--add {path}: cannot read it ({e.__class__.__name__})",
                                kind="usage", token=path) from None
    if not table_commands(text):
        raise KnotaspInputError(f"--add {path}: not a table that knotasp calibrate wrote "
                                "(its header names no calibrate command)", kind="usage",
                                token=path)
    return text


def cmd_calibrate(args) -> int:
    from ..sim import available
    if not available():
        raise KnotaspInputError("calibrate needs the sim extra: pip install 'knotasp[sim]'",
                                kind="missing-extra")
    from ..rules.encoding import parse_kinds
    from ..rules.executor import executor
    from ..sim.calibrate import Calibration, Tally, calibrate, table_commands, table_text
    if args.output:
        output_path(args.output, "-o", (".lp",))
    earlier = _earlier_table(args.add) if args.add else None
    cal = Calibration(states=args.states, crossings=_crossings(args.crossings),
                      seeds=args.seeds, trials=args.trials, kinds=parse_kinds(args.ops),
                      types=_types(args.types), first=args.first, every=args.every)
    tell = progress.reporter(not args.quiet, lambda i, n: f"rope {i} of {n}")
    with executor(jobs=args.jobs) as ex:
        tally = calibrate(cal, ex, tell)
    progress.clear(args)
    given = (("states", cal.states), ("crossings", args.crossings), ("seeds", cal.seeds),
             ("trials", cal.trials), ("ops", args.ops), ("types", args.types),
             ("first", args.first or None), ("add", args.add))
    command = " ".join(["knotasp calibrate", *(f"--{k} {v}" for k, v in given if v),
                        *(["--every"] if cal.every else [])])
    commands = [command]
    if earlier is not None:
        tally.merge(Tally.from_table(earlier))
        commands = table_commands(earlier) + commands
    text = table_text(tally, cal, commands)
    if args.output:
        from ..output import atomic_write
        with atomic_write(args.output) as f:
            f.write(text)
    if args.format == "json":
        emit_json({"command": command, **tally.to_json()})
    elif not args.output:
        sys.stdout.write(text)
    else:
        print(f"{tally.trials} trials; the table is in {args.output}")
    return 0
