"""The ``knotasp`` program's entry point.

It adds the commands of the floors above the command line (``serve``) to it, and
imports the command line itself, so that a Ctrl-C while the imports run (clingo,
networkx: a tenth of a second) ends with "interrupted" and status 130, as a Ctrl-C
later does, not with a traceback.
"""

from __future__ import annotations

import sys


def main() -> int:
    try:
        from .cli import main as run
        from .serve.command import add_serve
    except KeyboardInterrupt:
        sys.stderr.write("knotasp: interrupted\n")
        return 130
    return run(extra=(add_serve,))
