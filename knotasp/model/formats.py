"""Knot codes of other tools, read and written: one documented mapping each to the
paper's notation (README, "Sign convention": the paper's type ``+`` is knot sign -1).

* ``paper``: the notation, ``E_l-C1+a-C2+b-...-E_r``.
* ``ext-gauss``: the extended Gauss code of an open curve as pyknotid writes it,
  ``1+c,2-c,3+c,1-c,2+c,3-c``: one entry per passage along the rope, the crossing's
  number, ``+`` over or ``-`` under, and ``c`` (clockwise) for knot sign +1 or ``a``
  (anticlockwise) for -1.  pyknotid computes that letter as the sign of o x u, the
  over strand's direction crossed with the under strand's, which is the knot sign,
  as ``knotasp from-curve`` does.  The same information as the notation: the round
  trip is exact.
* ``gauss``: the signed Gauss code of the closure as regina reads and writes it,
  ``O1+U2-O3+U1+...``: ``O``/``U`` over or under, the crossing, ``+``/``-`` its knot
  sign.
* ``pd``: the planar diagram code of the closure, as KnotInfo and KnotTheory write it,
  ``X[1,5,2,4] X[3,1,4,6] X[5,3,6,2]`` (or the list of 4-tuples that spherogram and
  regina take): the arcs of the closed knot are numbered 1..2n along it, arc k
  running from the k-th passage to the next, and each crossing lists its four arcs
  counter-clockwise from the incoming under arc.
* ``dt``: the Dowker-Thistlethwaite code of the closure, ``4 6 2``: along the
  closed knot the passages are numbered 1..2n, and for the odd numbers in turn the
  code gives the even partner, negative where the even passage is over.  It does not
  give the crossings' types, so reading it finds a planar assignment (up to the
  mirror image).
* ``twisted``: the rope topology of TWISTED's rope-knot environments (softgym's
  ``RopeTopology``), a 4 x 2n array of integers, written as a nested list
  ``[[0,1],[1,0],[1,-1],[-1,-1]]``.  Column k is the rope's k-th passage (from 0,
  along the rope); its rows are the passage's number k (TWISTED's segment number), the
  column of the other passage of the same crossing, ``1`` over or ``-1`` under, and the
  crossing's sign, the sign of o x u seen from above (the knot sign: ``+`` type
  ``-``).  An open rope, like ``ext-gauss``: the round trip is exact.

**Closing a rope.**  ``gauss``, ``pd`` and ``dt`` describe the closed knot.  knotasp
closes the rope by an arc from E_r back to E_l through the face in which both ends
lie, so the closure adds no crossing; ``knotasp show`` says whether the ends share a
face.  When they do not, the arc runs above the whole rope, over the fewest strands
(knotasp/model/closure.py), and each strand it passes over is a crossing of the closure.

**Opening a closed code.**  Reading ``gauss`` or ``pd`` cuts the closed knot open in
one arc, and the rope begins with the passage after the cut: for ``gauss``,
``cut=K`` makes the code's passage K (counted from 0) the rope's first (default 0);
for ``pd``, ``cut=K`` cuts arc K, so the rope begins with the passage at its end
(default: the last arc, so that arc 1 runs from the rope's first passage).
Both ends then lie in the faces beside that arc, so the rope is realizable exactly
when the code is planar, which is checked.
"""

from __future__ import annotations

import json
import re

from .. import limits
from ..errors import KnotaspInputError, reading
from .closure import closed_rope
from .planarity import KNOT_SIGN, PAPER_TYPE, is_realizable
from .state import Passage, State

FORMATS = ("paper", "ext-gauss", "gauss", "pd", "dt", "twisted")
#: the most crossings a DT code may have to be read (its crossing types are found by
#: trying every assignment for a planar one)
DT_MAX = 10


def _bad(message: str, token: str | None = None) -> KnotaspInputError:
    return KnotaspInputError(message, kind="bad-code", source="code", token=token)


