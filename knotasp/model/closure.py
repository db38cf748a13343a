"""Closing an open rope into a knot, which is what its codes and its name describe.

* When both ends lie in one face, an arc in that face joins E_r to E_l and adds no
  crossing.
* Otherwise the closing arc leaves E_r and runs *above the whole rope* to E_l's face:
  it passes over every strand it meets.  An arc above everything can be moved to any
  other such arc without passing through the rope, so the knot does not depend on the
  path; knotasp takes the one that meets the fewest strands (a shortest path between
  the two faces in the dual graph, ties broken by the order of the faces and
  segments), so that the closed diagram is small.  "Above" depends on the side the
  rope is seen from: a state and its flip (the same rope turned over, one state to
  knotasp) would close above and below, which may be different knots.  So the arc
  runs above the state's canonical form (:meth:`~knotasp.model.state.State.canonical`),
  and equal states have one closure.

:func:`closed_rope` gives the closure as a longer open rope whose ends share a face:
the walk of the state, then one passage above for each strand met, each strand
getting the matching passage below.  Codes of the closed knot (PD, signed Gauss, DT)
and its polynomials are taken from that rope.
"""

from __future__ import annotations

from collections import deque

import networkx as nx

from .planarity import PAPER_TYPE, end_faces, faces
from .state import State


def dual(state: State) -> tuple[nx.MultiGraph, int, int]:
    """The dual graph of the diagram: a node per face (indices into
    :func:`~knotasp.model.planarity.faces`), an edge per segment between two different faces
    (``segment``, and ``left``: the face on the left of its direction); with the faces
    of E_r and of E_l."""
    fs = faces(state)
    ends = end_faces(state, fs)
    side_face = {(s.segment, s.forward): i for i, f in enumerate(fs) for s in f}
    g = nx.MultiGraph()
    g.add_nodes_from(range(len(fs)))
    for k in range(1, len(state.passages)):   # the tails 0 and M: one face on both sides
        left, right = side_face[(k, True)], side_face[(k, False)]
        if left != right:
            g.add_edge(left, right, segment=k, left=left)
    return g, ends["E_r"], ends["E_l"]


def closing_path(state: State) -> list[tuple[int, bool]]:
    """The segments the closing arc passes over, from E_r's face to E_l's face: each
    as ``(segment, left_to_right)``, whether the arc crosses it from the left of its
    direction (the face of its forward side) to its right.  Empty when the ends lie
    in one face."""
    if state.n == 0:
        return []
    g, start, goal = dual(state)
    parent: dict = {start: None}
    queue = deque([start])
    while queue:   # breadth-first, faces and segments in order (deterministic)
        f = queue.popleft()
        if f == goal:
            break
        for h, data in sorted(((h, d) for _, h, d in g.edges(f, data=True)),
                              key=lambda x: (x[0], x[1]["segment"])):
            if h not in parent:
                parent[h] = (f, data)
                queue.append(h)
    path = []
    f = goal
    while parent[f] is not None:
        prev, data = parent[f]
        path.append((data["segment"], data["left"] == prev))
        f = prev
    return path[::-1]


def closed_rope(state: State, path: list[tuple[int, bool]] | None = None) -> State:
    """The rope whose closure in the face of its ends is ``state``'s closure: ``state``
    itself when its ends share a face, else ``state`` extended by the closing arc
    (see the module's description) over ``path`` (default: :func:`closing_path` of
    the canonical form; any path of the dual graph between the two faces gives the
    same knot).  New crossings are numbered after the state's."""
    if path is None:
        if not closing_path(state):
            return state
        state = state.canonical()   # above as seen in the canonical form
        path = closing_path(state)
    if not path:
        return state
    first_new = max(p.crossing for p in state.passages) + 1
    under_at = {k: (first_new + j, ltr) for j, (k, ltr) in enumerate(path)}
    walk = []
    for pos, p in enumerate(state.passages, start=1):
        walk.append((p.crossing, p.sign, p.layer))
        if pos in under_at:   # segment pos runs from position pos to pos + 1
            c, ltr = under_at[pos]
            walk.append((c, PAPER_TYPE[1 if ltr else -1], "b"))
    for j, (k, ltr) in enumerate(path):
        walk.append((first_new + j, PAPER_TYPE[1 if ltr else -1], "a"))
    return State.from_tuples(walk)
