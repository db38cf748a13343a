"""Knot invariants of a rope's closure, computed from the state itself.

The Jones polynomial by the Kauffman bracket state sum over the PD code of the
closure (knotasp/model/formats.py): for X[i,j,k,l] the A-smoothing joins arcs i with j
and k with l, the B-smoothing i with l and j with k; with d = -A^2 - A^-2,

    <K> = sum over states of A^(#A - #B) d^(loops - 1),
    V(t) = (-A^3)^(-writhe) <K>  at  A = t^(-1/4).

The sum is taken one crossing at a time, the smoothings' paths joined as it goes
(:func:`bracket`), so it grows with the arcs left open, not with the 2^n states.  A
polynomial is a dict from exponent to coefficient (exponents of t are integers for
knots).

The Alexander polynomial from the Alexander matrix of the closure's diagram (Fox
calculus on its Wirtinger presentation): the arcs run from one under-passage to the
next; at a crossing with over arc k, incoming under arc i and outgoing under arc j, the
row has 1 - t at k and, looking along the over arc, t at the under arc on its left and
-1 at the one on its right (the outgoing one for knot sign +1, the incoming one for
-1).  Delete one row and one column; the determinant, normalized so that
Delta(t) = Delta(1/t) and Delta(1) = 1, is the polynomial (a fraction-free Bareiss
elimination over the integer polynomials: n^3 products, for any n).
"""

from __future__ import annotations

import re
from fractions import Fraction

from .formats import closed, pd_tuples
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


def _join(open_: dict, a, b) -> int:
    """Join the ends ``a`` and ``b`` of one smoothing in ``open_`` (each label that has
    been met once, mapped to the label at the other end of its path); the number of
    loops it closes (0 or 1)."""
    if a == b:                      # an arc from the crossing back to itself
        return 1
    pa, pb = open_.pop(a, None), open_.pop(b, None)
    if pa is None and pb is None:   # both met for the first time: a new path
        open_[a], open_[b] = b, a
    elif pb is None:                # the path from pa goes on to b
        open_[pa], open_[b] = b, pa
    elif pa is None:
        open_[pb], open_[a] = a, pb
    elif pa == b:                   # the path from b came back to a: a loop
        return 1
    else:                           # two paths become one, from pa to pb
        open_[pa], open_[pb] = pb, pa
    return 0


def bracket(pd) -> Poly:
    """The Kauffman bracket <K> as a polynomial in A.

    The state sum taken one crossing at a time, in an order that keeps few arcs
    open (the next crossing is the one with the most arcs already met): each partial
    state is the pairing of the open arcs' ends by the paths of the smoothings so
    far, with the loops closed, and states of the same pairing and loops are added up.
    The same sum as over all 2^n states, in far fewer terms."""
    left = list(range(len(pd)))
    states: dict = {((), 0): {0: 1}}   # (pairing, loops) -> polynomial in A
    met: set = set()
    while left:
        c = max(left, key=lambda x: (sum(a in met for a in pd[x]), -x))
        left.remove(c)
        i, j, k, l = pd[c]
        met.update(pd[c])
        out: dict = {}
        for (pairs, loops), poly in states.items():
            for smoothing, power in ((((i, j), (k, l)), 1), (((i, l), (j, k)), -1)):
                open_ = {}
                for x, y in pairs:
                    open_[x], open_[y] = y, x
                closed_ = loops + sum(_join(open_, a, b) for a, b in smoothing)
                key = (tuple(sorted((x, y) for x, y in open_.items() if x < y)), closed_)
                acc = out.setdefault(key, {})
                for e, v in poly.items():
                    acc[e + power] = acc.get(e + power, 0) + v
        states = {key: {e: v for e, v in p.items() if v} for key, p in out.items()}
    d = {2: -1, -2: -1}
    total: Poly = {}
    for (pairs, loops), poly in states.items():
        term = poly
        for _ in range(loops - 1):
            term = multiply(term, d)
        for e, v in term.items():
            total[e] = total.get(e, 0) + v
    return {e: c for e, c in total.items() if c}


def jones(state: State) -> Poly:
    """The Jones polynomial of the closure of ``state`` (exponents of t)."""
    state = closed(state.renumbered())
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


