"""Knot codes of other tools (knotasp/model/formats.py), checked against regina, which reads
PD and signed Gauss codes with its own conventions."""

import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import knotasp
from conftest import ROOT
import networkx as nx

from knotasp.model.closure import closed_rope, closing_path, dual
from knotasp.model.formats import from_code, pd_tuples, to_code
from knotasp.model.knot_names import identify
from knotasp.model.planarity import end_faces, is_realizable
from test_bundled_knots import closure, reference
from test_operations_properties import states

regina = pytest.importorskip("regina")
sys.path.insert(0, str(ROOT / "bench"))
from network_bench import random_state  # noqa: E402

SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def closable(s):
    return s.n == 0 or len(set(end_faces(s).values())) == 1


@SETTINGS
@given(st.integers(1, 12), st.integers(1, 10 ** 6))
def test_extended_gauss_round_trip_is_exact(n, seed):
    s = random_state(n, seed).renumbered()
    assert from_code(to_code(s, "ext-gauss"), "ext-gauss").passages == s.passages


@SETTINGS
@given(st.integers(0, 12), st.integers(1, 10 ** 6))
def test_twisted_round_trip_is_exact(n, seed):
    s = random_state(n, seed).renumbered()
    assert from_code(to_code(s, "twisted"), "twisted").passages == s.passages


def _twisted_from_curve(points):
    """TWISTED's array of a 3-D polyline by its own definition: the projected
    intersections of non-adjacent pieces in order along the rope, over where higher,
    and the sign of (over x under) seen from above."""
    import numpy as np
    pts = np.asarray(points, dtype=float)
    events = []  # (position along the rope, crossing id, height, direction)
    for i in range(len(pts) - 1):
        for j in range(i + 2, len(pts) - 1):
            a, b, c, d = pts[i, :2], pts[i + 1, :2], pts[j, :2], pts[j + 1, :2]
            m = np.array([b - a, c - d]).T
            if abs(np.linalg.det(m)) < 1e-12:
                continue
            t, u = np.linalg.solve(m, c - a)
            if 0 <= t < 1 and 0 <= u < 1:
                k = len(events) // 2
                for idx, w in ((i, t), (j, u)):
                    z = pts[idx, 2] + w * (pts[idx + 1, 2] - pts[idx, 2])
                    events.append((idx + w, k, z, pts[idx + 1, :2] - pts[idx, :2]))
    events.sort(key=lambda e: e[0])
    cols = {}
    for col, e in enumerate(events):
        cols.setdefault(e[1], []).append(col)
    rows = [list(range(len(events))), [0] * len(events), [0] * len(events), [0] * len(events)]
    for c1, c2 in cols.values():
        hi, lo = (c1, c2) if events[c1][2] > events[c2][2] else (c2, c1)
        o, u = events[hi][3], events[lo][3]
        sign = 1 if o[0] * u[1] - o[1] * u[0] > 0 else -1
        rows[1][c1], rows[1][c2] = c2, c1
        rows[2][hi], rows[2][lo] = 1, -1
        rows[3][c1] = rows[3][c2] = sign
    return rows


@pytest.mark.parametrize("name", ["overhand", "figure-eight", "fig2"])
def test_twisted_array_is_the_one_twisted_reads_off_the_rope(name):
    from knotasp.drawing.layout import geometry
    from knotasp.model.formats import twisted_array
    s = knotasp.load(name).initial.renumbered()
    assert twisted_array(s) == _twisted_from_curve(geometry(s).points)


@SETTINGS
@given(states(max_ops=3))
def test_closed_codes_are_the_closure_regina_reads(s):
    s = s.renumbered()
    if not closable(s):
        # closed by an arc above the rope: PD and signed Gauss codes of that closure
        pd = regina.Link.fromPD(pd_tuples(s))
        gauss = regina.Link.fromSignedGauss(to_code(s, "gauss"))
        assert pd.isClassical() and gauss.isClassical()
        assert str(pd.jones()) == str(gauss.jones()) == str(closure(closed_rope(s)).jones())
        return
    own = str(closure(s).jones())
    if s.n:
        pd = regina.Link.fromPD(pd_tuples(s))
        gauss = regina.Link.fromSignedGauss(to_code(s, "gauss"))
        assert pd.isClassical() and gauss.isClassical()
        assert str(pd.jones()) == own == str(gauss.jones())
    for fmt in ("gauss", "pd"):
        assert from_code(to_code(s, fmt), fmt).passages == s.passages


@pytest.mark.parametrize("name", ["overhand", "overhand-mirror", "figure-eight", "stevedore",
                                  "granny", "square", "double-overhand"])
def test_every_cut_of_a_closed_code_is_the_same_knot(name):
    s = knotasp.load(name).initial
    code = to_code(s, "pd")
    want = str(regina.Link.fromPD(pd_tuples(s)).jones())
    for cut in range(1, 2 * s.n + 1):
        opened = from_code(code, "pd", cut)
        assert str(regina.Link.fromPD(pd_tuples(opened)).jones()) == want, cut
    g = to_code(s, "gauss")
    for cut in range(2 * s.n):
        assert str(regina.Link.fromSignedGauss(to_code(from_code(g, "gauss", cut),
                                                       "gauss")).jones()) == want


