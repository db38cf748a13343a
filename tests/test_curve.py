"""knotasp from-curve: a rope's 3-D points read as its crossing state.

The sign convention is checked against geometry independent of knotasp's own: the
writhe of the closed curve (Gauss's double integral, computed numerically) has the
sign of the crossings, and regina names the closure of a cut-open trefoil curve."""

import json
import random

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

np = pytest.importorskip("numpy")

from knotasp import parse  # noqa: E402
from knotasp.drawing.curve import state_from_curve  # noqa: E402
from knotasp.model.planarity import KNOT_SIGN, is_realizable  # noqa: E402
from test_bundled_knots import closure, reference  # noqa: E402


def trefoil(n=400, cut=0.2):
    t = np.linspace(cut, 2 * np.pi - cut, n)
    return np.stack([np.sin(t) + 2 * np.sin(2 * t), np.cos(t) - 2 * np.cos(2 * t),
                     -np.sin(3 * t)], axis=1)


def writhe(points):
    """Gauss's integral for the closed polygon through ``points`` (midpoint rule)."""
    p = np.vstack([points, points[:1]])
    mid, d = (p[1:] + p[:-1]) / 2, p[1:] - p[:-1]
    r = mid[:, None, :] - mid[None, :, :]
    dist = np.linalg.norm(r, axis=2)
    np.fill_diagonal(dist, np.inf)
    triple = np.einsum("ijk,ijk->ij", np.cross(d[:, None, :], d[None, :, :]), r)
    return float((triple / dist ** 3).sum() / (4 * np.pi))


def test_a_cut_open_trefoil_is_the_left_overhand_by_geometry_and_by_regina():
    pts = trefoil()
    s = state_from_curve(pts)
    assert s.same_as(parse("E_l-C1+b-C2+a-C3+b-C1+a-C2+b-C3+a-E_r"))
    assert is_realizable(s)
    # geometry alone: the curve's writhe is negative, so its crossings are left-handed
    # (knot sign -1), which is the paper's '+'
    w = writhe(trefoil(1200, 0.0)[:-1])
    assert w < -2.5
    assert all(KNOT_SIGN[p.sign] == -1 for p in s.passages)
    assert str(closure(s).jones()) == str(reference("3_1 left").jones())


def test_one_crossing_by_hand():
    # the over strand runs along +x at height 1, the under strand along +y at height
    # 0: o x u = +1, knot sign +1, the paper's '-'
    pts = [(-1, 0, 1), (1, 0, 1), (1, -1, 0.5), (0, -1, 0), (0, 1, 0)]
    assert state_from_curve(pts).notation() == "E_l-C1-a-C1-b-E_r"
    # heights reversed: the mirror image, so the other handedness (o x u = -1)
    pts = [(x, y, -z) for x, y, z in pts]
    assert state_from_curve(pts).notation() == "E_l-C1+b-C1+a-E_r"
    assert state_from_curve([(0, 0, 0), (1, 0, 0)]).notation() == "E_l-E_r"


