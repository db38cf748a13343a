"""The fuzz tier (pytest -m fuzz): random and mutated input to every parser.  Each
input either parses or raises knotasp's own error (KnotaspInputError, whose message
the command line prints with exit 2), within a time bound far above what any such
input takes; the corpus holds the inputs that once gave a traceback or a blow-up."""

from __future__ import annotations

import json
import time

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from knotasp.errors import KnotaspInputError

pytestmark = pytest.mark.fuzz

#: seconds any one input may take: generous, so that no load can break it
BOUND = 30.0
SETTINGS = settings(max_examples=300, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow,
                                           HealthCheck.function_scoped_fixture])
GOOD = {
    "paper": "E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r",
    "ext-gauss": "1+c,2-c,3+c,1-c,2+c,3-c",
    "gauss": "O1-U2-O3-U1-O2-U3-",
    "pd": "X[1,5,2,4] X[3,1,4,6] X[5,3,6,2]",
    "dt": "4 6 2",
}


def _either(fn, *args):
    start = time.perf_counter()
    try:
        fn(*args)
    except KnotaspInputError as e:
        assert str(e)
    assert time.perf_counter() - start < BOUND


def _mutated(base: str):
    """Text near a valid input: characters replaced, inserted or deleted."""
    alphabet = st.sampled_from(list("0123456789+-abcCEOUX_lr,[]() ;:{}'\"\n") + ["9" * 30])
    return st.lists(st.tuples(st.integers(0, len(base)), st.integers(0, 2), alphabet),
                    max_size=6).map(lambda edits: _apply(base, edits))


def _apply(text: str, edits) -> str:
    for pos, op, ch in edits:
        pos = min(pos, len(text))
        text = (text[:pos] + ch + text[pos + 1:] if op == 0 else
                text[:pos] + ch + text[pos:] if op == 1 else text[:pos] + text[pos + 1:])
    return text


@SETTINGS
@given(st.sampled_from(sorted(GOOD)).flatmap(
    lambda f: st.tuples(st.just(f), st.one_of(_mutated(GOOD[f]), st.text(max_size=60)))))
@example(("pd", "[(1,'a',3,4)]"))
@example(("pd", "[(1,2,3,4j)]"))
@example(("pd", "-" * 5000 + "1"))
@example(("gauss", "O" + "1" * 5000 + "-U1-"))
@example(("paper", "E_l " + " ".join(f"C{i}+" for i in range(1, 13)) * 2 + " E_r"))
@example(("paper", "E_l-C99999999999999999999+a-E_r"))
@example(("paper", "E_l-C" + "9" * 4400 + "+a-C" + "9" * 4400 + "+b-E_r"))
@example(("paper", "E_l-C\u0665+a-C\u0665+b-E_r"))
@example(("pd", "~" * 50000 + "1"))
@example(("pd", "[" * 50000))
@example(("twisted", "[[0,1],[1,0],[1.5,-1],[1,1]]"))
@example(("ext-gauss", ",".join(f"{i}+c,{i}-c" for i in range(1, 1100))))
def test_codes_parse_or_fail_cleanly(case):
    from knotasp.model.formats import from_code, to_code
    fmt, text = case

    def both(t):
        s = from_code(t, fmt)
        for out in ("paper", "ext-gauss", "gauss", "pd", "dt"):
            try:
                to_code(s, out)
            except KnotaspInputError:
                pass
    _either(both, text)


KNOT_FILE = ("name: k\ninitial: E_l-C1+a-C1+b-E_r\ngoal: E_l-E_r\nfixed: [left]\n"
             "grasped: [right]\nmanipulators: 2\n")


@SETTINGS
@given(st.one_of(_mutated(KNOT_FILE), st.text(max_size=80)))
@example("initial: E_l-E_r\ngoal: E_l-E_r\nmanipulators: 0x10\n")
@example("initial: E_l-E_r\ngoal: E_l-E_r\nmanipulators: 1:30\n")
@example("initial: {[a]: pd, code: 1}\ngoal: E_l-E_r\n")
@example("initial: " + "[" * 500 + "]" * 500 + "\ngoal: E_l-E_r\n")
def test_knot_files_parse_or_fail_cleanly(text):
    from knotasp import loads
    _either(loads, text, "k.yaml")


PLAN = json.dumps({"operations": ["RO_IV(C3)", "RO_IV(C2)", "RO_I(C1)"],
                   "states": ["E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r",
                              "E_l-C1+a-C2+b-C1+b-C2+a-E_r", "E_l-C1+a-C1+b-E_r", "E_l-E_r"]})


@SETTINGS
@given(st.one_of(_mutated(PLAN), st.text(max_size=80)))
@example('{"states":[],"steps":[]}')
@example('{"states":["E_l-E_r"],"steps":"abc"}')
@example('{"states":["E_l-C1+a-C1+b-E_r","E_l-E_r"],"steps":[7]}')
@example('{"states":["E_l-E_r"],"operations":5}')
@example("[" * 3000 + "]" * 3000)
def test_plans_parse_and_check_or_fail_cleanly(text):
    from knotasp import load
    from knotasp.check.validate import check_plan, load_plans
    task = load("overhand")

    def check(t):
        for doc in load_plans(t, "p.json"):
            check_plan(task, doc.operations, doc.states, source="p.json", grasps=doc.grasps)
    _either(check, text)


