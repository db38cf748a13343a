"""What bounds a search and how it goes: the :class:`Limits` a user sets and the
:class:`Method` that proves N_t (docs/planning.md).  A search is given a
:class:`~knotasp.model.task.Task`, its limits and its method, and passes them down
whole."""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import KnotaspInputError

#: default largest horizon (``--max-steps``)
MAX_STEPS = 20

#: default seconds for ranking plans by their grasps (``--rank-time``): past it, the
#: best plan found so far is given, marked as not proven optimal
RANK_TIME = 60.0

#: the explicit search gives way to the horizon search past this many states
#: (``method="auto"``)
STATE_LIMIT = 300_000

#: how N_t may be proven
METHODS = ("auto", "explicit", "horizon")


@dataclass(frozen=True)
class Limits:
    """The bounds of a search: at most ``max_steps`` transitions, no state of more
    than ``max_crossings`` crossings (None: the most of the task's own states), at
    most ``manipulators`` at once (None: no limit), and ``rank_time`` seconds for
    ranking plans by their grasps (None: no limit), and no ranking past ``until`` (a
    :func:`time.perf_counter` time: a whole command's limit, ``solve --time-limit``)."""

    max_steps: int = MAX_STEPS
    max_crossings: int | None = None
    manipulators: int | None = None
    rank_time: float | None = RANK_TIME
    until: float | None = None

    def ranking_deadline(self, start: float) -> float | None:
        """When ranking that starts at ``start`` must stop: ``rank_time`` after it, or
        at ``until``, whichever comes first (None: never)."""
        ends = [t for t in (None if self.rank_time is None else start + self.rank_time,
                            self.until) if t is not None]
        return min(ends) if ends else None


@dataclass(frozen=True)
class Method:
    """How N_t is proven: ``name`` ``"explicit"`` (breadth-first over the states from
    both ends), ``"horizon"`` (iterative deepening in clingo) or ``"auto"`` (explicit
    unless it would hold more than ``state_limit`` states).  ``direction="auto"``
    plans knotting backwards from the goal, as the paper does (``"forward"``: always
    forwards); ``mode`` is how the horizon search grounds, ``"multishot"`` (one
    Control, horizon by horizon) or ``"oneshot"`` (a new Control per horizon).  The
    choices other than ``name``, ``jobs`` and ``executor`` are there to compare the
    ways (tests, bench/)."""

    name: str = "auto"
    direction: str = "auto"
    mode: str = "multishot"
    state_limit: int = STATE_LIMIT
    #: where the explicit search's successor rules run (knotasp.rules.executor):
    #: ``jobs`` local processes (1: this process, 0: one per core, once the search
    #: has done WARM_ATOMS of work here), or the Dask scheduler ``executor``
    #: (``dask://HOST:PORT``), or an Executor the caller keeps
    jobs: int = 0
    executor: object = None
    #: how the grasps are ranked over the explicit search's network: ``"auto"`` (a
    #: dynamic program where it follows from the rule files, each plan checked by
    #: clingo's ``#minimize``; else ``#minimize``) or ``"minimize"`` (clingo's
    #: ``#minimize`` over the whole network); knotasp.search.grasp_paths
    ranking: str = "auto"

    def __post_init__(self):
        if self.ranking not in ("auto", "minimize"):
            raise KnotaspInputError(f"unknown ranking {self.ranking!r}: expected auto or "
                                    "minimize", kind="usage")
        if self.name not in METHODS:
            raise KnotaspInputError(f"unknown method {self.name!r}: expected auto, explicit "
                                    "or horizon", kind="usage")
        if not isinstance(self.state_limit, int) or self.state_limit < 1:
            raise KnotaspInputError(f"state limit {self.state_limit!r}: expected a whole "
                                    "number of states, at least 1", kind="usage")

    @property
    def limit(self) -> int | None:
        """The explicit search's state limit: None when it is forced."""
        return self.state_limit if self.name == "auto" else None
