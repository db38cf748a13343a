"""The ``knotasp`` program's entry point.

It imports the command line itself, so that a Ctrl-C while the imports run (clingo,
networkx: a tenth of a second) ends with "interrupted" and status 130, as a Ctrl-C
later does, not with a traceback.
"""

from __future__ import annotations

import sys


def main() -> int:
    try:
        from .cli import main as run
    except KeyboardInterrupt:
        sys.stderr.write("knotasp: interrupted\n")
        return 130
    return run()
