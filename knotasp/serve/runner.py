"""The command line run for the API: a ``knotasp`` command in a worker process, its
output captured, so that the API's answers are the command's own.

A pool of worker processes runs the commands, so that a long one does not block the
server's event loop and at most ``workers`` run at once; a worker keeps its imports
warm between commands.
"""

from __future__ import annotations

import asyncio
import contextlib
import io
import multiprocessing
import os
import tempfile
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass


@dataclass
class Answer:
    """What a command did: its exit status, its standard output and its standard error,
    and the text of the file it wrote, if asked for one."""

    status: int
    out: str
    err: str
    file: str | None = None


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
            status = main(list(argv))
        text = None
        if path and status == 0 and os.path.exists(path):
            with open(path, encoding="utf-8") as f:
                text = f.read()
        return Answer(status, out.getvalue(), err.getvalue(), text)
    finally:
        if path and os.path.exists(path):
            os.unlink(path)


def _worker_start(parent: int) -> None:
    """A worker's first imports (the command line, and matplotlib for the drawings),
    done when it starts rather than at the first request;
    and a watch on the server, so that the worker ends when the server does, however
    the server ended."""
    import threading
    import time

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(0)

    threading.Thread(target=watch, daemon=True).start()
    from ..cli import program  # noqa: F401
    try:  # matplotlib's import is the slowest part of a first drawing
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot  # noqa: F401
    except ImportError:  # without the draw extra, a drawing says so when asked for
        pass


class Runner:
    """Commands run in ``workers`` worker processes."""

    def __init__(self, workers: int = 2):
        # spawned, not forked: a forked worker would hold the server's listening socket
        # open after the server stops, and keep the port taken
        self.pool = ProcessPoolExecutor(max_workers=workers, initializer=_worker_start,
                                        initargs=(os.getpid(),),
                                        mp_context=multiprocessing.get_context("spawn"))

    async def __call__(self, argv: list[str], output_suffix: str | None = None) -> Answer:
        loop = asyncio.get_running_loop()
        return await loop.run_in_executor(self.pool, run, argv, output_suffix)

    def close(self) -> None:
        self.pool.shutdown(wait=True, cancel_futures=True)
