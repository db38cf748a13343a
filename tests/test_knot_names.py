"""Names of knots that are right, or an honest "one of these": composites always
considered, the sum bound on the closure's crossings, no knot of more crossings than
a diagram of it, KnotInfo's names past the shipped table, DT codes of composites, and
one chirality vocabulary.  Checked on KnotInfo's own codes scrambled by regina's
Reidemeister moves, in both chiralities, composites and knots of 11 crossings."""

from __future__ import annotations

import random

import pytest

from knotasp import load, loads
from knotasp.errors import KnotaspInputError
from knotasp.model.formats import from_code
from knotasp.model.knot_names import identify, names_meant, openings, parse_knot
from knotasp.model.state import Passage, State

regina = pytest.importorskip("regina")
pytest.importorskip("database_knotinfo")


def _knotinfo(name: str) -> str:
    from database_knotinfo import link_list
    return next(k["pd_notation"] for k in link_list() if k["name"] == name)


def _link(name: str):
    """regina's link of a KnotInfo knot, ``K mirror`` reflected, summands composed."""
    if "#" in name:
        parts = [_link(p.strip()) for p in name.split("#")]
        for p in parts[1:]:
            parts[0].composeWith(p)
        return parts[0]
    base, _, word = name.partition(" ")
    link = regina.Link.fromPD(eval(_knotinfo(base)))
    if word == "mirror":
        link.reflect()
    return link


def _scrambled(link, rng: random.Random, extra: int):
    """The link with ``extra`` more crossings or so, by regina's random R1, R2 and R3
    moves: the same knot in another diagram."""
    link = regina.Link(link)
    target = link.size() + extra
    for _ in range(400):
        if link.size() >= target:
            break
        kind = rng.random()
        n = link.size()
        if kind < 0.35:
            s = link.strand(rng.randrange(2 * n)) if n else regina.StrandRef()
            link.r1(s, rng.choice((0, 1)), rng.choice((1, -1)))
        elif kind < 0.75 and n:
            a = link.strand(rng.randrange(2 * n))
            b = link.strand(rng.randrange(2 * n))
            link.r2(a, rng.choice((0, 1)), b, rng.choice((0, 1)))
        elif n:
            link.r3(link.crossing(rng.randrange(n)), rng.choice((0, 1)))
    return link


def _state(link) -> State:
    return from_code(str([tuple(c) for c in link.pdData()]), "pd")


#: knots whose polynomials other knots share, knots past the table, and composites
SAMPLE = ["3_1", "5_1", "6_2", "8_8", "8_16", "9_42", "10_132", "11n_37", "11a_175",
          "3_1 # 4_1", "3_1 # 3_1", "4_1 # 5_2",
          # 13 crossings: Jones polynomials that KnotInfo writes with /t terms
          "13n_2041", "13a_4305", "12n_242", "13a_1"]


@pytest.mark.parametrize("name", SAMPLE)
@pytest.mark.parametrize("mirrored", [False, True])
def test_scrambled_knotinfo_codes_are_named_right_or_listed(name, mirrored):
    """Never a wrong name: the knot's own name is the one given, or among those
    listed when the invariants cannot tell (or a knot past the tables may fit)."""
    from knotasp.model.knot_names import mirror_name
    rng = random.Random(f"{name}{mirrored}")
    link = _link(name)
    if mirrored:
        link.reflect()
    want = names_meant(name).pop()
    if mirrored:
        want = mirror_name(want)
    for extra in (0, 2, 3):
        s = _state(_scrambled(link, rng, extra))
        r = identify(s)
        assert want in r.candidates, (name, mirrored, extra, r.candidates)
        assert r.knot in (None, want), (name, mirrored, extra, r.knot)


