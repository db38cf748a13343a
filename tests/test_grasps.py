"""Grasps, unit motions and realizability (paper sections 4-6, Table 2): the table
itself, the case study's ranked plans, the manipulator limit, grasp persistence, and
check-plan on grasps."""

import json
import re
from itertools import product

import clingo
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from knotasp import load, loads, parse
from knotasp.rules.encoding import KINDS, Encoding
from knotasp.search.networks import network

from conftest import ROOT
from knotasp.search.planner import plan, solve
from knotasp.resources import encoding_text
from knotasp.model.state import Passage, State
from knotasp.rules.successors import grasp_sets, successors
from knotasp.check.validate import check_plan
from test_operations_properties import states

MOTIONS = [(m, d) for m in ("t_c", "t_p", "r_c", "r_p") for d in ("+", "-")]
ROTATIONS = ("r_c", "r_p")
#: paper Table 2, one row per plan: the grasp and unit motion of each transition
TABLE_2 = {
    1: ("T_c- of L_{3b,r}", "T_c- of L_{2a,r}", "T_c+ of L_{1b,r}"),
    2: ("T_c- of L_{2a,3b}", "T_c- of L_{2a,r}", "T_c+ of L_{1b,r}"),
    3: ("T_c- of L_{3b,r}", "T_c- of L_{1b,2a}", "T_c+ of L_{1b,r}"),
}
CASE_STUDY_OPS = ["RO_IV(C3)", "RO_IV(C2)", "RO_I(C1)"]


def grasp_row(p: dict) -> tuple:
    """The Table 2 cells of a JSON plan."""
    return tuple(" + ".join(f"{g['motion']} of {g['segment']}" for g in s["grasps"])
                 for s in p["steps"])


# -- the realizability table ---------------------------------------------------------
def _table():
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], encoding_text("grasp/realizability.lp"))
    ctl.ground([("base", [])])
    out = {}
    for a in ctl.symbolic_atoms.by_signature("realizability", 6):
        ty, kind, role, m, d, v = a.symbol.arguments
        key = (ty.string, kind.name, role.name, m.name, d.string)
        assert key not in out, f"two entries for {key}"
        out[key] = v.number
    return out


TABLE = _table()


def _roles():
    """(type, kind, role) of every built-in operation on the states of the Fig. 2
    raveling network (14 states, AO_III among their operations) and the bundled
    knots, read from the operation files' region(t) parts."""
    found = [d["state"] for _, d in network(load("fig2").initial,
                                            Encoding(("raveling",))).nodes(data=True)]
    found += [load(n).initial for n in ("overhand", "figure-eight", "kink", "straight")]
    seen = set()
    for moves in successors(found, Encoding(KINDS), regions=True):
        for m in moves:
            seen.update((m.type, m.kind, role) for role, _ in m.region)
    return seen


def test_table_covers_every_operation_role_and_motion():
    roles = _roles()
    assert {ty for ty, _, _ in roles} == {"I", "II", "III", "IV"}
    assert {k for _, k, _ in roles} == set(KINDS)
    for (ty, kind, role), (m, d) in product(roles, MOTIONS):
        assert (ty, kind, role, m, d) in TABLE, f"no entry for {ty} {kind} {role} {m}{d}"
    assert set(TABLE.values()) <= {0, 50, 100}


def test_table_has_the_papers_examples():
    # section 4, a type-I raveling region (crossing of type +, the table's reference)
    assert TABLE[("I", "raveling", "loop", "r_p", "-")] == 100
    assert TABLE[("I", "raveling", "after", "r_c", "+")] == 50
    assert TABLE[("I", "raveling", "loop", "r_p", "+")] == 0
    # Table 2 (at E_r)
    assert TABLE[("IV", "raveling", "tail", "t_c", "-")] > 0
    assert TABLE[("IV", "raveling", "behind", "t_c", "-")] > 0
    assert TABLE[("I", "raveling", "after", "t_c", "+")] > 0


