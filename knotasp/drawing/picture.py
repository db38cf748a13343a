"""Pictures of states with matplotlib: the rope of :mod:`knotasp.drawing.layout` drawn as in
the paper's figures, the under strand broken at each crossing."""

from __future__ import annotations

import os

from ..errors import KnotaspInputError
from ..model.state import State
from ..output import atomic_write
from . import DPI
from .layout import Geometry, geometry

ROPE = "#1f2a44"
HIGHLIGHT = "#d95f02"


def _plt():
    try:
        import matplotlib
        matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt
    except ImportError:
        raise KnotaspInputError("drawing needs matplotlib: pip install 'knotasp[draw]'",
                                kind="missing-extra") from None
    return plt


def draw_state(state: State | Geometry, *, ax=None, segments: bool = False,
               grasp=(), fixed=(), title: str | None = None, labels: bool = True,
               lw: float = 2.6, frame=None):
    """Draw a state (or its :class:`Geometry`) on ``ax`` (a new figure if None);
    returns the figure.  ``segments`` labels every segment ``L_{x,y}``; ``grasp``
    names segments to highlight; ``fixed`` the ends held by a fixture; ``frame``, the
    ``(low, high)`` corners of the view (default: the drawing's own, padded)."""
    plt = _plt()
    import numpy as np
    g = state if isinstance(state, Geometry) else geometry(state)
    s = g.state
    panel = ax is not None   # a panel of a larger figure (a storyboard's)
    if ax is None:
        side = 4.0 + 0.3 * max(0, s.n - 4)   # more crossings, a larger picture
        fig, ax = plt.subplots(figsize=(side, side))
    else:
        fig = ax.figure
    pts = g.points
    xy = pts[:, :2]
    span = float(max(xy.max(axis=0) - xy.min(axis=0))) or 1.0
    ax.plot(xy[:, 0], xy[:, 1], color=ROPE, lw=lw, solid_capstyle="round", zorder=2)
    names = s.segments()
    hl = {names.index(x) for x in grasp if x in names}
    for k, (a, b) in g.segments.items():
        if k in hl and b >= a:
            ax.plot(xy[a:b + 1, 0], xy[a:b + 1, 1], color=HIGHLIGHT, lw=lw * 2.2,
                    alpha=0.8, zorder=1)
    # the over strand at each crossing: a white halo breaks the under strand
    # (each run of over points drawn as one line: pieces drawn one by one leave seams
    # between them where the halo crosses a strand beside it)
    over = pts[:, 2] > 0.5
    i = 0
    while i < len(pts) - 1:
        if not (over[i] and over[i + 1]):
            i += 1
            continue
        j = i + 1
        while j + 1 < len(pts) and over[j + 1]:
            j += 1
        seg = xy[i:j + 1]
        ax.plot(seg[:, 0], seg[:, 1], color="white", lw=lw * 3.2, zorder=3,
                solid_capstyle="butt", solid_joinstyle="round")
        ax.plot(seg[:, 0], seg[:, 1], color=ROPE, lw=lw, zorder=4,
                solid_capstyle="round", solid_joinstyle="round")
        i = j
    pad = 0.08 * span
    view = (np.asarray(frame[0], float), np.asarray(frame[1], float)) if frame is not None \
        else (xy.min(axis=0) - pad, xy.max(axis=0) + pad)
    if labels:
        sign = {p.crossing: p.sign for p in s.passages}
        # a label's distance from its point is a share of the picture; in a panel (a
        # storyboard's) at least a length in points: there the text is large against
        # the rope, and a share alone puts it on the strands
        step, size = 0.045 * span, 9.0
        if panel:
            unit = _points_per_unit(ax, *(view[1] - view[0]))
            # where crossings lie close together on the page, the labels are smaller
            cs = np.array(list(g.crossings.values()), float).reshape(-1, 2)
            gaps = np.linalg.norm(cs[:, None, :] - cs[None, :, :], axis=2)
            if (gaps > 1e-9).any():
                room = float(gaps[gaps > 1e-9].min()) * unit
                size = float(np.clip(room * LABEL_ROOM, LABEL_LEAST, 9.0))
            step = max(step, LABEL_POINTS * size / 9.0 / unit)

        def extent(text):   # a label's half width and height, in the drawing's units
            return (None if not panel else
                    (0.3 * size * len(text) / unit, 0.5 * size / unit))
        place = _LabelPlacer(np, xy, list(g.crossings.values()), step,
                             (view[0] + 0.5 * step, view[1] - 0.5 * step))
        for c, (x, y) in sorted(g.crossings.items()):
            # off the strands: a little farther than the placer's step (no white ground:
            # in a small picture it would cut a strand, which reads as a crossing)
            text = f"C{c}{sign[c]}"
            ax.annotate(text, place((x, y), far=1.35, half=extent(text)), fontsize=size,
                        color="#444", ha="center", va="center", zorder=5)
        gap = float(np.linalg.norm(xy[0] - xy[-1]))  # the ends may lie side by side
        for end, p, inward in (("E_l", xy[0], xy[1]), ("E_r", xy[-1], xy[-2])):
            side = "left" if end == "E_l" else "right"
            ax.plot(*p, "o", color=ROPE, ms=5, zorder=5)
            if side in fixed:
                # the fixture holds the end from beyond its tip, along the rope's
                # direction there, and no larger than the gap to the other end
                out = p - inward
                out = out / (np.linalg.norm(out) or 1.0)
                half = min(0.04 * span, 0.3 * gap) if gap > 0 else 0.04 * span
                centre = p + out * half * 1.1
                ax.add_patch(plt.Rectangle((centre[0] - half, centre[1] - half),
                                           2 * half, 2 * half, hatch="////",
                                           fill=False, color="#666", zorder=5))
                place.taken.append(np.asarray(centre, float))
            ax.annotate(end, place(p, far=1.3, half=extent(end)), fontsize=size,
                        color="#222", ha="center",
                        va="center", zorder=5)
    if segments:
        centre = xy.mean(axis=0)
        inside = (xy.min(axis=0) - 0.04 * span, xy.max(axis=0) + 0.04 * span)
        taken = list(place.taken) if labels else [np.asarray(c, float)
                                                  for c in g.crossings.values()]
        for k, (a, b) in g.segments.items():
            if b < a:
                continue
            # of a few places beside the segment (at a third, half and two thirds of
            # it, on either side), the one farthest from the crossing labels, the
            # other segment labels and the rope
            best, score = None, -1e9
            for frac in (0.5, 0.35, 0.65, 0.2, 0.8, 0.1, 0.9):
                i = a + int(round(frac * (b - a)))
                mid = xy[i]
                tangent = xy[min(i + 1, len(xy) - 1)] - xy[max(i - 1, 0)]
                normal = np.array([-tangent[1], tangent[0]])
                normal /= np.linalg.norm(normal) or 1.0
                if normal @ (mid - centre) < 0:  # outside the curve's bend first
                    normal = -normal
                for side, off in ((1.0, 0.075), (-1.0, 0.075), (1.0, 0.11), (-1.0, 0.11)):
                    q = mid + side * off * span * normal
                    if off > 0.1 and not (np.all(q > inside[0]) and np.all(q < inside[1])):
                        continue   # the farther places only within the picture's frame
                    d_rope = float(np.min(np.linalg.norm(place.rope - q, axis=1))) \
                        if labels else 0.06 * span
                    # labels are wider than tall: apart when either gap is enough
                    d_taken = min((max(abs(float(t[0] - q[0])) / 2.4,
                                       abs(float(t[1] - q[1]))) for t in taken),
                                  default=span)
                    sc = min(d_taken, 1.5 * d_rope) - (0.0 if side > 0 else 1e-6) \
                        - (0.0 if off < 0.1 else 0.01 * span)   # the nearer first
                    if d_taken < 0.05 * span:  # it would cover a label placed before
                        sc -= span
                    if sc > score + 1e-9:
                        best, score = q, sc
            taken.append(best)
            ax.annotate(f"${names[k]}$", best, fontsize=8,
                        color=HIGHLIGHT if k in hl else "#1b7837", ha="center",
                        va="center", zorder=6,
                        bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none",
                              "alpha": 0.8})
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_xlim(view[0][0], view[1][0])
    ax.set_ylim(view[0][1], view[1][1])
    if title:
        ax.set_title(title, fontsize=9)
    return fig


