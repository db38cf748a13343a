"""knotasp identify: the knot of a rope's closure, by its Jones polynomial (computed by
knotasp's own state sum, checked against regina) and its Alexander polynomial (checked
against KnotInfo's), and KnotInfo's table."""

import json
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import knotasp
from conftest import ROOT
from knotasp.model.formats import from_code, pd_tuples
from knotasp.model.knot_names import identify, same_knot, table
from knotasp.model.invariants import alexander, alexander_normal, jones
from knotasp.model.planarity import end_faces
from knotasp.resources import bundled_knots

regina = pytest.importorskip("regina")
sys.path.insert(0, str(ROOT / "bench"))
from network_bench import random_state  # noqa: E402


def regina_jones(state):
    """regina's Jones polynomial (in x = t^(1/2)) as {exponent of t: coefficient}."""
    if state.n == 0:
        return {0: 1}
    j = regina.Link.fromPD(pd_tuples(state)).jones()
    out = {}
    for e in range(j.minExp(), j.maxExp() + 1):
        c = int(str(j[e]))  # regina's Laurent polynomial in x
        if c:
            assert e % 2 == 0
            out[e // 2] = c
    return out


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(1, 10), st.integers(1, 10 ** 6))
def test_the_jones_polynomial_is_regina_s(n, seed):
    s = random_state(n, seed).renumbered()
    if len(set(end_faces(s).values())) != 1:
        return
    assert jones(s) == regina_jones(s)


@pytest.mark.parametrize("name", [n for n in bundled_knots() if knotasp.load(n).knot])
def test_every_bundled_knot_is_what_its_file_says(name):
    task = knotasp.load(name)
    assert task.warnings == []
    assert same_knot(task.knot, identify(task.initial))


def test_knotinfo_prime_knots_up_to_8_crossings_are_named_back():
    """Each KnotInfo PD code read into knotasp and identified gives its own name back,
    alone or among the candidates the Jones polynomial cannot tell apart."""
    knots = [k for k in table()["knots"] if 3 <= k["crossings"] <= 8]
    matched, ambiguous = 0, []
    for k in knots:
        s = from_code(k["pd"].replace("[[", "[(").replace("]]", ")]")
                      .replace("],[", "),("), "pd")
        r = identify(s)
        names = {c.replace(" mirror", "").replace(" right", "").replace(" left", "")
                 for c in r.candidates}
        assert k["name"] in names, (k["name"], r.candidates)
        matched += 1
        if len(r.candidates) > 1:
            ambiguous.append((k["name"], r.candidates))
    assert matched == len(knots) == 35
    # 5_1, 8_8 and 8_16 share their Jones and Alexander polynomials with 10-crossing
    # knots (10_132 mirror, 10_129, 10_156), but a diagram of 5 or 8 crossings cannot be
    # a knot of crossing number 10: each is named alone
    assert ambiguous == []
    r = identify(from_code(next(k["pd"] for k in knots if k["name"] == "5_1")
                           .replace("[[", "[(").replace("]]", ")]").replace("],[", "),("),
                           "pd"))
    assert r.knot == "5_1" and r.bound == 5


def test_identify_on_the_command_line(cli, tmp_path):
    r = cli("identify", "overhand")
    assert r.code == 0 and r.out.splitlines()[0] == "3_1 left"
    r = cli("identify", "--code", "pd", "X[1,5,2,4] X[3,1,4,6] X[5,3,6,2]", "--format", "json")
    doc = r.json()
    assert doc["knot"] == "3_1 right" and doc["candidates"] == ["3_1 right"]
    assert doc["invariants"]["jones"] == "t + t^3 - t^4"
    r = cli("identify", "square", "--format", "json")
    assert r.json()["knot"] == "3_1 left # 3_1 right" and r.json()["agrees"] is True
    r = cli("identify", "--state", "E_l-C1+b-C2+a-C1+a-C2+b-E_r")   # ends apart
    assert r.code == 0 and r.out.splitlines()[0] == "unknot"
    r = cli("identify")
    assert r.code == 2


