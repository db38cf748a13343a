"""knotasp identify: the knot of a rope's closure, by its Jones polynomial (computed by
knotasp's own state sum, checked against regina) and KnotInfo's table."""

import json
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import knotasp
from conftest import ROOT
from knotasp.formats import from_code, pd_tuples
from knotasp.knot_names import identify, same_knot, table
from knotasp.invariants import jones
from knotasp.planarity import end_faces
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
    # the three knots of up to 8 crossings whose Jones polynomial a 10-crossing knot
    # shares (KnotInfo's table, up to mirror images): said, not guessed
    assert {name for name, _ in ambiguous} == {"5_1", "8_8", "8_16"}
    assert dict(ambiguous)["5_1"] == ["5_1", "10_132 mirror"]


def test_identify_on_the_command_line(cli, tmp_path):
    r = cli("identify", "overhand")
    assert r.code == 0 and r.out.splitlines()[0] == "3_1 left"
    r = cli("identify", "--code", "pd", "X[1,5,2,4] X[3,1,4,6] X[5,3,6,2]", "--format", "json")
    doc = r.json()
    assert doc["knot"] == "3_1 right" and doc["candidates"] == ["3_1 right"]
    assert doc["invariants"]["jones"] == "t + t^3 - t^4"
    r = cli("identify", "square", "--format", "json")
    assert r.json()["knot"] == "3_1 left # 3_1 right" and r.json()["agrees"] is True
    r = cli("identify", "--state", "E_l-C1+b-C2+a-C1+a-C2+b-E_r")
    assert r.code == 2 and "different faces" in r.err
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
    assert r.code == 1 and "not at the goal 5_2 (any opening of its diagram)" in r.out


def test_bad_knot_goals(cli, tmp_path):
    f = tmp_path / "g.yaml"
    f.write_text("initial: E_l-E_r\ngoal: {knot: 99_1}\n")
    r = cli("solve", f)
    assert r.code == 2 and "unknown knot '99_1'" in r.err and "g.yaml:2" in r.err
    f.write_text("initial: E_l-E_r\ngoal: {knot: 5_2 left}\n")
    r = cli("solve", f)
    assert r.code == 2 and "trefoils only" in r.err
    f.write_text("initial: E_l-E_r\ngoal: {knot: 4_1}\n")  # 4 openings: alternative goals
    r = cli("solve", f, "--method", "horizon")
    assert r.code == 2 and "explicit search" in r.err