def test_knotinfo_trefoil_is_read_as_regina_reads_it(cli):
    knotinfo = "X[1,5,2,4] X[3,1,4,6] X[5,3,6,2]"  # KnotInfo's PD code of 3_1
    s = from_code(knotinfo, "pd")
    assert (str(regina.Link.fromPD([(1, 5, 2, 4), (3, 1, 4, 6), (5, 3, 6, 2)]).jones())
            == str(regina.Link.fromPD(pd_tuples(s)).jones()))
    r = cli("convert", "--from", "pd", "--to", "paper", knotinfo)
    assert r.code == 0 and r.out.strip() == s.notation()
    assert str(closure(s).jones()) in (str(reference("3_1 left").jones()),
                                      str(reference("3_1 right").jones()))


def test_convert_on_the_command_line(cli):
    r = cli("convert", "--from", "paper", "--to", "ext-gauss",
            "E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r")
    assert r.code == 0 and r.out == "1+a,2-a,3+a,1-a,2+a,3-a\n"
    r = cli("convert", "--from", "ext-gauss", "--to", "gauss", "1+a,2-a,3+a,1-a,2+a,3-a",
            "--format", "json")
    assert r.json()["code"] == "O1-U2-O3-U1-O2-U3-" and r.json()["crossings"] == 3


@pytest.mark.parametrize("args, message", [
    (("ext-gauss", "1+c,2-c,1-c"), "met 1 time"),
    (("ext-gauss", "1+c,2+x"), "expected an entry like"),
    (("ext-gauss", "1+c,1+c"), "once over and once under"),
    (("ext-gauss", "1+c,1-a"), "two different signs"),
    (("ext-gauss", "1+c,2+c,1-c,2-c"), "not planar"),
    (("gauss", "O1+U2"), "expected a signed Gauss code"),
    (("pd", "X[1,2,3]"), "4 arcs"),
    (("pd", "X[1,5,2,4] X[3,1,4,6] X[5,3,6,7]"), "each met twice"),
    (("pd", "hello"), "expected a PD code"),
    (("twisted", "[[0,1],[1,0]"), "nested list"),
    (("twisted", "[[0,1],[1,0],[1,-1]]"), "4 rows"),
    (("twisted", "[[0,1],[1,0],[1,-1],[1]]"), "sign row has 1 entries"),
    (("twisted", "[[0,1],[1,0],[1,1],[1,1]]"), "column 0: over/under"),
    (("twisted", "[[0,1],[1,0],[1,-1],[1,-1]]"), "column 0: the sign"),
    (("twisted", "[[0,1],[0,1],[1,-1],[1,1]]"), "column 0: its corresponding"),
    (("twisted", "[[1,0],[1,0],[1,-1],[1,1]]"), "numbers its columns"),
    (("twisted", "[[0,1],[1,0],[1.5,-1],[1,1]]"), "whole numbers"),
    (("twisted", "[[0,1,2,3],[2,3,0,1],[1,1,-1,-1],[1,1,1,1]]"), "not planar"),
])
def test_bad_codes_are_bad_input(cli, args, message):
    fmt, code = args
    r = cli("convert", "--from", fmt, "--to", "paper", code)
    assert r.code == 2 and message in r.err and "Traceback" not in r.err, r.err


def _other_paths(s, limit=6):
    """Paths of the dual graph from E_r's face to E_l's face other than the closing
    path, as closed_rope takes them."""
    g, start, goal = dual(s)
    out = []
    for edges in nx.all_simple_edge_paths(g, start, goal, cutoff=6):
        path, here = [], start
        for u, v, key in edges:
            data = g.edges[u, v, key]
            path.append((data["segment"], data["left"] == here))
            here = v if u == here else u
        if path != closing_path(s):
            out.append(path)
        if len(out) == limit:
            break
    return out


@SETTINGS
@given(st.integers(1, 7), st.integers(1, 10 ** 6))
def test_an_arc_above_the_rope_closes_it_whatever_its_path(n, seed):
    """A rope whose ends lie in different faces is closed by an arc above it: the
    closed rope is realizable with both ends in one face, and another path of the
    arc (over other strands) gives the same knot, as regina computes it."""
    s = random_state(n, seed).renumbered()
    if closable(s):
        assert closing_path(s) == [] and closed_rope(s) == s
        return
    c = closed_rope(s)
    assert is_realizable(c) and closable(c)
    base = s.canonical()   # the arc runs above the canonical form
    assert c.n == s.n + len(closing_path(base))
    assert closed_rope(s) == closed_rope(s.flipped()) == closed_rope(base, closing_path(base))
    want = str(closure(c).jones())
    for path in _other_paths(base):
        other = closed_rope(base, path)
        assert is_realizable(other) and closable(other)
        assert str(closure(other).jones()) == want, path
    # the same state seen from the other side is the same knot (knotasp's own state
    # sum, 2^n terms: for the smaller closures)
    if c.n <= 9:
        assert identify(s).candidates == identify(s.flipped()).candidates