BAD = {
    "equal heights": ([(-1, 0, 0), (1, 0, 0), (1, -1, 0), (0, -1, 0), (0, 1, 0)],
                      "cross at equal heights"),
    "triple point": ([(-1, 0, 2), (1, 0, 2), (1, -1, 1), (0, -1, 1), (0, 1, 1), (-1, 1, 0),
                      (0.5, -0.5, 0)], "three strands cross at one point"),
    "tangent": ([(-1, 0, 1), (1, 0, 1), (1, -1, 0), (0, -1, 0), (0, 0, 0), (-1, -1, 0)],
                "touch or overlap"),
    "overlap": ([(0, 0, 0), (2, 0, 0), (2, 1, 0), (1, 1, 0), (1, 0, 1), (3, 0, 1)],
                "touch or overlap"),
    "turns back": ([(0, 0, 0), (2, 0, 0), (1, 0, 1)], "overlap"),
    "NaN": ([(0, 0, 0), (1, float("nan"), 0), (2, 0, 0)], "point 1 has a NaN"),
    "one point": ([(0, 0, 0)], "at least 2 points"),
    "closed": ([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 0, 0)], "closed"),
    # a vertical step is passed over (tests/test_robustness.py); a rope that is one
    # point in the view is not a rope there
    "one point in the view": ([(0, 0, 0), (0, 0, 1), (0, 0, 2)], "no length"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_degenerate_curves_are_bad_input(cli, tmp_path, case):
    pts, message = BAD[case]
    f = tmp_path / "curve.json"
    f.write_text(json.dumps(pts).replace("NaN", "NaN"))
    r = cli("from-curve", f)
    assert r.code == 2 and message in r.err and "Traceback" not in r.err, r.err
    assert str(f) in r.err


def test_the_three_formats_agree(cli, tmp_path):
    pts = trefoil(300)
    np.save(tmp_path / "c.npy", pts)
    (tmp_path / "c.json").write_text(json.dumps(pts.tolist()))
    (tmp_path / "c.csv").write_text("x,y,z\n" + "\n".join(",".join(map(repr, p))
                                                          for p in pts.tolist()))
    got = {cli("from-curve", tmp_path / f"c.{ext}").out for ext in ("npy", "json", "csv")}
    assert got == {"E_l-C1+b-C2+a-C3+b-C1+a-C2+b-C3+a-E_r\n"}
    doc = cli("from-curve", tmp_path / "c.csv", "--format", "json").json()
    assert doc["points"] == 300 and doc["crossings"] == 3 and doc["realizable"]


def smooth_walk(seed: int, n: int):
    rng = np.random.default_rng(seed)
    w = np.cumsum(rng.normal(size=(n, 3)), axis=0)
    k = np.ones(9) / 9
    return np.stack([np.convolve(w[:, i], k, mode="valid") for i in range(3)], axis=1)


@settings(max_examples=40, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(st.integers(0, 10 ** 6), st.integers(10, 120))
def test_a_random_smooth_curve_gives_a_realizable_state(cli, seed, n):
    s = state_from_curve(smooth_walk(seed, n))
    assert is_realizable(s)
    r = cli("show", "--state", s.notation(), "--format", "json")
    assert r.code == 0 and r.json()["notation"] == s.notation()


def test_mutated_curve_files_never_give_a_traceback(cli, tmp_path):
    rnd = random.Random(7)
    base = trefoil(40).tolist()
    for k in range(200):
        pts = [list(p) for p in base]
        for _ in range(rnd.randint(1, 4)):
            if not pts:
                break
            i = rnd.randrange(len(pts))
            what = rnd.randrange(7)
            if what == 0:
                pts[i][rnd.randrange(3)] = rnd.choice([float("nan"), float("inf"), 0.0, 1e300])
            elif what == 1:
                del pts[i]
            elif what == 2:
                pts.insert(i, list(pts[i]))
            elif what == 3:
                pts[i] = pts[i][:rnd.randint(0, 2)]
            elif what == 4:
                pts.append(list(pts[0]))
            elif what == 5 and len(pts[i]) == 3 and len(pts[(i + 7) % len(pts)]) == 3:
                pts[i][2] = pts[(i + 7) % len(pts)][2]
            else:
                pts = pts[:rnd.randint(0, 3)]
        text = json.dumps(pts)
        if k % 3 == 0:
            text = "\n".join(",".join(map(str, p)) for p in pts)
            f = tmp_path / f"m{k}.csv"
        else:
            if k % 3 == 1:
                text = text[:rnd.randint(0, len(text))]
            f = tmp_path / f"m{k}.json"
        f.write_text(text)
        r = cli("from-curve", f)
        assert r.code in (0, 2), (k, r.err)
        assert "Traceback" not in r.err
        if r.code == 2:
            assert r.err.startswith("knotasp: error: ") and str(f) in r.err, r.err
