"""Every bundled knot file loads, is realizable, and its closure is the knot it claims.

The closure is checked with regina, an independent knot library (test-only
dependency), from the signed Gauss code of the rope closed in the face where both
ends lie.  Sign convention under test: the paper's type '+' (left-hand helix) is
knot sign -1, so the paper's overhand knot (all '+') is the LEFT-handed trefoil.
"""

import pytest

from knotasp.model.knotfile import load
from knotasp.model.planarity import KNOT_SIGN, end_faces, is_realizable
from knotasp.resources import bundled_knots

regina = pytest.importorskip("regina")

# reference knots from regina's own examples and from Dowker-Thistlethwaite codes of
# the Rolfsen table (independent of knotasp's notation and sign convention)
DT = {"4_1": "4 6 8 2", "5_2": "4 8 10 2 6", "6_1": "4 8 12 10 2 6", "7_2": "4 10 14 12 2 8 6"}


def reference(name: str):
    if "#" in name:
        left, right = (reference(x.strip()) for x in name.split("#"))
        left.composeWith(right)
        return left
    if name == "unknot":
        return regina.ExampleLink.unknot()
    if name == "3_1 left":
        return regina.ExampleLink.trefoilLeft()
    if name == "3_1 right":
        return regina.ExampleLink.trefoilRight()
    if name.endswith(" mirror"):  # KnotInfo's name and its mirror image
        link = reference(name[:-len(" mirror")])
        link.reflect()
        return link
    return regina.Link.fromDT(DT[name])


def closure(state):
    """The rope closed by an arc in the common face of its ends."""
    if state.n == 0:
        return regina.ExampleLink.unknot()
    code = "".join(("O" if p.layer == "a" else "U") + str(p.crossing)
                   + ("+" if KNOT_SIGN[p.sign] > 0 else "-") for p in state.passages)
    return regina.Link.fromSignedGauss(code)


def mirror_jones(link):
    m = regina.Link(link)
    m.reflect()
    return str(m.jones())


def test_there_are_bundled_knots():
    names = bundled_knots()
    for required in ("straight", "overhand", "fig2", "overhand-mirror", "kink", "figure-eight",
                     "double-overhand", "stevedore"):
        assert required in names


@pytest.mark.parametrize("name", bundled_knots())
def test_bundled_file_is_valid_and_realizable(name):
    task = load(name)
    assert task.source, f"{name} must say where its diagram comes from"
    for s in [task.initial, task.goal, *task.via]:
        assert s.has_layers() and is_realizable(s)


@pytest.mark.parametrize("name", [n for n in bundled_knots() if load(n).knot])
def test_closure_is_the_claimed_knot(name):
    task = load(name)
    s = task.initial
    ends = end_faces(s)
    assert ends["E_l"] == ends["E_r"], "closure by an arc needs both ends in one face"
    got = str(closure(s).jones())
    ref = reference(task.knot)
    if "left" in task.knot or "right" in task.knot or task.knot == "unknot":
        assert got == str(ref.jones())  # chirality included
    else:
        assert got in (str(ref.jones()), mirror_jones(ref))


def test_sign_convention_through_chirality():
    """The paper's overhand (types + + +) is left-handed: its Jones polynomial is
    t^-1 + t^-3 - t^-4, not the right-handed t + t^3 - t^4."""
    left = str(closure(load("overhand").initial).jones())
    right = str(closure(load("overhand-mirror").initial).jones())
    assert left == str(regina.ExampleLink.trefoilLeft().jones())
    assert right == str(regina.ExampleLink.trefoilRight().jones())
    assert left != right
    # regina writes polynomials in x = sqrt(t): left-handed has only negative powers
    assert "x^-8" in left and "x^8" in right