def test_a_composite_is_never_hidden_behind_a_prime():
    """4_1 # 5_2 shares Jones, Alexander and HOMFLY polynomials with 9_12: both are
    listed, and neither is chosen."""
    fig8, double = load("figure-eight").initial, load("double-overhand").initial
    top = fig8.n
    walk = [*fig8.passages, *(Passage(p.crossing + top, p.sign, p.layer)
                              for p in double.passages)]
    r = identify(State(tuple(walk)).renumbered())
    assert r.knot is None and "4_1 # 5_2 mirror" in r.candidates and \
        "9_12 mirror" in r.candidates
    code = "U2+O1+U4-O3-U1+O2+U3-O4-O7+U5+O8+U6+O5+U7+O9+U8+O6+U9+"
    r = identify(from_code(code, "gauss"))
    assert r.knot is None and set(r.candidates) >= {"9_12", "4_1 # 5_2"}


def test_the_sum_search_is_bounded_by_the_closure_s_crossings():
    s = "E_l-C1-b-C2-a-C3+b-C4+a-C2-b-C1-a-C4+b-C3+a-C5+a-C6+b-C5+b-C6+a-E_r"
    from knotasp import parse
    r = identify(parse(s))
    assert r.crossings == 7 and r.knot == "3_1 left # 4_1"


def test_no_knot_of_more_crossings_than_the_diagram():
    r = identify(from_code(_knotinfo("5_1"), "pd"))
    assert r.knot == "5_1" and not any("10_132" in c for c in r.candidates)


def test_past_the_shipped_table_knotinfo_names_the_knot():
    """11n_37 had been named 10_155 alone: now both are listed."""
    r = identify(from_code(_knotinfo("11n_37"), "pd"))
    assert r.knot is None and set(r.candidates) == {"10_155", "11n_37"}
    # 11a_175 had been named 3_1 right # 8_16 alone, which has its polynomials
    r = identify(from_code(_knotinfo("11a_175"), "pd"))
    assert r.knot is None and set(r.candidates) == {"11a_175", "3_1 right # 8_16"}
    r = identify(from_code(_knotinfo("11a_3"), "pd"))
    assert r.knot == "11a_3"


def test_identify_reads_only_the_determinants_that_divide_the_knots(monkeypatch):
    """The second table is filed by determinant: naming 13a_1 (determinant 341 = 11 x
    31) reads the members of 1, 11, 31 and 341 and no other, and a name of the second
    table is found by its determinant too."""
    from knotasp.model import knot_names as kn
    read = []
    real = kn._member
    monkeypatch.setattr(kn, "_member", lambda name: read.append(name) or real(name))
    kn.knotinfo_of_determinant.cache_clear()
    state = from_code(_knotinfo("13a_1"), "pd")
    kn.knotinfo_of_determinant.cache_clear()
    read.clear()
    r = identify(state)
    assert r.knot == "13a_1"
    dets = sorted(int(m[4:-5]) for m in read if m.startswith("det/"))
    assert dets == [1, 11, 31, 341], read
    assert kn.determinant(kn.knotinfo_entry("13a_1")) == 341
    assert kn.knotinfo_entry("13a_99999") is None


def test_dt_codes_of_composites_list_every_knot(cli):
    r = cli("identify", "--code", "dt", "4 6 2 10 12 8")
    assert r.code == 0 and r.out.startswith("the DT code can be any of: ")
    for name in ("3_1 left # 3_1 left", "3_1 left # 3_1 right", "3_1 right # 3_1 right"):
        assert name in r.out
    r = cli("identify", "--code", "dt", "4 6 2")
    assert r.out.splitlines()[0] in ("3_1 left", "3_1 right")


# -- one chirality vocabulary ------------------------------------------------------------

def test_the_chirality_words():
    assert names_meant("3_1") == {"3_1 right"} == names_meant("3_1 right")
    assert names_meant("3_1 mirror") == {"3_1 left"} == names_meant("3_1 left")
    assert names_meant("3_1 any") == {"3_1 left", "3_1 right"}
    assert names_meant("5_2") == {"5_2"} and names_meant("5_2 mirror") == {"5_2 mirror"}
    assert names_meant("3_1 left # 3_1 any") == {"3_1 left # 3_1 left",
                                                 "3_1 left # 3_1 right"}
    for bad, why in (("4_1 left", "amphichiral"), ("4_1 mirror", "amphichiral"),
                     ("5_2 left", "trefoils only"), ("3_1*", "unknown knot"),
                     ("3_1 sideways", "unknown knot")):
        with pytest.raises(KnotaspInputError, match=why):
            parse_knot(bad)


