"""What every command shares: the checked numbers of the command line, the state a
command is given, knot files with their warnings, output paths, and JSON out."""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from pathlib import Path

from .. import limits
from ..errors import KnotaspInputError
from ..model.knotfile import load as _load_task
from ..model.notation import parse_state
from ..model.planarity import infer_layers
from ..rules.encoding import Encoding, parse_kinds


#: how a whole number and a number of seconds are written
_NUMBER = {int: r"[+-]?\d{1,12}", float: r"[+-]?(\d{1,12}(\.\d*)?|\.\d+)([eE][+-]?\d{1,3})?"}


#: what float() reads that is not a finite number, refused as such below
_NOT_FINITE = ("nan", "+nan", "-nan", "inf", "+inf", "-inf", "infinity", "+infinity",
               "-infinity")


def number(kind, lo, hi, what: str | None = None):
    """An argparse type: a whole number (``kind=int``) or a finite number of seconds
    (``kind=float``) from ``lo`` to ``hi``; anything else is a usage error (exit 2)
    that says what was expected, never a value wrapped by clingo's 32-bit integers."""

    def parse(text: str):
        try:
            # ASCII digits only: int() and float() also take other scripts' digits
            # and underscores (٥, 1_0), which no user means as a number here
            if not re.fullmatch(_NUMBER[kind], text.strip(), re.ASCII) and \
                    not (kind is float and text.strip().lower() in _NOT_FINITE):
                raise ValueError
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


#: the command line's numbers, each checked at the boundary
STEPS = number(int, 0, limits.MAX_STEPS)
CROSSINGS = number(int, 0, limits.MAX_CROSSINGS)
MANIPULATORS = number(int, 0, limits.MAX_MANIPULATORS, "more means no limit: leave it out")
PLAN_NUMBER = number(int, 1, limits.MAX_PLANS)
SECONDS = number(float, 0, limits.MAX_SECONDS)

#: the suffixes of the pictures knotasp writes
PICTURES = (".svg", ".png", ".pdf")


def emit_json(obj) -> None:
    sys.stdout.write(json.dumps(obj, indent=2) + "\n")


def add_format(sp, choices=("text", "json")) -> None:
    sp.add_argument("--format", choices=choices, default="text",
                    help="output format (default: text)")


def add_state_options(sp) -> None:
    """The arguments of :func:`given_state`."""
    sp.add_argument("file", nargs="?", help="knot file, or the name of a bundled knot")
    sp.add_argument("--state", help="a state in paper notation, e.g. 'E_l-C1+a-C1+b-E_r'")
    sp.add_argument("--code", nargs=2, metavar=("FORMAT", "CODE"),
                    help="a knot code (docs/formats.md), e.g. --code pd "
                         "'X[1,5,2,4] X[3,1,4,6] X[5,3,6,2]'")


def add_ops_options(sp, default: str, grasps: bool = True) -> None:
    """``--ops`` and ``--encoding``: the rules a command uses (:func:`encoding`); and,
    for a command that ranks grasps, ``--realizability``."""
    sp.add_argument("--ops", default=default,
                    help="operation kinds: a comma list of raveling, arranging, crossing, "
                         f"or all (default: {default})")
    sp.add_argument("--encoding", action="append", metavar="FILE.lp",
                    help="load more ASP rules beside the built-in ones (repeatable); an "
                         "operation type defined there is used under its own name")
    if grasps:
        sp.add_argument("--realizability", default="paper", metavar="TABLE",
                        help="the realizability table grasps are ranked by: paper (the "
                             "paper's, grasp/realizability.lp), measured (on the rope "
                             "model, knotasp calibrate), or a file of realizability/6 "
                             "facts (default: paper)")
    sp.add_argument("--strict", action="store_true",
                    help="treat the warnings about --encoding files (a predicate nothing "
                         "defines, a misspelt head, a wrong arity) as errors: exit 2")


def add_dpi_option(sp) -> None:
    from ..drawing import DPI
    sp.add_argument("--dpi", type=number(int, 10, 1200), default=DPI, metavar="DPI",
                    help=f"resolution of a PNG picture, dots per inch (10 to 1200, "
                         f"default: {DPI})")


def encoding(args) -> Encoding:
    """The encoding of ``--ops`` and ``--encoding``; the warnings about the
    ``--encoding`` files are printed (errors with ``--strict``)."""
    kinds = parse_kinds(args.ops)
    if args.encoding:
        from ..rules.lint import lint_files
        files = [f for f in args.encoding if Path(f).is_file()]
        for w in lint_files(files):
            if getattr(args, "strict", False):
                raise KnotaspInputError(f"{w.message} (--strict)", kind="lint",
                                        source=w.source, line=w.line)
            print(f"knotasp: {w}", file=sys.stderr)
    return Encoding(kinds, tuple(args.encoding or ()),
                    realizability=getattr(args, "realizability", "paper"))


def load(path):
    """A knot file for a command; what it states that does not hold is a warning on
    stderr (e.g. a ``knot:`` that its closure is not)."""
    task = _load_task(path)
    for w in task.warnings:
        print(f"knotasp: warning: {w}", file=sys.stderr)
    return task


def given_state(args, command: str):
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


def output_path(out: str, option: str, suffixes=PICTURES) -> str:
    """Check an output path before the work starts: its suffix is one of ``suffixes``
    and a file can be written there (bad input otherwise)."""
    from ..output import check_writable
    if not out.lower().endswith(tuple(suffixes)):
        kinds = ", ".join(suffixes[:-1]) + (" or " if len(suffixes) > 1 else "") + suffixes[-1]
        raise KnotaspInputError(f"{option} {out}: expected a {kinds} file", kind="usage",
                                token=out)
    check_writable(out, option)
    return out


def read_plan_file(path: str) -> str:
    """A plan file's text (a missing or unreadable file is bad input, and so is a pipe
    or device, which would wait for a writer)."""
    p = Path(path)
    if p.exists() and not p.is_file() and not p.is_dir():
        raise KnotaspInputError("cannot read the plan: not a regular file (a pipe or "
                                "device)", kind="bad-plan", source=path)
    try:
        return p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise KnotaspInputError("no such plan file", kind="missing-file",
                                source=path) from None
    except OSError as e:
        raise KnotaspInputError(f"cannot read the plan: {e.strerror or e}", kind="bad-plan",
                                source=path) from None
    except UnicodeDecodeError as e:
        raise KnotaspInputError(f"cannot read the plan: not UTF-8 text ({e.reason} at byte "
                                f"{e.start})", kind="bad-plan", source=path) from None


def plan_step(d: dict, source: str):
    """A plan file's step (bad input, with the file, where it is not one)."""
    from ..manipulation.plans import Step
    try:
        return Step.from_json(d)
    except ValueError as e:
        raise KnotaspInputError(f"step {d.get('operation', '?')!s:.40}: {e}", kind="bad-plan",
                                source=source) from None


def add_parallel_options(sp) -> None:
    """``--jobs N`` and ``--executor SPEC``: where the successor rules run
    (knotasp.rules.executor; docs/parallel.md)."""
    sp.add_argument("--jobs", type=number(int, 0, 1024), default=0, metavar="N",
                    help="run the successor rules in N local processes (1: this process; "
                         "default: 0, one per core, once a search has done a few seconds "
                         "of work here); the answer is the same")
    sp.add_argument("--executor", metavar="dask://HOST:PORT",
                    help="run the successor rules on the workers of the Dask cluster "
                         "whose scheduler is at HOST:PORT (the cluster extra)")