#: how far (in points) a crossing's or an end's label in a panel is placed from its
#: point, at the least: a 9-point label such as ``C3+`` then clears both strands of a
#: crossing
LABEL_POINTS = 11.0
#: a panel's label size, in points, is at most this share of the least distance
#: between two of its crossings on the page (between LABEL_LEAST and 9 points)
LABEL_ROOM, LABEL_LEAST = 0.4, 5.5


def _points_per_unit(ax, width: float, height: float) -> float:
    """Points per unit of the drawing's coordinates on ``ax``, for a drawing of that
    width and height drawn with an equal aspect (the smaller of the two scales)."""
    fig, box = ax.figure, ax.get_position()
    w = box.width * fig.get_figwidth() * 72
    h = box.height * fig.get_figheight() * 72
    return max(1e-9, min(w / max(width, 1e-9), h / max(height, 1e-9)))


class _LabelPlacer:
    """Where to put a label next to a point: of the eight places around it (the four
    diagonals, then the four sides), the one farthest from the rope, the crossings
    and the labels placed so far."""

    def __init__(self, np, rope, crossings, step: float, frame=None):
        self.np = np
        self.rope = rope[:: max(1, len(rope) // 600)]
        self.taken = [np.asarray(c, float) for c in crossings]
        self.step = step
        #: ``(low, high)`` corners of the picture: a place outside it is taken last
        #: (a label there would not be drawn)
        self.frame = frame

    def __call__(self, point, far: float = 1.0, half=None):
        """``half``: the label's half width and half height, when known; the rope's
        distance is then to the label's box, not to its centre."""
        np = self.np
        p = np.asarray(point, float)
        r = self.step * far
        dirs = [(1, 1), (-1, 1), (1, -1), (-1, -1), (1.4, 0), (-1.4, 0), (0, 1.4), (0, -1.4)]
        best, score = None, -1.0
        for dx, dy in dirs:
            q = p + r * np.array([dx, dy])
            if half is None:
                near_rope = float(np.min(np.linalg.norm(self.rope - q, axis=1)))
            else:   # to the box, and half a step more: a box's distance is the smaller
                out = np.maximum(np.abs(self.rope - q) - np.asarray(half), 0.0)
                near_rope = float(np.min(np.linalg.norm(out, axis=1))) + 0.5 * self.step
            others = [float(np.linalg.norm(t - q)) for t in self.taken
                      if float(np.linalg.norm(t - p)) > 1e-9]
            s = min([near_rope * 2, *others]) if others else near_rope * 2
            if self.frame is not None and not (np.all(q >= self.frame[0]) and
                                               np.all(q <= self.frame[1])):
                s -= 1e6
            if s > score + 1e-9:
                best, score = q, s
        self.taken.append(best)
        return tuple(best)


def save(fig, out, fmt: str | None = None, dpi: int = DPI) -> None:
    """Write ``fig`` to ``out`` (a path, or a binary stream with ``fmt``), with no
    date or random ids in the file, so that the same drawing gives the same bytes.
    A path is written whole or not at all (:func:`knotasp.output.atomic_write`)."""
    plt = _plt()
    suffix = fmt or str(out).rsplit(".", 1)[-1].lower()
    meta = {"svg": {"Date": None}, "pdf": {"CreationDate": None, "ModDate": None},
            "png": {}}.get(suffix, {})
    def write(target):
        with plt.rc_context({"svg.hashsalt": "knotasp", "svg.fonttype": "none"}):
            fig.savefig(target, format=suffix, metadata=meta, bbox_inches="tight", dpi=dpi)
    try:
        if isinstance(out, (str, os.PathLike)):
            with atomic_write(out, binary=True) as f:  # complete, or not there
                write(f)
        else:
            write(out)
    finally:
        plt.close(fig)


def svg(state: State, **kw) -> str:
    """The drawing of ``state`` as SVG text."""
    import io
    buf = io.BytesIO()
    save(draw_state(state, **kw), buf, "svg")
    return buf.getvalue().decode()


#: colours of the kinds of operation, in network drawings
KIND_COLOUR = {"raveling": "#c0392b", "arranging": "#2471a3", "crossing": "#1e8449"}
#: colours of a grasp in a storyboard: a new grasp, and one carried over
NEW_GRASP, KEPT_GRASP = "#d95f02", "#7570b3"


def _motion_mark(ax, g: Geometry, segment: str, motion: str, colour: str):
    """The unit motion of a grasped segment: an arrow for a translation (T_c along
    the rope from E_l towards E_r or against it, T_p towards the rest of the rope or
    away from it), a turning arrow for a rotation (R_c about the rope's axis, R_p
    about a perpendicular one; + is the left-hand helix, counter-clockwise here)."""
    import numpy as np
    names = g.state.segments()
    if segment not in names or not motion:
        return
    a, b = g.segments[names.index(segment)]
    xy = g.points[:, :2]
    if b < a:
        return
    i = (a + b) // 2
    mid = xy[i]
    t = xy[min(i + 1, len(xy) - 1)] - xy[max(i - 1, 0)]
    t = t / (np.linalg.norm(t) or 1.0)
    n = np.array([-t[1], t[0]])
    centre = xy.mean(axis=0)
    if n @ (centre - mid) < 0:
        n = -n
    span = float(max(xy.max(axis=0) - xy.min(axis=0))) or 1.0
    kind, sign = motion[:3], motion[3:]
    if kind in ("T_c", "T_p"):
        d = (t if kind == "T_c" else n) * (1 if sign == "+" else -1)
        start = mid - 0.02 * span * d if kind == "T_c" else mid
        ax.annotate("", xy=start + 0.18 * span * d, xytext=start,
                    arrowprops={"arrowstyle": "-|>", "color": colour, "lw": 1.8},
                    zorder=7)
    else:
        ax.annotate("↺" if sign == "+" else "↻", mid - 0.09 * span * n, color=colour,
                    fontsize=15, ha="center", va="center", zorder=7)
    ax.annotate(motion, mid - 0.17 * span * n, color=colour, fontsize=8, ha="center",
                va="center", zorder=7)


def draw_plan(states, steps, *, fixed=(), columns: int = 4, title: str | None = None):
    """A storyboard of a plan, in the style of the paper's Fig. 7: one panel per
    state, the operation of each step over the next panel, and in each panel the
    segments grasped for the step that follows, with their unit motions (a new grasp
    and a grasp carried over in two colours).  ``steps`` are :class:`Step` objects or
    the steps of the JSON of ``knotasp solve``.  Each state is drawn as close as it can
    lie to the one before (:mod:`.align`), and every panel shows the same part of the
    table, so that the ends and the fixture stay in place and what moved is seen."""
    import numpy as np
    from .align import in_place
    plt = _plt()
    geoms = in_place(states, fixed)
    n = len(states)
    cols = min(columns, n)
    rows = -(-n // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 3.4 * rows), squeeze=False)
    for ax in axes.flat:
        ax.axis("off")
    xy = np.vstack([np.asarray(g.points)[:, :2] for g in geoms])
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    pad = 0.08 * float(max(hi - lo) or 1.0)
    view = (lo - pad, hi + pad)   # one view of the table for every panel
    for i, s in enumerate(states):
        ax = axes.flat[i]
        grasps = _grasps_of(steps[i]) if i < len(steps) else []
        g = geoms[i]
        draw_state(g, ax=ax, fixed=fixed, labels=True, frame=view)
        for segment, motion, new in grasps:
            colour = NEW_GRASP if new else KEPT_GRASP
            names = g.state.segments()
            if segment in names:
                a, b = g.segments[names.index(segment)]
                xy = g.points[:, :2]
                ax.plot(xy[a:b + 1, 0], xy[a:b + 1, 1], color=colour, lw=6, alpha=0.75,
                        zorder=1, solid_capstyle="round", ls="-" if new else (0, (2, 1)))
            _motion_mark(ax, g, segment, motion, colour)
        head = f"S{i + 1}"
        if i > 0:
            prev = steps[i - 1]
            op = prev.operation if hasattr(prev, "operation") else prev.get("operation")
            head = f"{op} →  {head}"
        if grasps:
            head += "\n" + ", ".join((f"{m} of {sg}" if m else f"hold {sg}")
                                     + (" (new)" if new else "") for sg, m, new in grasps)
        ax.set_title(head, fontsize=8)
    kinds = {new for step in steps for _, _, new in _grasps_of(step)}
    if kinds:  # a legend for the two colours, below the panels
        handles = [plt.Line2D([], [], color=NEW_GRASP, lw=5, alpha=0.75,
                              label="a new grasp (N_c counts it)")] if True in kinds else []
        if False in kinds:
            handles.append(plt.Line2D([], [], color=KEPT_GRASP, lw=5, alpha=0.75,
                                      ls=(0, (2, 1)), label="a grasp carried over"))
        fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8,
                   frameon=False)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0.06 if kinds else 0, 1, 1))
    return fig


