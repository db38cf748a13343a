"""A state's geometry: the rope as a curve of 3-D points whose projection is the
state's diagram.

With spherogram installed (the ``draw`` extra), the rope is first drawn on a grid by
its orthogonal layout (:mod:`knotasp.drawing.orthogonal`): every crossing a right angle.
Where that is not available, or does not read back as the state (the check below),
the layout is Tutte's:

1. The diagram is the planar embedding of the state's rotation system
   (:func:`knotasp.model.planarity.embedding`: crossings, the two ends, and two vertices
   on every segment).
2. The outer face is the face of both ends when they share one, else the face of
   E_l (it is made the largest face, which networkx keeps outside), and the other
   faces are triangulated (:func:`networkx.algorithms.planar_drawing.triangulate_embedding`).
3. Tutte's barycentric embedding: the outer face on a circle, every other vertex at
   the mean of its neighbours (one linear solve).  A planar straight-line drawing
   of the triangulated diagram, so every rotation is the state's.
4. The rope runs through the vertices in walk order; at each crossing both strands
   cut the corner on the rays to their neighbours, so they cross transversally in a
   proper intersection near the vertex, the over strand at height 1 and the under
   strand at height -1 (0 elsewhere).  The polyline is then rounded by corner
   cutting (Chaikin), as far as the result still reads back as the same state.

The result is checked: :func:`knotasp.drawing.curve.state_from_curve` of the curve must be
the state itself, in the same numbering, orientation and layers; a drawing that
fails the check is an internal error, never a wrong picture.
"""

from __future__ import annotations

from dataclasses import dataclass

import networkx as nx

from ..errors import KnotaspError
from ..model.planarity import embedding, faces
from ..model.state import State
from .curve import numpy_module

#: corner-cutting rounds applied to the rope (each doubles the points)
SMOOTHING = 3
#: vertices added on every segment, between the two of planarity.embedding
EXTRA = 2
#: where the guide points before and after a crossing lie, in chord half-lengths
GUIDE = 1.8
#: the smallest angle, in degrees, at which the two strands of a crossing are drawn
#: where the layout allows it (the strands are turned apart to it, and the drawing
#: is kept if it still reads back as the state; Geometry.min_angle says what it got)
MIN_ANGLE = 35.0


@dataclass
class Geometry:
    """A drawn state: the rope's points (N x 3, from E_l to E_r), the point of each
    crossing, and where each segment's points lie in the curve."""

    state: State
    points: object  # numpy array (N, 3)
    crossings: dict  # crossing number -> (x, y)
    #: segment k -> (first index, last index) of its points in ``points``
    segments: dict
    #: the smallest angle between the two strands at a crossing, in degrees
    min_angle: float
    #: the corner-cutting rounds the curve kept (fewer when more would have made
    #: the curve touch itself)
    smoothing: int = 0
    #: the layout that gave it: "orthogonal" (spherogram's grid layout, with the
    #: ``draw`` extra), "tutte+" (Tutte's, each crossing's neighbours then spread a
    #: quarter turn apart), "tutte", or "grid" where those do not read back
    method: str = "tutte+"

    def to_json(self) -> dict:
        """The curve as ``knotasp draw --format json`` gives it."""
        return {"state": self.state.notation(),
                # every digit: a drawing of many crossings has small features
                "points": [[float(c) for c in p] for p in self.points],
                "crossings": {f"C{c}": [round(float(x), 6) for x in xy]
                              for c, xy in sorted(self.crossings.items())},
                "min_crossing_angle": round(self.min_angle, 1),
                "smoothing": self.smoothing}




