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


def test_when_every_plan_from_a_state_failed_there_they_are_tried_again():
    """The closed loop's next plan: the failed steps of the state the rope is in are
    avoided while some plan avoids them; when none does, they are tried again (the
    rope lies elsewhere in that state after each failure), and the failures of other
    states are still avoided; with no plan at all, none."""
    from knotasp.sim.run import replan_past
    kink = knotasp.parse("E_l-C1+a-C1+b-E_r")
    asked = []

    def replan(start, avoid):   # two ways out of the kink, "a" and "b"
        asked.append(avoid)
        ways = [w for w in ("a", "b") if (start.notation(), w) not in avoid]
        return ways[0] if ways else None

    key = kink.notation()
    avoid = {(key, "a"), ("elsewhere", "x")}
    assert replan_past(replan, kink, avoid) == "b" and len(asked) == 1
    avoid = {(key, "a"), (key, "b"), ("elsewhere", "x")}
    assert replan_past(replan, kink, avoid) == "a"
    assert avoid == {("elsewhere", "x")} and len(asked) == 3
    assert replan_past(lambda start, avoid: None, kink, set()) is None


def test_the_replanner_says_whether_the_goal_is_within_some_transitions():
    """Replanner.within, for the motion search's detours: the straight rope is one
    transition from a kink and two from two kinks, not fewer; the figure-eight's
    opening is not within three transitions of the straight rope by raveling alone
    (no plan at all)."""
    straight = knotasp.parse("E_l-E_r")
    replan = replanner(straight, (), encoding=Encoding(("raveling",)))
    kink = knotasp.parse("E_l-C1+a-C1+b-E_r")
    two = knotasp.parse("E_l-C1+a-C1+b-C2-a-C2-b-E_r")
    assert replan.within(kink, 1) and not replan.within(kink, 0)
    assert replan.within(two, 2) and replan.within(two, 5) and not replan.within(two, 1)
    assert replan.within(straight, 0)
    tie = replanner(tuple(openings("4_1")), ("left",), encoding=Encoding(("raveling",)))
    assert not tie.within(straight, 3)
