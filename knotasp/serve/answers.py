"""The light answers kept by the classroom server.

A light command (``show``, ``identify``, ``draw``, ``knots``, and ``network --depth 1``
of a small state) is a function of its arguments and of the files they name, so its
answer can be kept: a class that opens the same knot, or applies the same operation,
has it computed once.  Identical requests that arrive while the first is under way
wait for that one run rather than each taking a worker ("single flight"); the run is
stopped only when every client waiting for it has gone.  An answer stopped at a bound
(time, memory, the server stopping) is not kept, and a file named by the arguments
(a knot file, a rule file) is part of the key with its size and modification time,
so an edited file is read again.
"""

from __future__ import annotations

import asyncio
import os
from collections import OrderedDict
from typing import Awaitable, Callable

from .worker import Answer

__all__ = ["Answers", "key"]

Gone = Callable[[], Awaitable[bool]]


def key(argv: list[str], suffix: str | None) -> tuple:
    """What a command's answer depends on: its arguments, the suffix of the file it
    writes, and, for every argument that names a file, that file's size and
    modification time."""
    files = []
    for a in argv:
        try:
            st = os.stat(a)
        except (OSError, ValueError):
            continue
        files.append((a, st.st_size, st.st_mtime_ns))
    return (tuple(argv), suffix, tuple(files))


class _Flight:
    """A run under way and the clients waiting for it."""

    def __init__(self):
        self.waiters: list[Gone] = []
        self.task: asyncio.Future | None = None

    async def all_gone(self) -> bool:
        for gone in list(self.waiters):
            if not await gone():
                return False
        return True


class Answers:
    """At most ``size`` answers, the least recently asked dropped first.  ``runs``
    counts the commands actually run."""

    def __init__(self, size: int = 2048):
        self.size = size
        self.runs = 0
        self._kept: OrderedDict[tuple, Answer] = OrderedDict()
        self._flights: dict[tuple, _Flight] = {}

    async def __call__(self, k: tuple, run: Callable[[Gone], Awaitable[Answer]],
                       gone: Gone | None = None) -> Answer:
        """The answer kept under ``k``; else the one of the run under way for ``k``;
        else ``run(all_gone)``'s, where ``all_gone`` says whether every client
        waiting for it has gone."""
        if k in self._kept:
            self._kept.move_to_end(k)
            return self._kept[k]
        flight = self._flights.get(k)
        if flight is None:
            flight = self._flights[k] = _Flight()
            flight.task = asyncio.ensure_future(self._fly(k, run, flight))
        waiter = gone if gone is not None else _never
        flight.waiters.append(waiter)
        try:
            return await asyncio.shield(flight.task)
        finally:
            flight.waiters.remove(waiter)

    async def _fly(self, k: tuple, run, flight: _Flight) -> Answer:
        try:
            self.runs += 1
            answer = await run(flight.all_gone)
            if answer.limit is None:
                self._kept[k] = answer
                while len(self._kept) > self.size:
                    self._kept.popitem(last=False)
            return answer
        finally:
            del self._flights[k]


async def _never() -> bool:
    return False
