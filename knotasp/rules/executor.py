"""Where the successor rules run: in this process, in a pool of local processes
(``--jobs N``), or across the workers of a Dask cluster (``--executor
dask://HOST:PORT``), behind one interface (docs/parallel.md).

A search hands an :class:`Executor` a list of *calls*, each a batch of states for one
clingo call of :func:`knotasp.rules.successors.successors`, and gets their moves
back in the same order.  The calls are independent (each grounds its own states),
so where they run changes nothing but the time: a network or an explicit search
takes the results in the order of the calls, and numbers its states as one process
would.  The work counts of each call (:data:`~knotasp.rules.successors.STATS`) come
back with its moves, so that the call sizes and the explicit search's choice of the
side to grow are learnt as in one process.
"""

from __future__ import annotations

import contextlib
import os
import time
from collections import deque
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from multiprocessing import get_context

import clingo

from ..errors import KnotaspInputError
from ..lifetime import end_with
from ..model.state import State
from .encoding import Encoding
from .successors import STATS, Move, no_cyclic_gc, successors


@dataclass(frozen=True)
class Call:
    """One clingo call of the successor rules: ``states`` under ``encoding`` and
    ``fixed`` ends, with :func:`successors`'s ``options`` (``window``, ``names``,
    ``regions``).  ``want`` is what comes back of each move: ``"moves"`` (the
    :class:`~knotasp.rules.successors.Move`), ``"keys"`` (its result's crossing count
    and key: an explicit search) or ``"edges"`` (:func:`edge`: a network)."""

    states: tuple[State, ...]
    encoding: Encoding
    fixed: tuple = ()
    options: tuple = ()  # (name, value) pairs
    want: str = "moves"


def run(call: Call):
    """Run one call, here: what it wants of each move, per state, and the work
    counts it added to STATS.  This is what a worker runs."""
    before = dict(STATS)
    with no_cyclic_gc():  # as the searches read moves: many small tuples, no cycles
        moves = successors(list(call.states), call.encoding, call.fixed,
                           **dict(call.options))
        if call.want == "keys":
            out = [[(m.n, m.key) for m in here] for here in moves]
        elif call.want == "edges":
            out = [[edge(m) for m in here] for here in moves]
        else:
            out = [[_portable(m) for m in here] for here in moves]
    return out, {k: STATS[k] - before[k] for k in STATS}


def edge(m: Move) -> tuple:
    """What a network keeps of a move, small to send: its result's key, the
    operation's name, type and kind, and the first layer of the result as reached
    (the key has "a" there: "b" means the result is the key's state turned over).
    :func:`target` gives the result back."""
    return m.key, m.name, m.type, m.kind, m.walk[0][2] if m.walk else None


def target(e: tuple) -> State:
    """The result of an :func:`edge`, in the orientation reached (as ``Move.target``)."""
    s = State.from_tuples(e[0])
    return s.flipped() if e[4] == "b" else s


def _portable(m: Move) -> Move:
    """``m`` with its name worked out, so that it pickles without clingo symbols (a
    label may be one): the name is kept as the move's cached name."""
    if isinstance(m.label, clingo.Symbol):
        name = m.name
        m = Move(m.type, m.kind, m.walk, m.term, m.region, m.rank, m.term, ())
        m.__dict__["name"] = name
    return m


def _account(delta: dict) -> None:
    for k, v in delta.items():
        STATS[k] += v


