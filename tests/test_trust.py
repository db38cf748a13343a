"""Every result knotasp prints is true: plans reach their goal, check-plan checks every
plan it is given, "optimal" is never claimed on an unchecked bound, and bad extension
files are reported as bad input."""

import json

import pytest

from knotasp import loads
from knotasp.encoding import Encoding
from knotasp.validate import check_plan

# the goal is one AO_III away from the initial state, and the initial state one AO_III
# away from the goal: a 2-step plan could pass the goal and come back to the start
DETOUR = ("initial: E_l-C1+a-C2+b-C3-b-C1+b-C2+a-C3-a-E_r\n"
          "goal: E_l-C1+b-C2+a-C2+b-C3-b-C3-a-C1+a-E_r\n")


def _write(tmp_path, name, text):
    f = tmp_path / name
    f.write_text(text)
    return f


# -- plans end at the goal -------------------------------------------------------------
def test_every_plan_of_many_ends_at_the_goal(cli, tmp_path):
    """--plans 30 past the plans of the shortest horizon: no plan meets the goal and
    leaves it again; every plan printed passes check-plan."""
    f = _write(tmp_path, "detour.yaml", DETOUR)
    r = cli("solve", f, "--ops", "arranging", "--plans", "30", "--format", "json")
    assert r.code == 0, r.err
    doc = r.json()
    task = loads(DETOUR, str(f))
    assert doc["plans"]
    for p in doc["plans"]:
        assert task.goal.same_as(loads(f"initial: {p['states'][-1]}\ngoal: E_l-E_r\n").initial)
        v = check_plan(task, p["operations"], p["states"], Encoding(("arranging",)),
                       grasps=[s["grasps"] for s in p["steps"]],
                       criteria={k: p[k] for k in ("N_c", "N_m", "realizability")})
        assert v.valid, v.message
    plans = _write(tmp_path, "plans.json", r.out)
    r = cli("check-plan", f, plans, "--ops", "arranging")
    assert r.code == 0, r.out


# -- check-plan checks every plan --------------------------------------------------------
def test_check_plan_checks_every_plan_and_says_which(cli, tmp_path):
    r = cli("solve", "overhand", "--plans", "3", "--format", "json")
    doc = r.json()
    good = _write(tmp_path, "good.json", json.dumps(doc))
    r = cli("check-plan", "overhand", good)
    assert r.code == 0, r.out
    assert "checked all 3 plans of 3: valid" in r.out
    assert [ln.split(":")[0] for ln in r.out.splitlines()[:3]] == ["plan 1", "plan 2", "plan 3"]
    doc["plans"][1]["realizability"] = 0.01
    bad = _write(tmp_path, "bad.json", json.dumps(doc))
    r = cli("check-plan", "overhand", bad)
    assert r.code == 1
    assert "plan 2: invalid: the plan says realizability = 0.01" in r.out
    assert "invalid: plan 2" in r.out
    r = cli("check-plan", "overhand", bad, "--plan", "1")
    assert r.code == 0 and "checked plan 1 of 3: valid" in r.out
    r = cli("check-plan", "overhand", bad, "--plan", "2", "--format", "json")
    j = r.json()
    assert r.code == 1 and j["checked"] == [2] and j["of"] == 3 and not j["valid"]
    r = cli("check-plan", "overhand", bad, "--plan", "4")
    assert r.code == 2 and "--plan 4: the file holds 3 plans" in r.err


# -- a bad extension file is bad input, named with its line ---------------------------
@pytest.mark.parametrize("command", ["solve", "network"])
@pytest.mark.parametrize("rules, expected", [
    ("foo(X) :- bar.\n", "unsafe.lp:1: cannot ground the rules: unsafe variables in"),
    ('#program step(t).\nop(t,x,"I" raveling).\n', "unsafe.lp:2: cannot parse the rules: "
                                                   "syntax error"),
])
def test_a_bad_extension_file_is_reported_with_file_and_line(cli, tmp_path, monkeypatch,
                                                             command, rules, expected):
    monkeypatch.chdir(tmp_path)
    _write(tmp_path, "unsafe.lp", rules)
    r = cli(command, "overhand", "--encoding", "unsafe.lp")
    assert r.code == 2, (r.code, r.err)
    assert expected in r.err and "Traceback" not in r.err


def test_an_extension_whose_constraint_fails_is_bad_input(cli, tmp_path):
    f = _write(tmp_path, "fails.lp", "#program step(t).\n:- len(t,M).\n")
    r = cli("network", "overhand", "--encoding", f)
    assert r.code == 2 and "the rules have no model" in r.err


# -- knot files ---------------------------------------------------------------------------
def test_knot_names_are_read_as_written(cli, tmp_path):
    """YAML reads 5_2 as the integer 52; the knot file keeps the text."""
    assert loads("initial: E_l-E_r\ngoal: E_l-E_r\nknot: 5_2\n").knot == "5_2"
    f = _write(tmp_path, "k.yaml", "initial: E_l-E_r\ngoal: E_l-E_r\nknot: 5.2\n")
    r = cli("show", f)
    assert r.code == 2 and 'k.yaml:3' in r.err and 'quote it, as in knot: "5.2"' in r.err


def test_an_unquoted_segment_name_gets_a_hint(cli, tmp_path):
    f = _write(tmp_path, "g.yaml", "initial: E_l-C1+a-C1+b-E_r\ngoal: E_l-E_r\n"
                                   "grasped: [L_{1a,1b}]\n")
    r = cli("show", f)
    assert r.code == 2 and "g.yaml:3: malformed YAML" in r.err
    assert "must be quoted in YAML: grasped: ['L_{1a,1b}']" in r.err
