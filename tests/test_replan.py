"""The closed loop's replanner (knotasp.search.replan, docs/simulation.md, "Closed loop")."""

from __future__ import annotations

import knotasp
from knotasp.model.knot_names import openings
from knotasp.rules.encoding import KINDS, Encoding
from knotasp.search.options import Limits
from knotasp.search.replan import replanner


def test_past_a_first_step_every_ranked_plan_shares_the_replanner_goes_another_way():
    """Tying the figure-eight (4_1) from the straight rope: every one of the best-ranked
    plans starts with the same CO_II by the same grasp.  When that step has failed, the
    replanner gives the best plan through another state one step away (longer, and
    not starting so), rather than no plan."""
    goal = tuple(openings("4_1"))
    limits = Limits(manipulators=3, rank_time=10)
    start = knotasp.parse("E_l-E_r")
    best = knotasp.plan(start, goal, fixed=("left",), manipulators=3, encoding=None,
                        plans=20, rank_time=10).plans
    first = best[0].steps[0].signature
    assert all(p.steps[0].signature == first for p in best), "the ranked plans differ"
    replan = replanner(goal, ("left",), encoding=Encoding(KINDS), limits=limits)
    states, steps = replan(start, frozenset({(start.notation(), first)}))
    assert steps[0].signature != first
    assert any(states[-1].same_as(g) for g in goal)
    assert len(steps) >= len(best[0].steps)
