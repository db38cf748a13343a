"""Every result knotasp prints is true: plans reach their goal, check-plan checks every
plan it is given, "optimal" is never claimed on an unchecked bound, and bad extension
files are reported as bad input."""

import json

import pytest

from conftest import long_state
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from knotasp import loads
from knotasp.rules.encoding import Encoding
from knotasp.check.validate import check_plan
from test_operations_properties import states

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


# -- "optimal" never rests on an unchecked bound ---------------------------------------
# pulls the right end back across its last three crossings: 3 crossings in one step,
# more than any built-in operation, and no declaration of it anywhere
PULL_THREE = """#program step(t).
tail3(t,A,B,C) :- len(t,M), at(t,M,A,_), at(t,M-1,B,_), at(t,M-2,C,_),
                  A != B, B != C, A != C, not fixed(right).
op(t,ro_iv3(A,B,C),"IV3",raveling) :- tail3(t,A,B,C).
del(t,ro_iv3(A,B,C),(A;B;C)) :- tail3(t,A,B,C).
"""


@pytest.mark.parametrize("where", ["nowhere", "step"])
def test_an_extension_gets_no_false_optimal(cli, tmp_path, where):
    """The extension deletes three crossings at once and declares no bound (or
    declares one where it has no effect): the overhand is raveled in one step, as the
    network shows, and check-plan accepts that plan."""
    text = PULL_THREE + ("max_change(2).\n" if where == "step" else "")
    ext = _write(tmp_path, "three.lp", text)
    net = cli("network", "overhand", "--encoding", ext)
    assert "RO_IV3(C3,C2,C1)" in net.out
    r = cli("solve", "overhand", "--ops", "raveling", "--encoding", ext, "--format", "json")
    doc = r.json()
    assert doc["optimal"] and doc["N_t"] == 1
    assert doc["plans"][0]["operations"] == ["RO_IV3(C3,C2,C1)"]
    assert doc["bound"]["source"] == "derived" and doc["bound"]["passages"] == 6
    f = _write(tmp_path, "plan.json", r.out)
    r = cli("check-plan", "overhand", f, "--ops", "raveling", "--encoding", ext)
    assert r.code == 0, r.out


def test_without_a_derived_bound_every_horizon_is_searched(cli, tmp_path, monkeypatch):
    """When the bound cannot be derived in time, the planner uses none, says so, and
    the plan is still the shortest."""
    import knotasp.rules.bound
    monkeypatch.setattr(knotasp.rules.bound, "DERIVE_TIME", 0.3)
    ext = _write(tmp_path, "three.lp", PULL_THREE)
    # walks of up to 20 passages: the derivation takes far longer than 0.3 s
    r = cli("solve", "overhand", "--ops", "raveling", "--encoding", ext,
            "--max-crossings", "10")
    assert r.code == 0
    assert "N_t = 1 (optimal" in r.out
    assert "crossing-count bound: none" in r.out


def test_the_built_in_bound_is_the_derived_one():
    """plan/bound.lp's built-in value is what clingo derives from the built-in rules
    over every walk of up to 4 crossings."""
    from knotasp.rules.bound import builtin_bound, change_bound, derive_bound
    from knotasp.rules.encoding import KINDS
    enc = Encoding(KINDS)
    builtin = builtin_bound()
    assert change_bound(enc, (), 8).passages == builtin
    for kinds in (("raveling",), ("arranging",), KINDS):
        derived = derive_bound(Encoding(kinds), (), 8, time_limit=None)
        assert derived.source == "derived" and derived.passages <= builtin
    assert derive_bound(enc, (), 8, time_limit=None).passages == builtin


# -- semantics decided by the rules, not by Python ----------------------------------------
def test_no_manipulator_still_allows_an_operation_that_needs_no_grasp(cli, tmp_path):
    """--manipulators 0 is a limit for the rules: an operation with no grasp data
    needs no manipulator, so the plan exists; the built-in ones need one."""
    ext = _write(tmp_path, "three.lp", PULL_THREE)
    r = cli("solve", "overhand", "--ops", "raveling", "--encoding", ext,
            "--manipulators", "0", "--format", "json")
    assert r.code == 0, r.err
    p = r.json()["plans"][0]
    assert p["operations"] == ["RO_IV3(C3,C2,C1)"] and p["N_m"] == 0
    r = cli("solve", "overhand", "--ops", "raveling", "--manipulators", "0")
    assert r.code == 1 and "at most 0 manipulators" in r.err