def _grasps_of(step) -> list[tuple]:
    """A step's grasps as ``(segment, motion, new)``: from a :class:`Step`, or from a
    step of the JSON of ``knotasp solve``."""
    if hasattr(step, "grasps"):
        return [(gr.segment, gr.motion, gr.new) for gr in step.grasps]
    return [(gr["segment"], gr.get("motion"), gr.get("new", False))
            for gr in step.get("grasps") or []]


#: past this many states a network's picture is dense, and the CLI says so
DENSE_NETWORK = 100


def draw_network(g, *, pictures: int = 40, title: str | None = None):
    """The state transition network (``knotasp.network``) in the style of the
    paper's Fig. 6: states in rows by their number of crossings, transitions
    coloured by kind and labelled by type.  A network of at most ``pictures`` states
    shows each state's drawing; a larger one shows the state numbers."""
    plt = _plt()
    import numpy as np
    rows: dict = {}
    for v, n in g.nodes(data="crossings"):
        rows.setdefault(n, []).append(v)
    levels = sorted(rows, reverse=True)
    small = g.number_of_nodes() <= pictures
    # a row of many states is folded into lines of at most ``per_line``, so that a
    # large network is drawn about as wide as it is tall, not as a strip
    import math
    per_line = max(8, math.ceil(2 * math.sqrt(g.number_of_nodes())))
    width = min(per_line, max(len(vs) for vs in rows.values()))
    lines = {n: math.ceil(len(rows[n]) / per_line) for n in levels}
    cell = 1.6 if small else 0.6
    height = sum(lines.values())
    fig, ax = plt.subplots(figsize=(max(4.0, cell * width + 1),
                                    max(3.0, cell * 1.25 * height + 0.5)))
    pos = {}
    level_y = {}
    line_y = 0.0  # the height of the next line of states
    for n in levels:
        vs = rows[n]
        level_y[n] = line_y - 1.25 * (lines[n] - 1) / 2
        for start in range(0, len(vs), per_line):
            line = vs[start:start + per_line]
            for j, v in enumerate(line):
                pos[v] = np.array(((j - (len(line) - 1) / 2) * 1.0, line_y))
            line_y -= 1.25
    drawn = set()
    for u, v, d in g.edges(data=True):
        if u == v or (u, v) in drawn:
            continue
        drawn.add((u, v))
        colour = KIND_COLOUR.get(d["kind"], "#555")
        both = g.has_edge(v, u)
        if both:
            drawn.add((v, u))
        ax.annotate("", xy=pos[v], xytext=pos[u], zorder=1,
                    arrowprops={"arrowstyle": "<|-|>" if both else "-|>", "color": colour,
                                "lw": 1.0, "shrinkA": 18 if small else 6,
                                "shrinkB": 18 if small else 6})
        mid = (pos[u] + pos[v]) / 2
        ax.text(*mid, d["type"], fontsize=6, color=colour, ha="center", va="center",
                bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none"}, zorder=2)
    for v in g.nodes:
        x, y = pos[v]
        if small:
            inset = ax.inset_axes([x - 0.38, y - 0.38, 0.76, 0.76], transform=ax.transData)
            draw_state(g.nodes[v]["state"], ax=inset, labels=False, lw=1.3)
            inset.set_title(f"S{v + 1}", fontsize=7, pad=1)
        else:
            ax.text(x, y, f"S{v + 1}", fontsize=6, ha="center", va="center",
                    bbox={"boxstyle": "round,pad=0.2", "fc": "#f4f4f4", "ec": "#999"})
    for n in levels:
        ax.text(-width / 2 - 0.6, level_y[n], f"{n} crossing{'s' if n != 1 else ''}",
                fontsize=8, ha="right", va="center")
    xs = [p[0] for p in pos.values()]
    ax.set_xlim(min(xs) - 1.6, max(xs) + 0.6)
    ax.set_ylim(line_y + 1.25 - 0.6, 0.6)
    ax.set_aspect("equal")
    ax.axis("off")
    handles = [plt.Line2D([], [], color=c, label=k) for k, c in KIND_COLOUR.items()
               if any(d["kind"] == k for _, _, d in g.edges(data=True))]
    if handles:
        ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0),
                  frameon=False)
    if title:
        ax.set_title(title, fontsize=9)
    return fig
