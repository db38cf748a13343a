"""A worker process of the classroom server (``python -m knotasp.serve.worker``): it
runs ``knotasp`` commands one after the other, its imports kept warm between them.

It reads one request a line on its standard input, ``{"argv": [...], "suffix": ...}``,
and answers each with one line of JSON, :class:`Answer`'s fields, on the descriptor
its standard output had when it started; the commands' own output is captured, and
anything written to the descriptors by C code goes to standard error.  It is bounded
(``--memory MB``: its address space; a command that needs more is answered
``memory-limit`` and the worker ends, to be replaced), ends with the server however
the server ends (:func:`knotasp.lifetime.end_with`), and ignores the terminal's
Ctrl-C, which the server handles.  The server kills it, and whatever it started (its
own session), to stop a command: past the time limit, or when the client has gone.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import sys
import tempfile
from dataclasses import asdict, dataclass


@dataclass
class Answer:
    """What a command did: its exit status, its standard output and its standard error,
    and the text of the file it wrote, if asked for one; ``limit`` names the bound it
    broke (``memory-limit``), if any."""

    status: int
    out: str
    err: str
    file: str | None = None
    limit: str | None = None


def run(argv: list[str], output_suffix: str | None = None) -> Answer:
    """Run ``knotasp ARGV`` here and capture what it says; with ``output_suffix``, the
    command writes a file of that suffix (``-o``), whose text is returned too."""
    from ..cli.program import main
    out, err = io.StringIO(), io.StringIO()
    path = None
    if output_suffix:
        fd, path = tempfile.mkstemp(suffix=output_suffix)
        os.close(fd)
        os.unlink(path)
        argv = [*argv, "-o", path]
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                status = main(list(argv))
            except SystemExit as e:  # argparse: a usage error
                status = e.code if isinstance(e.code, int) else 2
        text = None
        if path and status == 0 and os.path.exists(path):
            with open(path, encoding="utf-8") as f:
                text = f.read()
        return Answer(status, out.getvalue(), err.getvalue(), text)
    finally:
        if path and os.path.exists(path):
            os.unlink(path)


def _bound_memory(megabytes: int) -> None:
    import resource
    limit = megabytes * 1024 * 1024
    with contextlib.suppress(ValueError, OSError):
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def _warm() -> None:
    """The first imports (the command line, and matplotlib for the drawings), done
    when the worker starts rather than at its first request."""
    from ..cli import program  # noqa: F401
    try:  # matplotlib's import is the slowest part of a first drawing
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot  # noqa: F401
    except ImportError:  # without the draw extra, a drawing says so when asked for
        pass


def _out_of_memory(e: BaseException) -> bool:
    return isinstance(e, MemoryError) or "bad_alloc" in str(e)


def main() -> None:
    p = argparse.ArgumentParser(prog="python -m knotasp.serve.worker")
    p.add_argument("--server", type=int, required=True, help="the server's process id")
    p.add_argument("--memory", type=int, default=0, help="address space bound (MB)")
    p.add_argument("--nice", type=int, default=0, help="how much nicer to run")
    args = p.parse_args()
    if args.nice:
        os.nice(args.nice)
    from ..lifetime import end_with
    end_with(args.server)
    answers = os.fdopen(os.dup(1), "w", encoding="utf-8")
    os.dup2(2, 1)  # what C code prints goes to the log, not into the answers
    sys.stdout = sys.stderr
    _warm()
    if args.memory:
        _bound_memory(args.memory)
    print("ready", file=answers, flush=True)
    for line in sys.stdin:
        request = json.loads(line)
        try:
            answer = run(request["argv"], request.get("suffix"))
        except BaseException as e:  # noqa: BLE001 - a worker answers, whatever happened
            if _out_of_memory(e):
                answer = Answer(2, "", "", limit="memory-limit")
                print(json.dumps(asdict(answer)), file=answers, flush=True)
                os._exit(3)  # its state is not to be trusted: the server starts another
            answer = Answer(70, "", f"knotasp: internal error: {type(e).__name__}")
        print(json.dumps(asdict(answer)), file=answers, flush=True)


if __name__ == "__main__":
    main()
