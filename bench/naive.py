"""The naive way, as fast as plain Python gets: the operations of the rule files
written out by hand, for the benchmarks' baselines only.

    python bench/naive.py --check       # compare with knotasp's successors
    python bench/naive.py STATE         # list STATE's raveling + arranging network

The product computes every operation from encodings/ (one source of truth); this file
is a second, independent transcription of the same rules, in the style of
tests/reference.py but without networkx: a walk is a tuple of ``(crossing, sign,
layer)`` triples, a dart an int (``2K`` segment K forwards, ``2K+1`` backwards), and
the face relation ``next`` is a dict built from state.lp's eight rules per crossing.
Its purpose is to measure what the work costs with no solver at all:

* :func:`listing`, the naive network listing: every state reachable by raveling and
  arranging operations, breadth first;
* :func:`bidirectional`, the fewest transitions by the same search as knotasp's
  explicit search (knotasp/search/explicit.py): a forward ball of raveling and
  arranging operations, a backward ball of their inverses (crossing and arranging),
  plan lengths tried from the crossing-count bound up, both balls pruned by the same
  crossing-count window, each state's successors computed once.

``--check`` compares :func:`moves` with ``knotasp.rules.successors`` on random states
(the sets of (type, target key) must be equal); the benchmarks run it first.
"""

from __future__ import annotations

import argparse
import sys
from collections import defaultdict
from pathlib import Path

from knotasp.model.state import walk_key

FORWARD, BACKWARD = 0, 1


def _cross(walk):
    """{crossing: (over position, under position, sign)}, positions from 1."""
    first: dict = {}
    out = {}
    for p, (c, g, layer) in enumerate(walk, 1):
        if c in first:
            q = first.pop(c)
            out[c] = (q, p, g) if walk[q - 1][2] == "a" else (p, q, g)
        else:
            first[c] = p
    return out


def _next(walk, cross):
    """The face relation next(t,D,E) of state.lp, darts as ints (2K forwards, 2K+1
    backwards): the dart after D on the face on D's left."""
    m = len(walk)
    nx = {2 * m: 2 * m + 1, 1: 0}
    for o, u, g in cross.values():
        if g == "-":
            nx[2 * u + 1] = 2 * o
            nx[2 * (o - 1)] = 2 * u
            nx[2 * (u - 1)] = 2 * (o - 1) + 1
            nx[2 * o + 1] = 2 * (u - 1) + 1
        else:
            nx[2 * (u - 1)] = 2 * o
            nx[2 * (o - 1)] = 2 * (u - 1) + 1
            nx[2 * u + 1] = 2 * (o - 1) + 1
            nx[2 * o + 1] = 2 * u
    return nx


def _faces(nx, m):
    """The faces, each the list of its darts in order."""
    seen = set()
    out = []
    for d in range(2 * m + 2):
        if d in seen:
            continue
        face = []
        while d not in seen:
            seen.add(d)
            face.append(d)
            d = nx[d]
        out.append(face)
    return out


def _edit(walk, top, dels=(), swaps=(), ins=None):
    """The renumbered key of ``walk`` after an edit (effects.lp): crossings ``dels``
    deleted, the passages at K and K+1 swapped for K in ``swaps``, and ``ins``
    {segment K: [(rank, new crossing index, layer, sign)]} put into segment K."""
    w = list(walk)
    for k in swaps:
        w[k - 1], w[k] = w[k], w[k - 1]
    out = []
    if ins and 0 in ins:
        out.extend((top + y, g, lay) for _, y, lay, g in sorted(ins[0]))
    for k, p in enumerate(w, 1):
        if p[0] not in dels:
            out.append(p)
        if ins and k in ins:
            out.extend((top + y, g, lay) for _, y, lay, g in sorted(ins[k]))
    return walk_key(out)


PTYPE = {1: "-", -1: "+"}
FLIP = {"a": "b", "b": "a"}


