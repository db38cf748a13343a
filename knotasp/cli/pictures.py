"""The commands of the rope's geometry: ``draw`` (a state as a picture or as 3-D
points), ``draw-plan`` (a storyboard) and ``from-curve`` (3-D points read as a state)."""

from __future__ import annotations

import argparse
import json
import math
import sys

from ..errors import KnotaspInputError
from ..model.notation import parse_state
from ..model.planarity import infer_layers
from ..words import count
from . import progress
from .common import (PICTURES, PLAN_NUMBER, add_dpi_option, add_format, add_state_options,
                     emit_json, given_state, load, output_path, plan_step, read_plan_file)


# -- draw ---------------------------------------------------------------------------------
def add_draw(sub) -> None:
    sp = sub.add_parser("draw", help="draw a state as a rope in the plane",
                        description="Draw a knot file's initial state (or its goal, or one "
                                    "--state or --code) as a smooth rope: the under strand broken at "
                                    "each crossing, crossings labelled with their types, "
                                    "the ends and fixtures marked.  Needs matplotlib "
                                    "(pip install 'knotasp[draw]').  --format json gives "
                                    "the rope as 3-D points instead (from-curve reads "
                                    "them back as the same state).")
    add_state_options(sp)
    sp.add_argument("--goal", action="store_true", help="draw the file's goal state")
    sp.add_argument("-o", "--output", metavar="OUT", help="write OUT.svg, OUT.png or "
                                                         "OUT.pdf (default: SVG on stdout)")
    sp.add_argument("--segments", action="store_true", help="label every segment L_{x,y}")
    sp.add_argument("--grasp", action="append", metavar="SEG",
                    help="highlight segment SEG, e.g. 'L_{3b,r}' (repeatable)")
    add_dpi_option(sp)
    sp.add_argument("--format", choices=("svg", "json"), default="svg",
                    help="svg: the picture (its kind from -o's suffix); json: the rope as "
                         "3-D points, which from-curve reads (also chosen by -o OUT.json)")
    sp.set_defaults(func=cmd_draw)


def _drawn_state(args):
    """The state ``draw`` draws, and the fixed ends to mark."""
    state, task, _ = given_state(args, "draw")
    if task is not None:
        return (task.goal if args.goal else task.initial), task.fixed
    if args.goal:
        raise KnotaspInputError("--goal draws a knot file's goal state: give a knot FILE, "
                                "not --state or --code", kind="usage")
    return state, ()


def cmd_draw(args) -> int:
    from ..drawing.layout import geometry
    as_json = args.format == "json" or (args.output or "").lower().endswith(".json")
    if args.output:
        output_path(args.output, "-o", (".json",) if as_json else PICTURES)
    elif not as_json and sys.stdout.isatty():
        raise KnotaspInputError("draw writes a picture: give -o OUT.svg, .png or .pdf (or "
                                "redirect standard output to a file for SVG)", kind="usage")
    state, fixed = _drawn_state(args)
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
            emit_json(geo.to_json())
        return 0
    from ..drawing.picture import draw_state, save
    fig = draw_state(geo, segments=args.segments, grasp=args.grasp or (), fixed=fixed)
    if args.output:
        save(fig, args.output, dpi=args.dpi)
    else:
        save(fig, sys.stdout.buffer, "svg")
    return 0


# -- draw-plan ----------------------------------------------------------------------------
def add_draw_plan(sub) -> None:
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
    sp.add_argument("--plan", type=PLAN_NUMBER, default=1, metavar="N",
                    help="which plan of the file (default: 1)")
    add_rope_option(sp)
    add_dpi_option(sp)
    sp.add_argument("-q", "--quiet", action="store_true",
                    help="no progress indication while the rope is simulated")
    sp.set_defaults(func=cmd_draw_plan, format="text")


def add_rope_option(sp) -> None:
    sp.add_argument("--rope", choices=("drawn", "simulated", "auto"), default="drawn",
                    help="what the storyboard shows: each state drawn as close as it can "
                         "lie to the one before, with the grasps' arrows (the default), or "
                         "the rope as simulated step by step (the sim extra; the plan needs "
                         "its grasps; seconds a step); auto: simulated when the sim extra "
                         "is installed and the plan has its grasps")


def storyboard(args, task, states, steps, title: str):
    """The storyboard of a plan as ``--rope`` asks: the simulated rope, or the states
    drawn in place."""
    from ..drawing.picture import draw_plan
    from ..sim import available
    has_grasps = all(getattr(st, "grasps", None) for st in steps)
    rope = args.rope
    if rope == "simulated" and not available():
        raise KnotaspInputError("--rope simulated needs the sim extra: pip install "
                                "'knotasp[sim]'", kind="missing-extra")
    if rope == "simulated" and not has_grasps:
        raise KnotaspInputError("--rope simulated needs the grasps of every step, as "
                                "knotasp solve --format json writes them", kind="bad-plan")
    if rope == "drawn" or not (available() and has_grasps):
        return draw_plan(states, steps, fixed=task.fixed, title=title)
    from ..sim.movie import storyboard as simulated
    from ..sim.run import simulate
    tell = progress.reporter(not getattr(args, "quiet", False),
                             lambda i, n, op: f"simulating step {i + 1} of {n}: {op}")
    run = simulate(states, steps, task.fixed, progress=tell)
    progress.clear(args)
    return simulated(run, task.fixed, title=f"{title}, the simulated rope", planned=states)


def cmd_draw_plan(args) -> int:
    from ..check.validate import load_plans
    from ..drawing.picture import save
    output_path(args.output, "-o")
    task = load(args.file)
    plans = load_plans(read_plan_file(args.plan_file), args.plan_file)  # as check-plan's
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
    if all(isinstance(st, dict) and st.get("grasps") and "region" in st for st in steps):
        steps = [plan_step(st, args.plan_file) for st in steps]
    save(storyboard(args, task, states, steps, f"{task.name}, plan {args.plan}"),
         args.output, dpi=args.dpi)
    return 0


# -- from-curve ---------------------------------------------------------------------------
def direction(text: str) -> tuple[float, float, float]:
    """An argparse type: a direction in space, ``X,Y,Z`` or an axis ``x``, ``y``, ``z``."""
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


def add_from_curve(sub) -> None:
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
    sp.add_argument("--view", type=direction, default=(0.0, 0.0, 1.0), metavar="X,Y,Z",
                    help="the direction towards the viewer: the rope is projected along it "
                         "and what is nearer the viewer is above (default: 0,0,1, the "
                         "xy-plane seen from above; x, y and z name the axes)")
    add_format(sp)
    sp.set_defaults(func=cmd_from_curve)


def cmd_from_curve(args) -> int:
    from ..drawing.curve import read_points, state_from_curve
    points = read_points(args.points, args.points_format)
    state = state_from_curve(points, source=args.points, direction=args.view)
    if args.format == "json":
        # a projection of a curve in space is planar by construction: no test needed
        emit_json({"file": args.points, "points": len(points), "state": state.notation(),
                   "crossings": state.n, "realizable": True})
    else:
        print(state.notation())
    return 0