# -- the bundled extension example --------------------------------------------------------
def test_pull_end_two_tells_the_two_ends_apart(cli, tmp_path):
    """Both ends of E_l-C1+a-C2+a-C2+b-C1+b-E_r meet C1 and C2: two operations, one at
    each end, each with the region and grasps of its own end."""
    from knotasp import parse
    from knotasp.rules.successors import grasp_sets, successors
    s = parse("E_l-C1+a-C2+a-C2+b-C1+b-E_r")
    enc = Encoding(("raveling",), ("pull_end_two.lp",))
    moves = [m for m in successors([s], enc, (), regions=True)[0] if m.type == "IV2"]
    assert sorted(m.term for m in moves) == ["ro_iv2(left,1,2)", "ro_iv2(right,1,2)"]
    assert {m.name for m in moves} == {"RO_IV2(C1,C2)"}
    regions = {m.term: dict((r, g) for r, g in m.region) for m in moves}
    assert regions["ro_iv2(left,1,2)"] == {"tail": "L_{l,1a}", "between": "L_{1a,2a}",
                                           "behind": "L_{2a,2b}"}
    assert regions["ro_iv2(right,1,2)"] == {"tail": "L_{1b,r}", "between": "L_{2b,1b}",
                                            "behind": "L_{2a,2b}"}
    sets = dict(zip((m.term for m in moves),
                    grasp_sets([(s, m.term) for m in moves], enc)))
    # pulling the tail back: along the rope's axis towards the end, so T_c+ at E_l
    assert (100, frozenset({(0, "t_c", "+")})) in sets["ro_iv2(left,1,2)"]
    assert (100, frozenset({(4, "t_c", "-")})) in sets["ro_iv2(right,1,2)"]
    f = _write(tmp_path, "two.yaml", "initial: E_l-C1+a-C2+a-C2+b-C1+b-E_r\ngoal: E_l-E_r\n"
                                     "fixed: [right]\n")
    r = cli("solve", f, "--ops", "raveling", "--encoding", "pull_end_two.lp",
            "--format", "json")
    p = r.json()["plans"][0]
    assert p["operations"] == ["RO_IV2(C1,C2)"]
    step = p["steps"][0]
    region = {x["role"]: x["segment"] for x in step["region"]}
    assert region == regions["ro_iv2(left,1,2)"]  # the free end's operation
    assert step["grasps"][0]["segment"] in region.values()
    plans = _write(tmp_path, "plan.json", r.out)
    r = cli("check-plan", f, plans, "--ops", "raveling", "--encoding", "pull_end_two.lp")
    assert r.code == 0, r.out


# -- network transitions say when their stored target is turned over ---------------------
def test_network_transitions_say_when_the_target_is_flipped(cli, tmp_path):
    """Replaying every transition of a crossing network: each operation's result is the
    stored target, or, where the transition says "flipped", the stored target with
    every layer the other way.  Both happen."""
    from knotasp import parse
    from knotasp.rules.successors import successors
    f = _write(tmp_path, "n.yaml", "initial: E_l-C1+b-C2+a-C1+a-C2+b-E_r\ngoal: E_l-E_r\n")
    r = cli("network", f, "--ops", "all", "--max-crossings", "3", "--format", "json")
    doc = r.json()
    states = {s["id"]: parse(s["notation"]) for s in doc["states"]}
    sources = sorted({t["source"] for t in doc["transitions"]})
    moves = dict(zip(sources, successors([states[u] for u in sources],
                                         Encoding(("raveling", "arranging", "crossing")))))
    seen = set()
    for t in doc["transitions"]:
        stored = states[t["target"]]
        for name, flipped in zip(t["operations"], t["flipped"], strict=True):
            results = {m.target for m in moves[t["source"]] if m.name == name}
            assert (stored.flipped() if flipped else stored) in results, (t, name)
            seen.add(flipped)
    assert seen == {False, True}


