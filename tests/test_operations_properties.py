"""Property tests of the operation rules (hypothesis), on realizable states built by
random crossing operations from the straight rope, with a differential check against
the simple reference implementation in tests/reference.py."""

from functools import lru_cache

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import reference as ref
from knotasp import parse
from knotasp.rules.encoding import KINDS, Encoding
from knotasp.model.planarity import is_realizable
from knotasp.model.state import State
from knotasp.rules.successors import successors

ALL = Encoding(KINDS)
RAVEL_ARRANGE = Encoding(("raveling", "arranging"))
FIXED = st.sampled_from([(), ("left",), ("right",)])
SETTINGS = settings(max_examples=300, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


@lru_cache(maxsize=None)
def _succ(key, fixed, enc):
    state = State.from_tuples(key)
    return tuple(successors([state], enc, fixed)[0])


def succ(state, enc=ALL, fixed=()):
    """Successors of ``state`` exactly as given (cached by its literal walk)."""
    return _succ(tuple((p.crossing, p.sign, p.layer) for p in state.passages), fixed, enc)


@st.composite
def states(draw, max_ops=3):
    """A state reached from E_l-E_r by random crossing operations."""
    s = parse("E_l-E_r")
    for _ in range(draw(st.integers(0, max_ops))):
        moves = [m for m in succ(s, Encoding(("crossing",))) if m.target.n <= 4]
        if not moves:
            break
        s = moves[draw(st.integers(0, len(moves) - 1))].target
    return s


@pytest.mark.slow
@SETTINGS
@given(states(), FIXED)
def test_every_successor_is_realizable(s, fixed):
    for m in succ(s, ALL, fixed):
        assert is_realizable(m.target), (s, m)
        assert m.key == m.target.key() and m.n == m.target.n


@pytest.mark.slow
@SETTINGS
@given(states(), FIXED)
def test_crossing_operations_are_undone_by_raveling(s, fixed):
    moves = succ(s, Encoding(("crossing",)), fixed)
    # one clingo call for all the targets
    backs = successors([m.target for m in moves], Encoding(("raveling",)), fixed)
    for m, back in zip(moves, backs):
        assert (m.type, s.key()) in {(r.type, r.target.key()) for r in back}, (s, m)


@SETTINGS
@given(states())
def test_ao_iii_twice_gives_back_the_state(s):
    for m in succ(s, Encoding(("arranging",))):
        again = {r.target.key() for r in succ(m.target, Encoding(("arranging",)))}
        assert s.key() in again


@pytest.mark.slow
@SETTINGS
@given(states(), FIXED)
def test_raveling_lowers_and_crossing_raises_the_crossings(s, fixed):
    for m in succ(s, ALL, fixed):
        delta = {"raveling": -1, "arranging": 0, "crossing": 1}[m.kind]
        assert (m.target.n > s.n) - (m.target.n < s.n) == delta


@pytest.mark.slow
@SETTINGS
@given(states(), FIXED, st.permutations(range(1, 5)))
def test_renaming_or_flipping_does_not_change_successors(s, fixed, perm):
    renamed = State.from_tuples([(perm[p.crossing - 1], p.sign, p.layer) for p in s.passages])
    want = {(m.type, m.target.key()) for m in succ(s, ALL, fixed)}
    assert {(m.type, m.target.key()) for m in succ(renamed, ALL, fixed)} == want
    assert {(m.type, m.target.key()) for m in succ(s.flipped(), ALL, fixed)} == want


@SETTINGS
@given(states(), FIXED)
def test_raveling_and_arranging_agree_with_the_reference(s, fixed):
    got = {(m.type, m.target.key()) for m in succ(s, RAVEL_ARRANGE, fixed)}
    assert got == ref.raveling(s, fixed) | ref.arranging(s)


@pytest.mark.slow
@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(states(max_ops=1), FIXED)
def test_crossing_operations_agree_with_brute_force(s, fixed):
    got = {(m.type, m.target.key()) for m in succ(s, Encoding(("crossing",)), fixed)}
    assert got == ref.crossing(s, fixed)


@pytest.mark.parametrize("text", ["E_l-C1+a-C1+b-E_r", "E_l-C1-b-C2-a-C2-b-C1-a-E_r",
                                  "E_l-C1+a-C2+b-C1+b-C2+a-E_r"])
def test_crossing_operations_of_known_states_agree_with_brute_force(text):
    s = parse(text)
    got = {(m.type, m.target.key()) for m in succ(s, Encoding(("crossing",)))}
    assert got == ref.crossing(s)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(states(), FIXED)
def test_every_operation_has_a_crossing_region(s, fixed):
    """Every built-in operation names the segments a manipulator may grasp, each a
    segment of the state, with the roles of its type."""
    roles = {"I": {"before", "loop", "after", "twisted"},
             "II": {"upper", "lower", "upper_before", "upper_after", "lower_before",
                    "lower_after", "over", "under"},
             "III": {"top", "middle", "bottom"},
             "IV": {"tail", "behind", "crossed"}}
    names = set(s.segments())
    for m in successors([s], ALL, fixed, regions=True)[0]:
        assert m.region, m
        assert {g for _, g in m.region} <= names, (s, m)
        assert {r for r, _ in m.region} <= roles[m.type], (s, m)


@pytest.mark.slow
@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(states(), min_size=1, max_size=4), FIXED)
def test_model_read_from_text_is_the_model_read_through_symbols(batch, fixed):
    """successors() reads most shown atoms from their text (a regex) and the rest
    through clingo's Symbol API; both readers give the same moves, in one batch."""
    from unittest import mock

    import knotasp.rules.successors as successors_module

    def fields(result):
        return [[(m.name, m.type, m.kind, m.walk, m.term, m.region) for m in per]
                for per in result]

    by_text = successors(batch, ALL, fixed, regions=True)
    with mock.patch.object(successors_module, "_record", lambda *a: False):
        by_symbol = successors(batch, ALL, fixed, regions=True)
    assert fields(by_text) == fields(by_symbol)