def test_rotations_of_operations_without_one_crossing_are_symmetric():
    # types II and III have no single crossing type to mirror by, so mirror
    # consistency needs both directions of a rotation to have the same value
    for (ty, kind, role, m, d), v in TABLE.items():
        if ty in ("II", "III") and m in ROTATIONS:
            assert TABLE[(ty, kind, role, m, "+" if d == "-" else "-")] == v


def _mirror(s: State) -> State:
    """The mirror image: every crossing type changed, layers kept."""
    return State(tuple(Passage(p.crossing, "-" if p.sign == "+" else "+", p.layer)
                       for p in s.passages))


def _term(m):
    """An operation's term, up to the order in which AO_III's triangle is listed (the
    mirror image walks each face the other way round)."""
    if m.term.startswith("ao_iii("):
        return "ao_iii" + str(sorted(int(x) for x in m.term[7:-1].split(",")))
    return m.term


def _flip_rotations(grasps):
    return frozenset((k, m, ("+" if d == "-" else "-") if m in ROTATIONS else d)
                     for k, m, d in grasps)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(states(), st.sampled_from([(), ("left",), ("right",)]))
def test_grasp_sets_are_mirror_consistent(s, fixed):
    """Mirroring a state turns every rotation of every grasp set the other way and
    changes nothing else (raveling and arranging, whose operation terms do not
    carry a crossing type)."""
    enc = Encoding(("raveling", "arranging"))
    here, there = successors([s, _mirror(s)], enc, fixed)
    sets = grasp_sets([(s, m.term) for m in here] + [(_mirror(s), m.term) for m in there],
                      enc, fixed)
    mine, theirs = sets[:len(here)], sets[len(here):]
    mirrored = {_term(m): {(v, _flip_rotations(g)) for v, g in gs}
                for m, gs in zip(there, theirs)}
    assert {_term(m): set(gs) for m, gs in zip(here, mine)} == mirrored
    assert all(mine), "every operation can be performed"


@pytest.mark.slow
@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(states(max_ops=2), st.sampled_from([(), ("left",), ("right",)]))
def test_every_built_in_operation_has_a_grasp_set(s, fixed):
    """All kinds: each operation's grasp sets use segments of its own region, with
    realizability 50 or 100, and one or two grasps."""
    moves = successors([s], Encoding(KINDS), fixed, regions=True)[0]
    for m, sets in zip(moves, grasp_sets([(s, m.term) for m in moves], Encoding(KINDS), fixed)):
        assert sets, m.name
        region = {g for _, g in m.region}
        for v, g in sets:
            assert v in (50, 100) and 1 <= len(g) <= 2
            assert {s.segment_name(k) for k, _, _ in g} <= region


# -- the case study: paper section 6, Table 2 -------------------------------------------
def test_case_study_ranks_plan_1_first(cli):
    r = cli("solve", "overhand", "--manipulators", "3", "--plans", "3")
    assert r.code == 0, r.err
    lines = r.out.splitlines()
    head = next(i for i, ln in enumerate(lines) if ln.startswith("plan "))
    assert lines[head].split()[:4] == ["plan", "3\u21922", "2\u21921", "1\u21920"]
    assert "max N_m" in lines[head] and "N_c" in lines[head]
    row = re.split(r"\s{2,}", lines[head + 1])
    assert row == ["1", *TABLE_2[1], "1", "3", "0", "1"]
    assert lines[head + 2].split() == CASE_STUDY_OPS
    j = cli("solve", "overhand", "--manipulators", "3", "--plans", "3", "--format", "json").json()
    first = j["plans"][0]
    assert grasp_row(first) == TABLE_2[1] and first["operations"] == CASE_STUDY_OPS
    assert (first["N_t"], first["N_c"], first["N_m"], first["realizability"]) == (3, 0, 1, 1)
    assert [g["realizability"] for s in first["steps"] for g in s["grasps"]] == [1, 1, 1]
    costs = [(p["N_t"], p["N_c"], -p["realizability"], p["N_m"]) for p in j["plans"]]
    assert costs == sorted(costs)


