"""Bounded-horizon planning with clingo: the fewest transitions N_t, proven.

The planning encodings (``encodings/plan/``) reuse the state and operation rules
unchanged.  Horizon t grounds ``step(t-1)`` (the operations of the state at t-1),
``trans(t)`` (one of them applied, giving the state at t), ``target(t)`` (which
targets the state at t is) and ``check(t)`` (the goal at horizon t, under the
external ``query(t)``); see docs/planning.md.

Multi-shot (the default) keeps one clingo Control and grounds one more step per
horizon, as in clingo's incmode; one-shot (``mode="oneshot"``, for the bench)
grounds every horizon from scratch.  Either way the horizons are tried 0, 1, 2, ...,
so the first plan found has the fewest transitions, and every shorter horizon was
proved to have none.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import clingo

from .bound import ChangeBound, change_bound
from .control import control, ground, solve_interruptible
from .encoding import KINDS, Encoding, fixed_facts, parse_kinds, state_facts
from .errors import KnotaspError, NoPlanError
from .knotfile import KnotTask, load
from .manipulation import GraspModel, Plan, Step, with_grasps
from .state import Passage, State
from .parts import criteria_part, grasp_parts, horizon_parts
from .successors import successors
from .words import count

#: clingo options of the planner: the domain heuristic of plan/horizon.lp
SOLVER_OPTIONS = ("--heuristic=Domain",)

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


# -- facts ----------------------------------------------------------------------------
def target_facts(i: int, state: State, out: list[str]) -> None:
    """Append the facts of ``state`` as target ``i`` (see plan/goal.lp)."""
    out.append(f"target({i},{len(state.passages)}).")
    pos = state.positions()
    for k, p in enumerate(state.passages, start=1):
        a, b = pos[p.crossing]
        out.append(f"t_pair({i},{k},{b if k == a else a}).")
        out.append(f"t_layer({i},{k},{p.layer}).")
        out.append(f't_sign({i},{k},"{p.sign}").')


def default_max_crossings(initial: State, targets) -> int:
    """The default crossing bound: the most crossings among the task's states."""
    return max(s.n for s in [initial, *targets])


def problem_facts(initial: State, targets: list[State], fixed, max_crossings: int,
                  grasped=(), manipulators: int | None = None) -> list[str]:
    """Facts of a planning problem: the state at 0, the targets in order, fixed ends,
    the crossing bound, the initial grasps (segment numbers of ``initial``) and the
    manipulator limit."""
    facts = fixed_facts(fixed)
    facts.append(f"max_len({2 * max_crossings}).")
    state_facts(0, initial.renumbered(), facts)
    for i, s in enumerate(targets, start=1):
        target_facts(i, s, facts)
    facts.append(f"goal({len(targets)}).")
    facts.extend(f"grasped({k})." for k in grasped)
    if manipulators is not None:
        facts.append(f"manipulators({manipulators}).")
    return facts


def grasped_segments(state: State, grasped) -> list[int]:
    """The knot file's ``grasped`` entries (ends or segment names) as segment numbers
    of ``state``: an end is the segment at that end."""
    names = state.segments()
    out = []
    for g in grasped:
        k = 0 if g == "left" else len(names) - 1 if g == "right" else names.index(g)
        if k not in out:
            out.append(k)
    return out


# -- reading a plan back ----------------------------------------------------------------
def _read_states(symbols, horizon: int, grasps: GraspModel | None = None
                 ) -> tuple[list[State], dict[int, str]]:
    """The state at every step, and the operation term done at every step; the
    grasp atoms go into ``grasps``."""
    walks: dict[int, dict[int, tuple[int, str]]] = {t: {} for t in range(horizon + 1)}
    signs: dict[tuple[int, int], str] = {}
    done: dict[int, str] = {}
    for sym in symbols:
        a = sym.arguments
        if sym.name == "at":
            walks[a[0].number][a[1].number] = (a[2].number, a[3].name)
        elif sym.name == "sign":
            signs[(a[0].number, a[1].number)] = a[2].string
        elif sym.name == "do":
            done[a[0].number] = str(a[1])
        elif grasps is not None:
            grasps.add(sym)
    states = [State(tuple(Passage(c, signs[(t, c)], lay) for _, (c, lay) in sorted(w.items())))
              for t, w in sorted(walks.items())]
    return states, done


