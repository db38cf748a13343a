"""knotasp explain: the proof that N_t is minimal, and what separates two plans, read
from the planner's own result."""

import pytest


@pytest.mark.parametrize("method", ["explicit", "horizon"])
def test_why_optimal_on_the_case_study(cli, method):
    """The overhand (3 crossings, writhe 3) to the straight rope: horizons 0 and 1 are
    refuted by the crossing count (one step deletes at most two crossings), horizon 2
    by the bound of crossings and writhe (a step that deletes two crossings keeps the
    writhe, so three crossings of one type need three steps)."""
    doc = cli("explain", "overhand", "--why-optimal", "--method", method,
              "--format", "json").json()
    assert doc["N_t"] == 3 and doc["method"] == method
    assert doc["bound"] == {"passages": 4, "source": "built-in", "fewest_transitions": 2,
                            "writhe_transitions": 3}
    how = [h["refuted_by"] for h in doc["horizons"]]
    assert [h["horizon"] for h in doc["horizons"]] == [0, 1, 2]
    assert how == ["bound", "bound", "writhe bound"]
    assert doc["separated_by"] == "realizability"
    text = cli("explain", "overhand", "--why-optimal", "--method", method).out
    assert "horizon 2: refuted by the bound of crossings and writhe" in text
    assert "lower bound: 2 transitions" in text
    assert "lower bound by crossings and writhe: 3 transitions" in text


@pytest.mark.parametrize("method", ["explicit", "horizon"])
def test_why_optimal_names_the_horizons_an_exhaustive_search_refuted(cli, method):
    """The square knot (6 crossings, writhe 0) to the straight rope: the bounds allow
    3 transitions; horizons 3 to 5 are refuted by search, and N_t is 6."""
    doc = cli("explain", "square", "--why-optimal", "--method", method,
              "--format", "json").json()
    assert doc["N_t"] == 6 and doc["bound"]["writhe_transitions"] is None
    assert [h["refuted_by"] for h in doc["horizons"]] == ["bound"] * 3 + ["search"] * 3
    text = cli("explain", "square", "--why-optimal", "--method", method).out
    assert "horizon 5: refuted by exhaustive search" in text
    assert "crossings and writhe" not in text


def test_compare_names_the_criterion_and_the_steps(cli):
    doc = cli("explain", "overhand", "--compare", "1", "2", "--format", "json").json()
    assert doc["separated_by"] == "realizability" and doc["better"] == 1
    assert [s["differ"] for s in doc["steps"]] == [False, False, True]
    assert doc["plan 1"]["realizability"] > doc["plan 2"]["realizability"]
    # equal on every criterion (docs/criteria.md): a tie, and said so
    args = ("explain", "fig2-via", "--ops", "raveling", "--manipulators", "1", "--compare",
            "1", "2")
    doc = cli(*args, "--format", "json").json()
    assert doc["separated_by"] is None and doc["better"] is None
    assert "a tie broken by the solver" in cli(*args).out


def test_bad_explain_requests(cli):
    assert cli("explain", "overhand").code == 2
    r = cli("explain", "kink", "--compare", "1", "9")
    assert r.code == 2 and "only" in r.err


# -- explain --op: why an operation applies, or which precondition fails ----------------

def _fig2_moves():
    from knotasp.rules.encoding import KINDS, Encoding
    from knotasp.model.knotfile import load
    from knotasp.rules.successors import successors
    from conftest import KNOTS
    return successors([load(KNOTS / "fig2.yaml").initial], Encoding(KINDS))[0]


_FILE = {("I", "raveling"): "ops/ravel_i.lp", ("II", "raveling"): "ops/ravel_ii.lp",
         ("IV", "raveling"): "ops/ravel_iv.lp", ("III", "arranging"): "ops/arrange_iii.lp",
         ("I", "crossing"): "ops/cross_i.lp", ("II", "crossing"): "ops/cross_ii.lp",
         ("IV", "crossing"): "ops/cross_iv.lp"}


