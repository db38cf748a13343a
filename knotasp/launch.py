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
    code = run()
    if code == 130:
        # interrupted: a grounding may still run in its thread (knotasp.control); end
        # now rather than wait for it at the interpreter's exit
        import os
        sys.stderr.flush()
        os._exit(130)
    return code