def test_case_study_plans_2_and_3_have_one_grasp_change():
    result = solve("overhand", manipulators=3, plans=20)
    ranked = [p.to_json() for p in result.plans]
    one_change = {grasp_row(p) for p in ranked if p["N_t"] == 3 and p["N_c"] == 1
                  and p["operations"] == CASE_STUDY_OPS}
    assert TABLE_2[2] in one_change and TABLE_2[3] in one_change
    # N_c = 0 plans come first, and only plan 1's grasps never change
    assert all(p["N_c"] == 0 for p in ranked[:ranked.index(next(p for p in ranked
                                                                 if p["N_c"] == 1))])
    assert grasp_row(ranked[0]) == TABLE_2[1]
    for p in ranked:  # every ranked plan passes check-plan, grasps and criteria included
        v = check_plan(load("overhand"), p["operations"], p["states"], Encoding(KINDS),
                       grasps=[s["grasps"] for s in p["steps"]],
                       criteria={k: p[k] for k in ("N_c", "N_m", "realizability")})
        assert v.valid, (v.message, grasp_row(p))


def test_grasp_moves_with_its_piece_of_rope():
    """L_{2a,3b} held through RO_IV(C3) is L_{2a,r} (docs/model.md section 5): plan 2 of
    Table 2 changes its grasp once, at the start, and never again."""
    result = solve("overhand", manipulators=3, plans=20)
    p2 = next(p for p in result.plans if tuple(
        ", ".join(map(str, s.grasps)) for s in p.steps) == TABLE_2[2])
    assert [g.new for s in p2.steps for g in s.grasps] == [True, False, False]
    assert p2.N_c == 1


# -- the manipulator limit on the Fig. 2 state ------------------------------------------
def test_fig2_via_file_is_the_papers_path():
    task = load("fig2-via")
    assert task.initial.same_as(load("fig2").initial)
    v = check_plan(task, ["RO_II(C4,C5)", "RO_IV(C1)", "RO_IV(C1)", "RO_I(C1)"],
                   encoding=Encoding(("raveling",)))
    assert v.valid, v.message
    assert [s.key() for s in v.states[1:-1]] == [s.key() for s in task.via]


def test_manipulator_limit_changes_the_fig2_plan(cli):
    one = cli("solve", "fig2-via", "--ops", "raveling", "--manipulators", "1",
              "--format", "json").json()["plans"][0]
    two = cli("solve", "fig2-via", "--ops", "raveling", "--manipulators", "2",
              "--format", "json").json()["plans"][0]
    assert one["operations"] == two["operations"]
    # one hand: the left end is let go for RO_II and grasped again
    assert (one["N_c"], one["N_m"]) == (2, 1)
    # two hands: one keeps the left end still while the other does RO_II
    assert (two["N_c"], two["N_m"]) == (1, 2)
    held = [g for g in two["steps"][0]["grasps"] if g["motion"] is None]
    assert [g["segment"] for g in held] == ["L_{l,1a}"]
    assert max(len(s["grasps"]) for s in one["steps"]) == 1


def test_no_manipulator_is_infeasible(cli):
    r = cli("solve", "fig2", "--ops", "raveling", "--manipulators", "0")
    assert r.code == 1 and "with at most 0 manipulators" in r.err and "Traceback" not in r.err
    j = cli("solve", "fig2", "--ops", "raveling", "--manipulators", "0", "--format", "json")
    assert j.code == 1 and j.json()["reason"] == "manipulator-limit"


def test_the_limit_is_never_exceeded():
    for limit in (1, 2):
        for p in solve("fig2", "raveling", manipulators=limit, plans=5).plans:
            assert p.N_m <= limit