def _check(passages: list, fmt: str) -> State:
    """The rope of ``passages`` as a state, renumbered, if it is one."""
    if len(passages) > 2 * limits.STATE_CROSSINGS:
        raise KnotaspInputError(f"a code of {len(passages) // 2} crossings: knotasp reads "
                                f"states of at most {limits.STATE_CROSSINGS} crossings "
                                "(docs/limits.md)", kind="too-large")
    seen: dict = {}
    for p in passages:
        seen.setdefault(p.crossing, []).append(p)
    for c, ps in seen.items():
        if len(ps) != 2:
            raise _bad(f"crossing {c} is met {len(ps)} time{'s' if len(ps) != 1 else ''} "
                       f"in the {fmt} code; every crossing is met twice", str(c))
        if {p.layer for p in ps} != {"a", "b"}:
            raise _bad(f"crossing {c} must be passed once over and once under", str(c))
        if ps[0].sign != ps[1].sign:
            raise _bad(f"crossing {c} has two different signs", str(c))
    state = State(tuple(passages)).renumbered()
    if not is_realizable(state):
        raise _bad(f"the {fmt} code is not planar: no rope in 3-D has these crossings in "
                   "this order")
    return state


# -- extended Gauss (pyknotid) ------------------------------------------------------------
def to_ext_gauss(state: State) -> str:
    return ",".join(f"{p.crossing}{'+' if p.layer == 'a' else '-'}"
                    f"{'c' if KNOT_SIGN[p.sign] > 0 else 'a'}" for p in state.passages)


def from_ext_gauss(text: str) -> State:
    text = text.strip()
    if not text:
        return State(())
    passages = []
    for token in (t.strip() for t in text.split(",")):
        m = re.fullmatch(r"(\d+)([+-])([ca])", token)
        if m is None:
            raise _bad(f"expected an entry like 1+c or 2-a (crossing, + over or - under, "
                       f"c or a), got {token!r}", token)
        c, over, hand = m.groups()
        passages.append(Passage(int(c), PAPER_TYPE[1 if hand == "c" else -1],
                                "a" if over == "+" else "b"))
    return _check(passages, "ext-gauss")


# -- TWISTED's rope topology (softgym RopeTopology) ------------------------------------------
#: the rows of a TWISTED array
TWISTED_ROWS = ("segment number", "corresponding", "over/under", "sign")


def twisted_array(state: State) -> list[list[int]]:
    """The 4 x 2n array of TWISTED's rope topology (module description)."""
    pos = state.positions()
    other = {}
    for p1, p2 in pos.values():
        other[p1 - 1], other[p2 - 1] = p2 - 1, p1 - 1
    ps = state.passages
    return [list(range(len(ps))), [other[k] for k in range(len(ps))],
            [1 if p.layer == "a" else -1 for p in ps], [KNOT_SIGN[p.sign] for p in ps]]


def to_twisted(state: State) -> str:
    return "[" + ",".join("[" + ",".join(map(str, row)) + "]"
                          for row in twisted_array(state)) + "]"


def integer_lists(text: str):
    """Lists (or tuples) of whole numbers nested at most two deep, such as
    ``[(1,5,2,4), (3,1,4,6)]`` or ``[[0,1],[1,0]]``, read as lists; a ValueError for
    anything else.  Not Python's ``literal_eval``, which outside text can make take
    gigabytes (``'~' * 50000 + '1'``) or recurse past the stack."""
    if not re.fullmatch(r"[\[\]()\d\s,+-]*", text, re.ASCII):
        raise ValueError("only brackets, commas and whole numbers may stand in it")
    depth = 0
    for ch in text:
        if ch in "[(":
            depth += 1
            if depth > 2:
                raise ValueError("nested more than two deep")
        elif ch in "])":
            depth -= 1
    compact = text.replace("(", "[").replace(")", "]")
    compact = re.sub(r"(?<![\d])\+", "", compact)  # +3 is 3
    compact = re.sub(r",\s*\]", "]", compact)  # a trailing comma, as Python allows
    return json.loads(compact)


