"""An orthogonal drawing of a state: every strand made of horizontal and vertical
pieces on a grid, so that every crossing is at a right angle.

The layout is spherogram's (``spherogram.links.orthogonal``: Tamassia's
bend-minimizing flow, as SnapPy draws links), made for the closed knot
(:func:`knotasp.model.closure.closed_rope`) with the face of the closing arc outside.  The
rope is then cut out of it: the closing arc's middle is left out, so E_r and E_l lie
on either side of the gap, in the face of both ends (with an arc above the rope, the
strands it passed over are whole again).  Only the projection is taken from
spherogram; which strand is over comes from the state, and
:func:`knotasp.drawing.layout.geometry` checks that the curve reads back as the state.

Optional: it needs the ``spherogram`` package (the ``draw`` extra); without it, or
when its drawing does not read back as the state, the drawing falls back to Tutte's
layout.
"""

from __future__ import annotations

from ..model.closure import closed_rope
from ..model.formats import pd_tuples
from ..model.state import State
from .curve import numpy_module

#: half the length of the straight piece drawn through a crossing (spherogram's grid
#: step is 10)
CHORD = 3.0


def available() -> bool:
    try:
        import spherogram.links.orthogonal  # noqa: F401
    except ImportError:
        return False
    return True


def _diagram(closed: State):
    """spherogram's orthogonal diagram of the closed knot, the face of edge M (the
    closing arc, from the last passage to the first) outside.

    spherogram picks from sets of its objects (hashed by their addresses) and at
    random in places; here those choices follow the order in which the objects were
    made, and the random ones a fixed seed, so that a state is drawn the same way in
    every run (docs/figures, and SVG files that do not change)."""
    import random

    import spherogram
    from spherogram.links import orthogonal as ortho

    pd = pd_tuples(closed)
    link = spherogram.Link([list(t) for t in pd])
    m = len(closed.passages)

    class Face(ortho.Face):
        def edge_of_intersection(self, other):
            for e in self.edges:   # the first common edge in this face's order
                if e in other.edges:
                    return (self.edges[e], other.edges[e])

    class Rep(ortho.OrthogonalRep):
        def add_edge(self, a, b, kind):
            e = super().add_edge(a, b, kind)
            self.__dict__.setdefault("made", []).append(e)
            return e

        def _build_faces(self):
            self.faces, seen = [], set()
            for e in self.made:
                for side in ((e, e.head), (e, e.tail)):
                    if side not in seen:
                        face = ortho.OrthogonalFace(self, side)
                        seen.update(face)
                        self.faces.append(face)

    class Diagram(ortho.OrthogonalLinkDiagram):
        def __init__(self, link):
            self.link = link = link.copy()
            list.__init__(self, [Face(link, F) for F in link.faces()])
            beside = [F for F in self
                      if any(pd[cs.crossing.label][cs.strand_index] == m for cs in F)]
            max(beside or self, key=len).exterior = True
            self.face_network = self.flow_networkx()
            self.bend()
            self.orient_edges()
            self.edges = sum([F for F in self], [])
            self.repair_components()

        def orthogonal_rep(self):
            spec = [[(e.crossing, e.opposite().crossing) for e in self.edges
                     if self.orientations[e] == d] for d in ("right", "up")]
            return Rep(*spec)

    saved = ortho.random
    ortho.random = random.Random(0)   # its choice of a dummy edge's direction
    try:
        diagram = Diagram(link)
        data = diagram.plink_data()
    finally:
        ortho.random = saved
    return data, sorted(closed.positions())


def _walk(verts, arrows, crossings, labels):
    """The closed curve as a list of points in walk order, with the crossing
    passages met on it: ``(point, None)`` for a corner, ``((x, y), (crossing,
    over?))`` for a passage."""
    np = numpy_module("drawing a state")
    nxt = {a: (i, b) for i, (a, b) in enumerate(arrows)}
    on_arrow: dict = {}
    for under, over, _, label in crossings:
        c = labels[label]
        for arrow, is_over in ((under, False), (over, True)):
            on_arrow.setdefault(arrow, []).append((c, is_over, under, over))
    out = []
    start = arrows[0][0]
    v = start
    for _ in range(len(arrows)):
        i, w = nxt[v]
        p = np.array(verts[v], float)
        out.append((tuple(p), None))
        meets = []
        for c, is_over, under, over in on_arrow.get(i, []):
            a, b = verts[arrows[under][0]], verts[arrows[under][1]]
            e, f = verts[arrows[over][0]], verts[arrows[over][1]]
            x = _intersection(np, a, b, e, f)
            meets.append((float(np.linalg.norm(x - p)), tuple(x), (c, is_over)))
        out.extend((x, tag) for _, x, tag in sorted(meets))
        v = w
        if v == start:
            break
    return out


