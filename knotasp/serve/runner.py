"""The command line run for the API: a ``knotasp`` command in a worker process
(:mod:`.worker`), its output captured, so that the API's answers are the command's
own.

Workers come in pools: one for light requests (a small state's facts and drawing)
and one for heavy ones (networks, explanations, ground programs), so that light
requests are answered while heavy ones run; the heavy workers and the proofs run at a
lower CPU priority (:data:`HEAVY_NICE`, :data:`PROOF_NICE`), so that on a busy
machine a light request is not kept waiting for a core.  Every command has a time limit and a
memory bound, and is stopped when its client has gone: the worker running it is
killed with everything it started (it leads a session of its own), and another takes
its place.  Workers end with the server, however it ends.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import os
import signal
import sys
from dataclasses import dataclass

from .worker import Answer

__all__ = ["Answer", "Limits", "Pool", "Runner", "kill_session", "reap"]

#: how much nicer than the server a heavy worker runs (``nice(1)``'s increment)
HEAVY_NICE = 5
#: how much nicer than the server a proof runs, with every process it starts
PROOF_NICE = 10


@dataclass(frozen=True)
class Limits:
    """The bounds of one command: ``seconds`` of work, ``memory`` MB of address space
    for its worker (0: none)."""

    seconds: float = 30.0
    memory: int = 2048


def kill_session(pid: int) -> None:
    """Kill process ``pid`` and every process of its session (it leads one)."""
    for kill in (lambda: os.killpg(pid, signal.SIGKILL), lambda: os.kill(pid, signal.SIGKILL)):
        with contextlib.suppress(ProcessLookupError, PermissionError, OSError):
            kill()


def nicer(pid: int, steps: int) -> None:
    """Make process ``pid`` ``steps`` nicer than this one (where the system lets it)."""
    with contextlib.suppress(OSError, AttributeError):
        os.setpriority(os.PRIO_PROCESS, pid,
                       min(19, os.getpriority(os.PRIO_PROCESS, 0) + steps))


async def reap(proc: asyncio.subprocess.Process) -> None:
    """Wait until a killed process has ended, and let go of its pipes (before the
    event loop closes)."""
    with contextlib.suppress(Exception):
        await asyncio.wait_for(proc.wait(), 5.0)
    transport = getattr(proc, "_transport", None)
    if transport is not None:
        transport.close()


class _Worker:
    """One worker process, in a session of its own."""

    def __init__(self, proc: asyncio.subprocess.Process):
        self.proc = proc

    @classmethod
    async def start(cls, memory: int, nice: int = 0) -> "_Worker":
        proc = await asyncio.create_subprocess_exec(
            sys.executable, "-m", "knotasp.serve.worker", "--server", str(os.getpid()),
            "--memory", str(memory), "--nice", str(nice), stdin=asyncio.subprocess.PIPE,
            stdout=asyncio.subprocess.PIPE, start_new_session=True,
            limit=64 * 1024 * 1024)  # one answer is one line: an SVG of megabytes
        ready = await proc.stdout.readline()
        if ready.strip() != b"ready":
            kill_session(proc.pid)
            raise RuntimeError("a worker did not start")
        return cls(proc)

    async def ask(self, argv: list[str], suffix: str | None) -> Answer:
        self.proc.stdin.write((json.dumps({"argv": argv, "suffix": suffix}) + "\n").encode())
        await self.proc.stdin.drain()
        line = await self.proc.stdout.readline()
        if not line:
            raise EOFError("the worker ended")
        return Answer(**json.loads(line))

    def kill(self) -> None:
        kill_session(self.proc.pid)


class Pool:
    """At most ``size`` workers, started when first needed and kept warm, each
    ``nice`` steps nicer than the server: a command waits for a free one."""

    def __init__(self, size: int, limits: Limits, nice: int = 0):
        self.size, self.limits, self.nice = size, limits, nice
        #: set by :meth:`stop`: no command starts any more
        self.stopping = False
        self._idle: list[_Worker] = []
        self._all: set[_Worker] = set()
        self._dying: set[asyncio.Future] = set()
        self._free = asyncio.Semaphore(size)

    async def __call__(self, argv: list[str], suffix: str | None = None,
                       gone=None) -> Answer:
        """``knotasp ARGV`` on a worker of this pool.  ``gone`` is an async callable
        that says whether the client has gone; the command is stopped then, and past
        the time limit (an answer with ``limit`` set)."""
        async with self._free:
            if self.stopping:
                return Answer(2, "", "", limit="server-stopping")
            worker = self._idle.pop() if self._idle else None
            if worker is None or worker.proc.returncode is not None:
                worker = await _Worker.start(self.limits.memory, self.nice)
                self._all.add(worker)
            task = asyncio.ensure_future(worker.ask(argv, suffix))
            loop = asyncio.get_running_loop()
            deadline = loop.time() + self.limits.seconds
            answer = None
            try:
                while answer is None:
                    left = deadline - loop.time()
                    if left <= 0:
                        answer = Answer(2, "", "", limit="time-limit")
                        break
                    done, _ = await asyncio.wait({task}, timeout=min(left, 0.25))
                    if done:
                        try:
                            answer = task.result()
                        except (EOFError, OSError):  # it ended under the command
                            answer = Answer(2, "", "", limit="server-stopping"
                                            if self.stopping else "memory-limit")
                    elif gone is not None and await gone():
                        answer = Answer(2, "", "", limit="client-gone")
            finally:
                if answer is None or answer.limit is not None:  # stopped, or cancelled
                    task.cancel()
                    worker.kill()
                    self._all.discard(worker)
                    self._dying.add(asyncio.ensure_future(reap(worker.proc)))
                else:
                    self._idle.append(worker)
            return answer

    def stop(self) -> None:
        """Stop at once: every worker is killed, so that the commands under way end
        (their answers say the server is stopping) and none starts."""
        self.stopping = True
        self.close()

    def close(self) -> None:
        for worker in self._all:
            worker.kill()

    async def aclose(self) -> None:
        """Kill every worker and wait until they have ended."""
        self.close()
        await asyncio.gather(*(reap(w.proc) for w in self._all), *self._dying)
        self._all.clear()
        self._idle.clear()
        self._dying.clear()


class Runner:
    """The server's pools: ``light`` workers for a small state's facts and drawings,
    ``workers`` for everything else; and the proofs under way, each a ``knotasp
    solve`` process in a session of its own (:meth:`start_proof`)."""

    def __init__(self, workers: int = 2, light: int = 2, limits: Limits = Limits()):
        self.heavy = Pool(workers, limits, HEAVY_NICE)
        self.light = Pool(light, limits)
        #: set by :meth:`stop`: no command or proof starts any more
        self.stopping = False
        self._proofs: set = set()
        self._dying: set[asyncio.Future] = set()

    async def start_proof(self, argv: list[str], env: dict) -> asyncio.subprocess.Process:
        """``knotasp ARGV`` as a proof: its own process, in a session of its own, so that
        it and every process it starts (its pool) are ended together
        (:meth:`end_proof`); its standard output and error are pipes.  It runs
        :data:`PROOF_NICE` steps nicer than the server, set before its interpreter has
        started anything, so its pool inherits it."""
        proc = await asyncio.create_subprocess_exec(
            sys.executable, "-m", "knotasp", *argv, stdout=asyncio.subprocess.PIPE,
            stderr=asyncio.subprocess.PIPE, start_new_session=True, env=env)
        self._proofs.add(proc)
        nicer(proc.pid, PROOF_NICE)
        return proc

    def end_proof(self, proc) -> None:
        """Kill a proof and its session (its pool too, if it has ended and left one);
        it is reaped in the background.  Nothing is awaited: a stream the page closed is
        cancelled, and an await would be cancelled again."""
        kill_session(proc.pid)
        if proc in self._proofs:
            self._proofs.discard(proc)
            self._dying.add(asyncio.ensure_future(reap(proc)))

    def stop(self) -> None:
        """Stop every command and proof at once (safe in a signal handler)."""
        self.stopping = True
        self.heavy.stop()
        self.light.stop()
        for proc in list(self._proofs):
            kill_session(proc.pid)

    async def aclose(self) -> None:
        for proc in list(self._proofs):
            self.end_proof(proc)
        await asyncio.gather(*self._dying)
        self._dying.clear()
        await self.heavy.aclose()
        await self.light.aclose()
