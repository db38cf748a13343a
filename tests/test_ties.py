"""Equally good plans ordered by a second realizability table (knotasp.check.ties,
``simulate --ties``; docs/simulation.md, "Equally good plans")."""

from __future__ import annotations


import pytest

import knotasp
from knotasp.check.ties import order_ties, realizability_under
from knotasp.resources import encoding_text
from knotasp.rules.encoding import KINDS, Encoding
from knotasp.search.replan import replanner


@pytest.fixture(scope="module")
def fig2():
    t = knotasp.load("fig2")
    return t, knotasp.solve(t, plans=8).plans


def _runs(plans):
    out: dict = {}
    for p in plans:
        out.setdefault(p.cost, []).append(p)
    return out


def test_a_plan_graded_under_its_own_table_has_the_rankings_value(fig2):
    t, plans = fig2
    for p in plans[:3]:
        assert realizability_under(p, "paper", t.fixed, t.grasped,
                                   t.manipulators) == pytest.approx(p.realizability)


def test_equally_good_plans_are_ordered_by_the_measured_table(fig2):
    """Within each run of equal cost the plans come by their realizability under the
    measured table, highest first; no plan moves to another run; and on the Fig. 2
    state the order is not the ranking's (the measured table tells those plans
    apart)."""
    t, plans = fig2
    ordered = order_ties(plans, "measured", t.fixed, t.grasped, t.manipulators)
    assert [p.cost for p in ordered] == [p.cost for p in plans]
    assert sorted(map(id, ordered)) == sorted(map(id, plans))
    for run in _runs(ordered).values():
        values = [realizability_under(p, "measured", t.fixed, t.grasped, t.manipulators)
                  for p in run]
        assert all(v is not None for v in values)
        assert values == sorted(values, reverse=True), values
    assert [p.operations for p in ordered] != [p.operations for p in plans] or \
        [[str(g) for s in p.steps for g in s.grasps] for p in ordered] != \
        [[str(g) for s in p.steps for g in s.grasps] for p in plans]


def test_under_the_rankings_own_table_the_order_stays(fig2):
    """Plans of equal cost have the same realizability under the table they were
    ranked by, so ordering them by it changes nothing (the sort is stable)."""
    t, plans = fig2
    again = order_ties(plans, "paper", t.fixed, t.grasped, t.manipulators)
    assert [id(p) for p in again] == [id(p) for p in plans]


def test_a_table_file_orders_the_ties_as_its_values_say(fig2, tmp_path):
    """A table of the user's: the measured table with the entry of the lower side of a
    bigon carried across (RO_II by T_p+) at 1 %: the runs' first plans avoid it where
    another plan of the same cost does."""
    t, plans = fig2
    text = encoding_text("grasp/realizability_measured.lp")
    edited = text.replace('realizability("II",raveling,lower,t_p,"+", 58).',
                          'realizability("II",raveling,lower,t_p,"+",  1).')
    assert edited != text
    table = tmp_path / "mine.lp"
    table.write_text(edited, encoding="utf-8")
    by_measured = order_ties(plans, "measured", t.fixed, t.grasped, t.manipulators)
    by_mine = order_ties(plans, str(table), t.fixed, t.grasped, t.manipulators)
    assert [id(p) for p in by_mine] != [id(p) for p in by_measured]
    for run in _runs(by_mine).values():
        values = [realizability_under(p, str(table), t.fixed, t.grasped, t.manipulators)
                  for p in run]
        assert values == sorted(values, reverse=True), values


def test_only_the_first_runs_are_ordered_when_asked(fig2):
    t, plans = fig2
    first = order_ties(plans, "measured", t.fixed, t.grasped, t.manipulators, groups=1)
    whole = order_ties(plans, "measured", t.fixed, t.grasped, t.manipulators)
    n = len(_runs(plans)[plans[0].cost])
    assert [id(p) for p in first[:n]] == [id(p) for p in whole[:n]]
    assert [id(p) for p in first[n:]] == [id(p) for p in plans[n:]]


def test_the_replanner_looks_through_the_plans_in_the_order_given():
    """The closed loop's replanner takes the first acceptable plan of the order it is
    given: reversed, the worst of the ranked plans."""
    t = knotasp.load("fig2")
    seen = []

    def worst_first(plans):
        seen.append(len(plans))
        return list(reversed(plans))

    replan = replanner(t.goal, t.fixed, encoding=Encoding(KINDS), plans=4,
                       order=worst_first)
    states, steps = replan(t.initial, frozenset())
    ranked = knotasp.solve(t, plans=4).plans
    assert seen == [4]
    assert [str(g) for s in steps for g in s.grasps] == \
        [str(g) for s in ranked[-1].steps for g in s.grasps]


def test_simulate_rejects_an_unknown_tie_table(cli):
    pytest.importorskip("mujoco")
    r = cli("simulate", "kink", "--ties", "nosuch", "--format", "json")
    assert r.code == 2 and "Traceback" not in r.err
    err = r.json()["error"]
    assert err["kind"] == "missing-file" and err["file"] == "nosuch"
    assert err["message"].startswith("no such realizability table: nosuch")
    r = cli("simulate", "--help")
    assert "--ties" in r.out
