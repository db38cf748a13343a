"""knotasp's planner: the fewest transitions N_t, proven, and the plans ranked by
their grasps, from a task (initial state, via states, goal, fixed ends, grasps).

It chooses the direction (forwards, or backwards from the goal when only crossing
operations are allowed, as the paper knots) and puts the stages of
:mod:`knotasp.search` together: the task as facts, the horizon search, and the
replay check that names the steps.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from .bound import ChangeBound, change_bound
from .encoding import KINDS, Encoding, parse_kinds
from .errors import NoPlanError
from .knotfile import KnotTask, load
from .manipulation import Plan
from .search.horizon import search
from .search.naming import name_all, name_steps
from .search.problem import default_max_crossings, grasped_segments, impossible_reason
from .state import State

#: default largest horizon (``--max-steps``)
MAX_STEPS = 20

#: default seconds for ranking plans by their grasps (``--rank-time``): past it, the
#: best plan found so far is given, marked as not proven optimal
RANK_TIME = 60.0


@dataclass
class PlanResult:
    """The plans found, whether N_t is proven minimal, and where the time went."""

    plans: list[Plan]
    optimal: bool
    horizon: int
    #: per horizon tried: {"horizon", "ground", "solve", "result"} (seconds)
    log: list[dict] = field(default_factory=list)
    #: "forward" from the initial state, or "backward" from the goal (then reversed)
    direction: str = "forward"
    #: no state of the plans has more crossings (the bound of the search)
    max_crossings: int | None = None
    #: grasps were asked for (a plan without them ran out of --rank-time)
    grasps_requested: bool = True
    #: the crossing-count bound the search used (plan/bound.lp)
    bound: ChangeBound | None = None

    def to_json(self) -> dict:
        return {"plans": [p.to_json() for p in self.plans], "optimal": self.optimal,
                "N_t": self.horizon, "direction": self.direction,
                "bound": self.bound.to_json() if self.bound else None,
                "time": {"ground": round(sum(r["ground"] for r in self.log), 4),
                         "solve": round(sum(r["solve"] for r in self.log), 4)}}


def plan(initial: State, goal: State, *, via=(), encoding: Encoding | None = None,
         fixed=(), grasped=(), manipulators: int | None = None, plans: int = 1,
         grasps: bool = True, rank_time: float | None = RANK_TIME,
         max_steps: int = MAX_STEPS, max_crossings: int | None = None,
         mode: str = "multishot", direction: str = "auto",
         progress: Callable[[str], None] | None = None) -> PlanResult:
    """The ``plans`` best plans from ``initial`` through ``via`` to ``goal``.

    Plans are ranked by the criteria of ``encodings/plan/criteria.lp``: fewest
    transitions N_t, then fewest grasp changes N_c, then best realizability, then
    fewest manipulators at once, under the hard limit ``manipulators``.  ``grasped``
    lists the knot file's initial grasps (ends or segment names).  With
    ``grasps=False`` only the crossing states are planned (one plan, fewest N_t).
    Ranking stops after ``rank_time`` seconds (``None``: no limit); the plan found by
    then is given with ``proven=False``.

    ``direction="auto"`` plans backwards when :func:`backwards` says so, else forwards;
    ``"forward"`` always plans forwards (for comparison).  A plan found backwards is
    then graded forwards along its own states.

    Raises :class:`NoPlanError` when none exists within ``max_steps`` (or none can
    exist at all).  ``progress(message, seconds)`` is called before each horizon with
    what is being proved, and about every 0.2 s while clingo searches with
    ``message=None`` (the same task, more time gone by)."""
    encoding = encoding or Encoding(KINDS)
    targets = [*via, goal]
    why = impossible_reason(initial, targets, encoding)
    if why:
        raise NoPlanError(f"impossible goal: {why}", kind="impossible-goal")
    if max_crossings is None:
        max_crossings = default_max_crossings(initial, targets)
    bound = change_bound(encoding, fixed, 2 * max_crossings)
    grasp_facts = dict(grasped=grasped_segments(initial.renumbered(), grasped),
                       manipulators=manipulators, rank_time=rank_time, bound=bound)
    if direction == "auto" and backwards(encoding):
        # the paper's way: ravel the goal down to the initial state, then reverse
        inverse = Encoding(tuple(sorted({INVERSE[k] for k in encoding.kinds},
                                        key=KINDS.index)))
        found, log = search(goal, [*reversed(via), initial], inverse, fixed, max_steps,
                             max_crossings, mode, progress, grasp=False, bound=bound)
        states = found[0][0][::-1]
        if states[0] != initial.renumbered() and states[0].flipped() == initial.renumbered():
            states = [s.flipped() for s in states]  # keep the user's orientation
        if not grasps:
            p = name_steps(states, None, encoding, fixed)
            return PlanResult([p], optimal=True, horizon=p.N_t, log=log,
                              direction="backward", max_crossings=max_crossings,
                              grasps_requested=False, bound=bound)
        # grade it forwards: the same states, as via states, at their own horizon
        found, log2 = search(initial, states[1:] or states, encoding, fixed, len(states) - 1,
                              max_crossings, mode, progress, grasp=True, plans=plans,
                              min_horizon=len(states) - 1, **grasp_facts)
        ranked = name_all(found, encoding, fixed)
        return PlanResult(ranked, optimal=True, horizon=ranked[0].N_t, log=log + log2,
                          direction="backward", max_crossings=max_crossings, bound=bound)
    found, log = search(initial, targets, encoding, fixed, max_steps, max_crossings, mode,
                         progress, grasp=grasps, plans=plans, **grasp_facts)
    if not grasps:
        states, done, _, _ = found[0]
        p = name_steps(states, done, encoding, fixed)
        return PlanResult([p], optimal=True, horizon=p.N_t, log=log,
                          max_crossings=max_crossings, grasps_requested=False, bound=bound)
    ranked = name_all(found, encoding, fixed)
    return PlanResult(ranked, optimal=True, horizon=ranked[0].N_t, log=log,
                      max_crossings=max_crossings, bound=bound)


#: the kind that undoes each kind (docs/model.md section 3: CO_x is the inverse of RO_x)
INVERSE = {"raveling": "crossing", "crossing": "raveling", "arranging": "arranging"}


def backwards(encoding: Encoding) -> bool:
    """Plan backwards when the kinds add crossings but never remove any (knotting by
    crossing operations): the inverse kinds ravel, which grounds far less (no whole
    faces), and a plan of RO steps from the goal is exactly a plan of CO steps to it.
    Extension files are not inverted, so with them knotasp plans forwards."""
    return ("crossing" in encoding.kinds and "raveling" not in encoding.kinds
            and not encoding.extra)


def solve(task, ops="all", *, encodings=(), manipulators: int | None = None,
          plans: int = 1, max_steps: int = MAX_STEPS, max_crossings: int | None = None,
          rank_time: float | None = RANK_TIME) -> PlanResult:
    """Plan a knot file's task (a :class:`~knotasp.knotfile.KnotTask` or a file/bundled
    name) under ``ops`` (``"all"``, ``"raveling,arranging"`` or a tuple of kinds):
    the ``plans`` best plans, with at most ``manipulators`` (default: the file's)."""
    if not isinstance(task, KnotTask):
        task = load(task)
    kinds = parse_kinds(ops) if isinstance(ops, str) else tuple(ops)
    if manipulators is None:
        manipulators = task.manipulators
    return plan(task.initial, task.goal, via=task.via, encoding=Encoding(kinds, tuple(encodings)),
                fixed=task.fixed, grasped=task.grasped, manipulators=manipulators,
                plans=plans, max_steps=max_steps, max_crossings=max_crossings,
                rank_time=rank_time)
