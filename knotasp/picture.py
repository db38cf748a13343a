"""Pictures of states with matplotlib: the rope of :mod:`knotasp.layout` drawn as in
the paper's figures, the under strand broken at each crossing."""

from __future__ import annotations

from .errors import KnotaspInputError
from .layout import Geometry, geometry
from .state import State

ROPE = "#1f2a44"
HIGHLIGHT = "#d95f02"


def _plt():
    try:
        import matplotlib
        matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt
    except ImportError:  # pragma: no cover - the test extra installs it
        raise KnotaspInputError("drawing needs matplotlib: pip install 'knotasp[draw]'",
                                kind="missing-extra") from None
    return plt


def draw_state(state: State | Geometry, *, ax=None, segments: bool = False,
               grasp=(), fixed=(), title: str | None = None, labels: bool = True):
    """Draw a state (or its :class:`Geometry`) on ``ax`` (a new figure if None);
    returns the figure.  ``segments`` labels every segment ``L_{x,y}``; ``grasp``
    names segments to highlight; ``fixed`` the ends held by a fixture."""
    plt = _plt()
    import numpy as np
    g = state if isinstance(state, Geometry) else geometry(state)
    s = g.state
    if ax is None:
        fig, ax = plt.subplots(figsize=(4, 4))
    else:
        fig = ax.figure
    pts = g.points
    xy = pts[:, :2]
    span = float(max(xy.max(axis=0) - xy.min(axis=0))) or 1.0
    lw = 2.6
    ax.plot(xy[:, 0], xy[:, 1], color=ROPE, lw=lw, solid_capstyle="round", zorder=2)
    names = s.segments()
    hl = {names.index(x) for x in grasp if x in names}
    for k, (a, b) in g.segments.items():
        if k in hl and b >= a:
            ax.plot(xy[a:b + 1, 0], xy[a:b + 1, 1], color=HIGHLIGHT, lw=lw * 2.2,
                    alpha=0.8, zorder=1)
    # the over strand at each crossing: a white halo breaks the under strand
    over = pts[:, 2] > 0.5
    for i in range(len(pts) - 1):
        if over[i] and over[i + 1]:
            seg = xy[i:i + 2]
            ax.plot(seg[:, 0], seg[:, 1], color="white", lw=lw * 3.2, zorder=3,
                    solid_capstyle="butt")
            ax.plot(seg[:, 0], seg[:, 1], color=ROPE, lw=lw, zorder=4,
                    solid_capstyle="round")
    if labels:
        sign = {p.crossing: p.sign for p in s.passages}
        for c, (x, y) in g.crossings.items():
            ax.annotate(f"C{c}{sign[c]}", (x, y), xytext=(7, 7), textcoords="offset points",
                        fontsize=9, color="#444", zorder=5)
        for end, p in (("E_l", xy[0]), ("E_r", xy[-1])):
            side = "left" if end == "E_l" else "right"
            ax.plot(*p, "o", color=ROPE, ms=5, zorder=5)
            if side in fixed:
                ax.add_patch(plt.Rectangle((p[0] - 0.04 * span, p[1] - 0.04 * span),
                                           0.08 * span, 0.08 * span, hatch="////",
                                           fill=False, color="#666", zorder=5))
            ax.annotate(end, p, xytext=(-14, -14), textcoords="offset points", fontsize=9,
                        color="#222", zorder=5)
    if segments:
        centre = xy.mean(axis=0)
        for k, (a, b) in g.segments.items():
            if b < a:
                continue
            i = (a + b) // 2
            mid = xy[i]
            tangent = xy[min(i + 1, len(xy) - 1)] - xy[max(i - 1, 0)]
            normal = np.array([-tangent[1], tangent[0]])
            normal /= np.linalg.norm(normal) or 1.0
            if normal @ (mid - centre) < 0:  # the label outside the curve's bend
                normal = -normal
            ax.annotate(f"${names[k]}$", mid + 0.06 * span * normal, fontsize=8,
                        color=HIGHLIGHT if k in hl else "#1b7837", ha="center",
                        va="center", zorder=6,
                        bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none",
                              "alpha": 0.8})
    ax.set_aspect("equal")
    ax.axis("off")
    pad = 0.08 * span
    ax.set_xlim(xy[:, 0].min() - pad, xy[:, 0].max() + pad)
    ax.set_ylim(xy[:, 1].min() - pad, xy[:, 1].max() + pad)
    if title:
        ax.set_title(title, fontsize=9)
    return fig


def save(fig, out, fmt: str | None = None) -> None:
    """Write ``fig`` to ``out`` (a path, or a binary stream with ``fmt``), with no
    date or random ids in the file, so that the same drawing gives the same bytes."""
    plt = _plt()
    suffix = fmt or str(out).rsplit(".", 1)[-1].lower()
    meta = {"svg": {"Date": None}, "pdf": {"CreationDate": None, "ModDate": None},
            "png": {}}.get(suffix, {})
    with plt.rc_context({"svg.hashsalt": "knotasp", "svg.fonttype": "none"}):
        fig.savefig(out, format=suffix, metadata=meta, bbox_inches="tight")
    plt.close(fig)


def svg(state: State, **kw) -> str:
    """The drawing of ``state`` as SVG text."""
    import io
    buf = io.BytesIO()
    save(draw_state(state, **kw), buf, "svg")
    return buf.getvalue().decode()