def from_twisted(text: str) -> State:
    text = text.strip()
    example = "[[0,1],[1,0],[1,-1],[-1,-1]]"
    try:
        rows = integer_lists(text) if text else None
        rows = [list(r) for r in rows]
    except (ValueError, TypeError) as e:
        why = f" ({e})" if isinstance(e, ValueError) and "whole numbers" in str(e) else ""
        raise _bad(f"expected TWISTED's 4 x 2n array as a nested list, such as {example}"
                   f"{why}", text[:40]) from None
    if len(rows) != 4:
        raise _bad(f"a TWISTED array has 4 rows ({', '.join(TWISTED_ROWS)}), not "
                   f"{len(rows)}", text[:40])
    m = len(rows[0])
    for name, row in zip(TWISTED_ROWS, rows):
        if len(row) != m:
            raise _bad(f"the rows of a TWISTED array have one length; its {name} row has "
                       f"{len(row)} entries, not {m}", str(row)[:40])
        bad = next((x for x in row if type(x) is not int), None)
        if bad is not None:
            raise _bad(f"the entries of a TWISTED array are whole numbers, not {bad!r}",
                       str(bad)[:20])
    number, partner, over, sign = rows
    if m % 2 or number != list(range(m)):
        raise _bad(f"the first row of a TWISTED array numbers its columns 0 to 2n-1 in "
                   f"order, got {number[:8]}", str(number)[:40])
    for k in range(m):
        j = partner[k]
        where = f"column {k}"
        if not 0 <= j < m or j == k or partner[j] != k:
            raise _bad(f"{where}: its corresponding passage must be another column whose "
                       f"own corresponding passage is {k}, got {j}", str(j))
        if over[k] not in (1, -1) or over[j] != -over[k]:
            raise _bad(f"{where}: over/under is 1 or -1, the opposite of its corresponding "
                       f"column {j}'s", str(over[k]))
        if sign[k] not in (1, -1) or sign[j] != sign[k]:
            raise _bad(f"{where}: the sign is 1 or -1, the same as its corresponding "
                       f"column {j}'s", str(sign[k]))
    passages = [Passage(min(k, partner[k]) + 1, PAPER_TYPE[sign[k]],
                        "a" if over[k] == 1 else "b") for k in range(m)]
    return _check(passages, "twisted")


# -- closing and opening --------------------------------------------------------------------
def closed(state: State) -> State:
    """The rope whose ends share a face and whose closure is ``state``'s
    (:func:`knotasp.model.closure.closed_rope`: an arc in the face of both ends, or one
    above the whole rope)."""
    return closed_rope(state) if state.n else state


def _cut(passages: list, cut: int, fmt: str) -> list:
    if not 0 <= cut < max(len(passages), 1):
        raise _bad(f"cut={cut}: the {fmt} code has {len(passages)} arcs, 0 to "
                   f"{len(passages) - 1}", str(cut))
    return passages[cut:] + passages[:cut]


# -- signed Gauss (regina) ------------------------------------------------------------------
def to_gauss(state: State) -> str:
    # crossings numbered by first appearance along the code (a closing arc's crossings
    # too), so that reading the code back and writing it again gives the same text
    state = closed(state).renumbered()
    return "".join(f"{'O' if p.layer == 'a' else 'U'}{p.crossing}"
                   f"{'+' if KNOT_SIGN[p.sign] > 0 else '-'}" for p in state.passages)


def from_gauss(text: str, cut: int = 0) -> State:
    compact = re.sub(r"[\s,]+", "", text)
    if not compact:  # no crossing: the straight rope
        return State(())
    tokens = re.findall(r"[OoUu]\d+[+-]", compact)
    if "".join(tokens) != compact:
        raise _bad("expected a signed Gauss code such as O1+U2-O3+U1+O2-U3+ (O or U, the "
                   "crossing, its sign)", text.strip()[:40])
    passages = [Passage(int(t[1:-1]), PAPER_TYPE[1 if t[-1] == "+" else -1],
                        "a" if t[0] in "Oo" else "b") for t in tokens]
    return _check(_cut(passages, cut, "gauss"), "gauss")


# -- PD (KnotInfo, KnotTheory, spherogram) -------------------------------------------------------
def pd_tuples(state: State) -> list[tuple[int, int, int, int]]:
    """The PD code of the closure as 4-tuples, one per crossing (by number)."""
    state = closed(state)
    m = len(state.passages)
    out = []
    for c, (p1, p2) in sorted(state.positions().items()):
        over, under = (p1, p2) if state.passages[p1 - 1].layer == "a" else (p2, p1)
        u_in, u_out = (under - 1) or m, under
        o_in, o_out = (over - 1) or m, over
        if KNOT_SIGN[state.passages[p1 - 1].sign] > 0:
            out.append((u_in, o_out, u_out, o_in))
        else:
            out.append((u_in, o_in, u_out, o_out))
    return out


def to_pd(state: State) -> str:
    return " ".join(f"X[{','.join(map(str, t))}]" for t in pd_tuples(state))