# -- persistence through new crossings, and fixed ends ---------------------------------
def test_knotting_plan_grasps_replay():
    """Tying the overhand from the straight rope: new crossings split held segments,
    and the plan (found backwards, then graded forwards) passes check-plan."""
    task = load("tie-overhand")
    result = plan(task.initial, task.goal, encoding=Encoding(("crossing",)), fixed=task.fixed,
                  grasped=task.grasped, manipulators=2, method="horizon")
    p = result.plans[0].to_json()
    assert result.direction == "backward" and p["N_t"] == 3
    assert all(s["grasps"] for s in p["steps"])
    v = check_plan(task, p["operations"], p["states"], Encoding(("crossing",)),
                   grasps=[s["grasps"] for s in p["steps"]],
                   criteria={k: p[k] for k in ("N_c", "N_m", "realizability")})
    assert v.valid, v.message


def test_fixed_end_cannot_be_grasped(cli, tmp_path):
    f = tmp_path / "k.yaml"
    f.write_text("initial: E_l-C1+a-C1+b-E_r\ngoal: E_l-E_r\nfixed: [left]\n"
                 "grasped: [left]\n")
    r = cli("solve", f)
    assert r.code == 2 and f"{f}:4" in r.err and "fixture" in r.err


# -- check-plan on grasps --------------------------------------------------------------
def _edited_plan(cli, tmp_path, edit):
    doc = cli("solve", "overhand", "--format", "json").json()
    edit(doc["plans"][0])
    f = tmp_path / "plan.json"
    f.write_text(json.dumps(doc))
    return cli("check-plan", "overhand", f)


def test_check_plan_accepts_the_grasps_it_found(cli, tmp_path):
    r = _edited_plan(cli, tmp_path, lambda p: None)
    assert r.code == 0 and "with their grasps" in r.out and "N_c = 0" in r.out


def test_check_plan_rejects_a_wrong_motion(cli, tmp_path):
    def edit(p):
        p["steps"][1]["grasps"] = [{"segment": "L_{2a,r}", "motion": "T_c+"}]
    r = _edited_plan(cli, tmp_path, edit)
    assert r.code == 1 and "step 2" in r.out and "T_c+ of L_{2a,r}" in r.out
    assert "T_c- of L_{2a,r}" in r.out  # the grasp sets that would do


def test_check_plan_rejects_a_wrong_N_c(cli, tmp_path):
    def edit(p):
        p["steps"][1]["grasps"] = [{"segment": "L_{1b,2a}", "motion": "T_c-"}]  # plan 3
    r = _edited_plan(cli, tmp_path, edit)
    assert r.code == 1 and "N_c = 0" in r.out and "give 1" in r.out


def test_check_plan_rejects_a_bad_segment_or_motion(cli, tmp_path):
    def seg(p):
        p["steps"][0]["grasps"] = [{"segment": "L_{9a,r}", "motion": "T_c-"}]

    def mot(p):
        p["steps"][0]["grasps"] = [{"segment": "L_{3b,r}", "motion": "pull"}]
    r = _edited_plan(cli, tmp_path, seg)
    assert r.code == 1 and "L_{9a,r} is not a segment" in r.out
    r = _edited_plan(cli, tmp_path, mot)
    assert r.code == 1 and "unknown unit motion 'pull'" in r.out


def test_check_plan_applies_the_manipulator_limit(cli, tmp_path):
    doc = cli("solve", "fig2-via", "--ops", "raveling", "--manipulators", "2",
              "--format", "json").json()
    f = tmp_path / "plan.json"
    f.write_text(json.dumps(doc))
    ok = cli("check-plan", "fig2-via", f, "--ops", "raveling", "--manipulators", "2")
    assert ok.code == 0, ok.out
    bad = cli("check-plan", "fig2-via", f, "--ops", "raveling", "--manipulators", "1")
    assert bad.code == 1 and "step 1: needs 2 manipulators, the task has 1" in bad.out


