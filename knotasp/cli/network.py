"""The ``network`` command: the state transition network from a knot file's state."""

from __future__ import annotations

import sys

from ..errors import KnotaspInputError
from ..rules.encoding import parse_kinds
from ..rules.executor import executor
from ..words import count
from . import progress
from .common import (CROSSINGS, add_dpi_option, add_format, add_ops_options,
                     add_parallel_options, add_state_options, encoding, given_state, number,
                     output_path)


def add_network(sub) -> None:
    sp = sub.add_parser("network", help="generate a state transition network",
                        description="Generate the state transition network reachable from "
                                    "a knot file's initial (or goal) state, or from --state "
                                    "or --code (paper Fig. 6).")
    add_state_options(sp)
    sp.add_argument("--from", dest="start", choices=("initial", "goal"), default="initial",
                    help="the knot file's state to start from (default: initial)")
    add_ops_options(sp, "raveling", grasps=False)
    sp.add_argument("--max-crossings", type=CROSSINGS, metavar="N",
                    help="keep states of at most N crossings (crossing operations need "
                         "it, or --depth)")
    sp.add_argument("--depth", type=number(int, 1, 10 ** 6), metavar="K",
                    help="keep states at most K operations away from the start (1: the "
                         "states one operation makes)")
    sp.add_argument("--draw", metavar="OUT", help="also draw the network (paper Fig. 6) to "
                                                "OUT.svg, .png or .pdf: states in rows by "
                                                "crossings, each drawn up to 40 states")
    add_dpi_option(sp)
    add_parallel_options(sp)
    sp.add_argument("-q", "--quiet", action="store_true", help="no progress indication")
    add_format(sp, ("text", "json", "dot", "graphml"))
    sp.set_defaults(func=cmd_network)


def cmd_network(args) -> int:
    from ..search.networks import network, to_dot, to_graphml, write_json, write_text
    if args.draw:
        output_path(args.draw, "--draw")
    state, task, _ = given_state(args, "network")
    parse_kinds(args.ops)  # a bad --ops is reported first
    start = state if task is None or args.start == "initial" else task.goal
    fixed = task.fixed if task is not None else ()
    if args.max_crossings is not None and args.max_crossings < start.n:
        raise KnotaspInputError(f"--max-crossings {args.max_crossings} is below the "
                                f"{count(start.n, 'crossing')} of the {args.start} state", kind="usage")
    enc = encoding(args)
    _warn_of_size(start.n, enc, args)
    with executor(args.executor, args.jobs) as ex:
        g = network(start, enc, fixed=fixed, max_crossings=args.max_crossings,
                    depth=args.depth, executor=ex, progress=progress.reporter(
                        not args.quiet,
                        lambda n, m: f"{count(n, 'state')}, {count(m, 'transition')}"))
    progress.clear(args)
    if args.draw:  # before the output: a closed pipe (| head) must not lose the picture
        _draw(g, task, args)
    if args.format == "json":
        write_json(g, sys.stdout)
    elif args.format == "dot":
        print(to_dot(g))
    elif args.format == "graphml":
        print(to_graphml(g))
    else:
        write_text(g, sys.stdout)
    return 0


#: crossing networks grow about 25-fold with each crossing allowed (the overhand's has
#: 39, 1,097 and 27,309 states at 4, 5 and 6 crossings): past this many crossings above
#: the start's, the command warns before it starts
WARN_CROSSINGS_ABOVE = 4
#: a start of this many crossings has thousands of crossing operations
WARN_START_CROSSINGS = 30


def _warn_of_size(n: int, enc, args) -> None:
    """Say at the start when a network is likely to take minutes and gigabytes."""
    if "crossing" not in enc.kinds:
        return
    if args.max_crossings is not None and args.max_crossings - n >= WARN_CROSSINGS_ABOVE \
            and args.depth is None:
        print(f"knotasp: warning: crossing operations from {count(n, 'crossing')} up to "
              f"{args.max_crossings}: such a network grows about 25-fold with each crossing "
              "allowed (the overhand's: 39 states at 4, 1,097 at 5, 27,309 at 6), so this "
              "may take hours and gigabytes; --depth K bounds it, Ctrl-C stops it",
              file=sys.stderr)
    elif n >= WARN_START_CROSSINGS:
        print(f"knotasp: warning: crossing operations of a state of {count(n, 'crossing')} "
              "are thousands for each state (every pair of segments on a face): this may "
              "take minutes and gigabytes; Ctrl-C stops it", file=sys.stderr)


def _draw(g, task, args) -> None:
    from ..drawing.picture import DENSE_NETWORK, draw_network, save
    if g.number_of_nodes() > DENSE_NETWORK:
        print(f"knotasp: warning: a network of {count(g.number_of_nodes(), 'state')} and "
              f"{count(g.number_of_edges(), 'transition')} is drawn by state numbers "
              "and is dense to read; --max-crossings or fewer --ops give a smaller one",
              file=sys.stderr)
    where = f"{task.name}: " if task is not None else ""
    save(draw_network(g, title=f"{where}{args.ops} network from the {args.start} state"),
         args.draw, dpi=args.dpi)