# -- a search bounded by crossing counts: window.lp and the files it loads -------------
WINDOWS = st.tuples(st.integers(0, 6), st.integers(0, 6)).map(sorted)


@pytest.mark.slow
@SETTINGS
@given(states(), FIXED, WINDOWS)
def test_a_window_keeps_exactly_the_moves_within_it(s, fixed, window):
    """successors(window=) (window.lp, and only the operation files that can reach
    the window, bound.ops_for) gives the moves of the unbounded call whose result
    has a crossing count within the window: the same terms, the same results; and
    so does the call without window.lp where ops_for says that every result of the
    files it loads lies within the window."""
    from knotasp.rules.bound import ops_for
    lo, hi = window
    every = succ(s, ALL, fixed)
    want = sorted((m.term, m.key) for m in every if lo <= m.n <= hi)
    enc, test = ops_for(ALL, s.n, lo, hi)
    # the rules' window test, and without it where ops_for says it is not needed
    for asked in ([(lo, hi)], [(lo, hi)] if test else None):
        got = successors([s], enc, fixed, window=asked, names=False)[0]
        assert sorted((m.term, m.key) for m in got) == want, asked


def _one_step_of_a_generic_walk(name: str, extra: str, parts=()):
    """Solve plan/bound.lp's part ``bound`` (every walk of up to 4 crossings) with one
    operation of the built-in file ``name`` applied to it, the rules ``extra`` added
    and the program ``parts`` grounded too."""
    import clingo

    from knotasp.rules.control import control, ground
    ctl = control()
    Encoding(KINDS, ops=(name,)).add_to(ctl, plan=True)
    ctl.add("base", [], "max_len(8).\n" + extra)
    n = clingo.Number
    ground(ctl, [("base", []), ("bound", []), ("step", [n(0)]), ("trans", [n(1)]),
                 ("edit", [n(1)]), *[(p, []) for p in parts]])
    return ctl.solve()


def test_each_built_in_files_crossing_change_holds_for_every_walk():
    """plan/bound.lp's crossing_change(F,Lo,Hi) is a fact of the rules: over every
    walk of up to 4 crossings (the bound part's generic walks), no operation of file
    F changes the crossing count outside Lo..Hi, and some operation of F applies.
    Every built-in operation file has a range."""
    from knotasp.rules.bound import builtin_changes
    from knotasp.rules.encoding import _builtin_ops
    changes = builtin_changes()
    assert sorted(changes) == sorted(_builtin_ops())
    for name, (lo, hi) in changes.items():
        assert Encoding(KINDS, ops=(name,)).op_files() == (name,)
        outside = f":- size(1,N), len(0,M), {2 * lo} <= N-M, N-M <= {2 * hi}."
        assert _one_step_of_a_generic_walk(name, outside).unsatisfiable, name
        assert _one_step_of_a_generic_walk(name, "").satisfiable, name


@pytest.mark.slow
def test_each_built_in_files_writhe_change_holds_for_every_walk():
    """plan/bound.lp's writhe_change(F,W) is a fact of the rules: over every walk of
    up to 4 crossings (the bound part's generic walks, part writhe's split writhe),
    no operation of file F changes the split writhe by more than W, and some changes
    it by exactly W.  Every built-in operation file has a value."""
    from knotasp.rules.bound import builtin_writhe_changes
    from knotasp.rules.encoding import _builtin_ops
    changes = builtin_writhe_changes()
    assert sorted(changes) == sorted(_builtin_ops())
    for name, w in changes.items():
        more = f":- writhe_moved(W), W <= {w}."
        assert _one_step_of_a_generic_walk(name, more, ["writhe"]).unsatisfiable, name
        exactly = f":- not writhe_moved({w})."
        assert _one_step_of_a_generic_walk(name, exactly, ["writhe"]).satisfiable, name


def test_the_benchmarks_hand_transcription_of_the_rules_agrees_with_them():
    """bench/naive.py, the baseline of docs/bench.md's "beside the naive way", computes
    the same successors as the rule files (raveling and arranging, crossing, with and
    without a fixed end) on random states of up to 9 crossings."""
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))
    import naive
    naive.check(samples=20)
