"""knotasp's planner: the fewest transitions N_t, proven, and the plans ranked by
their grasps, from a task (initial state, via states, goal, fixed ends, grasps).

It chooses the direction (forwards, or backwards from the goal when only crossing
operations are allowed, as the paper knots) and puts the stages of
:mod:`knotasp.search` together: the task as facts, the horizon search, and the
replay check that names the steps.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace

from ..errors import KnotaspInputError, NoPlanError
from ..manipulation.plans import Plan, with_grasps
from ..model.knotfile import KnotTask, load
from ..model.state import State
from ..model.task import Task
from ..rules.bound import ChangeBound, change_bound, transition_bound
from ..rules.encoding import KINDS, Encoding, parse_kinds
from ..rules.executor import executor as make_executor
from ..rules.successors import no_cyclic_gc
from ..words import count
from .explicit import Exhausted, TooLarge, fewest_transitions, inverse, join
from .horizon import search
from .naming import name_all, name_steps
from .options import MAX_STEPS, RANK_TIME, Limits, Method
from .grasp_paths import rank
from .over_network import oriented, simplest_plan
from .problem import default_max_crossings, impossible_reason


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
    def ranking(self) -> dict | None:
        """How the plans' grasps were ranked: ``{"method": "dynamic program" or
        "#minimize", "why": ...}`` (why not by the dynamic program), or None when no
        network was ranked (the horizon search ranks by ``#minimize`` as it goes)."""
        for r in self.log:
            if "ranking" in r:
                return {"method": r["ranking"], **({"why": r["why"]} if "why" in r else {})}
        return None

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
                "ranking_stopped": self.ranking_stopped, "ranking": self.ranking,
                "bound": self.bound.to_json() if self.bound else None,
                "time": {"ground": round(sum(r["ground"] for r in self.log), 4),
                         "solve": round(sum(r["solve"] for r in self.log), 4)}}


def _rule_located(fn):
    """A fault of an extension's atoms found while ranking (where the encoding is not
    at hand) is given the file and line of the rule that shows such atoms."""
    @functools.wraps(fn)
    def located(task, encoding, *args, **kw):
        try:
            return fn(task, encoding, *args, **kw)
        except KnotaspInputError as e:
            if e.kind == "bad-extension" and e.source is None:
                from ..rules.extension_check import locate
                files = [f for f in encoding.files() if f[2] is not None
                         or f[0].startswith("extensions/")]
                e.source, e.line = locate(files, e.token or "op", None)
            raise
    return located


#: the keywords of :func:`plan` that stand for a field of its objects
_TASK_KEYS = ("via", "fixed", "grasped")
_LIMIT_KEYS = ("max_steps", "max_crossings", "manipulators", "rank_time")
_METHOD_KEYS = ("direction", "mode", "state_limit", "jobs", "executor", "ranking")


def plan(task: Task | State, goal=None, *, encoding: Encoding | None = None,
         limits: Limits | None = None, method: Method | str = "auto", plans: int = 1,
         grasps: bool = True, progress: Callable[[str | None, float], None] | None = None,
         **fields) -> PlanResult:
    """The ``plans`` best plans of ``task`` (a :class:`~knotasp.model.task.Task`),
    within ``limits`` (:class:`~knotasp.search.options.Limits`), N_t proven by
    ``method`` (a :class:`~knotasp.search.options.Method` or its name, ``"auto"``,
    ``"explicit"`` or ``"horizon"``).

    ``plan(initial, goal, via=..., fixed=..., max_steps=..., ...)`` is the same with
    the objects' fields as keywords: ``via``, ``fixed`` and ``grasped`` of the task;
    ``max_steps``, ``max_crossings``, ``manipulators`` and ``rank_time`` of the
    limits; ``direction``, ``mode``, ``state_limit``, ``jobs`` and ``executor`` of the
    method.

    Plans are ranked by the criteria of ``encodings/plan/criteria.lp``: fewest
    transitions N_t, then fewest grasp changes N_c, then best realizability, then
    fewest manipulators at once, under the hard limit ``limits.manipulators``.  With
    ``grasps=False`` only the crossing states are planned (one plan, fewest N_t).
    Ranking stops after ``limits.rank_time`` seconds; the plan found by then is given
    with ``proven=False``.

    Raises :class:`NoPlanError` when none exists within ``limits.max_steps`` (or none
    can exist at all).  ``progress(message, seconds)`` is called before each horizon
    with what is being proved, and about every 0.2 s while clingo searches with
    ``message=None`` (the same task, more time gone by)."""
    task, limits, method = _objects(task, goal, limits, method, fields)
    return plan_task(task, encoding or Encoding(KINDS), limits, method, plans=plans,
                     grasps=grasps, progress=progress)


