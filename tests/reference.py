"""A deliberately simple reference implementation of the operations, for tests only.

Raveling and arranging follow docs/model.md section 3 word for word, using the faces that
the Python validator (networkx) computes.  Crossing operations are found by brute
force from their definition: every state S' obtained by inserting new passages into
S that is realizable and that a raveling operation of the same type takes back to S.
It is slow by design and shares no code with the ASP encodings.
"""

from __future__ import annotations

from itertools import combinations, product

from knotasp.model.planarity import faces, is_realizable
from knotasp.model.state import Passage, State


def _delete(s: State, crossings) -> State:
    return State(tuple(p for p in s.passages if p.crossing not in crossings)).renumbered()


def raveling(s: State, fixed=()) -> set:
    """(type, key of target) for every raveling operation."""
    out = set()
    ps = s.passages
    m = len(ps)
    for i in range(m - 1):
        if ps[i].crossing == ps[i + 1].crossing:
            out.add(("I", _delete(s, {ps[i].crossing}).key()))
    if m and "left" not in fixed:
        out.add(("IV", _delete(s, {ps[0].crossing}).key()))
    if m and "right" not in fixed:
        out.add(("IV", _delete(s, {ps[-1].crossing}).key()))
    for face in faces(s) if m else []:
        segs = [side.segment for side in face]
        if len(face) == 2 and segs[0] != segs[1] and all(0 < k < m for k in segs):
            ends = [{ps[k - 1].crossing, ps[k].crossing} for k in segs]
            if ends[0] == ends[1] and len(ends[0]) == 2:
                if any(ps[k - 1].layer == "a" and ps[k].layer == "a" for k in segs):
                    out.add(("II", _delete(s, ends[0]).key()))
    return out


def arranging(s: State) -> set:
    out = set()
    ps = s.passages
    m = len(ps)
    for face in faces(s) if m else []:
        segs = [side.segment for side in face]
        if len(face) != 3 or len(set(segs)) != 3 or not all(0 < k < m for k in segs):
            continue
        corners = {ps[k - 1].crossing for k in segs} | {ps[k].crossing for k in segs}
        layers = [(ps[k - 1].layer, ps[k].layer) for k in segs]
        if len(corners) == 3 and ("a", "a") in layers and ("b", "b") in layers:
            new = list(ps)
            for k in segs:
                new[k - 1], new[k] = new[k], new[k - 1]
            out.add(("III", State(tuple(new)).renumbered().key()))
    return out


def _insertions(s: State, extra: int):
    """Every walk with ``extra`` new crossings inserted into ``s``'s walk."""
    old = list(s.passages)
    m = len(old) + 2 * extra
    top = max((p.crossing for p in old), default=0)
    for spots in combinations(range(m), 2 * extra):
        # pair the new spots into crossings: the first spot pairs with one of the rest
        pairings = [[(spots[0], spots[1])]] if extra == 1 else [
            [(spots[0], spots[j]), tuple(x for x in spots[1:] if x != spots[j])]
            for j in (1, 2, 3)]
        for pairing in pairings:
            for signs in product("+-", repeat=extra):
                for layers in product("ab", repeat=extra):
                    walk: list = [None] * m
                    for c, ((a, b), g, l) in enumerate(zip(pairing, signs, layers)):
                        walk[a] = Passage(top + c + 1, g, l)
                        walk[b] = Passage(top + c + 1, g, "b" if l == "a" else "a")
                    it = iter(old)
                    walk = [w if w is not None else next(it) for w in walk]
                    yield State(tuple(walk))


def crossing(s: State, fixed=()) -> set:
    """(type, key of target) for every crossing operation, by brute force."""
    out = set()
    key = s.key()
    for extra, types in ((1, ("I", "IV")), (2, ("II",))):
        for t in _insertions(s, extra):
            if is_realizable(t) and any((ty, key) in raveling(t, fixed) for ty in types):
                for ty in types:
                    if (ty, key) in raveling(t, fixed):
                        out.add((ty, t.key()))
    return out


def raveling_network(s: State) -> set:
    """The keys of every state reachable from ``s`` by raveling and arranging
    operations (breadth-first; the benchmarks' "listing the network")."""
    seen, frontier = {s.key()}, [s.key()]
    while frontier:
        nxt = []
        for k in frontier:
            st = State.from_tuples(k)
            for _, t in raveling(st) | arranging(st):
                if t not in seen:
                    seen.add(t)
                    nxt.append(t)
        frontier = nxt
    return seen