def test_a_wrong_knot_field_is_a_warning_with_both_names(cli, tmp_path):
    f = tmp_path / "k.yaml"
    f.write_text("knot: 4_1\ninitial: E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r\ngoal: E_l-E_r\n")
    r = cli("show", f)
    assert r.code == 0
    assert "warning" in r.err and "knot: 4_1" in r.err and "3_1 left" in r.err
    assert json.loads(cli("identify", f, "--format", "json").out)["agrees"] is False


def test_a_goal_by_knot_type(cli, tmp_path):
    f = tmp_path / "tie.yaml"
    f.write_text("initial: E_l-E_r\ngoal: {knot: 3_1 left}\n")
    doc = cli("solve", f, "-q", "--format", "json").json()
    assert doc["N_t"] == 3 and doc["optimal"] and doc["goal_knot"] == "3_1 left"
    reached = knotasp.parse(doc["plans"][0]["states"][-1])
    assert identify(reached).knot == "3_1 left"
    # the figure-eight: no longer than to the bundled diagram, and a 4_1
    doc = cli("solve", f, "-q", "--goal-knot", "4_1", "--format", "json").json()
    to_bundled = knotasp.plan(knotasp.parse("E_l-E_r"), knotasp.load("figure-eight").initial)
    assert doc["N_t"] <= to_bundled.horizon
    assert identify(knotasp.parse(doc["plans"][0]["states"][-1])).knot == "4_1"
    text = cli("solve", f, "-q").out
    assert "goal: 3_1 left, any opening of its table diagram; reached E_l-" in text
    # every printed plan passes check-plan, whichever opening it reached
    g = tmp_path / "g4.yaml"
    g.write_text("initial: E_l-E_r\ngoal: {knot: 4_1}\n")
    plan_file = tmp_path / "plan.json"
    plan_file.write_text(cli("solve", g, "-q", "--format", "json").out)
    r = cli("check-plan", g, plan_file)
    assert r.code == 0, r.out
    g.write_text("initial: E_l-E_r\ngoal: {knot: 5_2}\n")
    r = cli("check-plan", g, plan_file)
    assert r.code == 1 and "not at the goal 5_2 (any opening of its table diagram)" in r.out


def test_bad_knot_goals(cli, tmp_path):
    f = tmp_path / "g.yaml"
    f.write_text("initial: E_l-E_r\ngoal: {knot: 99_1}\n")
    r = cli("solve", f)
    assert r.code == 2 and "unknown knot '99_1'" in r.err and "g.yaml:2" in r.err
    f.write_text("initial: E_l-E_r\ngoal: {knot: 5_2 left}\n")
    r = cli("solve", f)
    assert r.code == 2 and "trefoils only" in r.err


def _from_table_pd(k):
    return from_code(k["pd"].replace("[[", "[(").replace("]]", ")]").replace("],[", "),("),
                     "pd")


def test_the_alexander_polynomial_is_knotinfo_s_for_every_table_knot():
    """knotasp's own Alexander polynomial of each KnotInfo PD code (read as a rope and
    closed again) is KnotInfo's, for all prime knots of up to 10 crossings."""
    import database_knotinfo
    from knotasp.model.invariants import parse_laurent
    theirs = {k["name"]: alexander_normal(parse_laurent(k["alexander_polynomial"]))
              for k in database_knotinfo.link_list()
              if k.get("crossing_number", "").isdigit() and "_" in k["name"]}
    knots = [k for k in table()["knots"] if k["crossings"] >= 3]
    assert len(knots) == 249
    for k in knots:
        assert alexander(_from_table_pd(k)) == theirs[k["name"]], k["name"]
    assert alexander(knotasp.parse("E_l-C1+a-C1+b-E_r")) == {0: 1}
    assert alexander(knotasp.load("granny").initial) == {-2: 1, -1: -2, 0: 3, 1: -2, 2: 1}


def test_identify_shows_both_polynomials(cli):
    doc = cli("identify", "figure-eight", "--format", "json").json()
    assert doc["knot"] == "4_1"
    assert doc["invariants"] == {"jones": "t^-2 - t^-1 + 1 - t + t^2",
                                 "alexander": "-t^-1 + 3 - t"}
    assert "  Alexander polynomial: -t^-1 + 3 - t" in cli("identify", "figure-eight").out