def _objects(task, goal, limits, method, fields) -> tuple[Task, Limits, Method]:
    """The task, limits and method of :func:`plan`'s arguments."""
    unknown = set(fields) - {*_TASK_KEYS, *_LIMIT_KEYS, *_METHOD_KEYS}
    if unknown:
        raise TypeError(f"plan() got an unexpected keyword argument {min(unknown)!r}")
    given = {k: fields[k] for k in _TASK_KEYS if k in fields}
    if isinstance(task, Task):
        if goal is not None or given:
            raise TypeError("plan(task) takes the goal, via, fixed and grasped of its Task")
    else:
        if goal is None:
            raise TypeError("plan(initial, goal) needs a goal")
        task = Task(task, goal, **given)
    if limits is None:
        limits = Limits(**{k: fields[k] for k in _LIMIT_KEYS if k in fields})
    elif any(k in fields for k in _LIMIT_KEYS):
        raise TypeError("plan() takes limits=Limits(...) or its fields as keywords, not both")
    if isinstance(method, str):
        method = Method(method, **{k: fields[k] for k in _METHOD_KEYS if k in fields})
    elif any(k in fields for k in _METHOD_KEYS):
        raise TypeError("plan() takes method=Method(...) or its fields as keywords, not both")
    return task, limits, method


@_rule_located
def plan_task(task: Task, encoding: Encoding, limits: Limits, method: Method, *,
              plans: int = 1, grasps: bool = True, progress=None) -> PlanResult:
    """:func:`plan`, given its objects: the direction is chosen and the stages of
    :mod:`knotasp.search` are put together."""
    # impossible when it is so for every goal (one of each crossing count)
    reasons = [impossible_reason(task.initial, [*task.via, g], encoding, task.fixed)
               for g in {g.n: g for g in task.goals}.values()]
    why = reasons[0] if all(reasons) else None
    if why:
        raise NoPlanError(f"impossible goal: {why}", kind="impossible-goal")
    if limits.max_crossings is None:
        limits = replace(limits, max_crossings=default_max_crossings(
            task.initial, task.targets(alternatives=False)))
    bound = change_bound(encoding, task.fixed, 2 * limits.max_crossings)
    shortest = 0  # no plan is shorter: what the explicit search proved before it stopped
    if method.name != "horizon":
        with no_cyclic_gc():  # bulk reading of moves: no reference cycles to collect
            try:
                found = _explicit(task, encoding, limits, method, bound, plans, grasps,
                                  progress)
            except TooLarge as e:
                if len(task.goals) > 1:
                    raise _past_state_limit(method, e.shortest) from None
                found, shortest = None, e.shortest
        if isinstance(found, PlanResult):
            return found
        if found is not None:  # every plan of N_t transitions breaks the manipulator limit
            shortest = found
    if len(task.goals) == 1 and method.direction == "auto" and backwards(encoding):
        return _backward(task, encoding, limits, method, bound, plans, grasps, progress,
                         shortest)
    # forwards; alternative goals (goal.lp's alternative/2) are always planned forwards
    found, log = search(task, encoding, limits, method.mode, progress, grasp=grasps,
                        plans=plans, bound=bound, min_horizon=shortest)
    common = dict(optimal=True, log=log, max_crossings=limits.max_crossings, bound=bound)
    if not grasps:
        states, done, _, _ = found[0]
        p = name_steps(states, done, encoding, task.fixed)
        return PlanResult([p], horizon=p.N_t, grasps_requested=False, **common)
    ranked = name_all(found, encoding, task.fixed)
    return PlanResult(ranked, horizon=ranked[0].N_t, **common)


def _past_state_limit(method: Method, shortest: int) -> NoPlanError:
    """The error of a knot-type goal past the explicit search's state limit.  Such a
    goal is not handed to the horizon search: from the straight rope to 5_1 it had
    not proven N_t after 100 s, where the explicit search takes one (docs/planning.md)."""
    return NoPlanError(
        f"the explicit search passed its state limit ({method.state_limit} states) with "
        f"no plan shorter than {shortest} transitions; a goal by knot type is not "
        "planned by the horizon search (far slower on such goals): raise the limit "
        "(--state-limit, Method(state_limit=...)) or give the goal as one state",
        kind="state-limit", horizon=shortest)


