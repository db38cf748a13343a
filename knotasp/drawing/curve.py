"""A rope's geometry read as its crossing state: a polyline of 3-D points, ordered
from E_l to E_r, projected to the xy-plane.

Each self-intersection of the projection is a crossing; the strand that is higher
there (larger z) passes it above (layer ``a``), the other below (``b``).  Its type
follows from the handedness: with ``o`` and ``u`` the directions of the over and
the under strand in the plane (along the walk from E_l), the knot sign is the sign
of ``o x u`` (positive when the under strand passes from right to left under the
over strand), and the paper's type is ``-`` for knot sign +1 and ``+`` for -1
(README, "Sign convention").  The crossings are then numbered by first appearance
along the rope.

The rope may be seen along another direction than z (``direction``): the points are
turned so that it becomes z, by a right-handed frame, which keeps every crossing's
handedness.  Repeated points, and consecutive points one above the other in the view
(what simulators and perception give), make no segment of the projection and are
passed over; the heights on either side are kept.

Degenerate geometry is bad input, named by point or segment (segment i joins points
i and i+1, both counted from 0): NaN, infinite or huge coordinates, fewer than 2 points, a
closed curve, a rope of no length in the view, segments that touch or overlap in the plane
(tangent, collinear, or meeting at a vertex), a crossing where both strands have the
same height, and three strands through one point.

Candidate pairs of segments come from a uniform grid over the plane (numpy), so that
10^4 points take milliseconds, not the 10^8 pair tests of a double loop.
"""

from __future__ import annotations

import json
from pathlib import Path

from ..errors import KnotaspInputError, reading
from ..model.planarity import KNOT_SIGN
from ..model.state import Passage, State

#: formats of a points file, by suffix
FORMATS = {".csv": "csv", ".txt": "csv", ".json": "json", ".npy": "npy"}


def numpy_module(what: str = "reading a curve"):
    """numpy, or bad input saying that ``what`` needs the draw extra."""
    try:
        import numpy
    except ImportError:
        raise KnotaspInputError(f"{what} needs numpy: pip install 'knotasp[draw]'",
                                kind="missing-extra") from None
    return numpy


def _bad(message: str, source, line=None) -> KnotaspInputError:
    return KnotaspInputError(message, kind="bad-curve", source=source, line=line)


@reading("the points", "bad-curve", source_arg=0)
def read_points(path, fmt: str | None = None):
    """The points of a curve file as an (N, 3) float array: CSV (``x,y,z`` per line,
    ``#`` comments and one header line allowed), JSON (``[[x,y,z], ...]``) or a
    NumPy ``.npy`` array of shape (N, 3)."""
    np = numpy_module()
    if str(path) == "-":  # standard input: the format given, else JSON or CSV by its text
        import sys
        if fmt == "npy":
            return _npy(np, sys.stdin.buffer.read(), "<stdin>")
        text = sys.stdin.read()
        fmt = fmt or ("json" if text.lstrip()[:1] in ("[", "{") else "csv")
        return _parse_text(np, text, fmt, "<stdin>")
    path = Path(path)
    src = str(path)
    fmt = fmt or FORMATS.get(path.suffix.lower())
    if fmt not in ("csv", "json", "npy"):
        raise KnotaspInputError(f"unknown points format of {path.name}: expected .csv, "
                                ".json or .npy (or --points-format)", kind="usage",
                                source=src)
    if path.exists() and not path.is_file():  # a pipe would wait for a writer
        raise KnotaspInputError("not a regular file (a directory, pipe or device): give a "
                                "points file", kind="missing-file", source=src)
    try:
        if fmt == "npy":
            return _npy(np, path.read_bytes(), src)
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise KnotaspInputError(f"no such file: {path}", kind="missing-file",
                                source=src) from None
    except (OSError, UnicodeDecodeError) as e:
        raise KnotaspInputError(f"cannot read points file: {e}", kind="missing-file",
                                source=src) from None
    return _parse_text(np, text, fmt, src)