def moves(walk, kinds=("raveling", "arranging"), fixed=(), most=None):
    """{(type, target key)} of every operation of ``kinds`` on the layered walk; with
    ``most``, only the crossing operations whose result has at most ``most``
    crossings (as window.lp asks)."""
    m = len(walk)
    cross = _cross(walk)
    nx = _next(walk, cross)
    out = set()
    layer = [None] + [p[2] for p in walk]
    at = [None] + [p[0] for p in walk]

    def loop(k):
        return 0 < k < m and at[k] == at[k + 1]

    def above(k):
        return 0 < k < m and layer[k] == "a" and layer[k + 1] == "a"

    def below(k):
        return 0 < k < m and layer[k] == "b" and layer[k + 1] == "b"

    if "raveling" in kinds and m:
        for k in range(1, m):                                   # RO_I
            if at[k] == at[k + 1]:
                out.add(("I", _edit(walk, 0, {at[k]})))
        if "left" not in fixed:                                 # RO_IV
            out.add(("IV", _edit(walk, 0, {at[1]})))
        if "right" not in fixed:
            out.add(("IV", _edit(walk, 0, {at[m]})))
        for d, e in nx.items():                                 # RO_II: a bigon
            k1, k2 = d >> 1, e >> 1
            if k1 < k2 and nx.get(e) == d and not loop(k1) and (above(k1) or above(k2)):
                out.add(("II", _edit(walk, 0, {at[k1], at[k1 + 1]})))
    if "arranging" in kinds and m:
        for d, e in nx.items():                                 # AO_III: a triangle
            f = nx[e]
            k1, k2, k3 = d >> 1, e >> 1, f >> 1
            if (nx[f] == d and k1 < k2 and k1 < k3 and k2 != k3
                    and not (loop(k1) or loop(k2) or loop(k3))
                    and (above(k1) or above(k2) or above(k3))
                    and (below(k1) or below(k2) or below(k3))):
                out.add(("III", _edit(walk, 0, swaps=(k1, k2, k3))))
    if "crossing" in kinds and (most is None or m // 2 + 1 <= most):
        out |= _crossing(walk, m, nx, fixed, most is None or m // 2 + 2 <= most)
    return out


def _crossing(walk, m, nx, fixed, two=True):
    """CO_I, CO_IV and CO_II (cross_i.lp, cross_iv.lp, cross_ii.lp)."""
    top = max((p[0] for p in walk), default=0)
    out = set()
    face_of = {}
    faces = _faces(nx, m)
    for i, f in enumerate(faces):
        for d in f:
            face_of[d] = i
    for k in range(m + 1):                                      # CO_I
        for g in "+-":
            for lay in "ab":
                out.add(("I", _edit(walk, top, ins={k: [(1, 1, lay, g), (2, 1, FLIP[lay], g)]})))
    ends = []
    if "left" not in fixed:
        ends.append(("left", 1, -1))                            # d(0,b), S = -1
    if "right" not in fixed:
        ends.append(("right", 2 * m, 1))                        # d(M,f), S = 1
    for end, dart, s in ends:                                   # CO_IV
        for d in faces[face_of[dart]]:
            k, x = d >> 1, (1 if d & 1 == 0 else -1)
            for lt, a in (("a", 1), ("b", -1)):
                g = PTYPE[s * a * x]
                ins: dict = defaultdict(list)
                if end == "left":
                    ins[0].append((1, 1, lt, g))
                    if k == 0:
                        ins[0].append((2, 1, FLIP[lt], g))
                    else:
                        ins[k].append((1, 1, FLIP[lt], g))
                else:
                    if k == m:
                        ins[m].append((2, 1, lt, g))
                    else:
                        ins[m].append((1, 1, lt, g))
                    ins[k].append((1, 1, FLIP[lt], g))
                out.add(("IV", _edit(walk, top, ins=ins)))
    for f in faces if two else ():                              # CO_II
        for d1 in f:
            for d2 in f:
                for ins in _co_ii(d1, d2):
                    out.add(("II", _edit(walk, top, ins=ins)))
    return out


def _co_ii(d1, d2):
    """The insertions of CO_II for darts D1 (above) and D2 of one face."""
    k1, x1 = d1 >> 1, d1 & 1          # x = 0 forwards, 1 backwards
    k2, x2 = d2 >> 1, d2 & 1
    s1, s2 = (1, -1)[x1], (1, -1)[x2]
    rank = ((1, 2), (2, 1))            # rank(f,1,2). rank(b,2,1).
    if d1 == d2:
        sign = {1: {1: -1, 2: 1}, 2: {1: 1, 2: -1}}
        fold = ((1, 2, 0), (2, 1, 0), (3, 1, 1), (4, 2, 1))   # (rank, new, part)
        lays = {1: ("a", "b"), 2: ("b", "a")}
        for v in (1, 2):
            yield {k1: [((r if x1 == 0 else 5 - r), y, lays[v][w], PTYPE[sign[v][y]])
                        for r, y, w in fold]}
        return
    g1, g2 = PTYPE[s1 * s2], PTYPE[-s1 * s2]
    r1, q1 = rank[x1]
    r2, q2 = rank[x2]
    if k1 != k2:
        yield {k1: [(r1, 1, "a", g1), (q1, 2, "a", g2)],
               k2: [(r2, 2, "b", g2), (q2, 1, "b", g1)]}
        return
    for v in (1, 2):
        o1, o2 = 2 * (v - 1), 2 * (2 - v)
        yield {k1: [(r1 + o1, 1, "a", g1), (q1 + o1, 2, "a", g2),
                    (r2 + o2, 2, "b", g2), (q2 + o2, 1, "b", g1)]}


def listing(walk, cap: int | None = None) -> int:
    """The number of states of ``walk``'s raveling + arranging network, listed
    breadth first (stopped once more than ``cap`` are found)."""
    start = walk_key(walk)
    seen, frontier = {start}, [start]
    while frontier and (cap is None or len(seen) <= cap):
        nxt = []
        for k in frontier:
            for _, t in moves(k):
                if t not in seen:
                    seen.add(t)
                    nxt.append(t)
        frontier = nxt
    return len(seen)


#: the most crossings one transition changes (RO_II and CO_II: two)
STEP = 2


def bidirectional(initial, goal, kinds=("raveling", "arranging"), limit=60):
    """(N_t, states expanded): the fewest transitions from ``initial`` to ``goal``
    (walks), by the explicit search's method: for each plan length L from the
    crossing-count bound up, a forward ball (``kinds``) and a backward ball (their
    inverses) whose depths add up to L, the cheaper one grown first (frontier states
    not expanded yet times the successors per state so far), a state at depth d kept
    only if its crossing count is within STEP x (L - d) of the other end's; a plan of L
    exists iff the balls meet.  Each state's successors are computed once per side
    (a state's crossing successors with the widest window asked so far)."""
    inverse = {"raveling": "crossing", "crossing": "raveling", "arranging": "arranging"}
    back = tuple(sorted({inverse[k] for k in kinds}))
    a, b = walk_key(initial), walk_key(goal)
    na, nb = len(a) // 2, len(b) // 2
    most = max(na, nb)
    sides = [(kinds, {}, [0, 0]), (back, {}, [0, 0])]   # kinds, key -> (hi, succ), work

    def successors(side, key, hi):
        ks, cache, w = sides[side]
        got = cache.get(key)
        if got is None or got[0] < hi:
            found = [t for _, t in moves(key, ks, most=hi)]
            cache[key] = got = (hi, found)
            w[0] += 1
            w[1] += len(found)
        return got[1]

    def cost(side, frontier, hi):
        _, cache, w = sides[side]
        todo = sum(1 for k in frontier if k not in cache or cache[k][0] < hi)
        return todo * (w[1] / w[0] if w[0] else 1000.0)

    for length in range(-(-abs(na - nb) // STEP), limit + 1):
        balls = [({a: 0}, [a], nb), ({b: 0}, [b], na)]
        depths = [0, 0]
        while depths[0] + depths[1] < length:
            windows = []
            for side in (0, 1):
                other = balls[side][2]
                remaining = length - depths[side] - 1
                windows.append((max(0, other - STEP * remaining),
                                min(most, other + STEP * remaining)))
            side = 0 if cost(0, balls[0][1], windows[0][1]) <= cost(
                1, balls[1][1], windows[1][1]) else 1
            seen, frontier, _ = balls[side]
            lo, hi = windows[side]
            d = depths[side] = depths[side] + 1
            nxt = []
            for k in frontier:
                for t in successors(side, k, hi):
                    if t not in seen and lo <= len(t) // 2 <= hi:
                        seen[t] = d
                        nxt.append(t)
            balls[side] = (seen, nxt, balls[side][2])
        fa, fb = balls[0][0], balls[1][0]
        if any(fb.get(k) == depths[1] for k, d in fa.items() if d == depths[0]):
            return length, sides[0][2][0] + sides[1][2][0]
    return None, sides[0][2][0] + sides[1][2][0]


def check(samples: int = 40) -> None:
    """Assert :func:`moves` equals knotasp's successors on random states."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import random

    from network_bench import random_state

    from knotasp.rules.encoding import Encoding
    from knotasp.rules.successors import successors
    rng = random.Random(7)
    states = [random_state(rng.randint(0, 9), rng.randint(1, 10 ** 6)) for _ in range(samples)]
    for kinds in (("raveling", "arranging"), ("crossing",)):
        for fixed in ((), ("left",)):
            got = successors(states, Encoding(kinds), fixed=fixed, names=False)
            for s, ms in zip(states, got):
                want = {(m.type, m.target.key()) for m in ms}
                mine = moves(tuple(s.passages), kinds, fixed)
                assert mine == want, (s.notation(), kinds, fixed, mine ^ want)
    print(f"naive moves agree with knotasp's on {samples} random states")


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("state", nargs="?")
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    if a.check:
        check()
    if a.state:
        from knotasp import parse
        print(listing(tuple(parse(a.state).passages)))