# -- extensions -----------------------------------------------------------------------
def test_extension_without_grasp_data_is_planned_without_grasps(cli, tmp_path):
    text = encoding_text("extensions/pull_end_two.lp")
    f = tmp_path / "bare.lp"
    # the operation and its name, without its region and realizability entries
    f.write_text(text[:text.index("#program region(t).")]
                 + text[text.index("#program name(t)."):text.index("#program base.")])
    r = cli("solve", "overhand", "--encoding", f, "--ops", "raveling")
    assert r.code == 0, r.err
    assert "RO_IV2(" in r.out and "(no grasp data)" in r.out
    r = cli("solve", "overhand", "--encoding", "pull_end_two.lp", "--ops", "raveling")
    assert r.code == 0 and "grasp: T_c- of L_{3b,r}" in r.out


@pytest.mark.parametrize("method, n, seed, compare", [("horizon", 8, 1, True),
                                                      ("explicit", 14, 2, False)])
def test_no_rank_time_still_gives_a_grasp_plan_and_its_bound(method, n, seed, compare):
    """Ranking these states by #minimize takes seconds (docs/bench.md); with no time
    for it, the plan is still graded: the best found, marked as not proven, which replays in
    check-plan, and no better than the proven one.  N_t stays proven either way."""
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))
    from network_bench import random_state

    s, enc = random_state(n, seed), Encoding(("raveling", "arranging"))
    r = plan(s, parse("E_l-E_r"), encoding=enc, rank_time=0.0, method=method,
             ranking="minimize")
    p = r.plans[0]
    assert r.optimal and r.method == method
    assert p.graded and not p.proven and r.ranking_stopped
    assert p.bound is None or 0 <= p.bound["N_c"] <= p.N_c
    j = p.to_json()
    task = loads(f"initial: {s.notation()}\ngoal: E_l-E_r\n")
    v = check_plan(task, j["operations"], j["states"], enc,
                   grasps=[st_["grasps"] for st_ in j["steps"]],
                   criteria={k: j[k] for k in ("N_c", "N_m", "realizability")})
    assert v.valid, v.message
    if compare:  # (the proven ranking of the 14-crossing state takes half a minute)
        best = plan(s, parse("E_l-E_r"), encoding=enc, rank_time=None, method=method)
        assert best.plans[0].proven and best.plans[0].cost <= p.cost
        assert best.horizon == r.horizon


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(states(), st.sampled_from([(), ("left",), ("right",)]),
       st.sampled_from([[], ["right"], ["left", "right"]]), st.sampled_from([None, 1, 2]))
def test_every_ranked_plan_passes_check_plan(s, fixed, grasped, manipulators):
    """Random states raveled to the straight rope, with random fixed ends, initial
    grasps and manipulator limits: each of the 2 best plans replays in check-plan
    with its grasps and criteria, and keeps the limit."""
    grasped = [g for g in grasped if g not in fixed]
    enc = Encoding(("raveling", "arranging"))
    text = (f"initial: {s.notation()}\ngoal: E_l-E_r\nfixed: {json.dumps(list(fixed))}\n"
            f"grasped: {json.dumps(grasped)}\n")
    task = loads(text)
    r = plan(task.initial, task.goal, encoding=enc, fixed=task.fixed, grasped=task.grasped,
             manipulators=manipulators, plans=2)
    for p in r.plans:
        j = p.to_json()
        assert manipulators is None or j["N_m"] <= manipulators
        v = check_plan(task, j["operations"], j["states"], enc,
                       grasps=[st_["grasps"] for st_ in j["steps"]],
                       criteria={k: j[k] for k in ("N_c", "N_m", "realizability")},
                       manipulators=manipulators)
        assert v.valid, (v.message, j)