@pytest.mark.slow
def test_every_operation_that_applies_to_fig2_is_explained_by_its_rule(cli):
    """Each name the successor rules give on the paper's Fig. 2 state is explained by
    the op/4 rule of its type's file, instantiated to exactly the operations of that
    name, with every body literal holding."""
    moves = _fig2_moves()
    names = sorted({m.name for m in moves})
    assert {m.type + m.kind for m in moves} >= {"IIraveling", "IVraveling", "Icrossing",
                                                "IIcrossing", "IVcrossing"}
    for name in names:
        doc = cli("explain", "fig2", "--op", name, "--format", "json").json()
        assert doc["applies"] is True and doc["operation"] == name
        terms = {m.term for m in moves if m.name == name}
        assert {r["operation"] for r in doc["reasons"]} == terms, name
        for r in doc["reasons"]:
            assert r["rule"].startswith(_FILE[r["type"], r["kind"]] + ":"), (name, r["rule"])
            assert r["derives"].startswith(f"op(t,{r['operation']},"), r
            assert r["body"] and all(b["literal"] for b in r["body"])
    text = cli("explain", "fig2", "--op", "RO_II(C4,C5)").out
    assert text.splitlines()[0].startswith("RO_II(C4,C5) applies to E_l-C1+a-C2+b-C3-b-C4-a")
    # the bigon, from the rule behind bigon/3, with its documentation comment
    assert "bigon(t,4,8)    bigon(t,K1,K2): segments K1 < K2 are the two sides of a face" in text
    assert "by ops/ravel_ii.lp:13  bigon(t,K1,K2) :- next(t,d(K1,X),d(K2,Y))" in text
    assert "above_both(t,4)" in text and "not loop(t,4)" in text


def _fails(doc):
    """Each reason as a tuple of (rule, failing literal)."""
    return {tuple((f["rule"], f["literal"]) for f in r["fails"]) for r in doc["reasons"]}


def test_an_operation_that_does_not_apply_names_the_failing_precondition(cli):
    # C1 and C2 bound a bigon by segments 1 and 6 (bigon/3 holds), but neither side is
    # above at both crossings: RO_II's third literal fails, in either rule
    doc = cli("explain", "fig2", "--op", "RO_II(C1,C2)", "--format", "json").json()
    assert doc["applies"] is False
    assert _fails(doc) == {(("ops/ravel_ii.lp:16", "above_both(t,1)"),),
                           (("ops/ravel_ii.lp:17", "above_both(t,6)"),)}
    assert all(r["fails"][0]["with"] == {"K1": "1", "K2": "6"} for r in doc["reasons"])
    # RO_I: the passages of C1 (at 1 and 6) are not next to each other
    doc = cli("explain", "fig2", "--op", "RO_I(C1)", "--format", "json").json()
    assert doc["applies"] is False
    assert {f for (_, f), in _fails(doc)} == {"at(t,2,1,_)", "at(t,7,1,_)", "at(t,5,1,_)"}
    # RO_IV at a fixed end: the negated literal holds
    doc = cli("explain", "overhand", "--op", "RO_IV(C1)", "--format", "json").json()
    assert doc["applies"] is False
    held = [r for r in doc["reasons"] if "holds" in r["fails"][0]]
    assert [r["fails"][0]["holds"] for r in held] == ["fixed(left)"]
    assert held[0]["fails"][0]["rule"] == "ops/ravel_iv.lp:9"
    assert held[0]["through"][-1]["text"].startswith('op(t,ro_iv(E,C),"IV",raveling)')
    text = cli("explain", "overhand", "--op", "RO_IV(C1)").out
    assert "  - fixed(left) holds    fixed(E): end E (left or right) is held by a fixture" in text
    # AO_III on the alternating overhand: the triangle of segments 1, 5, 3 is there,
    # but no side is above at both ends and none below at both: two preconditions fail
    doc = cli("explain", "overhand", "--op", "AO_III(C1,C2,C3)", "--format", "json").json()
    assert doc["applies"] is False
    first = doc["reasons"][0]["fails"]
    assert [(f["rule"], f["literal"]) for f in first] == [
        ("ops/arrange_iii.lp:21", "has_top(t,1,5,3)"),
        ("ops/arrange_iii.lp:21", "has_bottom(t,1,5,3)")]
    assert all(len(r["fails"]) == 2 for r in doc["reasons"])
    text = cli("explain", "overhand", "--op", "AO_III(C1,C2,C3)").out
    assert "  - has_top(t,1,5,3) is false" in text and "    and has_bottom(t,1,5,3) is false" in text


