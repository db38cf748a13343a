"""knotasp solve and check-plan: the paper's case study, knotting, Fig. 2, via states,
bad input and no-plan results, and a differential test against the network."""

import json

import networkx as nx
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import KNOTS, long_state
from knotasp import load, loads, parse
from knotasp.rules.encoding import Encoding
from knotasp.errors import NoPlanError
from knotasp.search.networks import network
from knotasp.search.planner import plan
from knotasp.check.validate import check_plan
from test_operations_properties import states

STRAIGHT = parse("E_l-E_r")


def solve_json(cli, *args):
    r = cli("solve", *args, "--format", "json")
    assert r.code == 0, r.err
    return r.json()


def assert_checks(task, p, enc=None):
    """Every plan produced passes check-plan (with the stated states)."""
    v = check_plan(task, p["operations"], p["states"], enc or Encoding(("raveling", "arranging", "crossing")))
    assert v.valid, v.message


def task_with(knot: str, **changes):
    """A bundled knot file with some keys replaced (YAML text -> task)."""
    text = (KNOTS / f"{knot}.yaml").read_text()
    lines = [ln for ln in text.splitlines() if ln.split(":")[0] not in changes]
    lines += [f"{k}: {json.dumps(v)}" for k, v in changes.items()]
    return "\n".join(lines) + "\n"


# -- the paper's case study (section 6, Fig. 7) -------------------------------------------
def test_case_study_left_end_fixed(cli):
    doc = solve_json(cli, KNOTS / "overhand.yaml", "--manipulators", "3")
    p = doc["plans"][0]
    assert p["operations"] == ["RO_IV(C3)", "RO_IV(C2)", "RO_I(C1)"]
    assert p["N_t"] == 3 and doc["optimal"] is True
    # both operations delete the loop of C1 at the free end; the paper names it RO_I
    assert p["steps"][2]["alternatives"] == ["RO_IV(C1)"]
    assert [parse(s).n for s in p["states"]] == [3, 2, 1, 0]
    assert doc["manipulators"] == 3
    assert_checks(load("overhand"), p)


def test_case_study_text_output(cli):
    r = cli("solve", KNOTS / "overhand.yaml", "--manipulators", "3")
    assert r.code == 0
    assert "plan: RO_IV(C3) \u2192 RO_IV(C2) \u2192 RO_I(C1)" in r.out
    assert "N_t = 3 (optimal" in r.out
    assert "S1  E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r" in r.out


def test_case_study_right_end_fixed(cli, tmp_path):
    f = tmp_path / "right.yaml"
    f.write_text(task_with("overhand", fixed=["right"], grasped=["left"]))
    p = solve_json(cli, f)["plans"][0]
    assert p["operations"] == ["RO_IV(C1)", "RO_IV(C1)", "RO_I(C1)"]
    assert_checks(loads(f.read_text(), str(f)), p)


def test_knotting_the_overhand_takes_three(cli):
    doc = solve_json(cli, "tie-overhand")
    p = doc["plans"][0]
    assert p["N_t"] == 3 and doc["optimal"]
    assert all(s["kind"] == "crossing" for s in p["steps"])
    task = load("tie-overhand")
    assert parse(p["states"][-1]).same_as(task.goal)
    assert_checks(task, p)


# -- Fig. 2 under raveling: N_t is the shortest path of the network -----------------------
def shortest(start, goal, enc, fixed=()):
    g = network(start, enc, fixed=fixed)
    target = next(v for v, d in g.nodes(data=True) if d["state"].same_as(goal))
    return nx.shortest_path_length(g, 0, target)


def test_fig2_to_straight_is_a_shortest_path(cli):
    task = load("fig2")
    doc = solve_json(cli, "fig2", "--ops", "raveling")
    p = doc["plans"][0]
    assert p["N_t"] == shortest(task.initial, task.goal, Encoding(("raveling",)))
    # the paper's example path is a plan too, only longer
    paper = ["RO_II(C4,C5)", "RO_IV(C1)", "RO_IV(C1)", "RO_I(C1)"]
    assert check_plan(task, paper, encoding=Encoding(("raveling",))).valid
    assert p["N_t"] < len(paper)
    assert_checks(task, p, Encoding(("raveling",)))