def _npy(np, data: bytes, src):
    """The array of a ``.npy`` file's bytes: its header read first, and the array only
    if the file holds as many values as the header claims (a header of 128 bytes can
    claim terabytes)."""
    import io
    import tokenize
    from math import prod
    f = io.BytesIO(data)
    try:
        version = np.lib.format.read_magic(f)
        read = (np.lib.format.read_array_header_1_0 if version == (1, 0)
                else np.lib.format.read_array_header_2_0)
        shape, _, dtype = read(f)
        if prod(shape) * dtype.itemsize > len(data) - f.tell():
            raise ValueError(f"its header claims shape {shape} of {dtype}, more than the "
                             f"{len(data)} bytes of the file hold")
        f.seek(0)
        import warnings
        with warnings.catch_warnings():  # numpy's note on a header of Python 2's
            warnings.simplefilter("ignore", UserWarning)
            a = np.load(f, allow_pickle=False)
    except (ValueError, EOFError, OSError, SyntaxError, TypeError, tokenize.TokenError,
            MemoryError) as e:
        raise _bad(f"not a NumPy array file: {e}", src) from None
    if a.ndim != 2 or a.shape[1] != 3:
        raise _bad(f"expected an array of shape (N, 3), got {a.shape}", src)
    try:
        return np.asarray(a, dtype=float)
    except (TypeError, ValueError):
        raise _bad("the array does not hold numbers", src) from None