def test_a_crossing_operation_named_by_a_new_number_that_no_result_has(cli):
    doc = cli("explain", "fig2", "--op", "CO_I(C9)", "--format", "json").json()
    assert doc["applies"] is False and doc["reasons"] == []
    assert "CO_I(C6)" in doc["same_type"] and "new crossing" in doc["note"]


EXTENSION = """\
% kink_two.lp -- a test extension: RO_K, delete a crossing whose two passages are two
% positions apart.
#program step(t).
% apart2(t,C,P): the passages of crossing C are at positions P and P+2
apart2(t,C,P) :- at(t,P,C,_), at(t,P+2,C,_).
op(t,ro_k(C),"K",raveling) :- apart2(t,C,_).
del(t,ro_k(C),C) :- op(t,ro_k(C),"K",raveling).
"""


def test_an_operation_from_an_extension_file_is_explained(cli, tmp_path):
    ext = tmp_path / "kink_two.lp"
    ext.write_text(EXTENSION)
    state = "E_l-C1+a-C2+b-C1+b-C2+a-E_r"
    doc = cli("explain", "--state", state, "--ops", "raveling", "--encoding", ext,
              "--op", "RO_K(C1)", "--format", "json").json()
    assert doc["applies"] is True
    (r,) = doc["reasons"]
    assert r["rule"] == f"{ext}:6" and r["type"] == "K"
    below = r["body"][0]
    assert below["literal"] == "apart2(t,1,1)"   # the "_" of the rule, with its value
    assert below["doc"] == "apart2(t,C,P): the passages of crossing C are at positions P and P+2"
    doc = cli("explain", "--state", "E_l-C1+a-C1+b-E_r", "--ops", "raveling", "--encoding",
              ext, "--op", "RO_K(C1)", "--format", "json").json()
    assert doc["applies"] is False
    assert ((f"{ext}:5", "at(t,3,1,_)"),) in _fails(doc)


def test_a_rule_file_that_does_not_parse_is_bad_input_for_explain_and_ground(cli, tmp_path):
    bad = tmp_path / "bad.lp"
    bad.write_text("#program step(t).\nop(t,x(C),\"X\",raveling) :- at(t,P,C,_), foo(.\n")
    for args in (("explain", "fig2", "--op", "RO_I(C1)"), ("ground", "fig2")):
        r = cli(*args, "--encoding", bad)
        assert r.code == 2 and f"{bad}:2: cannot parse the rules: syntax error" in r.err
        assert "Traceback" not in r.err


def test_bad_explain_op_requests(cli):
    r = cli("explain", "fig2", "--op", "RO_II(C4")
    assert r.code == 2 and "expected a name such as RO_II(C4,C5)" in r.err
    r = cli("explain", "fig2", "--ops", "raveling", "--op", "CO_I(C1)")
    assert r.code == 2 and "no operation named CO_I" in r.err and "RO_II" in r.err
    r = cli("explain", "--op", "RO_I(C1)")
    assert r.code == 2 and "FILE, --state NOTATION or --code" in r.err
    r = cli("explain", "fig2", "--op", "RO_I(C1)", "--why-optimal")
    assert r.code == 2 and "one of them" in r.err


def test_the_python_api_mirrors_explain():
    import knotasp
    d = knotasp.explain("fig2", op="RO_II(C4,C5)")
    assert d["applies"] and d["reasons"][0]["rule"] == "ops/ravel_ii.lp:16"
    assert knotasp.explain("E_l-C1+a-C1+b-E_r", op="RO_I(C1)", ops="raveling")["applies"]
    d = knotasp.explain("overhand", why_optimal=True)
    assert [h["refuted_by"] for h in d["horizons"]] == ["bound", "bound", "writhe bound"]
    assert knotasp.explain("overhand", compare=(1, 2))["separated_by"] == "realizability"
    with pytest.raises(knotasp.KnotaspInputError, match="one of them"):
        knotasp.explain("overhand")