def test_via_state_is_met_in_order(tmp_path, cli):
    task = load("fig2")
    enc = Encoding(("raveling",))
    g = network(task.initial, enc)
    # a 3-crossing state that the shortest plan need not pass through
    dist = nx.single_source_shortest_path_length(g, 0)
    via = max((v for v, d in g.nodes(data=True) if d["crossings"] == 3),
              key=lambda v: (dist[v], v))
    via_state = g.nodes[via]["state"]
    f = tmp_path / "via.yaml"
    f.write_text(task_with("fig2", via=[via_state.notation()]))
    p = solve_json(cli, f, "--ops", "raveling")["plans"][0]
    assert any(parse(s).same_as(via_state) for s in p["states"])
    assert p["N_t"] == dist[via] + shortest(via_state, task.goal, enc)
    assert_checks(loads(f.read_text(), str(f)), p, enc)


def test_oneshot_and_multishot_agree():
    task = load("fig2")
    enc = Encoding(("raveling", "arranging"))
    a = plan(task.initial, task.goal, encoding=enc, mode="multishot")
    b = plan(task.initial, task.goal, encoding=enc, mode="oneshot")
    assert a.horizon == b.horizon and a.optimal and b.optimal


# -- no plan ------------------------------------------------------------------------------
def test_impossible_goal_has_its_own_message(cli):
    r = cli("solve", "overhand", "--ops", "arranging")
    assert r.code == 1 and r.out == ""
    assert "impossible goal" in r.err and "--ops arranging" in r.err
    assert "Traceback" not in r.err


def test_exhausted_horizon_has_its_own_message(cli):
    r = cli("solve", "fig2", "--ops", "raveling", "--max-steps", "2")
    assert r.code == 1
    assert "no plan within 2 steps" in r.err and "impossible" not in r.err
    r = cli("solve", "fig2", "--ops", "raveling", "--max-steps", "2", "--format", "json")
    assert r.code == 1 and r.json()["reason"] == "horizon-exhausted"
    assert r.json()["plans"] == []


def test_a_knot_type_goal_past_the_state_limit_has_its_own_message(cli):
    r = cli("solve", "straight", "--goal-knot", "4_1", "--state-limit", "3", "-q")
    assert r.code == 1 and r.out == "" and "Traceback" not in r.err
    assert "state limit (3 states)" in r.err and "--state-limit" in r.err
    r = cli("solve", "straight", "--goal-knot", "4_1", "--state-limit", "3",
            "--format", "json")
    assert r.code == 1 and r.json()["reason"] == "state-limit"
    r = cli("solve", "straight", "--state-limit", "0")
    assert r.code == 2 and "state limit 0" in r.err and "Traceback" not in r.err


def test_a_plan_for_the_goal_itself_is_empty():
    task = load("overhand")
    r = plan(task.initial, task.initial.flipped(), fixed=task.fixed)
    assert r.horizon == 0 and r.plans[0].operations == []


@pytest.mark.parametrize("args, token", [
    (["--max-steps", "-1"], "--max-steps"),
    (["--manipulators", "-1"], "--manipulators"),
    (["--plans", "0"], "--plans"),
    (["--max-crossings", "1"], "--max-crossings 1"),
    (["--ops", "knotting"], "knotting"),
])
def test_bad_solve_options(cli, args, token):
    r = cli("solve", "overhand", *args)
    assert r.code == 2 and token in r.err and "Traceback" not in r.err


# -- check-plan ---------------------------------------------------------------------------
def test_check_plan_reports_the_first_invalid_step(cli, tmp_path):
    f = tmp_path / "plan.json"
    f.write_text(json.dumps({"operations": ["RO_IV(C3)", "RO_IV(C3)", "RO_I(C1)"]}))
    r = cli("check-plan", "overhand", f)
    assert r.code == 1
    assert "step 2: RO_IV(C3) does not apply" in r.out and "RO_IV(C2)" in r.out