def _parse_text(np, text: str, fmt: str, src: str):
    """The points of a CSV or JSON text."""
    if fmt == "json":
        try:
            data = json.loads(text)
        except json.JSONDecodeError as e:
            raise _bad(f"malformed JSON: {e.msg}", src, e.lineno) from None
        if isinstance(data, dict) and "points" in data:  # as draw --format json writes it
            data = data["points"]
        if not isinstance(data, list):
            raise _bad("expected a list of points [[x, y, z], ...], or an object with "
                       '"points", as knotasp draw --format json writes it', src)
        rows = []
        for i, p in enumerate(data):
            if (not isinstance(p, list) or len(p) != 3
                    or not all(isinstance(c, (int, float)) and not isinstance(c, bool)
                               for c in p)):
                raise _bad(f"point {i}: expected [x, y, z] (three numbers), got "
                           f"{json.dumps(p)[:60]}", src)
            rows.append(p)
        return np.array(rows, dtype=float).reshape(-1, 3)
    rows = []
    header = True  # the first line that is not a comment may be a header
    for n, line in enumerate(text.splitlines(), start=1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        first, header = header, False
        cells = [c.strip() for c in line.replace(";", ",").replace("\t", ",").split(",")]
        if len(cells) == 1:
            cells = line.split()
        try:
            values = [float(c) for c in cells]
        except ValueError:
            if first:  # a header line such as x,y,z
                continue
            raise _bad(f"expected three numbers x,y,z, got {line[:60]!r}", src, n) from None
        if len(values) != 3:
            raise _bad(f"expected three numbers x,y,z, got {len(values)}", src, n)
        rows.append(values)
    return np.array(rows, dtype=float).reshape(-1, 3)


def candidate_pairs(np, a0, a1):
    """Pairs (i, j), i < j - 1, of segments whose bounding boxes share a grid cell."""
    n = len(a0)
    lo = np.minimum(a0, a1)
    hi = np.maximum(a0, a1)
    span = hi - lo
    cell = float(np.median(np.maximum(span[:, 0], span[:, 1])))
    extent = float((hi.max(axis=0) - lo.min(axis=0)).max())
    if cell <= 0:
        cell = extent or 1.0
    cell = max(cell, extent / 4096)  # at most 4096 cells a side
    origin = lo.min(axis=0)
    budget = 16 * n + 4096  # cells covered in all: a few per segment, as on a real rope
    while True:  # a few long segments among many short ones must not cover millions
        c0 = np.floor((lo - origin) / cell).astype(np.int64)
        c1 = np.floor((hi - origin) / cell).astype(np.int64)
        nx_ = c1[:, 0] - c0[:, 0] + 1
        ny_ = c1[:, 1] - c0[:, 1] + 1
        counts = nx_ * ny_
        if int(counts.sum()) <= budget or cell >= extent:
            break
        cell *= 2
    seg = np.repeat(np.arange(n), counts)
    first = np.repeat(np.cumsum(counts) - counts, counts)
    k = np.arange(len(seg)) - first
    cx = c0[seg, 0] + k % nx_[seg]
    cy = c0[seg, 1] + k // nx_[seg]
    key = cx * (1 << 32) + cy
    order = np.lexsort((seg, key))
    key, seg = key[order], seg[order]
    pairs = []
    d = 1
    while d < len(key):
        same = key[d:] == key[:-d]
        if not same.any():
            break
        pairs.append(np.stack([seg[:-d][same], seg[d:][same]], axis=1))
        d += 1
    if not pairs:
        return np.empty((0, 2), dtype=np.int64)
    p = np.concatenate(pairs)
    p = np.unique(p[p[:, 1] > p[:, 0] + 1], axis=0)
    return p


def _orientations(np, a0, a1, i, j):
    """For the segment pairs (i, j): on which side of segment i each end of j lies,
    and of segment j each end of i (twice the signed triangle areas)."""
    def orient(p0, p1, q):
        return ((p1[:, 0] - p0[:, 0]) * (q[:, 1] - p0[:, 1])
                - (p1[:, 1] - p0[:, 1]) * (q[:, 0] - p0[:, 0]))
    return (orient(a0[i], a1[i], a0[j]), orient(a0[i], a1[i], a1[j]),
            orient(a0[j], a1[j], a0[i]), orient(a0[j], a1[j], a1[i]))


def _proper(i, j, o1, o2, o3, o4):
    """The pairs that cross properly, with the fraction of each segment where."""
    proper = (o1 * o2 < 0) & (o3 * o4 < 0)
    o1, o2, o3, o4 = o1[proper], o2[proper], o3[proper], o4[proper]
    return i[proper], o3 / (o3 - o4), j[proper], o1 / (o1 - o2)


def plane_crossings(points):
    """The proper crossings of a polyline's projection to the xy-plane, as arrays
    ``(i, ti, j, tj)``: segment i at fraction ti crosses segment j at fraction tj
    (no check of the geometry: :func:`state_from_curve` does that)."""
    np = numpy_module()
    xy = np.asarray(points, dtype=float)[:, :2]
    a0, a1 = xy[:-1], xy[1:]
    pairs = candidate_pairs(np, a0, a1)
    if not len(pairs):
        empty = np.empty(0)
        return empty.astype(int), empty, empty.astype(int), empty
    i, j = pairs[:, 0], pairs[:, 1]
    return _proper(i, j, *_orientations(np, a0, a1, i, j))


def view_basis(np, direction):
    """Orthonormal ``(u, v, w)``, right-handed, with ``w`` along ``direction``: a point
    ``q`` is seen at ``(q.u, q.v)`` in the plane and at height ``q.w`` (larger is
    above).  For the direction z this is x, y, z itself."""
    w = np.asarray(direction, dtype=float)
    norm = float(np.linalg.norm(w)) if w.shape == (3,) and np.isfinite(w).all() else 0.0
    if norm == 0:
        raise KnotaspInputError("the direction to project along is three finite numbers, "
                                "not all zero, e.g. 0,0,1", kind="usage")
    w = w / norm
    if w[2] > 0.999999:
        return np.eye(3)
    helper = np.array([1.0, 0.0, 0.0]) if abs(w[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(helper, w)
    u /= np.linalg.norm(u)
    return np.stack([u, np.cross(w, u), w])


def state_from_curve(points, source: str | None = None, direction=(0, 0, 1)) -> State:
    """The crossing state of a rope given as an (N, 3) array of points from E_l to
    E_r (see the module's description), seen along ``direction`` (towards the viewer:
    the default z sees the xy-plane, larger z above); bad geometry raises
    :class:`KnotaspInputError` naming the point or segment.  Repeated points, and
    consecutive points one above the other in the view (a vertical step), are no
    segment of the projection: they are passed over, and the heights on either side
    are kept."""
    return read_curve(points, source, direction)[0]


def read_curve(points, source: str | None = None, direction=(0, 0, 1)
               ) -> tuple[State, list[float]]:
    """:func:`state_from_curve`, and where each passage of the state lies on the
    curve, in walk order: the index of the point it follows plus the fraction of the
    way to the next point (passage k of the state is at position k of the list)."""
    np = numpy_module()
    src = source or "<curve>"
    p = np.asarray(points, dtype=float)
    if p.ndim == 2 and p.shape[1] == 3 and tuple(direction) != (0, 0, 1) \
            and np.isfinite(p).all():
        p = p @ view_basis(np, direction).T
    if p.ndim != 2 or p.shape[1] != 3:
        raise _bad(f"expected points of three coordinates, got shape {p.shape}", src)
    if len(p) < 2:
        raise _bad(f"a rope needs at least 2 points, got {len(p)}", src)
    bad = ~np.isfinite(p).all(axis=1)
    if bad.any():
        raise _bad(f"point {int(np.argmax(bad))} has a NaN or infinite coordinate", src)
    huge = (np.abs(p) > 1e100).any(axis=1)
    if huge.any():
        raise _bad(f"point {int(np.argmax(huge))} has a coordinate beyond 1e100", src)
    xy = p[:, :2]
    scale = float(np.abs(xy).max()) or 1.0
    eps = 1e-9 * scale
    if len(p) > 2 and np.linalg.norm(p[0] - p[-1]) <= eps:
        raise _bad("the curve is closed (its first and last points coincide); a rope has "
                   "two ends", src)
    step = xy[1:] - xy[:-1]
    keep = np.flatnonzero(np.hypot(step[:, 0], step[:, 1]) > eps)  # segments of the view
    if len(keep) == 0:
        raise _bad("every point lies at one place in the view: the rope has no length "
                   "there", src)
    a0, a1 = xy[keep], xy[keep + 1]
    z0, z1 = p[keep, 2], p[keep + 1, 2]
    d = a1 - a0
    length = np.hypot(d[:, 0], d[:, 1])
    # adjacent segments fold back onto each other when they point in opposite
    # directions along one line
    cross_adj = d[:-1, 0] * d[1:, 1] - d[:-1, 1] * d[1:, 0]
    dot_adj = (d[:-1] * d[1:]).sum(axis=1)
    fold = (np.abs(cross_adj) <= 1e-12 * length[:-1] * length[1:]) & (dot_adj < 0)
    if fold.any():
        i = int(np.argmax(fold))
        raise _bad(f"segments {int(keep[i])} and {int(keep[i + 1])} overlap (the curve "
                   f"turns back on itself at point {int(keep[i]) + 1})", src)
    pairs = candidate_pairs(np, a0, a1)
    crossings = []
    if len(pairs):
        i, j = pairs[:, 0], pairs[:, 1]
        o1, o2, o3, o4 = _orientations(np, a0, a1, i, j)
        tol = 1e-12 * (length[i] * length[j])

        def on(p0, dd, ln, q, o):
            """q lies on the segment from p0 along dd (of length ln), up to rounding"""
            t = ((q - p0) * dd).sum(axis=1)
            return (np.abs(o) <= tol) & (t >= -eps * ln) & (t <= ln * ln + eps * ln)
        touch = (on(a0[i], d[i], length[i], a0[j], o1) | on(a0[i], d[i], length[i], a1[j], o2)
                 | on(a0[j], d[j], length[j], a0[i], o3) | on(a0[j], d[j], length[j], a1[i], o4))
        if touch.any():
            k = int(np.argmax(touch))
            raise _bad(f"segments {int(keep[i[k]])} and {int(keep[j[k]])} touch or overlap in "
                       "the xy-plane (tangent, collinear or through a point) instead of "
                       "crossing", src)
        i, ti, j, tj = _proper(i, j, o1, o2, o3, o4)
        zi = z0[i] + ti * (z1[i] - z0[i])
        zj = z0[j] + tj * (z1[j] - z0[j])
        zscale = max(float(np.abs(p[:, 2]).max()), scale)
        flat = np.abs(zi - zj) <= 1e-9 * zscale
        if flat.any():
            k = int(np.argmax(flat))
            raise _bad(f"segments {int(keep[i[k]])} and {int(keep[j[k]])} cross at equal "
                       f"heights (z = {float(zi[k]):g}): which one is above is not known", src)
        where = a0[i] + ti[:, None] * d[i]
        crossings = list(zip(i.tolist(), ti.tolist(), j.tolist(), tj.tolist(),
                             (zi > zj).tolist(), where.tolist()))
    # three strands through one point: two crossings at one place
    if len(crossings) > 1:
        pts = np.array([c[5] for c in crossings])
        order = np.lexsort((pts[:, 1], pts[:, 0]))
        near = np.abs(np.diff(pts[order], axis=0)).max(axis=1) <= 1e-9 * scale
        if near.any():
            k = order[int(np.argmax(near))]
            c = crossings[k]
            raise _bad(f"three strands cross at one point ({c[5][0]:g}, {c[5][1]:g}), on "
                       f"segment {int(keep[c[0]])} and others", src)
    passages = []
    for n, (si, ti_, sj, tj_, i_above, _) in enumerate(crossings):
        over, under = (si, sj) if i_above else (sj, si)
        o, u = d[over], d[under]
        knot_sign = 1 if o[0] * u[1] - o[1] * u[0] > 0 else -1
        sign = next(g for g, k in KNOT_SIGN.items() if k == knot_sign)
        passages.append((int(keep[si]) + ti_, n, sign, "a" if i_above else "b"))
        passages.append((int(keep[sj]) + tj_, n, sign, "b" if i_above else "a"))
    passages.sort()
    state = State(tuple(Passage(c + 1, g, layer) for _, c, g, layer in passages))
    return state.renumbered(), [float(where) for where, _, _, _ in passages]