@dataclass
class Executor:
    """Runs calls in this process, one after the other."""

    #: how many calls may run at once
    jobs: int = 1

    def map(self, calls: list[Call]):
        """The results of ``calls``, in order, as each is ready: its moves per state
        and its work counts, which are added to this process's STATS."""
        for c in calls:
            yield run(c)  # it ran here: STATS counted it already

    def imap(self, items):
        """``((call, tag), result)`` for ``(call, tag)`` pairs made lazily (an
        iterable), in order, the results as in :meth:`map`.  In this process one call
        at a time, so that each call can be sized by what the calls before it
        grounded; in parallel, up to four calls per job are out at once."""
        for call, tag in items:
            yield (call, tag), run(call)

    def each(self, fn, items):
        """``fn(item)`` for every item, in order, as each is ready: whole tasks (a
        benchmark's rows, a coverage run's simulations) rather than successor calls.
        Where the executor runs them elsewhere, ``fn`` must be a module's function
        and it and the items must pickle."""
        for x in items:
            yield fn(x)

    def close(self) -> None:
        pass

    def terminate(self) -> None:
        """End at once, the calls under way too (an interrupted search: its workers
        are killed, not waited for)."""
        self.close()

    def __enter__(self):
        return self

    def __exit__(self, kind, *exc):
        if kind is None:
            self.close()
        else:
            self.terminate()

    @property
    def parallel(self) -> bool:
        return self.jobs > 1

    @property
    def started(self) -> bool:
        """Whether calls already run elsewhere (its processes are up)."""
        return False

    def share(self, n: int, alone: int) -> int:
        """How many of ``n`` states one call takes: ``alone`` in this process, and
        where calls run at once, a share that makes at least two calls per job (so
        that a job that finishes early takes another)."""
        return -(-n // (2 * self.jobs)) if self.parallel else alone


#: an executor that runs calls elsewhere runs them in this process until they have
#: ground this many atoms (about a second's work, docs/parallel.md): a search that is
#: over by then would gain less from other processes than starting them and sending
#: them its states costs.  The environment variable ``KNOTASP_WARM_ATOMS`` sets it
#: (0: every call goes to the pool, as the tests that kill a search need)
WARM_ATOMS = 300_000


def _warm_atoms() -> int:
    text = os.environ.get("KNOTASP_WARM_ATOMS", "")
    return int(text) if text.isascii() and text.isdigit() else WARM_ATOMS


class _Pooled(Executor):
    """An executor whose calls run elsewhere, once :data:`WARM_ATOMS` of work have
    been done here: up to four calls per job are out at once, and their results come
    back in order."""

    #: atoms ground in this process so far; calls go elsewhere past ``warm`` of them
    #: (a field of each kind)
    _here = 0

    @property
    def started(self) -> bool:
        return self._here >= self.warm

    def map(self, calls: list[Call]):
        yield from (result for _, result in self.imap((c, None) for c in calls))

    def imap(self, items):
        it = iter(items)
        while self._here < self.warm:
            item = next(it, None)
            if item is None:
                return
            out, delta = run(item[0])
            self._here += delta["atoms"]
            yield item, (out, delta)
        for item, (out, delta) in self._in_order(it, lambda item: self._start(run, item[0]),
                                                 4 * self.jobs):
            _account(delta)
            yield item, (out, delta)

    def each(self, fn, items):
        for _, result in self._in_order(iter(items), lambda x: self._start(fn, x),
                                        2 * self.jobs):
            yield result

    @staticmethod
    def _in_order(it, start, width: int):
        """``(item, result)`` for the items of the iterator ``it``, in order: up to
        ``width`` of them out at once, each started by ``start(item)`` (a future)."""
        pending: deque = deque()
        try:
            while True:
                while len(pending) < width:
                    item = next(it, _END)
                    if item is _END:
                        break
                    pending.append((item, start(item)))
                if not pending:
                    return
                item, future = pending.popleft()
                yield item, future.result()
        finally:
            for _, f in pending:
                f.cancel()

    def _start(self, fn, arg):
        """A future of ``fn(arg)``, run elsewhere."""
        raise NotImplementedError


#: the end of an iterable (items may be None)
_END = object()


@dataclass
class Processes(_Pooled):
    """Runs calls in a pool of ``jobs`` local processes, started when first needed
    (forked from a server process that has imported the rules once) and kept until
    :meth:`close`.  The workers end with this process, however it ends
    (:func:`knotasp.lifetime.end_with`): Python's forkserver exits when this process
    has gone, and the kernel then kills the workers forked from it."""

    #: run calls here until they have ground this many atoms (:data:`WARM_ATOMS`)
    warm: int = field(default_factory=_warm_atoms)
    _pool: ProcessPoolExecutor | None = field(default=None, repr=False)

    def _start(self, fn, arg):
        if self._pool is None:
            # not forked from this process, whose threads a fork would not carry over
            context = get_context("forkserver")
            context.set_forkserver_preload([__name__])
            self._pool = ProcessPoolExecutor(self.jobs, mp_context=context,
                                             initializer=end_with, initargs=(os.getpid(),))
        return self._pool.submit(fn, arg)

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(cancel_futures=True)
            self._pool = None

    def terminate(self) -> None:
        pool, self._pool = self._pool, None
        if pool is None:
            return
        # the pool's own processes (concurrent.futures keeps them by pid; shutdown
        # forgets them)
        procs = list((getattr(pool, "_processes", None) or {}).values())
        manager = getattr(pool, "_executor_manager_thread", None)
        # First the pool's thread drops the calls still queued, those that a search's
        # generator cancelled too, and only then are the workers killed: a pool broken
        # by the kill sets an exception on every call it still holds, and on Python
        # 3.11 a cancelled one makes that raise in its thread (CPython gh-107219).
        pool.shutdown(wait=False, cancel_futures=True)
        _dropped(pool, manager)
        for proc in procs:
            with contextlib.suppress(OSError, ValueError):
                proc.kill()


def _dropped(pool: ProcessPoolExecutor, manager, wait: float = 5.0) -> None:
    """Wait, at most ``wait`` seconds, until ``manager``, the thread of ``pool`` shut
    down with ``cancel_futures``, has dropped the calls that were still queued: it
    clears the pool's ``_cancel_pending_futures`` when it has.  A thread that is gone
    (a pool already broken) has nothing to drop."""
    deadline = time.monotonic() + wait
    while (getattr(pool, "_cancel_pending_futures", False) and manager is not None
           and manager.is_alive() and time.monotonic() < deadline):
        time.sleep(0.01)


@dataclass
class Dask(_Pooled):
    """Runs calls on the workers of a Dask cluster (``distributed``, the ``cluster``
    extra): ``address`` is its scheduler's, ``tcp://HOST:PORT``.  Every worker needs
    knotasp installed, at the same version; extension files must be at the same
    paths on the workers."""

    address: str = ""
    #: a cluster asked for is used from the first call
    warm: int = 0
    _client: object = field(default=None, repr=False)

    def __post_init__(self):
        try:
            from distributed import Client
        except ImportError:
            raise KnotaspInputError("--executor dask://... needs Dask's distributed "
                                    "scheduler: pip install 'knotasp[cluster]'",
                                    kind="usage") from None
        try:
            self._client = Client(self.address, timeout=10, set_as_default=False)
        except (OSError, TimeoutError) as e:
            raise KnotaspInputError(f"cannot reach the Dask scheduler at {self.address}: "
                                    f"{e}", kind="usage") from None
        self.jobs = max(1, sum(self._client.nthreads().values()))

    def _start(self, fn, arg):
        return self._client.submit(fn, arg, pure=False)

    def close(self) -> None:
        if self._client is not None:
            self._client.close()
            self._client = None


def executor(spec=None, jobs: int = 1) -> Executor:
    """The executor of ``--executor SPEC`` and ``--jobs N``: ``dask://HOST:PORT`` (a
    Dask scheduler), else local processes when ``jobs`` > 1 (0: one per core), else
    this process.  An :class:`Executor` given as ``spec`` is itself (the caller keeps
    it, and closes it)."""
    if isinstance(spec, Executor):
        return _Kept(spec)
    if spec:
        if spec.startswith("dask://"):
            return Dask(address="tcp://" + spec[len("dask://"):])
        if spec.startswith("tcp://"):
            return Dask(address=spec)
        raise KnotaspInputError(f"unknown executor {spec!r}: expected dask://HOST:PORT",
                                kind="usage")
    if jobs < 0:
        raise KnotaspInputError(f"--jobs {jobs}: expected 0 (one per core) or more",
                                kind="usage")
    n = (os.cpu_count() or 1) if jobs == 0 else jobs
    return Processes(jobs=n) if n > 1 else Executor()


class _Kept(Executor):
    """Another executor, not closed with this one (a caller's pool, kept for its
    next search)."""

    def __init__(self, inner: Executor):
        self.inner, self.jobs = inner, inner.jobs

    def map(self, calls):
        return self.inner.map(calls)

    def imap(self, items):
        return self.inner.imap(items)

    def each(self, fn, items):
        return self.inner.each(fn, items)

    @property
    def started(self) -> bool:
        return self.inner.started


#: the executor of a search given none: this process
SERIAL = Executor()