# -- messages a user reads ------------------------------------------------------------------
def test_counts_are_singular_or_plural(cli, tmp_path):
    r = cli("network", "kink", "--ops", "arranging")
    assert r.out.startswith("1 state, 0 transitions\n") and "  1 crossing:" in r.out
    one = _write(tmp_path, "one.yaml", "initial: E_l-C1+a-C1+b-E_r\ngoal: E_l-E_r\n")
    r = cli("solve", one, "--ops", "raveling", "--format", "json")
    plan = _write(tmp_path, "plan.json", r.out)
    r = cli("check-plan", one, plan, "--ops", "raveling")
    assert "valid: 1 step reaches the goal" in r.out
    r = cli("solve", one, "--ops", "raveling", "--plans", "30")
    assert "(only 5 plans of up to 20 transitions)" in r.out
    assert "1 -> 0 crossings" in r.out and "1 crossings" not in r.out.replace("1 -> 0", "")
    r = cli("solve", one, "--ops", "raveling", "--max-steps", "0")
    assert r.code == 1 and "no plan within 0 steps" in r.err
    r = cli("solve", one, "--ops", "raveling", "--max-steps", "1", "--manipulators", "0")
    assert "no plan within 1 step with at most 0 manipulators" in r.err


def test_states_are_numbered_from_S1_everywhere(cli):
    solve = cli("solve", "overhand").out
    assert "  S1  E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r" in solve and "S0 " not in solve
    net = cli("network", "fig2", "--format", "json").json()
    assert net["states"][0]["id"] == 1
    assert min(t["source"] for t in net["transitions"]) == 1
    text = cli("network", "fig2").out
    assert "    S1    " + net["states"][0]["notation"] in text


@pytest.mark.parametrize("args, kind", [
    (["show", "--state", "E_l-C1+a-E_r"], "crossing-count"),
    (["solve", "overhand", "--plans", "0"], "usage"),
    (["solve", "overhand", "--no-such-flag"], "usage"),
    (["network", "no-such-knot"], "missing-file"),
])
def test_errors_are_json_under_format_json(cli, args, kind):
    r = cli(*args, "--format", "json")
    assert r.code == 2
    err = r.json()["error"]
    assert set(err) == {"kind", "message", "file", "line"} and err["message"]
    if kind != "crossing-count":
        assert err["kind"] == kind


def test_the_progress_line_ticks_while_clingo_searches():
    """A search of several seconds reports its progress while it runs, saying what it
    is proving first and then ticking with the time gone by: checked by the content
    and order of the calls, with no wall-clock bound that a loaded machine could
    break."""
    from knotasp import plan
    calls = []
    # a random state of 30 crossings untied: minutes
    task = loads(f"initial: {long_state()}\ngoal: E_l-E_r\n")
    with pytest.raises(KeyboardInterrupt):  # stopped from the progress line after 3 s
        def progress(what, seconds):
            calls.append((what, seconds))
            if seconds > 3:
                raise KeyboardInterrupt
        plan(task.initial, task.goal, fixed=task.fixed, progress=progress,
             encoding=Encoding(("raveling", "arranging", "crossing")))
    first = calls[0][0]
    assert first and first.startswith("proving whether a plan of")
    ticks = [sec for what, sec in calls if what is None]
    # the line is rewritten while one length is being searched, with the time going on
    assert len(ticks) >= 3 and ticks == sorted(ticks) and ticks[-1] > 3
    # and says what it proves each time the length changes, in increasing lengths
    lengths = [int(w.split("plan of ")[1].split()[0]) for w, _ in calls
               if w and w.startswith("proving")]
    assert lengths == sorted(lengths) and len(set(lengths)) == len(lengths)


# -- every plan printed passes check-plan, with the criteria it states ---------------------

@pytest.mark.slow
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(states(max_ops=3).filter(lambda s: s.n > 0),
       st.sampled_from([(), ("left",), ("right",)]),
       st.sampled_from([[], ["right"], ["left", "right"]]), st.sampled_from([None, 1, 2]),
       st.sampled_from([1, 5, 30]),
       st.sampled_from([("raveling",), ("raveling", "arranging"),
                        ("raveling", "arranging", "crossing")]))