def test_a_rope_whose_ends_lie_apart_is_closed_above_it(cli):
    s = knotasp.parse("E_l-C1+b-C2+a-C1+a-C2+b-E_r")
    assert not closable(s)
    r = cli("convert", "--from", "paper", "--to", "pd", s.notation())
    assert r.code == 0 and len(r.out.split()) == 3   # one crossing added
    assert regina.Link.fromPD(pd_tuples(s)).isClassical()
    assert cli("identify", "--state", s.notation()).out.splitlines()[0] == "unknot"


def mirror_jones(link):
    m = regina.Link(link)
    m.reflect()
    return str(m.jones())


@SETTINGS
@given(st.integers(1, 8), st.integers(1, 10 ** 6))
def test_dt_state_dt_is_the_same_knot(n, seed):
    s = random_state(n, seed).renumbered()
    if not closable(s):
        return
    dt = to_code(s, "dt")
    back = from_code(dt, "dt")
    ours = regina.Link.fromPD(pd_tuples(s)) if s.n else regina.ExampleLink.unknot()
    theirs = regina.Link.fromDT(dt)
    # a DT code fixes the knot up to its mirror image
    assert str(ours.jones()) in (str(theirs.jones()), mirror_jones(theirs))
    again = regina.Link.fromPD(pd_tuples(back)) if back.n else regina.ExampleLink.unknot()
    assert str(again.jones()) in (str(ours.jones()), mirror_jones(ours))


@pytest.mark.parametrize("name", ["overhand", "figure-eight", "stevedore"])
def test_every_cut_of_a_dt_code_is_the_same_knot(cli, name):
    """--cut K opens a DT code before passage K: every cut is a rope of the same knot
    (up to the mirror image a DT code leaves open), and a cut past the end is bad
    input."""
    s = knotasp.load(name).initial
    dt = to_code(s, "dt")
    want = identify(from_code(dt, "dt")).candidates
    for cut in range(2 * s.n):
        rope = from_code(dt, "dt", cut)
        assert is_realizable(rope) and closable(rope), cut   # both ends beside the cut
        assert identify(rope).candidates == want, cut
    r = cli("convert", "--from", "dt", "--to", "paper", dt, "--cut", str(2 * s.n))
    assert r.code == 2 and f"the dt code has {2 * s.n} arcs" in r.err


@pytest.mark.parametrize("dt, name", [("4 6 2", "3_1 left"), ("4 6 8 2", "4_1"),
                                      ("4 8 10 2 6", "5_2"), ("4 8 12 10 2 6", "6_1")])
def test_rolfsen_dt_codes_read_as_their_knots(dt, name):
    s = from_code(dt, "dt")
    got = regina.Link.fromPD(pd_tuples(s))
    assert str(reference(name).jones()) in (str(got.jones()), mirror_jones(got))


@pytest.mark.parametrize("code, message", [("4 6 3", "even numbers 2 to 6"),
                                           ("4 4 2", "each once"), ("4 x", "even numbers")])
def test_bad_dt_codes(cli, code, message):
    r = cli("convert", "--from", "dt", "--to", "paper", code)
    assert r.code == 2 and message in r.err


def test_codes_in_knot_files_and_the_state_api(cli, tmp_path):
    f = tmp_path / "k.yaml"
    f.write_text("initial: {format: pd, code: 'X[1,5,2,4] X[3,1,4,6] X[5,3,6,2]'}\n"
                 "goal: E_l-E_r\n")
    task = knotasp.load(f)
    assert task.initial.notation() == "E_l-C1-a-C2-b-C3-a-C1-b-C2-a-C3-b-E_r"
    assert knotasp.solve(task).horizon == 3
    f.write_text("initial: {format: ext-gauss, code: '1+c,2-c,1-c'}\ngoal: E_l-E_r\n")
    r = cli("show", f)
    assert r.code == 2 and "k.yaml:1" in r.err and "met 1 time" in r.err
    s = knotasp.State.from_code("1+a,2-a,3+a,1-a,2+a,3-a", "ext-gauss")
    assert s.to_code("paper") == "E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r"
    assert s.to_code("dt") == "4 6 2"


def test_show_takes_a_code_and_says_how_the_rope_closes(cli):
    r = cli("show", "--code", "dt", "4 6 2")
    assert r.code == 0 and "closure    by an arc in F1, the face of both ends" in r.out
    r = cli("show", "--state", "E_l-C1+b-C2+a-C1+a-C2+b-E_r", "--format", "json")
    assert r.json()["closure"] == "over" and r.json()["closure_over"] == ["L_{2a,1a}"]
    r = cli("show", "--state", "E_l-C1+b-C2+a-C1+a-C2+b-E_r")
    assert ("closure    by an arc above the whole rope from F3 (E_r) to F1 (E_l), over "
            "L_{2a,1a} (1 crossing added)") in r.out
    r = cli("show", "--code", "pd", "X[1,2,3]")
    assert r.code == 2 and "4 arcs" in r.err