def test_check_plan_on_a_plan_file_it_cannot_read(cli, tmp_path):
    """A missing plan file, a folder and a file that is not text are bad input, each
    named (exit 2, no traceback)."""
    bad = tmp_path / "latin1.json"
    bad.write_bytes(b'{"operations": ["RO_I(C1)\xe9"]}')
    for path, says in ((tmp_path / "none.json", "no such plan file"),
                       (tmp_path, "cannot read the plan: Is a directory"),
                       (bad, "cannot read the plan: not UTF-8 text")):
        r = cli("check-plan", "overhand", path)
        assert r.code == 2 and says in r.err and str(path) in r.err, r.err
        assert "Traceback" not in r.err


def test_check_plan_reports_a_wrong_state(cli, tmp_path):
    doc = solve_json(cli, "overhand")
    doc["plans"][0]["states"][2] = "E_l-C1+a-C1+b-C2+a-C2+b-E_r"
    f = tmp_path / "plan.json"
    f.write_text(json.dumps(doc))
    r = cli("check-plan", "overhand", f)
    assert r.code == 1 and "step 2: RO_IV(C2) gives" in r.out


def test_check_plan_short_of_the_goal(cli, tmp_path):
    f = tmp_path / "plan.json"
    f.write_text(json.dumps({"operations": ["RO_IV(C3)"]}))
    r = cli("check-plan", "overhand", f)
    assert r.code == 1 and "not at the goal" in r.out


def test_check_plan_bad_json(cli, tmp_path):
    f = tmp_path / "plan.json"
    f.write_text('{"operations": [\n  "RO_IV(C3)",\n]}')
    r = cli("check-plan", "overhand", f)
    assert r.code == 2 and f"{f}:3:" in r.err and "not valid JSON" in r.err


def test_check_plan_wrong_shape(cli, tmp_path):
    f = tmp_path / "plan.json"
    f.write_text('{"steps": []}')
    r = cli("check-plan", "overhand", f)
    assert r.code == 2 and '"operations"' in r.err


# -- differential: N_t equals the shortest path in the network -----------------------------
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(states(max_ops=3), st.sampled_from([(), ("left",), ("right",)]))
def test_solve_matches_network_shortest_path(s, fixed):
    enc = Encoding(("raveling", "arranging"))
    g = network(s, enc, fixed=fixed)
    # the goal: the straight rope if reachable, else the farthest state of the network
    dist = nx.single_source_shortest_path_length(g, 0)
    goal_node = max(dist, key=lambda v: (g.nodes[v]["state"].n == 0, dist[v], -v))
    goal = g.nodes[goal_node]["state"]
    try:
        r = plan(s, goal, encoding=enc, fixed=fixed, max_steps=12)
    except NoPlanError:  # pragma: no cover - would be a failure
        pytest.fail(f"no plan from {s} to {goal}")
    assert r.horizon == dist[goal_node], (s, goal, fixed)
    p = r.plans[0]
    assert p.states[0].same_as(s) and p.states[-1].same_as(goal)


def test_knotting_by_crossing_operations_is_planned_backwards(cli):
    doc = solve_json(cli, "tie-overhand", "--ops", "crossing", "--method", "horizon")
    assert doc["direction"] == "backward" and doc["N_t"] == 3
    p = doc["plans"][0]
    assert p["states"][0] == "E_l-E_r"
    assert parse(p["states"][-1]).same_as(load("tie-overhand").goal)
    assert_checks(load("tie-overhand"), p, Encoding(("crossing",)))


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(states(max_ops=2), st.sampled_from([(), ("left",), ("right",)]))
def test_backward_knotting_matches_forward(s, fixed):
    """Raveling the goal and reversing finds plans exactly as short as planning with
    crossing operations forwards (CO_x is the inverse of RO_x)."""
    enc = Encoding(("crossing", "arranging"))
    try:
        fwd = plan(STRAIGHT, s, encoding=enc, fixed=fixed, max_steps=4, direction="forward",
                   method="horizon")
    except NoPlanError:
        with pytest.raises(NoPlanError):
            plan(STRAIGHT, s, encoding=enc, fixed=fixed, max_steps=4, method="horizon")
        return
    back = plan(STRAIGHT, s, encoding=enc, fixed=fixed, max_steps=4, method="horizon")
    assert back.direction == "backward" and back.horizon == fwd.horizon
    assert back.plans[0].states[-1].same_as(s)


