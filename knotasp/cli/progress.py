"""The progress indication of long runs: one line on stderr, rewritten in place, only
when stderr is a terminal (never in pipes, files or tests).  With the environment
variable ``KNOTASP_PROGRESS=lines``, each update is written as a line of its own
instead, terminal or not: the classroom server reads them to stream a proof's
progress to the page."""

from __future__ import annotations

import os
import sys


def _as_lines() -> bool:
    return os.environ.get("KNOTASP_PROGRESS") == "lines"


def reporter(enabled: bool, line):
    """A progress reporter: ``line(*args)`` rewritten in place on stderr."""
    if enabled and _as_lines():
        def report_line(*args) -> None:
            sys.stderr.write("progress: " + line(*args) + "\n")
            sys.stderr.flush()
        return report_line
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
    if sys.stderr.isatty() and not args.quiet and not _as_lines():
        sys.stderr.write("\r\x1b[K")
