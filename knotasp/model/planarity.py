"""Realizability of a crossing state in the plane (docs/model.md section 2).

At each crossing the four arms (in/out of each passage) have a cyclic order,
fixed by the crossing type and by which passage is above.  The state is a real
rope iff this rotation system is planar.  We build the networkx
:class:`~networkx.PlanarEmbedding` of the walk and let ``check_structure`` test
Euler's formula.  Its faces are exposed as lists of segment sides.

Conventions (shared with ``encodings/state.lp``):

* the paper's type ``+`` (left-hand helix) is knot-theory sign -1, type ``-`` is +1;
* at a crossing with knot sign +1 the arms in counter-clockwise order are
  (over-out, under-out, over-in, under-in); with sign -1 they are
  (over-out, under-in, over-in, under-out);
* a face is traced with the face on the left of each half-edge.

Each segment k is subdivided by two vertices so that loops and double edges of
the walk make a simple graph.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import product

import networkx as nx

from ..errors import KnotaspInputError
from .state import FLIP, Passage, State

#: the paper's crossing type -> the usual knot-theory sign
KNOT_SIGN = {"+": -1, "-": +1}
#: knot sign -> the paper's type (the inverse of KNOT_SIGN)
PAPER_TYPE = {sign: t for t, sign in KNOT_SIGN.items()}


def _arm_node(k: int, end: int):
    """Subdivision vertex of segment k next to its start (0) or its end (1)."""
    return ("h", k, end)


def _element_node(state: State, position: int):
    if position == 0:
        return ("E", "l")
    if position == len(state.passages) + 1:
        return ("E", "r")
    return ("C", state.passages[position - 1].crossing)


def rotation(state: State) -> dict:
    """Counter-clockwise rotation at every crossing, as arm ids ``(position, 'in'|'out')``."""
    rot = {}
    for c, (p1, p2) in state.positions().items():
        first = state.passages[p1 - 1]
        over, under = (p1, p2) if first.layer == "a" else (p2, p1)
        if KNOT_SIGN[first.sign] > 0:
            rot[c] = [(over, "out"), (under, "out"), (over, "in"), (under, "in")]
        else:
            rot[c] = [(over, "out"), (under, "in"), (over, "in"), (under, "out")]
    return rot


def embedding(state: State) -> nx.PlanarEmbedding:
    """The (possibly invalid) embedding of the rotation system; needs all layers."""
    m = len(state.passages)
    data: dict = {}
    for k in range(m + 1):  # segment k: element k -- h(k,0) -- h(k,1) -- element k+1
        data[_arm_node(k, 0)] = [_element_node(state, k), _arm_node(k, 1)]
        data[_arm_node(k, 1)] = [_arm_node(k, 0), _element_node(state, k + 1)]
    data[("E", "l")] = [_arm_node(0, 0)]
    data[("E", "r")] = [_arm_node(m, 1)]
    for c, arms in rotation(state).items():
        data[("C", c)] = [_arm_node(p, 0) if d == "out" else _arm_node(p - 1, 1) for p, d in arms]
    emb = nx.PlanarEmbedding()
    emb.set_data(data)
    return emb


def is_realizable(state: State) -> bool:
    """True iff the layered state is a rope in 3-D (its rotation system is planar)."""
    if not state.has_layers():
        raise ValueError("is_realizable needs every layer; use infer_layers")
    try:
        embedding(state).check_structure()
    except nx.NetworkXException:
        return False
    return True


@dataclass(frozen=True)
class Side:
    """One side of a segment on a face's boundary: segment k walked forward or backward."""

    segment: int
    forward: bool


def faces(state: State) -> list[list[Side]]:
    """The faces of a realizable state, each as its boundary of segment sides.

    The face on the left of each side is traced; every side belongs to one face.
    Faces are ordered by their first side in walk order.
    """
    emb = embedding(state)
    seen: set = set()
    out = []
    m = len(state.passages)
    for k in range(m + 1):
        for fwd in (True, False):
            he = (_arm_node(k, 0), _arm_node(k, 1)) if fwd else (_arm_node(k, 1), _arm_node(k, 0))
            if he in seen:
                continue
            face = []
            v, w = he
            while (v, w) not in seen:
                seen.add((v, w))
                if v[0] == "h" and w[0] == "h":
                    face.append(Side(v[1], v[2] == 0))
                v, w = emb.next_face_half_edge(v, w)
            out.append(face)
    return out


def end_faces(state: State, fs: list[list[Side]] | None = None) -> dict[str, int]:
    """Index (into :func:`faces`) of the face each end lies in."""
    fs = faces(state) if fs is None else fs
    last = len(state.passages)
    where = {}
    for i, f in enumerate(fs):
        if Side(0, True) in f:
            where["E_l"] = i
        if Side(last, True) in f:
            where["E_r"] = i
    return where


def layer_assignments(state: State):
    """All completions of the missing layers (given layers are kept)."""
    pos = state.positions()
    free = [c for c, (p1, p2) in sorted(pos.items())
            if state.passages[p1 - 1].layer is None and state.passages[p2 - 1].layer is None]
    fixed = {}
    for c, (p1, p2) in pos.items():
        l1, l2 = state.passages[p1 - 1].layer, state.passages[p2 - 1].layer
        if l1 is not None or l2 is not None:
            fixed[c] = l1 if l1 is not None else FLIP[l2]
    for choice in product("ab", repeat=len(free)):
        first = dict(fixed)
        first.update(zip(free, choice))
        seen: set[int] = set()
        out = []
        for p in state.passages:
            layer = first[p.crossing] if p.crossing not in seen else FLIP[first[p.crossing]]
            seen.add(p.crossing)
            out.append(Passage(p.crossing, p.sign, layer))
        yield State(tuple(out))


def infer_layers(state: State, *, source: str | None = None, line: int | None = None) -> State:
    """Complete missing layers by planarity, or raise an input error.

    A layered state is checked.  Otherwise every completion is tried; the
    realizable ones must be a single flip pair (or a single state).  Of a pair,
    the one whose first crossing is above at its first passage is returned.
    """
    if state.has_layers():
        if not is_realizable(state):
            raise KnotaspInputError(
                f"state {state.notation()} is not realizable: with these types and layers the "
                f"crossings cannot be drawn in the plane (the rotation system is not planar)",
                kind="not-realizable", source=source, line=line, token=state.notation())
        return state
    from .. import limits
    if state.n > limits.INFER_CROSSINGS:
        raise KnotaspInputError(
            f"the layers of a state of {state.n} crossings are not inferred (knotasp tries "
            f"every assignment, and does so for at most {limits.INFER_CROSSINGS} crossings): "
            "write the layers (a/b)", kind="too-large", source=source, line=line)
    good = [s for s in layer_assignments(state) if is_realizable(s)]
    if not good:
        raise KnotaspInputError(
            f"state {state.notation()} is not realizable with any layers: no choice of above/below "
            f"at the crossings can be drawn in the plane",
            kind="not-realizable", source=source, line=line, token=state.notation())
    keys = {s.key() for s in good}
    if len(keys) > 1:
        listing = "; ".join(s.notation() for s in good)
        raise KnotaspInputError(
            f"the layers of {state.notation()} are ambiguous: {len(good)} assignments are "
            f"realizable and they are {len(keys)} different states, not one seen from both "
            f"sides; write the layers (a/b). Candidates: {listing}",
            kind="ambiguous-layers", source=source, line=line, token=state.notation())
    good.sort(key=lambda s: (s.passages[0].layer != "a") if s.passages else 0)
    return good[0]