def test_an_extension_operation_is_planned_with(cli):
    """RO_IV2 (encodings/extensions/pull_end_two.lp) pulls the free end across two
    crossings at once: the case study then takes two transitions, not three."""
    doc = solve_json(cli, "overhand", "--encoding", "pull_end_two.lp")
    p = doc["plans"][0]
    # RO_IV2 first and RO_I last, or RO_IV first and RO_IV2 last: equal on every
    # criterion, so either may be the best
    assert p["N_t"] == 2 and "IV2" in [s["type"] for s in p["steps"]]
    assert p["operations"] in (["RO_IV2(C2,C3)", "RO_I(C1)"], ["RO_IV(C3)", "RO_IV2(C1,C2)"])
    assert_checks(load("overhand"), p, Encoding(("raveling", "arranging", "crossing"),
                                                ("pull_end_two.lp",)))


@pytest.mark.parametrize("command", ["show", "knots", "network", "solve", "check-plan", "convert", "explain",
                                     "identify",
                                     "from-curve"])
def test_every_command_has_help(cli, command):
    r = cli(command, "--help")
    assert r.code == 0 and "usage: knotasp " + command in r.out and "--format" in r.out


def test_backward_plan_meets_via_states_in_order(tmp_path, cli):
    """Knotting through a via state: planned backwards, the via still comes first."""
    via = "E_l-C1+a-C2+b-C1+b-C2+a-E_r"
    f = tmp_path / "via.yaml"
    f.write_text(task_with("tie-overhand", via=[via]))
    for method in ("horizon", "explicit"):
        doc = solve_json(cli, f, "--ops", "crossing", "--method", method)
        p = doc["plans"][0]
        assert doc["method"] == method
        assert method == "explicit" or doc["direction"] == "backward"
        assert any(parse(s).same_as(parse(via)) for s in p["states"])
        assert_checks(loads(f.read_text(), str(f)), p, Encoding(("crossing",)))


def test_impossible_goal_in_json(cli):
    r = cli("solve", "overhand", "--ops", "arranging", "--format", "json")
    assert r.code == 1 and r.json()["reason"] == "impossible-goal"


def test_case_study_regions_hold_the_segments_of_table_2(cli):
    """Each step's crossing region holds the segments the paper's Table 2 grasps:
    3->2 L_{3b,r} (plans 1, 3) or L_{2a,3b} (plan 2); 2->1 L_{2a,r} (plans 1, 2) or
    L_{1b,2a} (plan 3); 1->0 L_{1b,r}."""
    p = solve_json(cli, "overhand")["plans"][0]
    regions = [{r["segment"]: r["role"] for r in s["region"]} for s in p["steps"]]
    assert regions[0] == {"L_{3b,r}": "tail", "L_{2a,3b}": "behind"}
    assert regions[1] == {"L_{2a,r}": "tail", "L_{1b,2a}": "behind"}
    assert regions[2] == {"L_{l,1a}": "before", "L_{1a,1b}": "loop", "L_{1b,r}": "after"}


def test_ctrl_c_stops_a_long_search_cleanly(tmp_path):
    """SIGINT during a long search: the message "interrupted", status 130, nothing on
    stdout, no traceback (the search runs in clingo's thread and is cancelled)."""
    import signal
    import subprocess
    import sys
    import time

    f = tmp_path / "long.yaml"
    # a random state of 30 crossings untied: minutes
    f.write_text(f"initial: {long_state()}\ngoal: E_l-E_r\n")
    # the child gets Ctrl-C's default disposition: a test run started in the
    # background of a shell inherits SIGINT ignored, and so would the child
    proc = subprocess.Popen([sys.executable, "-m", "knotasp", "solve", str(f), "-q"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(4)  # well inside the search
    assert proc.poll() is None, proc.communicate()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=30)
    assert proc.returncode == 130 and out == ""
    assert "interrupted" in err and "Traceback" not in err
