"""The ``knotasp`` program: its parser, made of each command's own (one module per
command group), and :func:`main`, which runs a command and turns what goes wrong
into a message and an exit status.

Exit status: 0 success, 1 no plan / nothing found (or an invalid plan, for
check-plan), 2 bad input or usage, 130 interrupted (Ctrl-C).
Bad input never shows a traceback: the message names the file, line or token.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import signal
import sys

from .. import __version__
from ..errors import KnotaspError, KnotaspInputError
from . import check, explain, network, pictures, simulate, solve, states
from .common import emit_json

#: the commands, in the order ``knotasp --help`` lists them
COMMANDS = (states.add_show, states.add_convert, explain.add_explain, explain.add_ground,
            states.add_identify, pictures.add_draw, pictures.add_draw_plan,
            pictures.add_from_curve, network.add_network, solve.add_solve,
            check.add_check_plan, simulate.add_simulate, simulate.add_calibrate,
            states.add_knots)


class _Version(argparse.Action):
    """``--version``: the version and the folder the rules are read from, unwrapped
    (a path must stay whole to be opened)."""

    def __call__(self, parser, namespace, values, option_string=None):
        from ..resources import encodings_location
        print(f"knotasp {__version__}\nencodings: {encodings_location()}")
        parser.exit()


class _Parser(argparse.ArgumentParser):
    """argparse, with usage errors as JSON too when the command line asks for JSON, and
    no abbreviated options: ``--state`` is never read as ``--state-limit``."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("allow_abbrev", False)
        super().__init__(*args, **kwargs)

    def error(self, message):
        argv = sys.argv[1:] if _ARGV is None else _ARGV
        if "json" in argv and any(a == "--format" or a.startswith("--format=")
                                  for a in argv):
            _error_json("usage", message)
        super().error(message)


#: the arguments being parsed (for _Parser.error)
_ARGV: list[str] | None = None


def build_parser(extra=()) -> argparse.ArgumentParser:
    """The parser of every command, and of ``extra`` ones: the commands of the floors
    above the command line (``knotasp serve``), which the program's entry point adds."""
    p = _Parser(
        prog="knotasp",
        description="Plan rope manipulation, knotting and unknotting, over qualitative "
                    "crossing states (Wakamatsu et al.), with ASP rules solved by clingo.")
    p.add_argument("--version", action=_Version, nargs=0,
                   help="show the version and the encodings folder read, and exit")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for add in (*COMMANDS, *extra):
        add(sub)
    return p


def _error_json(kind: str, message: str, source=None, line=None) -> None:
    """An error under ``--format json``: ``{"error": {...}}`` on stdout as well."""
    emit_json({"error": {"kind": kind, "message": message, "file": source, "line": line}})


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
    with contextlib.suppress(OSError, ValueError):
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())


def main(argv: list[str] | None = None, extra=()) -> int:
    global _ARGV
    try:
        parser = build_parser(extra)
    except KeyboardInterrupt:  # a Ctrl-C while the commands' parsers are made
        print("knotasp: interrupted", file=sys.stderr)
        return 130
    _ARGV = argv
    if argv is None:
        sys.unraisablehook = _interrupted_in_a_finaliser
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
            sys.stderr.flush()  # interrupted work built (a large network takes seconds)
            _release_pool_resources()  # or waiting for a grounding left in its thread
            os._exit(130)              # (control.py)
        return 130


def _interrupted_in_a_finaliser(unraisable) -> None:
    """Python's hook for an exception it cannot raise: a Ctrl-C that lands while a
    finaliser runs (clingo's ``Control.__del__`` freeing a grounding) would be printed
    and dropped, and the search would go on.  It ends the program as an interrupt
    does; any other such exception is reported as Python would."""
    if issubclass(unraisable.exc_type, KeyboardInterrupt):
        print("knotasp: interrupted", file=sys.stderr)
        sys.stderr.flush()
        _release_pool_resources()
        os._exit(130)
    sys.__unraisablehook__(unraisable)


def _release_pool_resources() -> None:
    """Before ending at once: the semaphores of a pool's queues are released, so that
    multiprocessing's resource tracker does not warn of them as leaked."""
    util = sys.modules.get("multiprocessing.util")
    if util is not None:
        with contextlib.suppress(Exception):
            util._run_finalizers(0)
    # then the tracker ends with us, before it can warn at our exit of a semaphore
    # whose release it was not told of (a Ctrl-C that lands in the middle of a queue's
    # making or release; the finalisers above have unlinked every one that has one)
    tracker = sys.modules.get("multiprocessing.resource_tracker")
    pid = getattr(getattr(tracker, "_resource_tracker", None), "_pid", None)
    if pid:
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGKILL)
