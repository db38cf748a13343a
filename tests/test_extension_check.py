"""An extension's atoms and results are checked against the schema of
docs/extending.md: each fault is bad input naming the rule's file and line, the
operation and the state it came from, never a traceback; a rule that makes an
impossible rope is caught, and a plan through one is invalid for check-plan."""

from __future__ import annotations

import json
import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from knotasp import parse

BAD = {
    "type": ('op(t,x,foo,raveling) :- len(t,_).', 2, "the type must be a string"),
    "kind": ('op(t,x,"X",sideways) :- len(t,_).', 2, "the kind must be raveling"),
    "del": ('op(t,x,"X",raveling) :- len(t,_).\ndel(t,x,foo) :- len(t,_).', 3,
            "deletes no crossing of the state"),
    "label": ('op(t,x,"X",raveling) :- len(t,M), M > 0.\ndel(t,x,1) :- len(t,M), M > 0.\n'
              '#program name(t).\nlabel(t,x,"a,b(c") :- op(t,x,"X",raveling).', 5,
              "the name must be a term"),
    "swap": ('op(t,x,"X",arranging) :- len(t,_).\nswap(t,x,1000) :- len(t,_).', 3,
             "so K must be 1 to 5"),
    "sign": ('op(t,x,"X",crossing) :- len(t,_).\nins(t,x,0,1,new(1),a) :- len(t,_).\n'
             'ins(t,x,0,2,new(1),b) :- len(t,_).', 3, "has no new_sign"),
    "layers": ('op(t,x,"X",crossing) :- len(t,_).\nins(t,x,0,1,new(1),a) :- len(t,_).\n'
               'ins(t,x,0,2,new(1),a) :- len(t,_).\nnew_sign(t,x,new(1),"+") :- len(t,_).',
               3, "a crossing has two 'a' layers"),
    "region": ('op(t,x,"X",raveling) :- len(t,M), M > 0.\ndel(t,x,1) :- len(t,M), M > 0.\n'
               '#program region(t).\nregion(t,x,tail,K+5) :- len(t,K), op(t,x,"X",raveling).',
               5, "segment K must be 0 to 6"),
    "planar": ('% swaps any two adjacent passages\nop(t,sw(K),"SW",arranging) :- len(t,M), '
               'K = 1..M-1.\nswap(t,sw(K),K) :- op(t,sw(K),"SW",arranging).', 3,
               "is not a real rope"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_bad_extension_is_reported_with_its_rule(cli, tmp_path, case):
    body, line, expected = BAD[case]
    f = tmp_path / f"{case}.lp"
    f.write_text("#program step(t).\n" + body + "\n")
    command = ("solve", "overhand", "--ops", "all", "--encoding", f, "--plans", "2") \
        if case == "region" else ("network", "overhand", "--ops", "all", "--encoding", f,
                                  "--max-crossings", "4")
    r = cli(*command)
    assert r.code == 2, (r.out, r.err)
    if case == "region":  # met on the state of the plan where the operation is done
        state = re.search(r" on (E_l-\S*E_r): segment K must be 0 to (\d+)", r.err)
        assert state and int(state.group(2)) == len(parse(state.group(1)).passages), r.err
        assert f"{f}:{line}: " in r.err
    else:
        assert f"{f}:{line}: " in r.err and expected in r.err
        assert "E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r" in r.err  # the state it came from
    assert "Traceback" not in r.err


def test_the_built_in_example_passes_the_checks(cli):
    r = cli("network", "fig2", "--encoding", "pull_end_two.lp")
    assert r.code == 0 and "RO_IV2(" in r.out


def test_a_plan_through_an_impossible_rope_is_invalid_not_bad_input(cli, tmp_path):
    """check-plan: a stated state that is well written but not a real rope makes the
    plan invalid (exit 1)."""
    plan = tmp_path / "p.json"
    plan.write_text(json.dumps({
        "operations": ["SW(C1)", "RO_IV(C3)"],
        "states": ["E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r",
                   "E_l-C1+b-C2+a-C3+a-C2+b-C1+a-C3+b-E_r", "E_l-E_r"]}))
    r = cli("check-plan", "overhand", plan)
    assert r.code == 1 and "state 2 of the plan" in r.out and "not a real rope" in r.out


# generated extension files: heads of the schema's predicates with arguments drawn from
# good and bad values; each run either works or is knotasp's own error, named
_ARGS = {
    "op": [["x", "y(1)"], ['"X"', "foo", '"IV"', "3"], ["raveling", "arranging", "crossing",
                                                         "up", '"raveling"']],
    "del": [["x", "y(1)"], ["1", "2", "3", "0", "9", "foo", '"c"', "K"]],
    "swap": [["x", "y(1)"], ["1", "2", "5", "0", "6", "1000", "-1", "a"]],
    "ins": [["x", "y(1)"], ["0", "3", "6", "7", "-2"], ["1", "2", "a"],
            ["new(1)", "new(2)", "1", "n"], ["a", "b", "c", '"a"']],
    "new_sign": [["x", "y(1)"], ["new(1)", "new(2)"], ['"+"', '"-"', '"x"', "plus"]],
    "label": [["x", "y(1)"], ["x", "ro_x(1,2)", '"a,b(c"', "7", "lab(new(1))"]],
}


@st.composite
def extensions(draw):
    lines = ["#program step(t)."]
    for pred in draw(st.lists(st.sampled_from(sorted(_ARGS)), min_size=1, max_size=6)):
        args = [draw(st.sampled_from(choices)) for choices in _ARGS[pred]]
        body = "len(t,K)" if "K" in args else "len(t,_)"
        head = f"{pred}(t,{','.join(args)})"
        if pred == "label":
            lines.append("#program name(t).")
        lines.append(f"{head} :- {body}.")
        if pred == "label":
            lines.append("#program step(t).")
    return "\n".join(lines) + "\n"


@pytest.mark.fuzz
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                   HealthCheck.function_scoped_fixture])
@given(extensions(), st.sampled_from(["network", "solve", "explain"]))
def test_generated_extension_files_never_give_a_traceback(cli, tmp_path, text, command):
    f = tmp_path / "gen.lp"
    f.write_text(text)
    argv = {"network": ("network", "overhand", "--ops", "all", "--max-crossings", "3"),
            "solve": ("solve", "overhand", "--ops", "all", "--plans", "2", "-q"),
            "explain": ("explain", "overhand", "--op", "RO_IV(C3)")}[command]
    r = cli(*argv, "--encoding", f)
    assert r.code in (0, 1, 2), (text, r.err)
    assert "Traceback" not in r.err
    if r.code == 2:
        assert r.err.startswith("knotasp: error: ") and r.err.count("\n") == 1, (text, r.err)
