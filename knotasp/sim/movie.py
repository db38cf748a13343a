"""Pictures of a simulated rope: a storyboard of the rope after each step, and a movie
of the whole run (matplotlib's animation; a GIF needs no codec).

The rope is seen from above, the table's plane.  It is drawn as a tube with a pale rim,
and at each crossing of its projection the higher strand's piece is drawn again on top,
so that the lower strand is seen to pass under it.  The hands are blue
discs, a fixed end a black square, and each frame names the step's operation.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

#: the rope's colour, its rim's, and the hands'
ROPE, RIM, HAND = "#c0401a", "#fbf7f0", "#1f5fbf"


def _wrapped(notation: str, width: int = 44) -> str:
    """A state's notation broken after a passage where it is too long for a panel."""
    lines, line = [], ""
    for token in notation.split("-"):
        if line and len(line) + len(token) + 1 > width:
            lines.append(line + "-")
            line = token
        else:
            line = f"{line}-{token}" if line else token
    return "\n".join(lines + [line])


def _bounds(curves) -> tuple[float, float, float, float]:
    pts = np.vstack([c[:, :2] for c in curves])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = 0.08 * float(max(hi - lo)) + 0.01
    return lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad


def _over_pieces(c) -> list[tuple[int, int]]:
    """The pieces of the rope that pass over another strand where the projection
    crosses itself, as index ranges of ``c``: the strand higher there."""
    from ..drawing.curve import plane_crossings
    i, ti, j, tj = plane_crossings(c)
    out = []
    for a, ta, b, tb in zip(i.tolist(), ti.tolist(), j.tolist(), tj.tolist()):
        za = c[a, 2] + ta * (c[a + 1, 2] - c[a, 2])
        zb = c[b, 2] + tb * (c[b + 1, 2] - c[b, 2])
        k = a if za > zb else b
        out.append((max(k - 1, 0), min(k + 3, len(c))))
    return out


def draw_rope(ax, curve, fixed=(), hands=(), title: str | None = None, width: float = 5.0,
              radius: float | None = None):
    """The rope ``curve`` (N x 3, metres) on ``ax``, seen from above: the whole rope,
    then, at each crossing of its projection, the piece of the higher strand again on
    top, each with a pale rim, so that the lower strand is seen to pass under it.
    (``radius`` is accepted for the callers' sake; the crossings are found, not
    guessed from heights.)"""
    c = np.asarray(curve, dtype=float)
    kw = dict(solid_capstyle="round", solid_joinstyle="round")
    ax.plot(c[:, 0], c[:, 1], color=RIM, lw=width + 3.5, zorder=2, **kw)
    ax.plot(c[:, 0], c[:, 1], color=ROPE, lw=width, zorder=3, **kw)
    for a, b in _over_pieces(c):
        ax.plot(c[a:b, 0], c[a:b, 1], color=RIM, lw=width + 3.5, zorder=4, **kw)
        ax.plot(c[a:b, 0], c[a:b, 1], color=ROPE, lw=width, zorder=5, **kw)
    for name, p in (("left", c[0]), ("right", c[-1])):
        if name in fixed:
            ax.plot(p[0], p[1], "s", color="black", ms=9, zorder=7)
        ax.annotate("E_l" if name == "left" else "E_r", (p[0], p[1]), textcoords="offset points",
                    xytext=(6, 6), fontsize=8, zorder=7)
    for h in hands:
        ax.plot(h[0], h[1], "o", color=HAND, ms=10, alpha=0.8, zorder=8)
    if title:
        ax.set_title(title, fontsize=9)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])