def _brute_force_best(net, encoding, task, limits, most=20_000):
    """Every plan of ``net`` with every choice of grasps, as models of the ranking
    program with its #minimize ignored, each graded from what it shows: the best
    criteria (N_c, then realizability highest, then max N_m), and the paths seen."""
    from knotasp.manipulation.plans import GraspModel, with_grasps
    from knotasp.search.over_network import ranking_program
    ctl, read, query = ranking_program(net, encoding, task, limits)
    ctl.configuration.solve.opt_mode = "ignore"
    ctl.configuration.solve.models = 0
    ctl.assign_external(query, True)
    best, paths, models = None, set(), 0
    with ctl.solve(yield_=True) as handle:
        for model in handle:
            models += 1
            assert models <= most, "too many plans to enumerate"
            gm = GraspModel()
            states, p = read(model.symbols(shown=True), gm)
            g = with_grasps(p, gm)
            paths.add(tuple(s.key() for s in states))
            # the product of the steps' values is the realizability the rules compute
            value = 1.0
            for step in g.steps:
                value *= step.realizability if step.realizability is not None else 1.0
            assert g.realizability == pytest.approx(value)
            key = (g.N_c, -g.realizability, g.N_m)
            best = key if best is None else min(best, key)
    return best, paths, models


@pytest.mark.parametrize("n, seed, fixed, manipulators", [
    # best: N_c 1 and realizability 0.5 (six paths); N_c 2; 0.5 on one of three paths;
    # no manipulator limit; two manipulators
    (4, 6, ("left",), 1), (5, 17, ("left",), 1), (5, 18, (), 1), (4, 8, (), None),
    (3, 2, ("left",), 2)])
def test_the_ranking_is_the_best_of_every_plan_and_grasp_enumerated(n, seed, fixed,
                                                                     manipulators):
    """On small random tasks (raveling to the straight rope), the plan the ranking
    proves best has the best criteria among every plan of the shortest-path network
    with every choice of grasps, enumerated one by one; and every path of the network
    is among the enumerated plans."""
    import sys
    from pathlib import Path

    import networkx as nx
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))
    from network_bench import random_state

    from knotasp.manipulation.plans import with_grasps
    from knotasp.model.task import Task
    from knotasp.search.explicit import fewest_transitions
    from knotasp.search.options import Limits
    from knotasp.search.over_network import oriented, rank
    s = random_state(n, seed)
    enc = Encoding(("raveling", "arranging"))
    task = Task(s, parse("E_l-E_r"), fixed=fixed)
    limits = Limits(max_crossings=n, manipulators=manipulators, rank_time=None)
    layers = fewest_transitions(s, task.goal, enc, fixed, max_crossings=n, step=2,
                                shortest=0, max_steps=20)
    net = oriented(layers, s, enc, fixed, regions=False)
    found, stopped, _ = rank(net, enc, task, limits, plans=1)
    assert found and not stopped
    best = with_grasps(*found[0])
    assert best.proven
    brute, paths, models = _brute_force_best(net, enc, task, limits, most=5000)
    assert (best.N_c, -best.realizability, best.N_m) == brute
    g = nx.DiGraph([(u, v) for u, _, v in net.edges])
    last = [i for i, (_, t) in enumerate(net.nodes) if t == net.N_t]
    every = {tuple(net.nodes[i][0].key() for i in path)
             for end in last for path in nx.all_simple_paths(g, 0, end)}
    assert paths <= every
    if manipulators is None:  # no limit: every path has some grasp plan
        assert paths == every and models > len(every)


def test_a_step_with_no_grasp_data_leaves_the_realizability_unknown(cli):
    """An extension's operation type without realizability entries: the plan says so,
    and does not print a realizability of 1 for it."""
    r = cli("solve", ROOT / "docs" / "examples" / "two-kinks.yaml", "--encoding",
            ROOT / "docs" / "examples" / "two_loops.lp")
    assert r.code == 0 and "(no grasp data)" in r.out
    assert "realizability unknown: operation type I2 has no realizability entries" in r.out
    assert "realizability = 1" not in r.out
