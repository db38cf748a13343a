"""The Python API as a notebook uses it: short reprs, knotasp.network, exported
errors whose messages name the Python parameters."""

import pytest

import knotasp


def test_results_plans_steps_and_states_print_briefly():
    r = knotasp.solve("overhand", plans=2)
    for obj in (r, r.plans[0], r.plans[0].steps[0], r.plans[0].states[0],
                r.plans[0].steps[0].grasps[0]):
        assert len(repr(obj)) < 200, repr(obj)
    assert repr(r).startswith("<PlanResult 2 plans, N_t=3 proven")
    assert "<table>" in r._repr_html_() and "RO_IV(C3) → RO_IV(C2) → RO_I(C1)" in r._repr_html_()
    assert eval(repr(r.plans[0].states[0]), {"State": knotasp.parse}) == r.plans[0].states[0]


def test_no_plan_from_python_names_the_parameter(cli):
    with pytest.raises(knotasp.NoPlanError, match=r"\(max_steps=2\)") as e:
        knotasp.solve("overhand", ops="raveling", max_steps=2)
    assert "--" not in str(e.value)
    r = cli("solve", "overhand", "--ops", "raveling", "--max-steps", "2")
    assert r.code == 1 and "(--max-steps 2)" in r.err
    with pytest.raises(knotasp.NoPlanError, match="ops=arranging has none"):
        knotasp.solve("overhand", ops="arranging")
    r = cli("solve", "overhand", "--ops", "arranging")
    assert r.code == 1 and "--ops arranging has none" in r.err


def test_network_takes_a_task_a_name_or_a_state():
    assert knotasp.network("fig2").number_of_nodes() == 14
    assert knotasp.network(knotasp.load("fig2"), "raveling,arranging").number_of_nodes() == 22
    g = knotasp.network("E_l-C1+a-C1+b-E_r")
    assert g.number_of_nodes() == 2
    assert knotasp.network(knotasp.parse("E_l-C1+a-C1+b-E_r"), fixed=["left", "right"]).number_of_edges() == 1
    assert knotasp.network("overhand", "crossing", start="goal",
                           max_crossings=3).number_of_nodes() == 287
    with pytest.raises(knotasp.KnotaspInputError, match="max-crossings"):
        knotasp.network("overhand", "crossing")


def test_the_public_names_are_documented():
    from conftest import ROOT
    text = (ROOT / "docs" / "api.md").read_text()
    for name in knotasp.__all__:
        assert f"`{name}" in text or f"{name}(" in text, name