def storyboard(run, fixed=(), title: str | None = None, planned=None):
    """A figure: the settled rope at the start and after each step, with the step's
    operation, whether it was reached and the state read back, every panel showing the
    same part of the table, so that what moved is seen.  Where the run stopped before
    the plan's end, the states it did not reach follow as drawings (``planned``: the
    plan's states), each laid as close as it can to the rope before it."""
    import matplotlib.pyplot as plt
    curves = [run.initial_curve] + [s.curve for s in run.steps]
    rest = list(planned[len(curves):]) if planned is not None else []
    n = len(curves) + len(rest)
    cols = min(n, 4)
    rows = -(-n // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.4 * cols, 3.8 * rows), squeeze=False)
    for ax in axes.ravel()[n:]:
        ax.axis("off")
    drawn = _in_place(rest, curves[-1], fixed)
    view = _bounds(curves + [np.asarray(g.points) * [1.0, 1.0, 0.0] for g in drawn])
    for k, (ax, c) in enumerate(zip(axes.ravel(), curves)):
        if k == 0:
            label = f"S1, as drawn and settled\n{_wrapped(run.initial.notation())}"
        else:
            s = run.steps[k - 1]
            got = s.reached.notation() if s.reached is not None else "unreadable"
            then = ", replanned" if not s.ok and k < len(run.steps) else ""
            if s.refused:
                label = (f"S{k + 1}: {s.operation} not run (the model\nexecutes no motion "
                         f"of it){then}")
            else:
                label = (f"S{k + 1} after {s.operation}: "
                         f"{'reached' if s.ok else 'NOT reached'}{then}\n{_wrapped(got)}")
        draw_rope(ax, c, fixed, radius=run.params.radius)
        ax.set_title(label, fontsize=7)
        ax.set_xlim(*view[:2])
        ax.set_ylim(*view[2:])
    for k, (ax, g) in enumerate(zip(axes.ravel()[len(curves):n], drawn)):
        _draw_planned(ax, g, fixed, len(curves) + k + 1, view)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig


def _in_place(states, curve, fixed) -> list:
    """The drawings of the plan's states the rope did not reach, each laid as close as
    it can to the one before, the first to the rope ``curve``
    (:mod:`knotasp.drawing.align`)."""
    from ..drawing.align import near
    from ..drawing.layout import Geometry
    previous = Geometry(None, np.asarray(curve), {}, {}, 0.0)  # only its points count
    out = []
    for s in states:
        previous = near(s, previous, fixed)
        out.append(previous)
    return out


def _draw_planned(ax, g, fixed, number: int, view) -> None:
    from ..drawing.picture import draw_state
    draw_state(g, ax=ax, fixed=fixed, labels=False)
    ax.set_title(f"S{number}, as planned: not simulated\n{_wrapped(g.state.notation())}",
                 fontsize=7)
    ax.set_xlim(*view[:2])
    ax.set_ylim(*view[2:])


def movie(run, out: str, fixed=(), fps: int = 10, dpi: int = 80) -> None:
    """The run's frames (``simulate(..., frames=True)``) as a GIF or MP4 at ``out``."""
    import matplotlib.pyplot as plt
    from matplotlib import animation
    frames = run.frames
    fig, ax = plt.subplots(figsize=(5, 5))
    # one scale for the whole movie, the view following the rope
    half = max(max(b[1] - b[0], b[3] - b[2]) for b in (_bounds([f[2]]) for f in frames)) / 2

    def draw(i):
        t, op, curve, hands = frames[i]
        ax.clear()
        draw_rope(ax, curve, fixed, hands, title=f"{op}   t = {t:.1f} s",
                  radius=run.params.radius)
        x0, x1, y0, y1 = _bounds([curve])
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        ax.set_xlim(cx - half, cx + half)
        ax.set_ylim(cy - half, cy + half)
    anim = animation.FuncAnimation(fig, draw, frames=len(frames), interval=1000 / fps)
    writer = (animation.PillowWriter(fps=fps) if out.lower().endswith(".gif")
              else animation.FFMpegWriter(fps=fps))
    # written beside ``out`` and renamed once complete: never a partial movie
    target = Path(out)
    tmp = target.with_name(f".{target.name}.part{target.suffix}")
    try:
        anim.save(str(tmp), writer=writer, dpi=dpi)
        os.replace(tmp, target)
    finally:
        plt.close(fig)
        if tmp.exists():
            tmp.unlink()
