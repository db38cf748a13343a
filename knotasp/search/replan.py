"""Planning again from the state a physical rope reached: the closed loop of
:func:`knotasp.sim.run.simulate` (docs/simulation.md, "Closed loop").

A step that the rope did not execute leaves the rope in some state.  The planner is
deterministic, so planning from there again would give the same failing step; the
replanner takes the best of the ranked plans whose first step is not one that has
already failed from that state.  It also says whether the goal is within some number
of transitions of a state (:meth:`Replanner.within`), for the motion search's detours.
"""

from __future__ import annotations

from dataclasses import replace

from ..errors import KnotaspError
from ..model.state import State
from ..model.task import Task
from ..rules.encoding import Encoding
from ..rules.successors import successors
from .options import Limits, Method
from .planner import NoPlanError, plan_task

#: how many ranked plans a replanner looks through for one that avoids the failed steps
RANKED = 20


def replanner(goal: State, fixed=(), *, encoding: Encoding, limits: Limits = Limits(),
              method: Method = Method(), plans: int = RANKED, order=None) -> "Replanner":
    """``replan(start, avoid)`` for :func:`~knotasp.sim.run.simulate`: the best plan from
    ``start`` to ``goal`` (with ``fixed`` ends, nothing grasped) among the ``plans`` best
    whose first step, as ``(start notation, step signature)``, is not in ``avoid``; as
    ``(states, steps)``.  When every one of them starts so, the best plan through
    another state one step from ``start`` (the fewest transitions of those); None when
    there is none (or no plan at all).  ``order``, if given, reorders the ranked plans
    (best first) before they are looked through: equally good ones by a table
    measured on the rope (:func:`knotasp.check.ties.order_ties`)."""
    return Replanner(goal, tuple(fixed), encoding, limits, method, plans, order)


class Replanner:
    """What :func:`replanner` gives: called as ``replan(start, avoid)``, and
    :meth:`within`."""

    def __init__(self, goal, fixed: tuple, encoding: Encoding, limits: Limits,
                 method: Method, plans: int, order):
        self.goal, self.fixed = goal, fixed
        self._encoding, self._limits, self._method = encoding, limits, method
        self._plans, self._order = plans, order
        self._fewest: dict = {}   # a state's key: the fewest transitions found, or a bound

    def _plan(self, task: Task, limits: Limits, **kw):
        return plan_task(task, self._encoding, limits, self._method, **kw)

    def __call__(self, start: State, avoid: frozenset):
        key = start.notation()
        try:
            result = self._plan(Task(start, self.goal, fixed=self.fixed), self._limits,
                                plans=self._plans)
        except NoPlanError:
            return None
        ranked = self._order(result.plans) if self._order is not None else result.plans
        for p in ranked:
            if not p.steps or (key, p.steps[0].signature) not in avoid:
                return p.states, p.steps
        # every ranked plan starts with a step that failed here: of the best plans
        # through each other state one step away, the one of fewest transitions
        firsts = {p.states[1].key() for p in ranked}
        best = None
        for move in successors([start], self._encoding, self.fixed)[0]:
            if move.target.key() in firsts:
                continue
            try:
                r = self._plan(Task(start, self.goal, via=(move.target,), fixed=self.fixed),
                               self._limits, plans=1)
            except NoPlanError:
                continue
            p = r.plans[0]
            if p.steps and (key, p.steps[0].signature) not in avoid and \
                    (best is None or p.N_t < best.N_t):
                best = p
        return (best.states, best.steps) if best is not None else None

    def within(self, state: State, most: int) -> bool:
        """Whether some plan takes ``state`` to the goal in at most ``most``
        transitions (its N_t only: no ranking by the grasps)."""
        key = state.key()
        known = self._fewest.get(key)
        if known is not None:
            fewest, proved_above = known
            if fewest is not None:
                return fewest <= most
            if most <= proved_above:   # no plan of at most proved_above transitions
                return False
        try:
            r = self._plan(Task(state, self.goal, fixed=self.fixed),
                           replace(self._limits, max_steps=most), plans=1, grasps=False)
        except KnotaspError:   # no plan within most transitions (or none at all)
            self._fewest[key] = (None, most)
            return False
        self._fewest[key] = (r.plans[0].N_t, most)
        return r.plans[0].N_t <= most
