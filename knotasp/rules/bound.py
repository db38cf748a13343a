"""The crossing-count bound of a planning problem: how much one operation can change
the walk (``encodings/plan/bound.lp``).

With the built-in operation files alone, the bound is the built-in one (program part
``builtin``).  With extension files, clingo derives it from the rules, over generic
walks, within :data:`DERIVE_TIME` seconds; if it cannot prove the largest change in
that time, the planner uses no bound and says so.  A declaration in an extension
file is never trusted: a bound too small would cut real plans.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from functools import lru_cache

import clingo

from ..resources import encoding_text
from .control import control, ground, solve_interruptible
from .encoding import Encoding, fixed_facts

#: seconds allowed for deriving the bound of extension files
DERIVE_TIME = 2.0


@dataclass(frozen=True)
class ChangeBound:
    """No operation changes the walk by more than ``passages`` (``None``: unknown).
    ``source`` is ``"built-in"``, ``"derived"`` or ``"none"``."""

    passages: int | None
    source: str
    #: seconds spent deriving it
    time: float = 0.0

    def to_json(self) -> dict:
        return {"passages": self.passages, "source": self.source,
                "time": round(self.time, 4)}

    def facts(self) -> list[str]:
        """The fact ``change_bound(D)`` for goal.lp; none without a bound."""
        return [] if self.passages is None else [f"change_bound({self.passages})."]

    def fewest_steps(self, n0: int, n_goal: int) -> int:
        """The fewest transitions from ``n0`` to ``n_goal`` crossings that the bound
        allows: ``|2 n0 - 2 n_goal| / D`` rounded up (0 without a bound).  Shorter
        horizons fail goal.lp's redundant test, so they need no solving."""
        d = self.passages
        return -(-abs(2 * n0 - 2 * n_goal) // d) if d else 0


def change_bound(encoding: Encoding, fixed, max_len: int) -> ChangeBound:
    """The bound for planning with ``encoding`` over walks of at most ``max_len``
    passages (derived within :data:`DERIVE_TIME` seconds for extension files)."""
    if not encoding.extra:
        return ChangeBound(builtin_bound(), "built-in")
    return derive_bound(encoding, fixed, max_len, DERIVE_TIME)


@lru_cache(maxsize=None)
def _builtin_part() -> clingo.Control:
    ctl = control()
    ctl.add("base", [], encoding_text("plan/bound.lp"))
    ground(ctl, [("builtin", [])])
    return ctl


@lru_cache(maxsize=None)
def builtin_bound() -> int:
    """``change_bound/1`` of plan/bound.lp's part ``builtin`` (read once per process)."""
    (d,) = [a.symbol.arguments[0].number
            for a in _builtin_part().symbolic_atoms.by_signature("change_bound", 1)]
    return d


@lru_cache(maxsize=None)
def builtin_changes() -> dict[str, tuple[int, int]]:
    """``crossing_change/3`` of plan/bound.lp's part ``builtin``: the crossing-count
    change ``(fewest, most)`` of every operation of each built-in operation file."""
    return {a.symbol.arguments[0].string: (a.symbol.arguments[1].number,
                                           a.symbol.arguments[2].number)
            for a in _builtin_part().symbolic_atoms.by_signature("crossing_change", 3)}


@lru_cache(maxsize=4096)
def ops_for(encoding: Encoding, n: int, lo: int, hi: int) -> tuple[Encoding, bool]:
    """What a search that wants only results of ``lo..hi`` crossings loads for a state
    of ``n`` crossings: ``encoding`` with only the built-in operation files whose
    results can lie in the window (``crossing_change/3``), and whether the rules must
    still test the window (``window.lp``): not when every result of those files lies
    in it.  Extension files are always kept and always tested: their changes are not
    declared."""
    changes = builtin_changes()
    files = encoding.op_files()
    keep = tuple(name for name in files
                 if name not in changes
                 or (n + changes[name][0] <= hi and n + changes[name][1] >= lo))
    test = bool(encoding.extra) or any(
        name not in changes or n + changes[name][0] < lo or n + changes[name][1] > hi
        for name in keep)
    return (encoding if keep == files else replace(encoding, ops=keep)), test


def derive_bound(encoding: Encoding, fixed, max_len: int,
                 time_limit: float | None = DERIVE_TIME) -> ChangeBound:
    """Derive the bound from the rules (program part ``bound``): the largest change of
    length any operation makes to any walk of at most ``max_len`` passages, proven
    within ``time_limit`` seconds (``None``: no limit), else ``source="none"``."""
    t0 = time.perf_counter()
    ctl = control()
    encoding.add_to(ctl, plan=True)
    ctl.add("base", [], "\n".join([f"max_len({max_len}).", *fixed_facts(fixed)]))
    n = clingo.Number
    ground(ctl, [("base", []), ("bound", []), ("step", [n(0)]), ("trans", [n(1)]), ("edit", [n(1)])])
    ctl.configuration.solve.opt_mode = "opt"
    best: list[int] = []

    def on_model(m):
        best[:] = [s.arguments[0].number for s in m.symbols(atoms=True)
                   if s.name == "change" and len(s.arguments) == 1]

    res, stopped = solve_interruptible(ctl, on_model,
                                       None if time_limit is None else t0 + time_limit)
    spent = time.perf_counter() - t0
    if stopped:
        return ChangeBound(None, "none", spent)
    # unsatisfiable: no operation applies to any walk, so no step changes anything
    return ChangeBound(max(best, default=0), "derived", spent)


# -- the bound of crossings and writhe -------------------------------------------------

@lru_cache(maxsize=None)
def builtin_writhe_changes() -> dict[str, int]:
    """``writhe_change/2`` of plan/bound.lp's part ``builtin``: the most each built-in
    operation file changes the split writhe (:func:`writhes`), both parts' changes
    added."""
    return {a.symbol.arguments[0].string: a.symbol.arguments[1].number
            for a in _builtin_part().symbolic_atoms.by_signature("writhe_change", 2)}


def writhes(passages) -> tuple[int, int]:
    """The split writhe of a walk of ``(crossing, sign, layer)`` passages (plan/bound.lp,
    part ``writhe``): the sums of the types (+1, -1) of the crossings met first above,
    and of those met first below.  Renumbering keeps it; a flip swaps the two."""
    seen: set = set()
    split = {"a": 0, "b": 0}
    for c, g, layer in passages:
        if c not in seen:
            seen.add(c)
            split[layer] += 1 if g == "+" else -1
    return split["a"], split["b"]


@dataclass(frozen=True)
class TransitionBound:
    """The fewest transitions between two states that the loaded operation files
    allow, from their crossing counts and split writhes alone: each file's operations
    change the count by ``crossing_change/3`` and the split writhe by at most
    ``writhe_change/2`` (plan/bound.lp), so a plan is at least as long as the
    shortest sequence of such changes, which a breadth-first search over
    (crossings still to add, writhe still to change) finds.  Turning the rope over
    swaps the two parts of a split writhe, so the bound is the smaller of the two
    orientations.  It is at least the crossing-count bound of :class:`ChangeBound`."""

    #: the changes one transition makes: (crossings, writhe)
    moves: tuple

    def fewest(self, n0: int, w0: tuple, n1: int, w1: tuple) -> int:
        """The fewest transitions from ``n0`` crossings of split writhe ``w0`` to
        ``n1`` of ``w1`` (a flip of either allowed)."""
        a0, b0 = w0
        a1, b1 = w1
        d = min(abs(a1 - a0) + abs(b1 - b0), abs(b1 - a0) + abs(a1 - b0))
        return self._table(n1 - n0, d)

    def between(self, s, t) -> int:
        """:meth:`fewest` between the walks ``s`` and ``t`` (states or keys)."""
        ps = getattr(s, "passages", s)
        pt = getattr(t, "passages", t)
        return self.fewest(len(ps) // 2, writhes(ps), len(pt) // 2, writhes(pt))

    def _table(self, dn: int, dw: int) -> int:
        depth = 16
        while True:
            got = _distances(self.moves, depth).get((dn, dw))
            if got is not None:
                return got
            if depth >= DEPTH:   # more than DEPTH moves: a bound of DEPTH + 1
                return DEPTH + 1
            depth = min(2 * depth, DEPTH)


#: the most transitions the bound of crossings and writhe counts exactly (past it,
#: it says DEPTH + 1, still a lower bound); no search plans that far
DEPTH = 64


@lru_cache(maxsize=64)
def _distances(moves: tuple, depth: int) -> dict:
    """The fewest moves to each (crossings to add, writhe to change) within
    ``depth`` moves: a breadth-first search back from (0, 0), where a move
    ``(dn, dw)`` takes (x, y) to (x - dn, y') with ``|y' - y| <= dw``, y' >= 0."""
    dist = {(0, 0): 0}
    frontier = [(0, 0)]
    for k in range(1, depth + 1):
        nxt = []
        for x, y in frontier:
            for dn, dw in moves:
                for z in range(max(0, y - dw), y + dw + 1):
                    p = (x + dn, z)
                    if p not in dist:
                        dist[p] = k
                        nxt.append(p)
        frontier = nxt
    return dist


@lru_cache(maxsize=64)
def transition_bound(encoding: Encoding) -> TransitionBound | None:
    """The bound of crossings and writhe for ``encoding``'s operation files; None
    with extension files, whose changes are not declared (nor derived)."""
    if encoding.extra:
        return None
    crossings, writhe = builtin_changes(), builtin_writhe_changes()
    moves = set()
    for name in encoding.op_files():
        lo, hi = crossings[name]
        for dn in range(lo, hi + 1):
            moves.add((dn, writhe[name]))
    return TransitionBound(tuple(sorted(moves)))
