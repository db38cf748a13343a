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
    sp.add_argument("--time", type=number(float, 1, 3600), default=30.0, metavar="SEC",
                    help="the longest any other request may take (default: 30)")
    sp.add_argument("--memory", type=number(int, 256, 1 << 20), default=2048, metavar="MB",
                    help="the memory one request may use, in MB (default: 2048)")
    sp.add_argument("--knots", metavar="DIR",
                    help="a directory of knot files (.yaml) that requests may name, beside "
                         "the bundled ones; no other file is read")
    sp.add_argument("--exercises", metavar="FILE",
                    help="a set of exercises for the Exercises page (YAML: each a start, "
                         "a goal, the fixed ends, the manipulators, the operation kinds and "
                         "a hint; docs/classroom.md)")
    sp.add_argument("--no-warm", action="store_true",
                    help="do not make the page's first answers of every knot file (and of "
                         "the states one operation makes from each) as the server starts; "
                         "by default they are made, one at a time, before a class arrives")
    sp.set_defaults(func=cmd_serve, format="text")


def _directory(option: str, path: str | None) -> None:
    from pathlib import Path
    if path is not None and not Path(path).is_dir():
        raise KnotaspInputError(f"{option} {path}: no such directory", kind="missing-file",
                                source=path)


def listen(host: str, port: int):
    """A socket listening on ``host``:``port``, or the reason it cannot be (bad input:
    the port is taken, the address is not this machine's or not an address)."""
    import socket
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM,
                                   flags=socket.AI_PASSIVE)
    except (socket.gaierror, UnicodeError) as e:
        raise KnotaspInputError(f"--host {host}: not an address of this machine "
                                f"({getattr(e, 'strerror', None) or e})", kind="usage",
                                token=host) from None
    family, kind, proto, _, address = infos[0]
    sock = socket.socket(family, kind, proto)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind(address)
        sock.listen(128)
    except OSError as e:
        sock.close()
        raise KnotaspInputError(f"cannot serve on {host}:{port}: {e.strerror or e}",
                                kind="usage", token=f"{host}:{port}") from None
    sock.set_inheritable(False)
    return sock


def cmd_serve(args) -> int:
    try:
        import uvicorn

        from .app import create_app
        from .runner import Limits
    except ImportError:
        raise KnotaspInputError("serve needs the serve extra: pip install 'knotasp[serve]'",
                                kind="missing-extra") from None
    _directory("--rules", args.rules)
    _directory("--knots", args.knots)
    exercises = []
    if args.exercises:
        from .exercises import load_exercises
        exercises = load_exercises(args.exercises)
    sock = listen(args.host, args.port)
    if args.host != LOCAL:
        print(f"knotasp: warning: serving on {args.host}, not {LOCAL}: anyone who can reach "
              "this address can run clingo here", file=sys.stderr)
    url = f"http://{'localhost' if args.host == LOCAL else args.host}:{args.port}/"
    print(f"knotasp: the classroom is at {url} (Ctrl-C stops it)", file=sys.stderr)
    if args.open:
        import threading
        import webbrowser
        threading.Timer(1.0, webbrowser.open, (url,)).start()
    app = create_app(args.rules, args.workers, args.solves, args.solve_time,
                     knots_dir=args.knots, limits=Limits(args.time, args.memory),
                     exercises=exercises, warm=not args.no_warm)
    # a Ctrl-C stops the server at once: the open streams of plans are closed, not
    # waited for (their proofs are killed with the workers)
    config = uvicorn.Config(app, log_level="warning", timeout_graceful_shutdown=1)
    _server_class()(config).run(sockets=[sock])
    return 0


def _server_class():
    import uvicorn

    class Server(uvicorn.Server):
        """uvicorn's server, which on a Ctrl-C or SIGTERM first stops the application's
        commands (their requests are answered at once), so that its graceful shutdown
        has nothing left to wait for or cancel."""

        def handle_exit(self, sig, frame):
            self.config.app.state.stop()
            super().handle_exit(sig, frame)

    return Server
