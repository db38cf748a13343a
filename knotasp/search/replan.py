"""Planning again from the state a physical rope reached: the closed loop of
:func:`knotasp.sim.run.simulate` (docs/simulation.md, "Closed loop").

A step that the rope did not execute leaves the rope in some state.  The planner is
deterministic, so planning from there again would give the same failing step; the
replanner takes the best of the ranked plans whose first step is not one that has
already failed from that state.
"""

from __future__ import annotations

from ..model.state import State
from ..model.task import Task
from ..rules.encoding import Encoding
from .options import Limits, Method
from .planner import NoPlanError, plan_task

#: how many ranked plans a replanner looks through for one that avoids the failed steps
RANKED = 20


def replanner(goal: State, fixed=(), *, encoding: Encoding, limits: Limits = Limits(),
              method: Method = Method(), plans: int = RANKED):
    """``replan(start, avoid)`` for :func:`~knotasp.sim.run.simulate`: the best plan from
    ``start`` to ``goal`` (with ``fixed`` ends, nothing grasped) among the ``plans`` best
    whose first step, as ``(start notation, step signature)``, is not in ``avoid``; as
    ``(states, steps)``, or None when every one of them starts so (or none exists)."""
    def replan(start: State, avoid: frozenset):
        try:
            result = plan_task(Task(start, goal, fixed=tuple(fixed)), encoding, limits,
                               method, plans=plans)
        except NoPlanError:
            return None
        key = start.notation()
        for p in result.plans:
            if not p.steps or (key, p.steps[0].signature) not in avoid:
                return p.states, p.steps
        return None
    return replan