def _positions(state: State, method: str = "tutte") -> dict:
    """Positions of the diagram's vertices: Tutte's barycentric embedding inside a
    frame (``"tutte"``), or networkx's straight-line grid drawing (``"grid"``:
    Chrobak and Payne's algorithm, exact on a grid, never degenerate)."""
    np = numpy_module("drawing a state")
    emb = embedding(state)
    if state.n == 0:  # the straight rope
        line = [("E", "l"), ("h", 0, 0), *(("m", 0, i) for i in range(1, EXTRA + 1)),
                ("h", 0, 1), ("E", "r")]
        return {v: (i / (len(line) - 1), 0.0) for i, v in enumerate(line)}
    # the face of E_l is kept outside (it is the face of both ends when they share
    # one): pendant vertices on E_l, which lies in that face only, make it the
    # largest face, the one triangulate_embedding leaves outside
    big = max(len(f) for f in faces(state)) * 3 + 8
    anchor = ("E", "l")
    for i in range(big):
        d = ("dummy", i)
        emb.add_half_edge_first(d, anchor)
        emb.add_half_edge_first(anchor, d)
    # more vertices on every segment: h(k,0) - m(k,1) ... m(k,EXTRA) - h(k,1), so that
    # the rope can bend between crossings
    data = emb.get_data()
    for k in range(len(state.passages) + 1):
        a, b = ("h", k, 0), ("h", k, 1)
        chain = [a, *(("m", k, i) for i in range(1, EXTRA + 1)), b]
        data[a] = [chain[1] if w == b else w for w in data[a]]
        data[b] = [chain[-2] if w == a else w for w in data[b]]
        for i in range(1, len(chain) - 1):
            data[chain[i]] = [chain[i - 1], chain[i + 1]]
    emb = nx.PlanarEmbedding()
    emb.set_data(data)
    if method == "grid":
        grid = nx.combinatorial_embedding_to_pos(emb, fully_triangulate=False)
        return {v: (-float(x), float(y)) for v, (x, y) in grid.items() if v[0] != "dummy"}
    tri, outer = nx.algorithms.planar_drawing.triangulate_embedding(emb, False)
    # a frame around the drawing: a cycle on a circle, joined to the outer face by a
    # band of triangles, so that every vertex of the rope is placed by Tutte's rule
    # (the pendant vertices only chose the outer face: they go before the layout)
    graph = nx.Graph(tri)
    graph.remove_nodes_from([v for v in tri if v[0] == "dummy"])
    outer = [v for v in outer if v[0] != "dummy"]
    outer = [v for i, v in enumerate(outer) if v != outer[i - 1]] or outer[:1]
    k = len(outer)
    for j, v in enumerate(outer):
        graph.add_edge(("frame", j), ("frame", (j + 1) % k))
        graph.add_edge(v, ("frame", j))
        graph.add_edge(v, ("frame", (j + 1) % k))
    nodes = list(graph.nodes)
    index = {v: i for i, v in enumerate(nodes)}
    n = len(nodes)
    pos = np.zeros((n, 2))
    fixed = np.zeros(n, dtype=bool)
    for j in range(k):
        a = 2 * np.pi * j / k
        pos[index[("frame", j)]] = (np.cos(a), np.sin(a))
        fixed[index[("frame", j)]] = True
    free = np.flatnonzero(~fixed)
    edges = np.array([(index[v], index[w]) for v, w in graph.edges])
    lap = np.zeros((n, n))
    np.add.at(lap, (edges[:, 0], edges[:, 1]), -1.0)
    np.add.at(lap, (edges[:, 1], edges[:, 0]), -1.0)
    np.add.at(lap, (edges[:, 0], edges[:, 0]), 1.0)
    np.add.at(lap, (edges[:, 1], edges[:, 1]), 1.0)
    a = lap[np.ix_(free, free)]
    b = -lap[np.ix_(free, np.flatnonzero(fixed))] @ pos[fixed]
    pos[free] = np.linalg.solve(a, b)
    # planarity.embedding lists each rotation counter-clockwise where networkx reads
    # it clockwise: its drawing is the mirror image, so it is mirrored back
    pos[:, 0] = -pos[:, 0]
    return {v: tuple(pos[index[v]]) for v in nodes if v[0] not in ("dummy", "frame")}


def _chaikin(np, pts, keep, rounds):
    """Corner cutting of the polyline ``pts`` (N x 3); points flagged in ``keep``
    (the crossing chords' ends) and the two ends stay where they are."""
    for _ in range(rounds):
        out, flags = [pts[0]], [True]
        for i in range(len(pts) - 1):
            p, q = pts[i], pts[i + 1]
            if keep[i] and keep[i + 1]:  # a crossing chord: kept straight
                out.append(q)
                flags.append(True)
                continue
            if keep[i]:
                out.append(0.75 * p + 0.25 * q if i else p)
                flags.append(False)
            else:
                out.append(0.75 * p + 0.25 * q)
                flags.append(False)
            out.append(0.25 * p + 0.75 * q)
            flags.append(False)
            if keep[i + 1]:
                out.append(q)
                flags.append(True)
        out.append(pts[-1])
        flags.append(True)
        # drop consecutive duplicates
        arr = np.array(out)
        fl = np.array(flags)
        same = np.r_[False, (np.abs(np.diff(arr, axis=0)).max(axis=1) < 1e-12)]
        pts, keep = arr[~same], fl[~same]
    return pts, keep