def test_ground_prints_each_rule_and_its_true_instances(cli):
    state = "E_l-C1-a-C2+a-C2+b-C1-b-E_r"
    doc = cli("ground", "--state", state, "--op-file", "ravel_ii.lp", "--format",
              "json").json()
    rules = {r["rule"]: r["ground"] for r in doc["rules"]}
    assert rules["ops/ravel_ii.lp:16"] == [
        'op(0,ro_ii(1,3),"II",raveling) :- bigon(0,1,3); not loop(0,1); above_both(0,1).']
    assert rules["ops/ravel_ii.lp:17"] == []   # segment 3 is not above at both ends
    assert all(r["rule"].startswith("ops/ravel_ii.lp:") for r in doc["rules"])
    # every op instance printed is an operation the successor rules give
    from knotasp import parse
    from knotasp.rules.encoding import KINDS, Encoding
    from knotasp.rules.successors import successors
    doc = cli("ground", "--state", state, "--format", "json").json()
    ops = {g.split(" :- ")[0] for r in doc["rules"] if r["text"].startswith("op(")
           for g in r["ground"]}
    moves = successors([parse(state)], Encoding(KINDS))[0]
    import clingo
    terms = {str(clingo.parse_term(o.replace("op(0,", "op(", 1)).arguments[0]) for o in ops}
    assert terms == {m.term for m in moves}
    r = cli("ground", "--state", state, "--op-file", "nope.lp")
    assert r.code == 2 and "not an operation file" in r.err and "ops/ravel_ii.lp" in r.err


def test_the_python_solve_plans_to_any_opening_of_a_knot_goal(tmp_path, cli):
    import knotasp
    f = tmp_path / "fig8.yaml"
    f.write_text("name: fig8\ninitial: E_l-E_r\ngoal: {knot: 4_1}\n")
    task = knotasp.load(f)
    assert len(task.goals) > 1
    result = knotasp.solve(task, ops="crossing,arranging", max_crossings=4, rank_time=None)
    doc = cli("solve", f, "--ops", "crossing,arranging", "--max-crossings", "4",
              "--format", "json").json()
    assert result.horizon == doc["N_t"]
    last = result.plans[0].states[-1]
    assert last.key() in {g.key() for g in task.goals}


def test_an_operation_named_by_crossings_no_face_joins_is_explained(cli):
    """AO_III(C1,C2,C3) on Fig. 2: no triangle has those corners.  The answer names a
    failing precondition and, one level down, the face that is missing, in the
    state's segments, not "no rule gives an operation of that name"."""
    r = cli("explain", "fig2", "--op", "AO_III(C1,C2,C3)")
    assert r.code == 0 and "no rule gives" not in r.out
    assert "tri_ok(t,1,10,K3) is false for every K3" in r.out
    assert "because no triangle(t,1,10,K3) holds    triangle(t,K1,K2,K3): segments K1 < " \
           "K2, K3 are the sides of a face of three sides" in r.out
    assert "K1 = 1 (L_{1a,2b}), K2 = 10 (L_{3a,r})" in r.out
    doc = cli("explain", "fig2", "--op", "AO_III(C1,C2,C3)", "--format", "json").json()
    first = doc["reasons"][0]["fails"][0]
    assert first["any"] == ["K3"] and first["segments"]["K1"] == "L_{1a,2b}"
    assert first["because"]["literal"].startswith("triangle(t,1,10,")
    for name in ("RO_II(C1,C4)", "RO_II(C2,C4)", "RO_II(C3,C5)"):
        doc = cli("explain", "fig2", "--op", name, "--format", "json").json()
        assert not doc["applies"] and doc["reasons"], name


@pytest.mark.slow
def test_every_operation_that_does_not_apply_gets_a_reason():
    """Every name of types I, II, III and IV over the crossings of Fig. 2 and the
    overhand: it applies, or its answer names at least one failing precondition."""
    import itertools
    from knotasp import load
    from knotasp.explanation.operation import explain_op
    for knot in ("fig2", "overhand"):
        s = load(knot).initial
        cs = range(1, s.n + 1)
        names = ([f"RO_I(C{i})" for i in cs] + [f"RO_IV(C{i})" for i in cs]
                 + [f"RO_II(C{a},C{b})" for a, b in itertools.combinations(cs, 2)]
                 + [f"AO_III(C{a},C{b},C{c})" for a, b, c in itertools.combinations(cs, 3)])
        for name in names:
            d = explain_op(s, name)
            assert d["applies"] or d["reasons"], (knot, name)


def test_the_plain_reason_comes_first(cli):
    """RO_IV(C1) on the overhand: its left end is fixed, said before the atoms that
    are false for other lengths of walk."""
    r = cli("explain", "overhand", "--op", "RO_IV(C1)")
    reasons = [ln for ln in r.out.splitlines() if ln.startswith("  - ")]
    assert reasons[0].startswith("  - fixed(left) holds"), reasons