def _backward(task: Task, encoding, limits: Limits, method: Method, bound, plans, grasps,
              progress, shortest: int = 0) -> PlanResult:
    """The paper's way to knot: ravel the goal down to the initial state, reverse the
    plan, then grade it forwards along its own states.  ``shortest``: no plan is
    shorter (the explicit search refuted those lengths)."""
    back = Task(task.goal, task.initial, tuple(reversed(task.via)), task.fixed)
    found, log = search(back, inverse(encoding), replace(limits, manipulators=None),
                        method.mode, progress, grasp=False, bound=bound,
                        min_horizon=shortest)
    states = found[0][0][::-1]
    initial = task.initial.renumbered()
    if states[0] != initial and states[0].flipped() == initial:
        states = [s.flipped() for s in states]  # keep the user's orientation
    common = dict(optimal=True, direction="backward", max_crossings=limits.max_crossings,
                  bound=bound)
    if not grasps:
        p = name_steps(states, None, encoding, task.fixed)
        return PlanResult([p], horizon=p.N_t, log=log, grasps_requested=False, **common)
    # grade it forwards: the same states, as via states, at their own horizon
    along = replace(task, goal=states[-1], via=tuple(states[1:-1])) if len(states) > 1 \
        else replace(task, goal=states[0], via=())
    found, log2 = search(along, encoding, replace(limits, max_steps=len(states) - 1),
                         method.mode, progress, grasp=True, plans=plans,
                         min_horizon=len(states) - 1, bound=bound)
    ranked = name_all(found, encoding, task.fixed)
    return PlanResult(ranked, horizon=ranked[0].N_t, log=log + log2, **common)


def _explicit(task: Task, encoding, limits: Limits, method: Method, bound, plans, grasps,
              progress) -> PlanResult | int | None:
    """Plan by the explicit search; N_t when the plans of N_t transitions all break
    the manipulator limit (the horizon search then goes on from N_t).  Raises
    :class:`TooLarge` past the method's state limit."""
    start = time.perf_counter()
    with make_executor(method.executor, method.jobs) as ex:
        layers = _legs(task, encoding, limits, method, bound,
                       _explicit_progress(progress, start), ex)
        net = oriented(layers, task.initial, encoding, task.fixed, regions=not grasps,
                       executor=ex)
        log = [{"horizon": leg["length"], "ground": 0.0, "solve": leg["seconds"],
                "result": "plan" if leg["plan"] else "bound" if "bound" in leg else "none",
                "method": "explicit", "expanded": leg["expanded"],
                **({"bound": leg["bound"]} if "bound" in leg else {})}
               for leg in layers.stats.get("lengths", [])]
        common = dict(optimal=True, horizon=layers.N_t, max_crossings=limits.max_crossings,
                      bound=bound, method="explicit")
        if not grasps:
            return PlanResult([simplest_plan(net)], log=log, grasps_requested=False, **common)
        tick = None
        if progress:
            progress(f"ranking the plans of {count(layers.N_t, 'transition')} by their grasps",
                     time.perf_counter() - start)

            def tick():
                progress(None, time.perf_counter() - start)
        deadline = limits.ranking_deadline(time.perf_counter())
        # the search's processes, if any, ground the ranking's weights too
        found, stopped, times = rank(net, encoding, task, limits, plans=plans,
                                     deadline=deadline, tick=tick, ranking=method.ranking,
                                     executor=ex)
    log.append({"horizon": layers.N_t, "ground": times["ground"], "solve": times["solve"],
                "result": f"{len(found)} ranked" + (" (time limit)" if stopped else ""),
                "stopped": stopped, "ranking": times["ranking"],
                **({"why": times["why"]} if "why" in times else {})})
    if not found and stopped:
        return PlanResult([simplest_plan(net)], log=log, grasps_requested=False, **common)
    if not found:
        return layers.N_t  # every plan of N_t breaks the manipulator limit
    out = [with_grasps(p, gm, cost) for p, gm, cost in found]
    if len(out) < plans and not stopped:
        # more plans than N_t has: the horizon search goes on from N_t + 1
        try:
            more, log2 = search(task, encoding, limits, method.mode, progress, grasp=True,
                                plans=plans - len(out), min_horizon=layers.N_t + 1,
                                deadline=deadline, bound=bound)
            out += name_all(more, encoding, task.fixed)
            log += log2
        except NoPlanError:
            pass
    return PlanResult(out, log=log, **common)


def _explicit_progress(progress, start: float):
    """The explicit search's progress: a new message per length, else the same again."""
    if not progress:
        return None
    told = [None]

    def tell(length, _seconds):
        what = None
        if length != told[0]:
            told[0] = length
            what = (f"proving whether a plan of {count(length, 'transition')} exists "
                    "(explicit search)")
        progress(what, time.perf_counter() - start)
    return tell