def test_every_printed_plan_passes_check_plan(s, fixed, grasped, manipulators, k, kinds):
    """Random tasks: random states raveled to the straight rope, random fixed ends,
    initial grasps and manipulator limits, up to 30 plans, each kind of operation.
    Every plan that solve prints ends at the goal and passes check-plan with its
    grasps, and its N_t, N_c, N_m and realizability are what check-plan recomputes."""
    from knotasp import plan
    from knotasp.errors import NoPlanError
    grasped = [g for g in grasped if g not in fixed]
    task = loads(f"initial: {s.notation()}\ngoal: E_l-E_r\nfixed: {json.dumps(list(fixed))}\n"
                 f"grasped: {json.dumps(grasped)}\n")
    enc = Encoding(kinds)
    try:
        r = plan(task.initial, task.goal, encoding=enc, fixed=task.fixed,
                 grasped=task.grasped, manipulators=manipulators, plans=k, max_steps=6)
    except NoPlanError:
        return
    assert 1 <= len(r.plans) <= k
    event(f"{len(r.plans)} plans, N_t {r.plans[0].N_t}")
    for p in r.plans:
        j = p.to_json()
        assert manipulators is None or not p.graded or j["N_m"] <= manipulators
        v = check_plan(task, j["operations"], j["states"], enc,
                       grasps=[st_["grasps"] for st_ in j["steps"]] if p.graded else None,
                       manipulators=manipulators)
        assert v.valid, (v.message, j)
        assert len(v.states) - 1 == j["N_t"]
        if p.graded:
            assert v.criteria == {"N_c": j["N_c"], "N_m": j["N_m"],
                                  "realizability": j["realizability"]}, j


def test_an_extension_file_that_is_not_text_is_bad_input(cli, tmp_path):
    """clingo cannot print a message about a file that is not UTF-8; knotasp says so."""
    f = tmp_path / "binary.lp"
    f.write_bytes(b"\xff\xfe not text\n")
    r = cli("network", "overhand", "--encoding", f)
    assert r.code == 2 and "cannot read encoding file" in r.err and "binary.lp" in r.err


# -- no back and forth after solving -----------------------------------------------------
def test_after_the_search_only_the_replay_check_runs(monkeypatch):
    """A horizon search makes one Control for the search and one for the replay check
    that names the steps (search/naming.py), however many plans it prints.  (The
    explicit search names its steps from the moves it followed, with no replay.)"""
    import knotasp
    import knotasp.rules.control
    from knotasp import solve
    solve("overhand")  # the built-in bound, read once, is cached from here on
    made = []
    real = knotasp.rules.control.control
    monkeypatch.setattr(knotasp.rules.control, "control",
                        lambda *a, **k: made.append(1) or real(*a, **k))
    import knotasp.search.horizon
    import knotasp.rules.successors
    monkeypatch.setattr(knotasp.search.horizon, "control", knotasp.rules.control.control)
    monkeypatch.setattr(knotasp.rules.successors, "control", knotasp.rules.control.control)
    from knotasp.search.planner import plan
    task = knotasp.load("overhand")
    result = plan(task.initial, task.goal, fixed=task.fixed, grasped=task.grasped, plans=3,
                  method="horizon")
    assert len(result.plans) == 3
    assert len(made) == 2


def test_the_replay_check_rejects_a_step_that_does_not_replay():
    from knotasp import parse
    from knotasp.errors import KnotaspError
    from knotasp.search.naming import name_steps
    s = parse("E_l-C1+a-C1+b-E_r")
    straight = parse("E_l-E_r")
    enc = Encoding(("raveling",))
    assert name_steps([s, straight], {0: "ro_i(1)"}, enc).operations == ["RO_I(C1)"]
    with pytest.raises(KnotaspError, match="step 1 of the plan does not replay"):
        name_steps([s, straight], {0: "ro_ii(1,2)"}, enc)
    with pytest.raises(KnotaspError, match="does not replay"):
        name_steps([s, s], {0: "ro_i(1)"}, enc)


def test_check_plan_and_the_cli_import_nothing_private():
    """Every stage is used through its public functions: no module imports a name
    beginning with an underscore from another.  Of other packages' private names,
    only knotasp.rules.reading takes clingo's C library (as clingo's wrapper calls
    it), with the wrapper as its fallback (tests/test_reading.py)."""
    import ast
    from pathlib import Path
    import knotasp
    outside = set()
    for path in Path(knotasp.__file__).parent.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module != "__future__":
                private = [a.name for a in node.names
                           if a.name.startswith("_") and not a.name.startswith("__")]
                if node.level == 0 and not (node.module or "").startswith("knotasp"):
                    if private:
                        outside.add((path.name, node.module, tuple(private)))
                    continue
                assert not private, f"{path.name} imports {private} from {node.module}"
    assert outside == {("reading.py", "clingo._internal", ("_ffi", "_lib"))}, outside
