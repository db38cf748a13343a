"""The rope's shape read back: its centre line as a crossing state (``from-curve``'s
reading, :func:`knotasp.drawing.curve.read_curve`), and where each passage, segment
and crossing of that state lies on the physical rope."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..drawing.curve import read_curve
from ..model.state import State


@dataclass
class Shape:
    """A rope's centre line (``points``, from E_l to E_r) and its reading."""

    points: np.ndarray
    #: the state read back, renumbered
    state: State
    #: arc length at every point
    arc: np.ndarray
    #: arc length of each passage of :attr:`state`, in walk order
    passages: np.ndarray

    @classmethod
    def of(cls, points) -> "Shape":
        p = np.asarray(points, dtype=float)
        state, where = read_curve(p)
        arc = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))]
        idx = np.arange(len(p))
        return cls(p, state, arc, np.interp(np.asarray(where, dtype=float), idx, arc))

    @property
    def length(self) -> float:
        return float(self.arc[-1])

    def at(self, s: float) -> np.ndarray:
        """The point at arc length ``s``."""
        s = float(np.clip(s, 0.0, self.length))
        return np.array([np.interp(s, self.arc, self.points[:, k]) for k in range(3)])

    def tangent(self, s: float, h: float = 0.01) -> np.ndarray:
        """The unit tangent in the table's plane at ``s``, from E_l towards E_r."""
        d = self.at(s + h) - self.at(s - h)
        d[2] = 0.0
        n = np.linalg.norm(d)
        return d / n if n > 0 else np.array([1.0, 0.0, 0.0])

    def segment(self, k: int) -> tuple[float, float]:
        """The arc-length interval of segment ``k`` (0: from E_l to the first
        passage; the last: from the last passage to E_r)."""
        bounds = np.r_[0.0, self.passages, self.length]
        return float(bounds[k]), float(bounds[k + 1])

    def crossing(self, planned: State, c: int) -> np.ndarray:
        """Where crossing ``c`` of ``planned`` (the same state, up to renumbering and
        flip) lies: the midpoint of its two passages on the rope, on the table."""
        i, j = [k for k, p in enumerate(planned.passages) if p.crossing == c]
        x = (self.at(self.passages[i]) + self.at(self.passages[j])) / 2
        x[2] = 0.0
        return x

    def crossings(self) -> list[tuple[float, float, str]]:
        """Each crossing as the arc lengths of its over and its under passage, and its
        type."""
        where: dict = {}
        for s_k, p in zip(self.passages, self.state.passages):
            where.setdefault(p.crossing, {"type": p.sign})[p.layer] = float(s_k)
        return [(w["a"], w["b"], w["type"]) for w in where.values()]


#: how far (m) along the rope a crossing's passages may move between two readings and
#: still be the same pieces of rope
SAME_PIECE = 0.02


def passed_through(before: Shape, after: Shape, tol: float = SAME_PIECE):
    """A crossing of ``before`` whose two pieces of rope still cross in ``after``, but
    the other way over and so of the other type: a crossing change, which only a rope
    passing through itself makes between two close readings.  (Turning the pieces over
    together, as R_p does, also swaps over and under, but keeps the type.)  The arc
    lengths (over, under) of that crossing before, or ``None``."""
    for over, under, kind in before.crossings():
        for o, u, k in after.crossings():
            if abs(o - under) < tol and abs(u - over) < tol and k != kind:
                return over, under
    return None