def from_pd(text: str, cut: int | None = None) -> State:
    text = text.strip()
    if text.startswith("PD["):
        text = text[3:-1].strip()
    if text in ("", "[]"):  # no crossing: the straight rope
        return State(())
    try:
        if text.startswith("X"):
            tuples = [tuple(int(x) for x in m.split(","))
                      for m in re.findall(r"X\[\s*([\d\s,]+?)\s*\]", text)]
            if not tuples:
                raise ValueError
        else:
            tuples = [tuple(t) for t in integer_lists(text)]
    except (ValueError, SyntaxError, TypeError):
        raise _bad("expected a PD code such as X[1,5,2,4] X[3,1,4,6] X[5,3,6,2] or "
                   "[(1,5,2,4), ...]", text[:40]) from None
    if any(len(t) != 4 for t in tuples):
        raise _bad("every crossing of a PD code has 4 arcs")
    bad = next((a for t in tuples for a in t if type(a) is not int), None)
    if bad is not None:
        raise _bad(f"the arcs of a PD code are whole numbers, not {bad!r}", str(bad)[:20])
    m = 2 * len(tuples)
    uses: dict = {}
    for t in tuples:
        for a in t:
            uses[a] = uses.get(a, 0) + 1
    if sorted(uses) != list(range(1, m + 1)) or set(uses.values()) != {2}:
        raise _bad(f"the arcs of a PD code of {len(tuples)} crossings are 1 to {m}, each "
                   "met twice")
    passages: dict[int, Passage] = {}  # the passage at the end of each arc
    for c, (i, j, k, l) in enumerate(tuples, start=1):
        # the under strand runs i -> k; the over strand j -> l or l -> j, by the arc
        # numbering along the knot, and so the sign
        if k != i % m + 1:
            raise _bad(f"crossing {c}: its under strand must run from arc {i} into arc "
                       f"{i % m + 1}", f"{i},{j},{k},{l}")
        forward, backward = l == j % m + 1, j == l % m + 1  # over runs j -> l / l -> j
        if forward and backward:  # one crossing, two arcs: arc i ends under here
            forward = j != i
        if forward:  # over runs j -> l: from the right of the under strand
            sign, o_in = -1, j
        elif backward:
            sign, o_in = 1, l
        else:
            raise _bad(f"crossing {c}: its over strand must join two consecutive arcs",
                       f"{i},{j},{k},{l}")
        passages[i] = Passage(c, PAPER_TYPE[sign], "b")
        passages[o_in] = Passage(c, PAPER_TYPE[sign], "a")
    # the rope begins with the passage at the end of arc `cut` (default: the last arc,
    # so that arc 1 runs from the rope's first passage to its second)
    cut = m if cut is None else cut
    if not 1 <= cut <= m:
        raise _bad(f"cut={cut}: the arcs of this PD code are 1 to {m}", str(cut))
    return _check([passages[(cut - 1 + k) % m + 1] for k in range(m)], "pd")


# -- DT (Dowker-Thistlethwaite) --------------------------------------------------------------
def to_dt(state: State) -> str:
    """The DT code of the closure: along the closed knot the passages are numbered
    1..2n; every crossing has an odd and an even number, and for the odd numbers
    1, 3, ... in turn the code gives the even partner, negative when the even
    passage is the over one."""
    state = closed(state)
    pos = state.positions()
    out = []
    for odd in range(1, len(state.passages) + 1, 2):
        c = state.passages[odd - 1].crossing
        p1, p2 = pos[c]
        even = p2 if p1 == odd else p1
        if even % 2:
            raise _bad("this diagram's passages do not alternate odd and even at every "
                       "crossing, so it has no DT code")
        out.append(-even if state.passages[even - 1].layer == "a" else even)
    return " ".join(map(str, out))


def from_dt(text: str, cut: int = 0) -> State:
    """A rope from a DT code, cut open before passage 1 (before passage ``cut`` + 1,
    counted from 0 as for ``gauss``).  A DT code does not give
    the crossings' types: those of a planar diagram are found by trying every
    assignment (the first crossing's type is fixed: the other choice is the mirror
    image of the projection, the same diagram seen in a mirror, so the knot may come
    out as its mirror image)."""
    where = _dt_passages(text)
    if not where:
        return State(())
    for state in _dt_assignments(where):
        # cut elsewhere: the closed diagram is planar, so every opening is a rope
        return State(tuple(_cut(list(state.passages), cut, "dt"))).renumbered()
    raise _bad("the DT code is not planar: no knot diagram has it")


