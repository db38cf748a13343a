"""The figures in docs/figures are the program's own drawings: each is drawn again
here and compared with docs/figures/figures.json, which docs/figures/make.py writes
with the pictures.  A change to the drawing fails this test until the script is run
again (python docs/figures/make.py)."""

import importlib.util
import json

import pytest

pytest.importorskip("matplotlib")

from conftest import ROOT  # noqa: E402

FIGURES = ROOT / "docs" / "figures"


def _make():
    spec = importlib.util.spec_from_file_location("make_figures", FIGURES / "make.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_every_figure_is_what_the_program_draws():
    make = _make()
    kept = json.loads((FIGURES / "figures.json").read_text())
    figures = make.figures()
    assert set(kept) == set(figures) | {"storyboard", "network"}
    for name, (state, _, _) in figures.items():
        assert (FIGURES / f"{name}.png").stat().st_size > 1000
        same_drawing(make.record(state), kept[name], name)
    _, _, _, plan, network = make.case_study()
    assert plan["operations"] == kept["storyboard"]["operations"]
    assert plan["grasps"] == kept["storyboard"]["grasps"]
    for now, was in zip(plan["states"], kept["storyboard"]["states"], strict=True):
        same_drawing(now, was, "storyboard")
    assert network["transitions"] == kept["network"]["transitions"]
    for now, was in zip(network["states"], kept["network"]["states"], strict=True):
        same_drawing(now, was, "network")
    for name in ("storyboard", "network"):
        assert (FIGURES / f"{name}.png").stat().st_size > 1000


def same_drawing(now, was, name):
    assert now["state"] == was["state"] and now["points"] == was["points"], name
    for a, b in zip(now["moments"], was["moments"], strict=True):
        assert abs(a - b) <= 1e-6 * max(1.0, abs(b)), (name, now["moments"], was["moments"])
