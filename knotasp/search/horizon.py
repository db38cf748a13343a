"""The horizon search: iterative deepening over the horizon with one clingo Control,
then ranking the plans of the shortest horizon by their grasps.

Horizon t grounds ``step(t-1)`` (the operations of the state at t-1), ``trans(t)``
(one of them applied, giving the state at t), ``target(t)`` (which targets the state
at t is) and ``check(t)`` (the goal at horizon t, under the external ``query(t)``);
see docs/planning.md.  Multi-shot (the default) keeps one Control and grounds one more
step per horizon, as in clingo's incmode; one-shot (``mode="oneshot"``, for the
bench) grounds every horizon from scratch.  Either way the horizons are tried 0, 1,
2, ..., so the first plan found has the fewest transitions, and every shorter
horizon was proved to have none.
"""

from __future__ import annotations

import time

import clingo

from ..errors import NoPlanError
from ..manipulation.plans import GraspModel
from ..manipulation.readback import read_states
from ..model.task import Task
from ..rules.bound import ChangeBound, transition_bound
from ..rules.control import control, ground, solve_interruptible
from ..rules.encoding import Encoding
from ..words import count
from .options import Limits
from .parts import criteria_part, grasp_parts, horizon_parts
from .problem import grasped_segments, problem_facts

#: clingo options of the planner: the domain heuristic of plan/horizon.lp
SOLVER_OPTIONS = ("--heuristic=Domain",)


def search(task: Task, encoding: Encoding, limits: Limits, mode: str, progress, *,
           grasp: bool, plans: int = 1, min_horizon: int = 0, deadline: float | None = None,
           bound: ChangeBound):
    """Iterative deepening over the horizon, up to ``limits.max_steps``, then ranking.

    Horizons are tried 0, 1, 2, ... over the crossing states alone until one has a
    plan; from then on every horizon also grounds the grasps and criteria, and its
    plans are taken best first (clingo optimization, each found plan then excluded)
    until ``plans`` are found or the horizon has no more.  Ranking stops at
    ``deadline`` (a :func:`time.perf_counter` time), else ``limits.rank_time`` seconds
    after it starts or at ``limits.until``, over all horizons: a horizon is not grounded past it, and the last
    entry of the log then has ``"stopped": True``.  Returns the found plans as
    ``(states, done, grasps, cost)`` and the log of horizons."""
    initial, goals = task.initial, task.goals
    max_steps, manipulators = limits.max_steps, limits.manipulators
    facts = problem_facts(initial, task.targets(), task.fixed, limits.max_crossings,
                          grasped_segments(initial.renumbered(), task.grasped), manipulators)
    facts += bound.facts()
    log: list[dict] = []
    start = time.perf_counter()
    tick = None
    if progress:
        def tick():  # the same line again, with the time gone by
            progress(None, time.perf_counter() - start)
    ctl = None
    graded_from = None  # the first horizon whose grasps are grounded
    states_only: list = []  # the model of crossing states found at graded_from
    # no plan is shorter: the given minimum, or what the crossing-count bound allows,
    # or the bound of crossings and writhe (TransitionBound)
    by_count = min(bound.fewest_steps(initial.n, g.n) for g in goals)
    writhe = transition_bound(encoding)
    by_writhe = min(writhe.between(initial, g) for g in goals) if writhe else 0
    shortest = max(min_horizon, by_count, by_writhe)
    found: list = []
    for h in range(max_steps + 1):
        if graded_from is not None and deadline is not None and time.perf_counter() > deadline:
            log.append({"horizon": h, "ground": 0.0, "solve": 0.0,
                        "result": "not ranked (time limit)", "stopped": True})
            return found, log
        if progress and h >= shortest:
            progress(f"proving whether a plan of {count(h, 'transition')} exists",
                     time.perf_counter() - start)
        t0 = time.perf_counter()
        if mode == "oneshot" or ctl is None:
            ctl = control(SOLVER_OPTIONS)
            encoding.add_to(ctl, plan=True)
            ctl.add("base", [], "\n".join(facts))
            parts = [("base", [])]
            for t in range(h + 1):
                parts += horizon_parts(t)
            if graded_from is not None:
                for t in range(1, h + 1):
                    parts += grasp_parts(t)
                parts += criteria_part(h)
            ground(ctl, parts)
        else:
            ground(ctl, horizon_parts(h) + (grasp_parts(h) + criteria_part(h)
                                            if graded_from is not None else []))
        t1 = time.perf_counter()
        if h < shortest:  # refuted by a bound (goal.lp's redundant test): ground only
            log.append({"horizon": h, "ground": t1 - t0, "solve": 0.0, "result": "bound",
                        **({"bound": "writhe"} if by_count <= h < by_writhe else {})})
            continue
        query = clingo.Function("query", [clingo.Number(h)])
        ctl.assign_external(query, True)
        if graded_from is None:
            res, _ = solve_interruptible(ctl, lambda m: states_only.append(m.symbols(shown=True)),
                                         tick=tick)
            t2 = time.perf_counter()
            log.append({"horizon": h, "ground": t1 - t0, "solve": t2 - t1,
                        "result": "plan" if res.satisfiable else "none"})
            if res.satisfiable and not grasp:
                states, done = read_states(states_only[-1], h)
                return [(states, done, None, ())], log
            if res.satisfiable:
                graded_from = h
                t1 = time.perf_counter()
                ground_parts = ([p for t in range(1, h + 1) for p in grasp_parts(t)]
                          + criteria_part(h))
                ground(ctl, ground_parts)
                t2 = time.perf_counter()
                log[-1]["ground"] += t2 - t1
        if graded_from is not None:
            if progress:
                progress(f"ranking the plans of {count(h, 'transition')} by their grasps",
                         time.perf_counter() - start)
            t2 = time.perf_counter()
            if deadline is None:   # one time limit for every horizon ranked
                deadline = limits.ranking_deadline(t2)
            before = len(found)
            more, stopped = ranked(ctl, h, query, plans - len(found), deadline, tick)
            found += more
            log.append({"horizon": h, "ground": 0.0, "solve": time.perf_counter() - t2,
                        "result": f"{len(found) - before} ranked"
                                  + (" (time limit)" if stopped else ""), "stopped": stopped})
            if stopped and not found and states_only:
                # no grasp plan within the time: give the plan of crossing states alone
                states, done = read_states(states_only[-1], h)
                return [(states, done, None, ())], log
            if len(found) >= plans or stopped:
                return found, log
        if mode == "multishot":
            ctl.release_external(query)
    if found:
        return found, log
    if graded_from is not None and manipulators is not None:
        raise NoPlanError(f"no plan within {count(max_steps, 'step')} with at most "
                          f"{count(manipulators, 'manipulator')} (manipulators="
                          f"{manipulators}): plans of crossing states exist from "
                          f"{count(graded_from, 'transition')} on, but every one needs more "
                          f"manipulators at once", kind="manipulator-limit",
                          horizon=max_steps)
    raise NoPlanError(f"no plan within {count(max_steps, 'step')} (max_steps={max_steps}); every "
                      f"horizon up to {max_steps} was searched", kind="horizon-exhausted",
                      horizon=max_steps)


