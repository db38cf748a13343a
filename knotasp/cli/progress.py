"""The progress indication of long runs: one line on stderr, rewritten in place, only
when stderr is a terminal (never in pipes, files or tests)."""

from __future__ import annotations

import sys


def reporter(enabled: bool, line):
    """A progress reporter: ``line(*args)`` rewritten in place on stderr."""
    if not enabled or not sys.stderr.isatty():
        return None

    def report(*args) -> None:
        sys.stderr.write("\r  " + line(*args) + " ...\x1b[K")
        sys.stderr.flush()

    return report


def search_progress(enabled: bool):
    """The progress line of a search: what is being proved and the time gone by,
    rewritten at least every second while clingo searches."""
    state = {"what": "", "shown": -1}

    def line(what, seconds) -> str:
        if what is not None:
            state["what"] = what
        return f"{state['what']} ({seconds:.0f} s)"

    report = reporter(enabled, line)
    if report is None:
        return None

    def tick(what, seconds) -> None:
        if what is not None or int(seconds) != state["shown"]:
            state["shown"] = int(seconds)
            report(what, seconds)

    return tick


def clear(args) -> None:
    """Remove the progress line before the output."""
    if sys.stderr.isatty() and not args.quiet:
        sys.stderr.write("\r\x1b[K")
