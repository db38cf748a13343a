"""A plan's drawings kept in place: each state's drawing turned, scaled and moved to lie
as close as it can to the drawing of the state before.

An operation changes the rope in one region only, but every state is laid out on its
own (:func:`.layout.geometry`), so two consecutive drawings may differ by a turn, a
scale and a shift as well, and the ends jump from panel to panel.  Here each next
state's candidate drawings (:func:`.layout.drawings`) is scaled to the size of the
previous drawing (the diagonal of the box around it, so that every panel shows the
rope at one size) and then turned (never mirrored, which would draw
another state) and moved to best match the previous rope point by point along their
length, the ends weighted most (weighted least squares).  An orthogonal drawing is
turned by quarter turns only, so that it stays on its grid; another by any angle
(Kabsch's rotation).  A rope with one fixed end is turned about that end, which stays
where it was.  The candidate that fits best is kept, as fitted.
"""

from __future__ import annotations

from dataclasses import replace

from ..model.state import State
from .layout import Geometry, drawings

#: points along each rope that are matched
SAMPLES = 64
#: the weight of an end, and of a fixed end, against one point along the rope
END_WEIGHT, FIXED_WEIGHT = 24.0, 100.0


def resample(xy, m: int = SAMPLES):
    """``m`` points evenly spaced by arc length along the polyline ``xy``."""
    import numpy as np
    xy = np.asarray(xy, dtype=float)
    arc = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))]
    at = np.linspace(0.0, arc[-1], m)
    return np.stack([np.interp(at, arc, xy[:, k]) for k in range(2)], axis=1)


def size(xy) -> float:
    """The diagonal of the box around the points ``xy``."""
    import numpy as np
    xy = np.asarray(xy, float)
    return float(np.linalg.norm(xy.max(axis=0) - xy.min(axis=0)))


def fit(src, dst, weights, pivot: int | None = None, quarter_turns: bool = False):
    """The rotation ``R`` (det +1; a multiple of a quarter turn if ``quarter_turns``)
    and translation ``t`` minimising the weighted squared distance of ``R src + t`` to
    ``dst``, with point ``pivot`` of ``src`` put exactly on its match if given; and that
    distance's weighted mean."""
    import numpy as np
    w = np.asarray(weights, dtype=float) / np.sum(weights)
    if pivot is None:
        mu_s, mu_d = w @ src, w @ dst
    else:
        mu_s, mu_d = src[pivot], dst[pivot]
    a, b = src - mu_s, dst - mu_d
    if quarter_turns:
        rots = [np.array([[c, -s], [s, c]]) for c, s in ((1, 0), (0, 1), (-1, 0), (0, -1))]
    else:
        u, _, vt = np.linalg.svd((b * w[:, None]).T @ a)
        rots = [u @ np.diag([1.0, np.sign(np.linalg.det(u @ vt)) or 1.0]) @ vt]
    best = None
    for rot in rots:
        err = float(w @ np.sum((a @ rot.T - b) ** 2, axis=1))
        if best is None or err < best[2]:
            best = (rot, mu_d - rot @ mu_s, err)
    return best


def _weights(fixed) -> list[float]:
    w = [1.0] * SAMPLES
    w[0] = FIXED_WEIGHT if "left" in fixed else END_WEIGHT
    w[-1] = FIXED_WEIGHT if "right" in fixed else END_WEIGHT
    return w


def moved(g: Geometry, c: float, rot, t) -> Geometry:
    """``g`` scaled by ``c``, turned by ``rot`` and moved by ``t`` in the table's plane
    (heights kept)."""
    import numpy as np
    pts = np.array(g.points, dtype=float)
    pts[:, :2] = (c * pts[:, :2]) @ rot.T + t
    crossings = {k: tuple(c * rot @ np.asarray(xy, float) + t)
                 for k, xy in g.crossings.items()}
    return replace(g, points=pts, crossings=crossings)


def near(state: State, previous: Geometry, fixed=()) -> Geometry:
    """The drawing of ``state`` that lies closest to ``previous``, moved onto it."""
    import numpy as np
    before = np.asarray(previous.points)[:, :2]
    target = resample(before)
    weights = _weights(fixed)
    pivot = {("left",): 0, ("right",): SAMPLES - 1}.get(tuple(sorted(fixed)))
    best = None
    candidates = list(drawings(state))
    if any(g.method == "orthogonal" for g in candidates):  # tidier: never Tutte's then
        candidates = [g for g in candidates if g.method == "orthogonal"]
    for g in candidates:
        xy = np.asarray(g.points)[:, :2]
        c = size(before) / (size(xy) or 1.0)
        rot, t, err = fit(c * resample(xy), target, weights, pivot,
                          quarter_turns=g.method == "orthogonal")
        if best is None or err < best[0]:
            best = (err, moved(g, c, rot, t))
    return best[1]


def in_place(states, fixed=()) -> list[Geometry]:
    """The drawings of ``states`` in turn, each as close as it can lie to the one
    before; the first as :func:`.layout.geometry` draws it."""
    from .layout import geometry
    out: list[Geometry] = []
    for s in states:
        out.append(geometry(s) if not out else near(s, out[-1], fixed))
    return out
