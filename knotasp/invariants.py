"""Knot invariants of a rope's closure, computed from the state itself.

The Jones polynomial by the Kauffman bracket state sum over the PD code of the
closure (knotasp/formats.py): for X[i,j,k,l] the A-smoothing joins arcs i with j
and k with l, the B-smoothing i with l and j with k; with d = -A^2 - A^-2,

    <K> = sum over states of A^(#A - #B) d^(loops - 1),
    V(t) = (-A^3)^(-writhe) <K>  at  A = t^(-1/4).

2^n states: fine up to about 16 crossings.  A polynomial is a dict from exponent to
coefficient (exponents of t are integers for knots).
"""

from __future__ import annotations

from itertools import product

from .formats import pd_tuples
from .planarity import KNOT_SIGN
from .state import State

Poly = dict


def multiply(p: Poly, q: Poly) -> Poly:
    """The product of two polynomials."""
    out: Poly = {}
    for a, x in p.items():
        for b, y in q.items():
            out[a + b] = out.get(a + b, 0) + x * y
    return {e: c for e, c in out.items() if c}


def _loops(pd, state) -> int:
    parent: dict = {}

    def find(a):
        while parent.setdefault(a, a) != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for (i, j, k, l), s in zip(pd, state):
        pairs = ((i, j), (k, l)) if s == 0 else ((i, l), (j, k))
        for a, b in pairs:
            parent[find(a)] = find(b)
    return len({find(a) for t in pd for a in t})


def bracket(pd) -> Poly:
    """The Kauffman bracket <K> as a polynomial in A."""
    d = {2: -1, -2: -1}
    powers = {0: {0: 1}}
    total: Poly = {}
    for state in product((0, 1), repeat=len(pd)):
        loops = _loops(pd, state)
        while loops - 1 not in powers:
            powers[len(powers)] = multiply(powers[len(powers) - 1], d)
        a = state.count(0) - state.count(1)
        for e, c in powers[loops - 1].items():
            total[e + a] = total.get(e + a, 0) + c
    return {e: c for e, c in total.items() if c}


def jones(state: State) -> Poly:
    """The Jones polynomial of the closure of ``state`` (exponents of t)."""
    state = state.renumbered()
    if state.n == 0:
        return {0: 1}
    pd = pd_tuples(state)
    writhe = sum(KNOT_SIGN[p.sign] for p in state.passages) // 2
    b = bracket(pd)
    sign = -1 if writhe % 2 else 1  # (-A^3)^(-w) = (-1)^w A^(-3w)
    v = {e - 3 * writhe: sign * c for e, c in b.items()}
    if any(e % 4 for e in v):
        raise ValueError("not a knot: the Jones polynomial has fractional powers of t")
    return {-e // 4: c for e, c in v.items()}


def mirror(p: Poly) -> Poly:
    """The polynomial of the mirror image: t -> 1/t."""
    return {-e: c for e, c in p.items()}


def to_text(p: Poly) -> str:
    """E.g. ``t^-4 + t^-3 + t^-1`` (highest power last), ``1`` for the unknot."""
    terms = []
    for e in sorted(p):
        c = p[e]
        mono = "" if e == 0 else ("t" if e == 1 else f"t^{e}")
        coef = str(abs(c)) if (abs(c) != 1 or e == 0) else ""
        body = coef + mono
        terms.append(("- " if c < 0 else "+ ") + body)
    text = " ".join(terms) or "0"
    return text[2:] if text.startswith("+ ") else "-" + text[2:]