def test_the_unknot_goal_is_every_state_of_at_most_2_crossings():
    """goal: unknot stands for the states of at most 2 crossings whose closure is the
    unknot: here every state that the rules reach from the straight rope without
    passing 2 crossings (a closure above the rope could add crossings, but for
    these it does not make a knot)."""
    from knotasp.model.knot_names import openings, unknot_diagrams
    g = knotasp.network("straight", ops="all", max_crossings=2)
    reached = {d["state"].key() for _, d in g.nodes(data=True)}
    assert {s.key() for s in openings("unknot")} == reached
    assert len(reached) == 23
    # with 3 crossings, the states whose closure is the unknot are a part of those
    three = unknot_diagrams(3)
    assert all(identify(s).knot == "unknot" for s in three)
    g = knotasp.network("straight", ops="all", max_crossings=3)
    states = [d["state"] for _, d in g.nodes(data=True)]
    assert {s.key() for s in three} < {s.key() for s in states}
    assert any(s.n == 3 for s in three)


def test_untying_to_the_unknot_stops_at_the_first_unknotted_state(cli, tmp_path):
    f = tmp_path / "untie.yaml"
    f.write_text("name: untie\ninitial: E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r\n"
                 "goal: unknot\nfixed: [left]\n")
    doc = cli("solve", f, "--format", "json").json()
    assert doc["N_t"] == 1 and doc["goal_knot"] == "unknot"
    last = knotasp.parse(doc["plans"][0]["states"][-1])
    assert last.n == 2 and identify(last).knot == "unknot"
    out = cli("solve", f).out
    assert "goal: unknot, any state of at most 2 crossings whose closure is the " \
           "unknot; reached E_l-C1+a-C2+b-C1+b-C2+a-E_r" in out
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(doc))
    assert cli("check-plan", f, plan).code == 0
    # the same as {knot: unknot} and as --goal-knot unknot, from any task
    f2 = tmp_path / "untie2.yaml"
    f2.write_text(f.read_text().replace("goal: unknot", "goal: {knot: unknot}"))
    assert cli("solve", f2, "--format", "json").json()["N_t"] == 1
    doc = cli("solve", "stevedore", "--goal-knot", "unknot", "--format", "json").json()
    assert identify(knotasp.parse(doc["plans"][0]["states"][-1])).knot == "unknot"
    # raveling alone reaches the straight rope from one crossing, one of the goals
    assert cli("solve", "kink", "--goal-knot", "unknot", "--ops", "raveling").code == 0


@pytest.mark.parametrize("goal, initial, fixed, n_t, bound", [
    ("unknot", "E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r", ["left"], 1, 3),
    ("{knot: 3_1 left}", "E_l-E_r", [], 3, 3),
    ("{knot: 4_1}", "E_l-E_r", [], 3, 4)])
def test_both_searches_plan_to_alternative_goals(cli, tmp_path, goal, initial, fixed, n_t,
                                                 bound):
    """A goal by knot type is a set of alternative goals: the explicit search and the
    horizon search (goal.lp's alternative/2) find the same N_t, and each plan ends at
    one of them and passes check-plan."""
    f = tmp_path / "task.yaml"
    f.write_text(f"name: task\ninitial: {initial}\ngoal: {goal}\nfixed: {fixed}\n")
    goals = {g.key() for g in knotasp.load(f).goals}
    for method in ("explicit", "horizon"):
        doc = cli("solve", f, "--method", method, "--max-crossings", bound, "--format",
                  "json").json()
        assert doc["N_t"] == n_t and doc["method"] == method
        assert knotasp.parse(doc["plans"][0]["states"][-1]).key() in goals
        plan = tmp_path / f"{method}.json"
        plan.write_text(json.dumps(doc))
        assert cli("check-plan", f, plan).code == 0, method