def name_steps(states: list[State], done: dict[int, str] | None, encoding: Encoding,
               fixed=(), regions: bool = True, moves: list | None = None) -> Plan:
    """Name each step of a state sequence, with the same rules (one clingo call).

    The operation chosen at step t (its term ``done[t]``) must be among the
    successors of ``states[t]`` and lead to ``states[t+1]``; this checks the planning
    effects (``plan/effects.lp``) against the network's reading of the same edit.
    The step is named by that operation, and the others that make the same step
    (RO_I(C1) and RO_IV(C1) both delete a loop at a free end) are kept as
    ``alternatives``.  With ``done=None`` (a plan found backwards) some successor
    must lead there, and the one of lowest type names the step, as the paper does.
    With ``regions``, each step gets its operation's crossing region.  ``moves``, if
    given, are the successors of ``states[:-1]`` (see :func:`_name_all`)."""
    steps = []
    if moves is None:
        moves = successors(states[:-1], _naming_encoding(encoding, [states]), fixed,
                           regions=regions)
    for t, here in enumerate(moves):
        key = states[t + 1].key()
        same = sorted((m for m in here if m.key == key),
                      key=lambda m: (m.rank, m.name))
        if done is not None:
            same.sort(key=lambda m: m.term != done[t])
        if not same or (done is not None and same[0].term != done[t]):
            raise KnotaspError(f"internal error: step {t + 1} of the plan does not replay "
                               f"({states[t]} -> {states[t + 1]})")
        best = same[0]
        others = dict.fromkeys(m.name for m in same[1:] if m.name != best.name)
        steps.append(Step(best.name, best.type, best.kind, tuple(others), best.region))
    return Plan(states, steps)


# -- impossibility ------------------------------------------------------------------------
def impossible_reason(initial: State, targets: list[State], encoding: Encoding) -> str | None:
    """Why no plan can exist, from the crossing counts alone; ``None`` if it may exist.

    Without crossing operations no operation adds a crossing, without raveling
    operations none removes one (extension files may do either, so with extensions
    nothing is concluded)."""
    if encoding.extra:
        return None
    ops = ",".join(encoding.kinds)
    prev, prev_name = initial, "the initial state"
    for i, s in enumerate(targets, start=1):
        name = "the goal" if i == len(targets) else f"via state {i}"
        if s.n > prev.n and "crossing" not in encoding.kinds:
            return (f"{name} has {count(s.n, 'crossing')} and {prev_name} {prev.n}; only crossing "
                    f"operations add crossings, and --ops {ops} has none")
        if s.n < prev.n and "raveling" not in encoding.kinds:
            return (f"{name} has {count(s.n, 'crossing')} and {prev_name} {prev.n}; only raveling "
                    f"operations remove crossings, and --ops {ops} has none")
        prev, prev_name = s, name
    return None