# ---- the Alexander polynomial --------------------------------------------------------

def _p_mul(p: list, q: list) -> list:
    out = [0] * (len(p) + len(q) - 1) if p and q else []
    for a, x in enumerate(p):
        if x:
            for b, y in enumerate(q):
                out[a + b] += x * y
    return _trim(out)


def _p_sub(p: list, q: list) -> list:
    out = [0] * max(len(p), len(q))
    for a, x in enumerate(p):
        out[a] += x
    for b, y in enumerate(q):
        out[b] -= y
    return _trim(out)


def _p_div(p: list, q: list) -> list:
    """``p / q`` for integer polynomials that divide exactly (dense, low degree first)."""
    p = list(p)
    if not p:
        return []
    out = [0] * (len(p) - len(q) + 1)
    for a in range(len(out) - 1, -1, -1):
        c, r = divmod(p[a + len(q) - 1], q[-1])
        if r:
            raise ArithmeticError("inexact polynomial division")
        out[a] = c
        for b, y in enumerate(q):
            p[a + b] -= c * y
    if any(p):
        raise ArithmeticError("inexact polynomial division")
    return _trim(out)


def _trim(p: list) -> list:
    while p and p[-1] == 0:
        p.pop()
    return p


def _determinant(m: list) -> list:
    """The determinant of a square matrix of integer polynomials (Bareiss)."""
    m = [row[:] for row in m]
    n = len(m)
    if n == 0:
        return [1]
    sign, prev = 1, [1]
    for k in range(n - 1):
        if not m[k][k]:
            swap = next((i for i in range(k + 1, n) if m[i][k]), None)
            if swap is None:
                return []
            m[k], m[swap] = m[swap], m[k]
            sign = -sign
        for i in range(k + 1, n):
            for j in range(k + 1, n):
                m[i][j] = _p_div(_p_sub(_p_mul(m[i][j], m[k][k]), _p_mul(m[i][k], m[k][j])),
                                 prev)
        prev = m[k][k]
    det = m[n - 1][n - 1]
    return [sign * c for c in det]


def alexander(state: State) -> Poly:
    """The Alexander polynomial of the closure of ``state``, symmetric (exponents
    -d..d) with Delta(1) = 1: ``{-1: 1, 0: -1, 1: 1}`` for the trefoil."""
    state = closed(state.renumbered())
    if state.n == 0:
        return {0: 1}
    m = len(state.passages)
    parent = list(range(m + 1))   # edges 1..m: edge e runs from position e to e+1

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    crossings = []
    for c, (p1, p2) in sorted(state.positions().items()):
        over, under = (p1, p2) if state.passages[p1 - 1].layer == "a" else (p2, p1)
        o_in, o_out = (over - 1) or m, over
        u_in, u_out = (under - 1) or m, under
        parent[find(o_in)] = find(o_out)   # the over arc goes on through the crossing
        crossings.append((o_in, u_in, u_out, KNOT_SIGN[state.passages[p1 - 1].sign]))
    arcs = sorted({find(e) for e in range(1, m + 1)})
    index = {a: i for i, a in enumerate(arcs)}
    n = len(crossings)
    matrix = [[[] for _ in range(n)] for _ in range(n)]
    for row, (o, i, j, eps) in enumerate(crossings):
        left, right = (j, i) if eps > 0 else (i, j)
        for arc, entry in ((o, [1, -1]), (left, [0, 1]), (right, [-1])):
            col = index[find(arc)]
            matrix[row][col] = _trim([x + y for x, y in _zip_pad(matrix[row][col], entry)])
    det = _determinant([r[:-1] for r in matrix[:-1]])
    return alexander_normal(dict(enumerate(det)))


def _zip_pad(p: list, q: list):
    size = max(len(p), len(q))
    return zip(p + [0] * (size - len(p)), q + [0] * (size - len(q)))


def alexander_normal(p: Poly) -> Poly:
    """An Alexander polynomial given up to units +-t^k (e.g. KnotInfo's 1 - t + t^2),
    made symmetric with Delta(1) = 1: ``{-1: 1, 0: -1, 1: 1}``."""
    p = {e: c for e, c in p.items() if c}
    low, high = min(p), max(p)
    sign = -1 if sum(p.values()) < 0 else 1
    if sum(p.values()) * sign != 1 or (high - low) % 2:
        raise ValueError("not the Alexander polynomial of a knot")
    shift = low + (high - low) // 2
    return {e - shift: sign * c for e, c in p.items()}


