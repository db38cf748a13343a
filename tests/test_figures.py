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
    assert set(kept) == set(figures)
    for name, (state, _, _) in figures.items():
        assert (FIGURES / f"{name}.png").stat().st_size > 1000
        now = make.record(state)
        was = kept[name]
        assert now["state"] == was["state"]
        assert len(now["points"]) == len(was["points"]), name
        worst = max(abs(a - b) for p, q in zip(now["points"], was["points"])
                    for a, b in zip(p, q))
        assert worst < 1e-4, (name, worst)
