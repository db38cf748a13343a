"""knotasp explain: the proof that N_t is minimal, and what separates two plans, read
from the planner's own result."""

import pytest


@pytest.mark.parametrize("method", ["explicit", "horizon"])
def test_why_optimal_on_the_case_study(cli, method):
    doc = cli("explain", "overhand", "--why-optimal", "--method", method,
              "--format", "json").json()
    assert doc["N_t"] == 3 and doc["method"] == method
    assert doc["bound"] == {"passages": 4, "source": "built-in", "fewest_transitions": 2}
    how = [h["refuted_by"] for h in doc["horizons"]]
    assert [h["horizon"] for h in doc["horizons"]] == [0, 1, 2]
    assert how == ["bound", "bound", "search"]
    assert doc["separated_by"] == "realizability"
    text = cli("explain", "overhand", "--why-optimal", "--method", method).out
    assert "horizon 2: refuted by exhaustive search" in text
    assert "lower bound: 2 transitions" in text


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