#: one term of a Laurent polynomial as KnotInfo writes them: a sign, a coefficient,
#: and a power of t written ``t``, ``t^3``, ``t^(-2)``, ``*t^2`` or ``/t^7`` (a
#: negative power): ``- 4/t^7``, ``+ 37*t``, ``t^(-8)``, ``47``
_TERM = re.compile(r"\s*([+-])?\s*(\d+)?\s*(?:([*/])?\s*(t)(?:\s*\^\s*(?:\(\s*(-?\d+)\s*\)"
                   r"|(-?\d+)))?)?\s*")


def parse_laurent(text: str) -> Poly:
    """KnotInfo's writing of a Laurent polynomial in t, as ``{exponent: coefficient}``:
    every form its tables use (``t^(-2)-t^(-1)+ 1-t+ t^2``, ``2*t^3``, and the
    13-crossing knots' ``9 + 2/t^2 - 5/t - 12*t``).  A ValueError for text that is not
    such a polynomial: every character is read, none skipped."""
    out: dict = {}
    pos, n = 0, len(text)
    if not text.strip():
        raise ValueError("an empty polynomial")
    while pos < n:
        m = _TERM.match(text, pos)
        sign, coef, op, t, e1, e2 = m.groups()
        if m.end() == pos or (coef is None and t is None) or (op == "/" and coef is None) \
                or (op == "*" and coef is None) or (pos > 0 and sign is None):
            raise ValueError(f"not a Laurent polynomial in t at column {pos + 1}: "
                             f"{text[pos:pos + 20]!r}")
        c = int(coef) if coef else 1
        e = (int(e1 or e2) if (e1 or e2) else 1) if t else 0
        if op == "/":
            e = -e
        out[e] = out.get(e, 0) + (-c if sign == "-" else c)
        pos = m.end()
    return {e: c for e, c in out.items() if c}


def evaluate_text(text: str, t) -> Fraction:
    """The value at ``t`` of a polynomial written as arithmetic in ``t`` (``+ - * /``,
    ``^`` for powers, whole numbers): read independently of :func:`parse_laurent`, by
    Python's own parser with only those operations allowed, so that the two can be
    checked against each other."""
    import ast
    tree = ast.parse(text.replace("^", "**").strip(), mode="eval")
    ops = {ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b,
           ast.Mult: lambda a, b: a * b, ast.Div: lambda a, b: a / b,
           ast.Pow: lambda a, b: a ** b}

    def value(node):
        if isinstance(node, ast.Expression):
            return value(node.body)
        if isinstance(node, ast.BinOp) and type(node.op) in ops:
            right = value(node.right)
            if isinstance(node.op, ast.Pow) and (right.denominator != 1 or abs(right) > 99):
                raise ValueError("a power of t is a small whole number")
            return ops[type(node.op)](value(node.left), right)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = value(node.operand)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.Constant) and type(node.value) is int:
            return Fraction(node.value)
        if isinstance(node, ast.Name) and node.id == "t":
            return Fraction(t)
        raise ValueError(f"not a polynomial in t: {ast.dump(node)[:40]}")

    return value(tree)


def evaluate(poly: Poly, t) -> Fraction:
    """The value of ``{exponent: coefficient}`` at ``t``."""
    return sum((c * Fraction(t) ** e for e, c in poly.items()), Fraction(0))


#: the most crossings of a closure whose Jones polynomial is compared (2^n states)
JONES_CROSSINGS = 12


def knot_type_difference(a: State, b: State) -> str | None:
    """Why the closures of ``a`` and ``b`` are different knots, by an invariant that
    differs (the Alexander polynomial, then the Jones polynomial while the closure is
    small); ``None`` if none tells them apart."""
    from .closure import closed_rope
    if alexander(a) != alexander(b):
        return "their Alexander polynomials differ"
    if max(closed_rope(s.renumbered()).n for s in (a, b)) <= JONES_CROSSINGS \
            and jones(a) != jones(b):
        return "their Jones polynomials differ"
    return None