def _legs(task: Task, encoding, limits: Limits, method: Method, bound, tell, ex):
    """The shortest-path network of the whole task by the explicit search.

    With via states, each leg (initial -> via 1 -> ... -> goal) is searched on its
    own: a plan meets each target first at the end of its leg, so the fewest
    transitions are the sum of the legs' and the shortest plans are the shortest
    legs one after the other; their networks are joined at the via states."""
    step = None if bound.passages is None else -(-bound.passages // 2)
    limit = method.limit if method.limit is not None else 1 << 62
    layers, prev = None, task.initial
    try:
        for target in task.targets():
            n_targets = [t.n for t in target] if isinstance(target, list) else [target.n]
            try:
                leg = fewest_transitions(
                    prev, target, encoding, task.fixed, max_crossings=limits.max_crossings,
                    step=step,
                    shortest=min(bound.fewest_steps(prev.n, n) for n in set(n_targets)),
                    max_steps=limits.max_steps - (layers.N_t if layers else 0), limit=limit,
                    progress=tell, executor=ex, writhe=transition_bound(encoding))
            except TooLarge as e:  # the legs before are proven: the whole is that longer
                raise TooLarge(e.shortest + (layers.N_t if layers else 0)) from None
            if leg is None:
                raise NoPlanError(f"no plan within {count(limits.max_steps, 'step')} "
                                  f"(max_steps={limits.max_steps}); every horizon up to "
                                  f"{limits.max_steps} was searched",
                                  kind="horizon-exhausted", horizon=limits.max_steps)
            layers = leg if layers is None else join(layers, leg)
            prev = target if not isinstance(target, list) else \
                layers.states[layers.layers[-1][0]]
    except Exhausted as e:
        where = ("from the initial state" if e.end == "initial"
                 else "backwards from the goal")
        raise NoPlanError(
            f"no plan at any length through states of at most "
            f"{count(limits.max_crossings, 'crossing')}: every state reachable {where} "
            f"({count(e.states, 'state')}) was searched, and none is on a plan"
            + (f"; a bound above max_crossings={limits.max_crossings} may give one"
               if "crossing" in encoding.kinds or encoding.extra else ""),
            kind="unreachable", horizon=None) from None
    return layers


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
            max_crossings: int | None = None, fixed=None, jobs: int = 0,
            executor=None):
    """The state transition network (a :class:`networkx.MultiDiGraph`, see
    :func:`knotasp.search.networks.network`) reachable from a task's initial state (or its
    goal, ``start="goal"``) under ``ops``.  ``task`` is a :class:`KnotTask`, a knot
    file or bundled knot, a :class:`State` or a state's notation; ``fixed`` (the
    fixed ends) defaults to the task's.  Crossing operations need
    ``max_crossings``.  The successor rules run as ``knotasp network``'s
    ``--jobs`` and ``--executor`` say: ``jobs`` local processes (0: one per core,
    once the network has done enough work here to pay for them; 1: this process),
    or on the Dask scheduler ``executor`` (``"dask://HOST:PORT"``)."""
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
    with make_executor(executor, jobs) as ex:
        return _network(state, Encoding(kinds, tuple(encodings)),
                        fixed=task_fixed if fixed is None else tuple(fixed),
                        max_crossings=max_crossings, executor=ex)


def solve(task, ops="all", *, encodings=(), manipulators: int | None = None,
          plans: int = 1, max_steps: int = MAX_STEPS, max_crossings: int | None = None,
          rank_time: float | None = RANK_TIME, method: str = "auto",
          realizability: str = "paper", ranking: str = "auto") -> PlanResult:
    """Plan a knot file's task (a :class:`~knotasp.model.knotfile.KnotTask` or a
    file/bundled name) under ``ops`` (``"all"``, ``"raveling,arranging"`` or a tuple of
    kinds): the ``plans`` best plans, with at most ``manipulators`` (default: the
    file's).  ``method`` is how N_t is proven (``"auto"``, ``"explicit"``,
    ``"horizon"``, see :func:`plan`).  ``realizability`` is the table the grasps are
    ranked by: ``"paper"``, ``"measured"`` (on the rope model, ``knotasp calibrate``)
    or a file of ``realizability/6`` facts.  ``ranking`` is how the grasps' ranking
    is proven: ``"auto"`` (a dynamic program where it follows from the rule files) or
    ``"minimize"`` (clingo's ``#minimize`` over the whole network)."""
    task = as_task(task)
    kinds = parse_kinds(ops) if isinstance(ops, str) else tuple(ops)
    limits = Limits(max_steps, max_crossings,
                    task.manipulators if manipulators is None else manipulators, rank_time)
    return plan_task(task.task, Encoding(kinds, tuple(encodings), realizability=realizability),
                     limits, Method(method, ranking=ranking), plans=plans)
