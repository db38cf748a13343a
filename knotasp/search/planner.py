"""knotasp's planner: the fewest transitions N_t, proven, and the plans ranked by
their grasps, from a task (initial state, via states, goal, fixed ends, grasps).

It chooses the direction (forwards, or backwards from the goal when only crossing
operations are allowed, as the paper knots) and puts the stages of
:mod:`knotasp.search` together: the task as facts, the horizon search, and the
replay check that names the steps.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field

from ..rules.bound import ChangeBound, change_bound
from ..rules.encoding import KINDS, Encoding, parse_kinds
from ..errors import NoPlanError
from ..model.knotfile import KnotTask, load
from ..errors import KnotaspInputError
from ..manipulation.plans import Plan, with_grasps
from .explicit import (STATE_LIMIT, Exhausted, TooLarge, fewest_transitions, inverse,
                              join)
from .horizon import search
from .over_network import oriented, rank, simplest_plan
from .naming import name_all, name_steps
from .problem import default_max_crossings, grasped_segments, impossible_reason
from ..model.state import State
from ..rules.successors import no_cyclic_gc
from ..words import count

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
    #: how N_t was proven: "explicit" (breadth-first over the states, from both ends,
    #: then the grasps ranked over the shortest-path network) or "horizon"
    #: (iterative deepening in clingo); see docs/planning.md
    method: str = "horizon"

    @property
    def ranking_stopped(self) -> bool:
        """Whether ``rank_time`` ran out before every plan asked for was ranked."""
        return any(r.get("stopped") for r in self.log)

    def __repr__(self) -> str:
        best = repr(self.plans[0])[len("<Plan "):-1] if self.plans else "none"
        return (f"<PlanResult {len(self.plans)} plan{'s' if len(self.plans) != 1 else ''}, "
                f"N_t={self.horizon}{' proven' if self.optimal else ''} by the {self.method} "
                f"search; best: {best}>")

    def _repr_html_(self) -> str:
        """The plans as a table (Jupyter)."""
        from html import escape
        rows = "".join(
            f"<tr><td>{i}</td><td>{escape(' → '.join(p.operations))}</td><td>{p.N_t}</td>"
            f"<td>{p.N_c if p.graded else ''}</td><td>{p.N_m if p.graded else ''}</td>"
            f"<td>{'' if p.realizability is None else f'{p.realizability:g}'}</td></tr>"
            for i, p in enumerate(self.plans, start=1))
        return ("<table><tr><th>plan</th><th>operations</th><th>N_t</th><th>N_c</th>"
                f"<th>max N_m</th><th>realizability</th></tr>{rows}</table>"
                f"<p>N_t {'proven minimal' if self.optimal else 'not proven'} by the "
                f"{self.method} search</p>")

    def to_json(self) -> dict:
        return {"plans": [p.to_json() for p in self.plans], "optimal": self.optimal,
                "N_t": self.horizon, "method": self.method, "direction": self.direction,
                "ranking_stopped": self.ranking_stopped,
                "bound": self.bound.to_json() if self.bound else None,
                "time": {"ground": round(sum(r["ground"] for r in self.log), 4),
                         "solve": round(sum(r["solve"] for r in self.log), 4)}}


def _rule_located(fn):
    """A fault of an extension's atoms found while ranking (where the encoding is not
    at hand) is given the file and line of the rule that shows such atoms."""
    @functools.wraps(fn)
    def located(initial, goal, **kw):
        try:
            return fn(initial, goal, **kw)
        except KnotaspInputError as e:
            enc = kw.get("encoding")
            if e.kind == "bad-extension" and e.source is None and enc is not None:
                from ..rules.extension_check import locate
                files = [f for f in enc.files() if f[2] is not None
                         or f[0].startswith("extensions/")]
                e.source, e.line = locate(files, e.token or "op", None)
            raise
    return located


@_rule_located
def plan(initial: State, goal: State, *, via=(), encoding: Encoding | None = None,
         fixed=(), grasped=(), manipulators: int | None = None, plans: int = 1,
         grasps: bool = True, rank_time: float | None = RANK_TIME,
         max_steps: int = MAX_STEPS, max_crossings: int | None = None,
         mode: str = "multishot", direction: str = "auto", method: str = "auto",
         state_limit: int = STATE_LIMIT,
         progress: Callable[[str], None] | None = None) -> PlanResult:
    """The ``plans`` best plans from ``initial`` through ``via`` to ``goal``.

    Plans are ranked by the criteria of ``encodings/plan/criteria.lp``: fewest
    transitions N_t, then fewest grasp changes N_c, then best realizability, then
    fewest manipulators at once, under the hard limit ``manipulators``.  ``grasped``
    lists the knot file's initial grasps (ends or segment names).  With
    ``grasps=False`` only the crossing states are planned (one plan, fewest N_t).
    Ranking stops after ``rank_time`` seconds (``None``: no limit); the plan found by
    then is given with ``proven=False``.

    ``method="auto"`` tries the explicit search first (breadth-first over the states
    from both ends, :mod:`knotasp.search.explicit`) and takes the horizon search when
    the explicit search would hold more than ``state_limit`` states; ``"explicit"`` and ``"horizon"`` force one (for
    comparison).

    ``direction="auto"`` plans backwards when :func:`backwards` says so, else forwards;
    ``"forward"`` always plans forwards (for comparison).  A plan found backwards is
    then graded forwards along its own states.

    Raises :class:`NoPlanError` when none exists within ``max_steps`` (or none can
    exist at all).  ``progress(message, seconds)`` is called before each horizon with
    what is being proved, and about every 0.2 s while clingo searches with
    ``message=None`` (the same task, more time gone by)."""
    encoding = encoding or Encoding(KINDS)
    goals = list(goal) if isinstance(goal, (list, tuple)) else [goal]
    # alternative goals (by knot type): the one of most crossings stands for them
    # where one state is needed (the default crossing bound)
    goal = goals[0] if len(goals) == 1 else max(goals, key=lambda g: g.n)
    targets = [*via, goal]
    # impossible when it is so for every goal (one of each crossing count)
    reasons = [impossible_reason(initial, [*via, g], encoding, fixed)
               for g in {g.n: g for g in goals}.values()]
    why = reasons[0] if all(reasons) else None
    if why:
        raise NoPlanError(f"impossible goal: {why}", kind="impossible-goal")
    if max_crossings is None:
        max_crossings = default_max_crossings(initial, targets)
    bound = change_bound(encoding, fixed, 2 * max_crossings)
    grasp_facts = dict(grasped=grasped_segments(initial.renumbered(), grasped),
                       manipulators=manipulators, rank_time=rank_time, bound=bound)
    if method not in ("auto", "explicit", "horizon"):
        raise KnotaspInputError(f"unknown method {method!r}: expected auto, explicit or "
                                "horizon", kind="usage")
    if method != "horizon":
        legs = [*via, goals] if len(goals) > 1 else targets
        with no_cyclic_gc():  # bulk reading of moves: no reference cycles to collect
            found = _explicit(initial, legs, encoding, fixed, max_steps, max_crossings,
                              bound, grasps, plans, grasp_facts, mode, progress,
                              state_limit if method == "auto" else None)
        if found is not None:
            return found
    if len(goals) > 1:   # alternative goals (goal.lp's alternative/2), planned forwards
        targets = [*via, goals]
    elif direction == "auto" and backwards(encoding):
        # the paper's way: ravel the goal down to the initial state, then reverse
        found, log = search(goal, [*reversed(via), initial], inverse(encoding), fixed,
                             max_steps, max_crossings, mode, progress, grasp=False,
                             bound=bound)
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


def _explicit(initial, targets, encoding, fixed, max_steps, max_crossings, bound, grasps,
              plans, grasp_facts, mode, progress, state_limit):
    """Plan by the explicit search; ``None`` when it would hold more than
    ``state_limit`` states (``None``: no limit) or when the plans of N_t transitions
    all break the manipulator limit (the horizon search then goes on from N_t).

    With via states, each leg (initial -> via 1 -> ... -> goal) is searched on its
    own: a plan meets each target first at the end of its leg, so the fewest
    transitions are the sum of the legs' and the shortest plans are the shortest
    legs one after the other; their networks are joined at the via states."""
    import time
    step = None if bound.passages is None else -(-bound.passages // 2)
    start = time.perf_counter()
    tell = None
    if progress:
        told = [None]

        def tell(length, _seconds):  # a new message per length, else the same again
            what = None
            if length != told[0]:
                told[0] = length
                what = (f"proving whether a plan of {count(length, 'transition')} exists "
                        "(explicit search)")
            progress(what, time.perf_counter() - start)
    layers = None
    try:
        prev = initial
        for target in targets:
            left = max_steps - (layers.N_t if layers else 0)
            n_targets = [t.n for t in target] if isinstance(target, list) else [target.n]
            leg = fewest_transitions(prev, target, encoding, fixed,
                                     max_crossings=max_crossings, step=step,
                                     shortest=min(bound.fewest_steps(prev.n, n)
                                                  for n in set(n_targets)),
                                     max_steps=left,
                                     limit=state_limit if state_limit is not None else 1 << 62,
                                     progress=tell)
            if leg is None:
                layers = None
                break
            layers = leg if layers is None else join(layers, leg)
            prev = target if not isinstance(target, list) else \
                layers.states[layers.layers[-1][0]]
    except TooLarge:
        return None
    except Exhausted as e:
        where = ("from the initial state" if e.end == "initial"
                 else "backwards from the goal")
        raise NoPlanError(
            f"no plan at any length through states of at most "
            f"{count(max_crossings, 'crossing')}: every state reachable {where} "
            f"({count(e.states, 'state')}) was searched, and none is on a plan"
            + (f"; a bound above max_crossings={max_crossings} may give one"
               if "crossing" in encoding.kinds or encoding.extra else ""),
            kind="unreachable", horizon=None) from None
    if layers is None:
        raise NoPlanError(f"no plan within {count(max_steps, 'step')} (max_steps="
                          f"{max_steps}); every horizon up to {max_steps} was searched",
                          kind="horizon-exhausted", horizon=max_steps)
    net = oriented(layers, initial, encoding, fixed, regions=not grasps)
    log = [{"horizon": leg["length"], "ground": 0.0, "solve": leg["seconds"],
            "result": "plan" if leg["plan"] else "none", "method": "explicit",
            "expanded": leg["expanded"]} for leg in layers.stats.get("lengths", [])]
    common = dict(optimal=True, horizon=layers.N_t, max_crossings=max_crossings,
                  bound=bound, method="explicit")
    if not grasps:
        return PlanResult([simplest_plan(net)], log=log, grasps_requested=False, **common)
    rank_time = grasp_facts["rank_time"]
    tick = None
    if progress:
        progress(f"ranking the plans of {count(layers.N_t, 'transition')} by their grasps",
                 time.perf_counter() - start)

        def tick():
            progress(None, time.perf_counter() - start)
    deadline = None if rank_time is None else time.perf_counter() + rank_time
    found, stopped, times = rank(
        net, encoding, fixed, max_crossings, plans=plans, grasped=grasp_facts["grasped"],
        manipulators=grasp_facts["manipulators"], deadline=deadline, tick=tick)
    log.append({"horizon": layers.N_t, "ground": times["ground"], "solve": times["solve"],
                "result": f"{len(found)} ranked" + (" (time limit)" if stopped else ""),
                "stopped": stopped})
    if not found and stopped:
        return PlanResult([simplest_plan(net)], log=log, grasps_requested=False, **common)
    if not found:
        return None  # every plan of N_t breaks the manipulator limit
    out = [with_grasps(p, gm, cost) for p, gm, cost in found]
    if len(out) < plans and not stopped:
        # more plans than N_t has: the horizon search goes on from N_t + 1
        try:
            more, log2 = search(initial, targets, encoding, fixed, max_steps, max_crossings,
                                mode, progress, grasp=True, plans=plans - len(out),
                                min_horizon=layers.N_t + 1, deadline=deadline,
                                **grasp_facts)
            out += name_all(more, encoding, fixed)
            log += log2
        except NoPlanError:
            pass
    return PlanResult(out, log=log, **common)


def backwards(encoding: Encoding) -> bool:
    """Plan backwards when the kinds add crossings but never remove any (knotting by
    crossing operations): the inverse kinds ravel, which grounds far less (no whole
    faces), and a plan of RO steps from the goal is exactly a plan of CO steps to it.
    Extension files are not inverted, so with them knotasp plans forwards."""
    return ("crossing" in encoding.kinds and "raveling" not in encoding.kinds
            and not encoding.extra)


def as_task(task) -> KnotTask:
    """A :class:`KnotTask`, a knot file's path or a bundled knot's name, as a task."""
    return task if isinstance(task, KnotTask) else load(task)


def network(task, ops="raveling", *, start: str = "initial", encodings=(),
            max_crossings: int | None = None, fixed=None):
    """The state transition network (a :class:`networkx.MultiDiGraph`, see
    :func:`knotasp.search.networks.network`) reachable from a task's initial state (or its
    goal, ``start="goal"``) under ``ops``.  ``task`` is a :class:`KnotTask`, a knot
    file or bundled knot, a :class:`State` or a state's notation; ``fixed`` (the
    fixed ends) defaults to the task's.  Crossing operations need
    ``max_crossings``."""
    from .networks import network as _network
    if isinstance(task, State):
        state, task_fixed = task, ()
    elif isinstance(task, str) and task.lstrip().startswith("E_l"):
        from ..model.notation import parse
        state, task_fixed = parse(task), ()
    else:
        t = as_task(task)
        if start not in ("initial", "goal"):
            raise KnotaspInputError(f"start must be 'initial' or 'goal', not {start!r}",
                                    kind="usage")
        state, task_fixed = (t.initial if start == "initial" else t.goal), t.fixed
    kinds = parse_kinds(ops) if isinstance(ops, str) else tuple(ops)
    return _network(state, Encoding(kinds, tuple(encodings)),
                    fixed=task_fixed if fixed is None else tuple(fixed),
                    max_crossings=max_crossings)


def solve(task, ops="all", *, encodings=(), manipulators: int | None = None,
          plans: int = 1, max_steps: int = MAX_STEPS, max_crossings: int | None = None,
          rank_time: float | None = RANK_TIME, method: str = "auto") -> PlanResult:
    """Plan a knot file's task (a :class:`~knotasp.model.knotfile.KnotTask` or a file/bundled
    name) under ``ops`` (``"all"``, ``"raveling,arranging"`` or a tuple of kinds):
    the ``plans`` best plans, with at most ``manipulators`` (default: the file's).
    ``method`` is how N_t is proven (``"auto"``, ``"explicit"``, ``"horizon"``, see
    :func:`plan`)."""
    task = as_task(task)
    kinds = parse_kinds(ops) if isinstance(ops, str) else tuple(ops)
    if manipulators is None:
        manipulators = task.manipulators
    return plan(task.initial, task.goals or task.goal, via=task.via,
                encoding=Encoding(kinds, tuple(encodings)),
                fixed=task.fixed, grasped=task.grasped, manipulators=manipulators,
                plans=plans, max_steps=max_steps, max_crossings=max_crossings,
                rank_time=rank_time, method=method)