def test_a_knot_file_and_a_goal_mean_the_same_by_a_bare_name(cli, tmp_path):
    """A bare 3_1 is KnotInfo's trefoil, the right-handed one, both as a file's
    knot: and as --goal-knot; 3_1 any is either, with no warning."""
    left = load("overhand").initial.notation()
    f = tmp_path / "k.yaml"
    f.write_text(f"initial: {left}\ngoal: E_l-E_r\nknot: 3_1 any\n")
    assert loads(f.read_text(), str(f)).warnings == []
    f.write_text(f"initial: {left}\ngoal: E_l-E_r\nknot: 3_1\n")
    assert "closure is 3_1 left" in loads(f.read_text(), str(f)).warnings[0]
    assert all(identify(s).knot == "3_1 right" for s in openings("3_1"))
    r = cli("solve", "straight", "--goal-knot", "4_1 left", "-q")
    assert r.code == 2 and "amphichiral" in r.err


def test_knotinfo_s_polynomials_with_negative_powers_written_as_division():
    from knotasp.model.invariants import parse_laurent
    assert parse_laurent("9 + 2/t^2 - 5/t - 12*t") == {-2: 2, -1: -5, 0: 9, 1: -12}
    assert parse_laurent("t^(-2)-t^(-1)+ 1-t+ t^2") == {-2: 1, -1: -1, 0: 1, 1: -1, 2: 1}
    assert parse_laurent("47 + t^(-8) - 4/t^7") == {0: 47, -8: 1, -7: -4}
    for bad in ("", "x", "1 +", "t^", "3 4", "~~1", "2/x"):
        with pytest.raises(ValueError):
            parse_laurent(bad)


def test_the_shipped_tables_are_knotinfo_s_polynomials():
    """Every knot of both shipped tables has KnotInfo's Jones and Alexander
    polynomials as read now, and (for a seeded sample) as KnotInfo's text evaluates,
    read by Python's own parser, at four points."""
    from fractions import Fraction

    from database_knotinfo import link_list

    from knotasp.model.invariants import alexander_normal, evaluate, evaluate_text, parse_laurent
    from knotasp.model.knot_names import knotinfo_knots, polynomial, table
    theirs = {k["name"]: k for k in link_list()}
    shipped = [*table()["knots"], *knotinfo_knots()]
    assert len(shipped) > 12900 and {k["crossings"] for k in shipped} == set(range(14)) - {1, 2}
    rng = random.Random(13)
    for k in shipped:
        ki = theirs[k["name"]]
        jones, alexander = polynomial(k, "jones"), polynomial(k, "alexander")
        assert jones == parse_laurent(ki["jones_polynomial"]), k["name"]
        assert alexander == alexander_normal(parse_laurent(ki["alexander_polynomial"]))
        if rng.random() < 0.05 or k["name"] in ("13n_2041", "13a_4305"):
            for t in (Fraction(2), Fraction(-1, 3)):
                assert evaluate(jones, t) == evaluate_text(ki["jones_polynomial"], t)


def test_the_knots_of_11_to_13_crossings_are_shipped():
    """The 12,716 knots of 11 to 13 crossings load from their shipped table, without
    KnotInfo's package (whose tables take seconds to load; bench/identify_bench.py)."""
    import subprocess
    import sys
    code = ("import sys; sys.modules['database_knotinfo'] = None; "
            "from knotasp.model.knot_names import knotinfo_knots, parse_knot; "
            "n = len(knotinfo_knots()); parse_knot('13n_2041'); print(n)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.split()
    assert int(out[0]) == 12716