def geometry(state: State, smoothing: int = SMOOTHING, layout: str = "auto") -> Geometry:
    """The rope of ``state`` as a curve (see the module's description); ``layout=
    "tutte"`` skips the orthogonal layout (for comparison)."""
    for g in drawings(state, smoothing, layout):
        return g
    raise KnotaspError(f"internal error: the drawing of {state} does not read back "
                       "as the state")


def drawings(state: State, smoothing: int = SMOOTHING, layout: str = "auto"):
    """The drawings of ``state`` that read back as it, best first: spherogram's
    orthogonal layout seen from each side that keeps the state (with the ``draw``
    extra, unless ``layout="tutte"``), then the first of Tutte's layouts that reads
    back."""
    state = state.renumbered()
    from . import orthogonal
    got = orthogonal.polyline(state) if layout == "auto" else None
    if got is not None:   # spherogram's orthogonal layout, seen from either side
        base, flags, crossing_at = got
        for up, height in ((1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)):
            b = base.copy()
            b[:, 1] *= up
            b[:, 2] *= height
            g = _finish(state, b, flags, smoothing,
                        {c: (x, up * y) for c, (x, y) in crossing_at.items()})
            if g is not None:
                g.method = "orthogonal"
                yield g
    for method in ("tutte+", "tutte", "grid"):
        pos = _positions(state, method.rstrip("+"))
        if method.endswith("+"):
            pos = _open_crossings(state, pos)
        # crossings turned apart to MIN_ANGLE first, then as laid out; corner cuts last
        tries = ((("guided", True), ("straight", True)) if method.endswith("+") else
                 (("guided", True), ("guided", False), ("straight", False),
                  ("corner", False)))
        for straight, widen in tries:
            g = _curve(state, pos, smoothing, straight, widen)
            if g is not None:
                g.method = method
                yield g
                return


def _open_crossings(state: State, pos: dict) -> dict:
    """Tutte's rule may put a crossing's four neighbours nearly on one line; here
    they are moved onto a small circle around it, a quarter turn apart, in the order
    they had (so the rotation is kept), turned as little as possible."""
    np = numpy_module("drawing a state")
    pos = dict(pos)
    for c, (p1, p2) in state.positions().items():
        centre = np.array(pos[("C", c)])
        arms = [("h", p1 - 1, 1), ("h", p1, 0), ("h", p2 - 1, 1), ("h", p2, 0)]
        vec = [np.array(pos[a]) - centre for a in arms]
        dist = [float(np.linalg.norm(v)) for v in vec]
        if min(dist) == 0:
            continue
        angle = np.array([np.arctan2(v[1], v[0]) for v in vec])
        order = np.argsort(angle)
        # the k-th arm counter-clockwise goes to theta0 + k quarter turns
        offsets = angle[order] - np.arange(4) * np.pi / 2
        theta0 = float(np.arctan2(np.sin(offsets).sum(), np.cos(offsets).sum()))
        radius = 0.6 * min(dist)
        for k, i in enumerate(order):
            a = theta0 + k * np.pi / 2
            pos[arms[i]] = tuple(centre + radius * np.array([np.cos(a), np.sin(a)]))
    return pos


def _directions(np, state: State, pos: dict, widen: bool) -> dict:
    """The direction of the rope through each crossing, by walk position: the mean
    of the directions from its previous neighbour and to its next one.  With
    ``widen``, the two strands of a crossing are turned apart (symmetrically) until
    they cross at MIN_ANGLE at least."""
    out = {}
    for c, (p1, p2) in state.positions().items():
        centre = np.array(pos[("C", c)])
        ds = []
        for p in (p1, p2):
            u_in = np.array(pos[("h", p - 1, 1)]) - centre
            u_out = np.array(pos[("h", p, 0)]) - centre
            d = u_out / np.linalg.norm(u_out) - u_in / np.linalg.norm(u_in)
            ds.append(d / np.linalg.norm(d))
        if widen:
            phi = np.degrees(np.arctan2(ds[0][0] * ds[1][1] - ds[0][1] * ds[1][0],
                                        ds[0] @ ds[1]))
            acute = min(abs(phi), 180 - abs(phi))
            if acute < MIN_ANGLE:
                grow = MIN_ANGLE - acute
                target = np.sign(phi or 1) * (abs(phi) + grow if abs(phi) <= 90
                                              else abs(phi) - grow)
                half = np.radians((target - phi) / 2)

                def turn(v, a):
                    return np.array([v[0] * np.cos(a) - v[1] * np.sin(a),
                                     v[0] * np.sin(a) + v[1] * np.cos(a)])
                ds = [turn(ds[0], -half), turn(ds[1], half)]
        out[p1], out[p2] = ds
    return out


