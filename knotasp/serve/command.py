"""The ``serve`` command: the classroom's web server on this machine.

It binds to 127.0.0.1 unless ``--host`` says otherwise, and then warns: the page runs
clingo for whoever can reach it.  Importing this module imports no web framework; the
``serve`` extra is needed only when the command runs.
"""

from __future__ import annotations

import sys

from ..cli.common import number
from ..errors import KnotaspInputError

LOCAL = "127.0.0.1"


def add_serve(sub) -> None:
    sp = sub.add_parser("serve", help="serve the classroom page in a browser",
                        description="Start a local web server with a page that shows a "
                                    "state's drawing, faces and knot, the operations that "
                                    "apply and why the others do not, and applies one by "
                                    "a click; every answer comes from its JSON API under "
                                    "/api/, which answers as --format json does.  Needs "
                                    "the serve extra (pip install 'knotasp[serve]'); "
                                    "docs/classroom.md.")
    sp.add_argument("--port", type=number(int, 1, 65535), default=8000, metavar="P",
                    help="the port (default: 8000)")
    sp.add_argument("--host", default=LOCAL,
                    help=f"the address to bind (default: {LOCAL}, this machine only)")
    sp.add_argument("--open", action="store_true", help="open the page in a web browser")
    sp.add_argument("--rules", metavar="DIR",
                    help="a directory of extension rule files (.lp) that requests may "
                         "name; rules are never uploaded")
    sp.add_argument("--workers", type=number(int, 1, 64), default=2, metavar="N",
                    help="commands run at once, each in its own process (default: 2)")
    sp.add_argument("--solves", type=number(int, 1, 64), default=2, metavar="N",
                    help="plans proven at once; the others wait (default: 2)")
    sp.add_argument("--solve-time", type=number(float, 1, 3600), default=120.0,
                    metavar="SEC", help="the longest one proof may take (default: 120)")
    sp.set_defaults(func=cmd_serve, format="text")


def cmd_serve(args) -> int:
    try:
        import uvicorn

        from .app import create_app
    except ImportError:
        raise KnotaspInputError("serve needs the serve extra: pip install 'knotasp[serve]'",
                                kind="missing-extra") from None
    if args.rules is not None:
        from pathlib import Path
        if not Path(args.rules).is_dir():
            raise KnotaspInputError(f"--rules {args.rules}: no such directory",
                                    kind="missing-file", source=args.rules)
    if args.host != LOCAL:
        print(f"knotasp: warning: serving on {args.host}, not {LOCAL}: anyone who can reach "
              "this address can run clingo here", file=sys.stderr)
    url = f"http://{'localhost' if args.host == LOCAL else args.host}:{args.port}/"
    print(f"knotasp: the classroom is at {url} (Ctrl-C stops it)", file=sys.stderr)
    if args.open:
        import threading
        import webbrowser
        threading.Timer(1.0, webbrowser.open, (url,)).start()
    uvicorn.run(create_app(args.rules, args.workers, args.solves, args.solve_time),
                host=args.host, port=args.port, log_level="warning")
    return 0