@pytest.mark.slow
def test_no_ranked_plan_passes_a_goal_before_its_end():
    """With alternative goals a longer plan could meet one goal and go on to another;
    such a plan could stop at the first, so it is never ranked (goal.lp)."""
    task = knotasp.loads("name: u\ninitial: E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r\n"
                         "goal: unknot\nfixed: [left]\n")
    goals = {g.key() for g in task.goals}
    result = knotasp.plan(task.initial, task.goals, fixed=task.fixed, plans=5)
    assert result.plans and result.plans[0].N_t == 1
    for p in result.plans:
        assert p.states[-1].key() in goals
        assert not any(s.key() in goals for s in p.states[:-1]), p.operations


def _bracket_by_definition(pd) -> dict:
    """The Kauffman bracket as its definition reads: the sum over all 2^n states of
    A^(#A - #B) d^(loops - 1), loops counted by joining each state's smoothings."""
    from itertools import product

    from knotasp.model.invariants import multiply
    total: dict = {}
    for state in product((0, 1), repeat=len(pd)):
        parent: dict = {}

        def find(a):
            while parent.setdefault(a, a) != a:
                a = parent[a]
            return a
        for (i, j, k, l), s in zip(pd, state):
            for a, b in (((i, j), (k, l)) if s == 0 else ((i, l), (j, k))):
                parent[find(a)] = find(b)
        loops = len({find(a) for x in pd for a in x})
        term = {state.count(0) - state.count(1): 1}
        for _ in range(loops - 1):
            term = multiply(term, {2: -1, -2: -1})
        for e, c in term.items():
            total[e] = total.get(e, 0) + c
    return {e: c for e, c in total.items() if c}


def test_the_bracket_taken_crossing_by_crossing_is_the_state_sum():
    """The Kauffman bracket summed one crossing at a time equals the sum over every
    state, on the closures of 40 random states of 1 to 9 crossings and on two
    one-crossing diagrams whose arcs return to their crossing."""
    from knotasp.model.formats import closed, pd_tuples
    from knotasp.model.invariants import bracket
    from knotasp.rules.sampling import random_state
    pds = [[(1, 1, 2, 2)], [(1, 2, 2, 1)]]
    for seed in range(40):
        s = closed(random_state(1 + seed % 9, 700 + seed).renumbered())
        if s.n:
            pds.append(pd_tuples(s))
    for pd in pds:
        assert bracket(pd) == _bracket_by_definition(pd), pd


def _torus_2(n: int) -> str:
    """The PD code of the torus knot T(2, n), the closed braid of n like crossings."""
    spherogram = pytest.importorskip("spherogram")
    pd = spherogram.Link(braid_closure=[1] * n).PD_code()
    return " ".join("X[%s]" % ",".join(str(a + 1) for a in x) for x in pd)


def test_a_closure_of_up_to_40_crossings_is_identified_and_one_of_41_is_too_large(cli):
    """T(2, 39) is reduced and alternating, so no diagram of it has fewer than its 39
    crossings: identify computes both polynomials, names nothing past the table's 13
    crossings, and says so (and follows no connected sum of trefoils that the
    polynomials do not divide); T(2, 41) is past the limit, a one-line error."""
    r = cli("identify", "--code", "pd", _torus_2(39), "--format", "json")
    assert r.code == 0, r.err
    doc = r.json()
    assert doc["knot"] is None and doc["candidates"] == [] and doc["beyond_table"]
    r = cli("identify", "--code", "pd", _torus_2(41))
    assert r.code == 2 and "at most 40 crossings" in r.err and "has 41" in r.err
    assert r.err.strip().count("\n") == 0


def test_sums_are_found_by_dividing_the_polynomials():
    """The granny and the square knot, and a sum of three: the summands' polynomials
    divide the knot's, and the quotient leaves the next summand."""
    from knotasp.model.invariants import multiply
    from knotasp.model.knot_names import divide
    trefoil = {1: 1, 3: 1, 4: -1}
    figure_eight = {-2: 1, -1: -1, 0: 1, 1: -1, 2: 1}
    three = multiply(multiply(trefoil, trefoil), figure_eight)
    assert divide(three, figure_eight) == multiply(trefoil, trefoil)
    assert divide(divide(three, trefoil), trefoil) == figure_eight
    assert divide(trefoil, figure_eight) is None
    assert divide({0: 2}, {0: 3}) is None          # not over the integers
    assert divide({5: 1}, {2: 1}) == {3: 1}
