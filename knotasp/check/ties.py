"""Equally good plans ordered by a second realizability table (``simulate --ties``).

The ranking (plan/criteria.lp) decides between plans by N_t, N_c, the realizability
under one table and max N_m; plans equal on all of them come in the ranking's own
order (docs/criteria.md).  A rope that is to execute the plan can do better among
those: of two plans the criteria cannot tell apart, take the one whose grasps the rope
model executes more often, the table measured on it (``knotasp calibrate``,
``grasp/realizability_measured.lp``).

Each plan's realizability under that table is graded by the encodings, not here: the
plan is replayed with its grasps (:func:`.validate.check_plan`, the grasp rules with
the other table loaded), and the value is the rules' ``plan_value``.  Only the order
within a group of equal cost changes; a plan whose grasps are not a grasp set under
the other table (an entry of value 0 there) goes last in its group.
"""

from __future__ import annotations

from ..manipulation.plans import Plan
from ..model.knotfile import KnotTask
from ..rules.encoding import KINDS, Encoding
from .validate import check_plan


def realizability_under(plan: Plan, table: str, fixed=(), grasped=(),
                        manipulators: int | None = None, kinds=KINDS,
                        extensions=()) -> float | None:
    """The realizability of ``plan`` (its states, operations and grasps) under the
    realizability table ``table`` (``"paper"``, ``"measured"`` or a file), as the grasp
    rules grade it; ``None`` when its grasps are not grasp sets of that table or it
    has none."""
    if not plan.steps or not plan.graded:
        return None
    task = KnotTask(name="plan", initial=plan.states[0], goal=plan.states[-1],
                    fixed=list(fixed), grasped=list(grasped), manipulators=manipulators)
    grasps = [[{"segment": g.segment, "motion": g.motion} for g in s.grasps]
              for s in plan.steps]
    verdict = check_plan(task, [s.operation for s in plan.steps],
                         [s.notation() for s in plan.states],
                         Encoding(tuple(kinds), tuple(extensions), realizability=table),
                         grasps=grasps, manipulators=manipulators)
    return verdict.criteria["realizability"] if verdict.valid else None


def order_ties(plans: list[Plan], table: str = "measured", fixed=(), grasped=(),
               manipulators: int | None = None, kinds=KINDS, extensions=(),
               groups: int | None = None) -> list[Plan]:
    """``plans`` (best first, as the ranking gives them) with each run of plans of
    equal cost ordered by their realizability under ``table``, highest first (stable:
    equal values keep the ranking's order).  Only the first ``groups`` runs are
    ordered (``1``: the best plans alone, when only the first plan is wanted)."""
    out: list[Plan] = []
    i = runs = 0
    while i < len(plans):
        j = i
        while j < len(plans) and plans[j].cost == plans[i].cost:
            j += 1
        run = plans[i:j]
        if len(run) > 1 and plans[i].cost and (groups is None or runs < groups):
            values = [realizability_under(p, table, fixed, grasped, manipulators, kinds,
                                          extensions) for p in run]
            order = sorted(range(len(run)),
                           key=lambda k: -values[k] if values[k] is not None else 1.0)
            run = [run[k] for k in order]
        runs += 1
        out += run
        i = j
    return out