# -- the search ---------------------------------------------------------------------------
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
        found, log = _search(goal, [*reversed(via), initial], inverse, fixed, max_steps,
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
        found, log2 = _search(initial, states[1:] or states, encoding, fixed, len(states) - 1,
                              max_crossings, mode, progress, grasp=True, plans=plans,
                              min_horizon=len(states) - 1, **grasp_facts)
        ranked = _name_all(found, encoding, fixed)
        return PlanResult(ranked, optimal=True, horizon=ranked[0].N_t, log=log + log2,
                          direction="backward", max_crossings=max_crossings, bound=bound)
    found, log = _search(initial, targets, encoding, fixed, max_steps, max_crossings, mode,
                         progress, grasp=grasps, plans=plans, **grasp_facts)
    if not grasps:
        states, done, _, _ = found[0]
        p = name_steps(states, done, encoding, fixed)
        return PlanResult([p], optimal=True, horizon=p.N_t, log=log,
                          max_crossings=max_crossings, grasps_requested=False, bound=bound)
    ranked = _name_all(found, encoding, fixed)
    return PlanResult(ranked, optimal=True, horizon=ranked[0].N_t, log=log,
                      max_crossings=max_crossings, bound=bound)


def _naming_encoding(encoding: Encoding, sequences) -> Encoding:
    """The encoding restricted to the kinds the steps of ``sequences`` can be: an
    operation that makes a step from n to n' crossings is raveling (n' < n),
    arranging (n' = n) or crossing (n' > n), so the operations making the same step
    are all of one kind, and naming needs no other (extension files stay)."""
    needed = set()
    for states in sequences:
        for a, b in zip(states, states[1:]):
            needed.add("raveling" if b.n < a.n else "arranging" if b.n == a.n else "crossing")
    return Encoding(tuple(k for k in encoding.kinds if k in needed), encoding.extra)


def _name_all(found: list, encoding: Encoding, fixed) -> list[Plan]:
    """Name the found plans (one clingo call for the states of all of them), with
    their grasps."""
    distinct: dict = {}
    for states, *_ in found:
        for s in states[:-1]:
            distinct.setdefault(s, None)
    order = list(distinct)
    regions = any(gm is None for _, _, gm, _ in found)
    enc = _naming_encoding(encoding, [states for states, *_ in found])
    moves = dict(zip(order, successors(order, enc, fixed, regions=regions))) if order else {}
    out = []
    for states, done, gm, cost in found:
        p = name_steps(states, done, encoding, fixed, moves=[moves[s] for s in states[:-1]])
        out.append(with_grasps(p, gm, cost) if gm is not None else p)
    return out


#: the kind that undoes each kind (docs/model.md section 3: CO_x is the inverse of RO_x)
INVERSE = {"raveling": "crossing", "crossing": "raveling", "arranging": "arranging"}


def backwards(encoding: Encoding) -> bool:
    """Plan backwards when the kinds add crossings but never remove any (knotting by
    crossing operations): the inverse kinds ravel, which grounds far less (no whole
    faces), and a plan of RO steps from the goal is exactly a plan of CO steps to it.
    Extension files are not inverted, so with them knotasp plans forwards."""
    return ("crossing" in encoding.kinds and "raveling" not in encoding.kinds
            and not encoding.extra)


def _search(initial: State, targets: list[State], encoding: Encoding, fixed, max_steps: int,
            max_crossings: int, mode: str, progress, *, grasp: bool, plans: int = 1,
            grasped=(), manipulators: int | None = None, min_horizon: int = 0,
            rank_time: float | None = None, bound: ChangeBound):
    """Iterative deepening, then ranking.

    Horizons are tried 0, 1, 2, ... over the crossing states alone until one has a
    plan; from then on every horizon also grounds the grasps and criteria, and its
    plans are taken best first (clingo optimization, each found plan then excluded)
    until ``plans`` are found or the horizon has no more.  Returns the found plans as
    ``(states, done, grasps, cost)`` and the log of horizons."""
    goal = targets[-1]
    facts = problem_facts(initial, targets, fixed, max_crossings, grasped, manipulators)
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
    # no plan is shorter: the given minimum, or what the crossing-count bound allows
    shortest = max(min_horizon, bound.fewest_steps(initial.n, goal.n))
    found: list = []
    for h in range(max_steps + 1):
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
        if h < shortest:  # refuted by goal.lp's redundant bound: ground only
            log.append({"horizon": h, "ground": t1 - t0, "solve": 0.0, "result": "bound"})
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
                states, done = _read_states(states_only[-1], h)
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
            before = len(found)
            more, stopped = _ranked(ctl, h, query, plans - len(found),
                                    None if rank_time is None else t2 + rank_time, tick)
            found += more
            log.append({"horizon": h, "ground": 0.0, "solve": time.perf_counter() - t2,
                        "result": f"{len(found) - before} ranked"
                                  + (" (time limit)" if stopped else "")})
            if stopped and not found and states_only:
                # no grasp plan within the time: give the plan of crossing states alone
                states, done = _read_states(states_only[-1], h)
                return [(states, done, None, ())], log
            if len(found) >= plans or stopped:
                return found, log
        if mode == "multishot":
            ctl.release_external(query)
    if found:
        return found, log
    if graded_from is not None and manipulators is not None:
        raise NoPlanError(f"no plan within {count(max_steps, 'step')} with at most "
                          f"{count(manipulators, 'manipulator')} (--manipulators "
                          f"{manipulators}): plans of crossing states exist from "
                          f"{count(graded_from, 'transition')} on, but every one needs more "
                          f"manipulators at once", kind="manipulator-limit",
                          horizon=max_steps)
    raise NoPlanError(f"no plan within {count(max_steps, 'step')} (--max-steps {max_steps}); every "
                      f"horizon up to {max_steps} was searched", kind="horizon-exhausted",
                      horizon=max_steps)


def _ranked(ctl: clingo.Control, h: int, query, k: int, deadline: float | None, tick=None):
    """Up to ``k`` plans of horizon ``h``, best first: each is an optimal model of
    what is left once the plans before it are excluded (by their operations and
    grasp sets, under ``query``, so longer horizons are not affected).

    At ``deadline`` the search stops: the best model found so far is kept, marked
    as not proven optimal, and no more are ranked.  Returns the plans and whether
    the deadline stopped it."""
    out = []
    ctl.configuration.solve.opt_mode = "opt"
    while len(out) < k:
        best: list = []
        res, stopped = solve_interruptible(ctl, lambda m: best.append((m.symbols(shown=True),
                                                         tuple(m.cost))), deadline, tick)
        if not best:
            return out, stopped
        symbols, cost = best[-1]
        gm = GraspModel(proven=not stopped)
        states, done = _read_states(symbols, h, gm)
        out.append((states, done, gm, cost))
        if stopped:
            return out, True
        chosen = [s for s in symbols if s.name in ("do", "use")]
        with ctl.backend() as backend:
            lits = [ctl.symbolic_atoms[s].literal for s in [query, *chosen]]
            backend.add_rule([], lits)
    return out, False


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