@SETTINGS
@given(st.lists(st.tuples(*[st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                                      st.integers(-3, 3))] * 3), max_size=12),
       st.sampled_from(["csv", "json", "jsonobj"]))
@example([(i * 1e-7, (i % 2) * 1e-7, i * 0.1) for i in range(15)]
         + [(1, 0.3, 0.5), (0.2, 1.1, 0.5), (-0.5, 0.4, 0.5), (0.7, -0.6, 0.5)], "csv")
def test_curves_parse_or_fail_cleanly(tmp_path, points, fmt):
    from knotasp.drawing.curve import read_points, state_from_curve
    f = tmp_path / f"c.{'csv' if fmt == 'csv' else 'json'}"
    if fmt == "csv":
        f.write_text("\n".join(",".join(map(str, p)) for p in points))
    else:
        data = [list(p) for p in points]
        f.write_text(json.dumps(data if fmt == "json" else {"points": data}))

    def read(path):
        state_from_curve(read_points(path), source=str(path))
    _either(read, f)


@pytest.mark.parametrize("data", [b"", b"garbage", b"\x93NUMPY\x01\x00"])
def test_broken_npy_files_fail_cleanly(tmp_path, data):
    from knotasp.drawing.curve import read_points
    f = tmp_path / "c.npy"
    f.write_bytes(data)
    with pytest.raises(KnotaspInputError):
        read_points(f)


# -- the readers of polynomials, plan steps, .npy curves and rule files -------------

@SETTINGS
@given(st.one_of(_mutated("9 + 2/t^2 - 5/t - 12*t"), _mutated("t^(-2)-t^(-1)+ 1-t+ t^2"),
                 st.text(max_size=40)))
@example("~" * 5000 + "1")
@example("t^" + "9" * 5000)
def test_laurent_polynomials_read_or_fail_cleanly(text):
    """parse_laurent reads KnotInfo's polynomials or raises ValueError; what it reads
    has the value the text has, wherever Python's own parser reads the text too."""
    from fractions import Fraction

    from knotasp.model.invariants import evaluate, evaluate_text, parse_laurent
    start = time.perf_counter()
    try:
        poly = parse_laurent(text)
    except ValueError:
        poly = None
    assert time.perf_counter() - start < BOUND
    if poly is not None:
        try:
            want = evaluate_text(text, Fraction(3))
        except (ValueError, SyntaxError, ZeroDivisionError, TypeError, RecursionError,
                MemoryError, OverflowError):
            return
        assert evaluate(poly, Fraction(3)) == want, (text, poly)


STEP = {"operation": "RO_IV(C3)", "type": "IV", "kind": "raveling",
        "region": [{"role": "behind", "segment": "L_{2a,3b}"}],
        "grasps": [{"segment": "L_{3b,r}", "motion": "T_c-", "realizability": 1}]}


@SETTINGS
@given(st.one_of(_mutated(json.dumps(STEP)), st.text(max_size=60)))
@example('{"operation": "x", "region": 5}')
@example('{"operation": "x", "region": [[1, 2, 3]]}')
@example('{"operation": "x", "grasps": [{"segment": 3}]}')
def test_plan_steps_read_or_fail_cleanly(text):
    from knotasp.manipulation.plans import Step
    try:
        d = json.loads(text)
    except (ValueError, RecursionError):
        return
    if not isinstance(d, dict) or not isinstance(d.get("operation"), str):
        return
    try:
        Step.from_json(d)
    except ValueError as e:
        assert str(e)


@SETTINGS
@given(st.binary(max_size=200))
@example(b"\x93NUMPY\x01\x00\x36\x00{'descr': '<f8', 'fortran_order': False, 'shape': (3,")
@example(b"\x93NUMPY\x01\x00\x46\x00{'descr': '<f8', 'fortran_order': False, "
         b"'shape': (100000000000, 3), }" + b" " * 10 + b"\n")
def test_npy_curves_read_or_fail_cleanly(data):
    pytest.importorskip("numpy")
    from knotasp.drawing.curve import _npy, numpy_module
    _either(_npy, numpy_module(), b"\x93NUMPY\x01\x00" + data, "curve.npy")
    _either(_npy, numpy_module(), data, "curve.npy")


@SETTINGS
@given(st.one_of(_mutated('#program step(t).\nop(t,x(K),"X",raveling) :- loop(t,K).\n'),
                 st.text(max_size=60)))
@example("p :- \u00e9.\n")
@example('#include "self.lp".\n')
def test_rule_files_are_checked_or_fail_cleanly(tmp_path_factory, text):
    """A rule file's text: its ASCII check and its warnings, or knotasp's own error
    (clingo's parse errors are left to clingo's message)."""
    from knotasp.rules.control import check_ascii
    from knotasp.rules.lint import lint_files
    f = tmp_path_factory.mktemp("rules") / "x.lp"
    f.write_text(text, encoding="utf-8")
    _either(check_ascii, text, str(f))
    try:
        check_ascii(text, str(f))
    except KnotaspInputError:
        return
    start = time.perf_counter()
    for w in lint_files([f]):
        assert w.line >= 0 and w.message
    assert time.perf_counter() - start < BOUND