def _curve(state: State, pos: dict, smoothing: int, straight: str,
           widen: bool = False) -> Geometry | None:
    """The rope through ``pos``, crossing straight through each crossing point (with
    guide points before and after, ``"guided"``, or without) or cutting its corner
    (``"corner"``), the strands turned apart to MIN_ANGLE with ``widen``; None if it
    does not read back as ``state``."""
    np = numpy_module("drawing a state")
    m = len(state.passages)
    directions = _directions(np, state, pos, widen)

    def node(p):
        if p == 0:
            return ("E", "l")
        if p == m + 1:
            return ("E", "r")
        return ("C", state.passages[p - 1].crossing)

    pts, keep = [], []
    crossing_at: dict = {}
    for p in range(m + 2):
        v = node(p)
        if v[0] == "E":
            pts.append((*pos[v], 0.0))
            keep.append(True)
        else:
            c = np.array(pos[v])
            prev, nxt = np.array(pos[("h", p - 1, 1)]), np.array(pos[("h", p, 0)])
            arms = [np.array(pos[w]) for w in (("h", q - 1, 1) for q in state.positions()[v[1]])]
            arms += [np.array(pos[("h", q, 0)]) for q in state.positions()[v[1]]]
            r = 0.35 * min(np.linalg.norm(a - c) for a in arms)
            z = 1.0 if state.passages[p - 1].layer == "a" else -1.0
            u_in = (prev - c) / np.linalg.norm(prev - c)
            u_out = (nxt - c) / np.linalg.norm(nxt - c)
            if straight != "corner":  # through the crossing point, along the strand's
                # mean direction, with a guide point on either side so that the rope
                # enters straight
                d = directions[p]
                chord = [(c - r * d, z, True), (c + r * d, z, True)]
                if straight == "guided":
                    chord = [(c - GUIDE * r * d, z / 2, False), *chord,
                             (c + GUIDE * r * d, z / 2, False)]
            else:  # cutting the corner between the rays to the neighbours
                chord = [(c + r * u_in, z, True), (c + r * u_out, z, True)]
            for e, h, kept in chord:
                pts.append((*e, h))
                keep.append(kept)
            crossing_at[v[1]] = tuple(c)
        if p <= m:
            for w in (("h", p, 0), *(("m", p, i) for i in range(1, EXTRA + 1)), ("h", p, 1)):
                pts.append((*pos[w], 0.0))
                keep.append(False)
    return _finish(state, np.array(pts, dtype=float), np.array(keep), smoothing, crossing_at)


def _finish(state: State, base, flags, smoothing: int, crossing_at: dict) -> Geometry | None:
    """The polyline ``base`` (N x 3; ``flags``: points corner cutting keeps) rounded
    by ``smoothing`` rounds of corner cutting, or fewer, as far as it still reads back
    as ``state``; None if not even the polyline does."""
    np = numpy_module("drawing a state")
    from .curve import state_from_curve
    for rounds in sorted({smoothing, 0}, reverse=True):  # rounded, else as laid out
        curve, _ = _chaikin(np, base, flags, rounds)
        try:
            back = state_from_curve(curve)
        except KnotaspError:
            continue
        if back.passages == state.passages:
            break
    else:
        return None
    # segments: a point belongs to segment k between the k-th and (k+1)-th crossing
    # passages along the curve (found again by reading the curve)
    segments = _segment_ranges(np, curve, state)
    angles = _crossing_angles(np, curve)
    return Geometry(state, curve, crossing_at, segments, min(angles, default=90.0), rounds)


def _segment_ranges(np, curve, state: State) -> dict:
    """Segment k -> (first, last) point indices, from the curve's own crossings."""
    from .curve import plane_crossings
    i, ti, j, tj = plane_crossings(curve)
    params = sorted([*(i + ti).tolist(), *(j + tj).tolist()])
    bounds = [0.0, *params, float(len(curve) - 1)]
    return {k: (int(np.ceil(bounds[k])), int(np.floor(bounds[k + 1])))
            for k in range(len(bounds) - 1)}


def _crossing_angles(np, curve) -> list:
    """The angle between the two strands at each crossing of the curve, in degrees."""
    from .curve import plane_crossings
    i, _, j, _ = plane_crossings(curve)
    d = np.diff(curve[:, :2], axis=0)
    r, s = d[i], d[j]
    cos = np.abs((r * s).sum(axis=1)) / (np.linalg.norm(r, axis=1) * np.linalg.norm(s, axis=1))
    return np.degrees(np.arccos(np.minimum(1.0, cos))).tolist()