#: when the proof of the best plan stops at its time limit before any plan is found,
#: branch-and-bound looks for one: until its first plan, then this many seconds more
#: to improve it (docs/criteria.md, "Time")
FALLBACK_TIME = 2.0


def lower_bounds(ctl: clingo.Control) -> tuple[int, ...] | None:
    """The lower bounds of the cost levels that core-guided optimization (``usc``)
    had proven when it stopped, highest priority first (None under another
    strategy, whose bounds say nothing)."""
    if not str(ctl.configuration.solver.opt_strategy).startswith("usc"):
        return None
    return tuple(int(x) for x in ctl.statistics["summary"]["lower"])


def ranked(ctl: clingo.Control, h: int, query, k: int, deadline: float | None, tick=None,
           read=None):
    """Up to ``k`` plans of horizon ``h``, best first: each is an optimal model of
    what is left once the plans before it are excluded (by their operations and
    grasp sets, under ``query``, so longer horizons are not affected).  ``read(symbols,
    grasps)`` reads a model's plan (default: the states of plan/horizon.lp).

    At ``deadline`` the search stops: the best model found so far is kept, marked
    as not proven optimal, with the lower bounds proven by then (``GraspModel.lower``),
    and no more are ranked.  When the first plan has no model yet by then,
    branch-and-bound goes on until it has one and :data:`FALLBACK_TIME` seconds more,
    so that a ranking always gives a plan when one exists.  Returns the plans and
    whether the deadline stopped it."""
    out = []
    ctl.configuration.solve.opt_mode = "opt"
    while len(out) < k:
        if out and deadline is not None and time.perf_counter() > deadline:
            return out, True  # the plans so far are proven; no time for the next
        best: list = []

        def keep(m):
            best.append((m.symbols(shown=True), tuple(m.cost)))
        res, stopped = solve_interruptible(ctl, keep, deadline, tick)
        lower = lower_bounds(ctl) if stopped else None
        if stopped and not best and not out:
            solver = ctl.configuration.solver
            strategy = solver.opt_strategy
            solver.opt_strategy = "bb,lin"
            solve_interruptible(ctl, keep, time.perf_counter() + FALLBACK_TIME, tick,
                                until=lambda: bool(best))
            solver.opt_strategy = strategy
        if not best:
            return out, stopped
        symbols, cost = min(reversed(best), key=lambda b: b[1])  # the last of the best
        gm = GraspModel(proven=not stopped, lower=lower)
        states, done = (read or (lambda sy, g: read_states(sy, h, g)))(symbols, gm)
        out.append((states, done, gm, cost))
        if stopped:
            return out, True
        chosen = [s for s in symbols if s.name in ("do", "use")]
        with ctl.backend() as backend:
            lits = [ctl.symbolic_atoms[s].literal for s in [query, *chosen]]
            backend.add_rule([], lits)
    return out, False