def _intersection(np, a, b, e, f):
    a, b, e, f = (np.array(z, float) for z in (a, b, e, f))
    d1, d2 = b - a, f - e
    den = d1[0] * d2[1] - d1[1] * d2[0]
    t = ((e - a)[0] * d2[1] - (e - a)[1] * d2[0]) / den
    return a + t * d1


def polyline(state: State):
    """The rope of ``state`` as points (x, y, z) with flags for the points that must
    stay where they are (the crossing chords), from E_l to E_r, and each crossing's
    point; None when spherogram is missing or its drawing does not fit the state."""
    if state.n == 0 or not available():
        return None
    np = numpy_module("drawing a state")
    closed = closed_rope(state)
    try:
        (verts, arrows, crossings), labels = _diagram(closed)
    except Exception:   # spherogram's own failure: fall back to Tutte's layout
        return None
    walk = _walk(verts, arrows, crossings, labels)
    want = [(p.crossing, p.layer == "a") for p in closed.passages]
    # align the curve with the walk: a rotation, run either way
    for seq in (walk, walk[::-1]):
        tags = [t for _, t in seq if t is not None]
        shift = next((s for s in range(len(tags)) if tags[s:] + tags[:s] == want), None)
        if shift is not None:
            walk = seq
            break
    else:
        return None
    # index of each passage of the closed walk in ``walk``
    at = [i for i, (_, t) in enumerate(walk) if t is not None]
    at = at[shift:] + at[:shift]
    n0 = max(p.crossing for p in state.passages)
    last = max(i for i, p in enumerate(closed.passages) if p.crossing <= n0)
    # the closing stretch: from the last passage of the state to the first, the
    # arc's own passages (over the strands it met) in between
    pts = [np.array(p) for p, _ in walk]
    n = len(walk)

    def path(i, j):
        """Points of the curve from walk index i to j, forward, cyclically."""
        out = [pts[i]]
        while i != j:
            i = (i + 1) % n
            out.append(pts[i])
        return out

    def cut(points, f):
        """The point at fraction f of the polyline's length, and the index of the
        piece it lies on."""
        lengths = [float(np.linalg.norm(b - a)) for a, b in zip(points, points[1:])]
        goal = f * sum(lengths)
        for k, seg in enumerate(lengths):
            if goal <= seg and seg > 0:
                return points[k] + (points[k + 1] - points[k]) * (goal / seg), k
            goal -= seg
        return points[-1], len(points) - 2

    end_r_from, end_l_to = at[last], at[0]
    if last == len(closed.passages) - 1:    # closed in the face of both ends
        stretch = path(end_r_from, end_l_to)
        e_r, kr = cut(stretch, 1 / 3)
        e_l, kl = cut(stretch, 2 / 3)
        before_r, after_l = stretch[1:kr + 1], stretch[kl + 1:-1]
    else:
        first_new, last_new = at[last + 1], at[-1]
        s_r, s_l = path(end_r_from, first_new), path(last_new, end_l_to)
        e_r, kr = cut(s_r, 0.5)
        e_l, kl = cut(s_l, 0.5)
        before_r, after_l = s_r[1:kr + 1], s_l[kl + 1:-1]
    # the rope: E_l, on to the first passage, every passage to the state's last, E_r
    out, keep, crossing_at = [(*e_l, 0.0)], [True], {}
    out += [(*p, 0.0) for p in after_l]
    keep += [False] * len(after_l)
    body = path(end_l_to, end_r_from)
    for k, p in enumerate(body):
        tag = walk[(end_l_to + k) % n][1]
        if tag is None or tag[0] > n0:   # a corner, or a strand the arc passed over
            out.append((*p, 0.0))
            keep.append(False)
            continue
        c, is_over = tag
        q = body[k + 1] if k + 1 < len(body) else p
        r = body[k - 1] if k else p
        d = q - r
        d = d / (np.linalg.norm(d) or 1.0)
        z = 1.0 if is_over else -1.0
        out += [(*(p - CHORD * d), z), (*(p + CHORD * d), z)]
        keep += [True, True]
        crossing_at[c] = tuple(float(x) for x in p)
    out += [(*p, 0.0) for p in before_r]
    keep += [False] * len(before_r)
    out.append((*e_r, 0.0))
    keep.append(True)
    arr = np.array(out, float)
    # a unit box (which way up reads back as the state, layout.geometry tries)
    lo, hi = arr[:, :2].min(axis=0), arr[:, :2].max(axis=0)
    scale = float(max(hi - lo)) or 1.0
    arr[:, :2] = (arr[:, :2] - lo) / scale
    crossing_at = {c: tuple((np.array(xy) - lo) / scale) for c, xy in crossing_at.items()}
    return arr, np.array(keep), crossing_at