def _dt_passages(text: str) -> dict:
    """A DT code read and checked: passage number -> (crossing, over?)."""
    try:
        evens = [int(x) for x in re.split(r"[\s,]+", text.strip()) if x]
    except ValueError:
        raise _bad("expected a DT code of even numbers such as 4 6 2", text.strip()[:40]) \
            from None
    n = len(evens)
    if n and sorted(abs(e) for e in evens) != list(range(2, 2 * n + 1, 2)):
        raise _bad(f"a DT code of {n} crossings holds the even numbers 2 to {2 * n}, each "
                   "once (wrong parity or a repeated number)", text.strip()[:40])
    if n > DT_MAX:
        raise _bad(f"this version reads DT codes of at most {DT_MAX} crossings")
    where = {}
    for k, e in enumerate(evens, start=1):
        where[2 * k - 1] = (k, e > 0)
        where[abs(e)] = (k, e < 0)
    return where


def _dt_assignments(where: dict):
    """Each planar choice of the crossings' types for a DT code's passages, the first
    crossing's type fixed (the other is the mirror image)."""
    from itertools import product
    n = len(where) // 2
    for types in product("+-", repeat=n - 1):
        sign = ("+", *types)
        passages = [Passage(c, sign[c - 1], "a" if over else "b")
                    for c, over in (where[q] for q in range(1, 2 * n + 1))]
        state = State(tuple(passages)).renumbered()
        if is_realizable(state):
            yield state


def dt_readings(text: str) -> list[State]:
    """Every diagram a DT code can be, as ropes cut before passage 1: one per planar
    choice of the crossings' types, up to the mirror image.  A prime diagram has one;
    a composite one has one per way of turning a summand over (the square knot's
    ``4 6 2 10 12 8`` is also the granny's), which a DT code does not record."""
    where = _dt_passages(text)
    if not where:
        return [State(())]
    readings = list(_dt_assignments(where))
    if not readings:
        raise _bad("the DT code is not planar: no knot diagram has it")
    return readings


# -- one entry point ----------------------------------------------------------------------------
def from_code(text: str, fmt: str, cut: int | None = None) -> State:
    """The state of ``text`` in format ``fmt`` (see the module's description)."""
    if not isinstance(text, str):
        raise KnotaspInputError(f"a code is text, not {type(text).__name__}", kind="bad-code")
    if fmt not in FORMATS:
        raise KnotaspInputError(f"unknown format {fmt!r}: expected one of "
                                f"{', '.join(FORMATS)}", kind="usage", token=str(fmt))
    if len(text) > limits.TEXT_CHARS:
        raise KnotaspInputError(f"the code has {len(text)} characters, more than the "
                                f"{limits.TEXT_CHARS} knotasp reads", kind="too-large")
    too_long = re.search(r"\d{%d,}" % (limits.NUMBER_DIGITS + 1), text)
    if too_long:
        raise KnotaspInputError(f"the number {too_long.group()[:12]}... has more than "
                                f"{limits.NUMBER_DIGITS} digits", kind="bad-code",
                                token=too_long.group()[:20])
    return _from_code(text, fmt, cut)


@reading("the code", "bad-code")
def _from_code(text: str, fmt: str, cut: int | None) -> State:
    from .notation import parse
    if fmt == "paper":
        return parse(text)
    if fmt == "ext-gauss":
        return from_ext_gauss(text)
    if fmt == "gauss":
        return from_gauss(text, cut or 0)
    if fmt == "pd":
        return from_pd(text, cut)
    if fmt == "dt":
        return from_dt(text, cut or 0)
    if fmt == "twisted":
        return from_twisted(text)
    raise KnotaspInputError(f"unknown format {fmt!r}: expected one of {', '.join(FORMATS)}",
                            kind="usage", token=fmt)


def to_code(state: State, fmt: str) -> str:
    """``state`` written in format ``fmt``; a state of no crossing is ``[]`` in PD
    and the empty text in the other codes."""
    state = state.renumbered()
    if fmt == "pd" and state.n == 0:
        return "[]"
    if fmt == "paper":
        return state.notation()
    if fmt == "ext-gauss":
        return to_ext_gauss(state)
    if fmt == "gauss":
        return to_gauss(state)
    if fmt == "pd":
        return to_pd(state)
    if fmt == "dt":
        return to_dt(state)
    if fmt == "twisted":
        return to_twisted(state)
    raise KnotaspInputError(f"unknown format {fmt!r}: expected one of {', '.join(FORMATS)}",
                            kind="usage", token=fmt)
