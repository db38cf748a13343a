"""What ``knotasp show`` tells about one state: notation, segments, faces."""

from __future__ import annotations

from .closure import closing_path
from .planarity import end_faces, faces
from .state import State


def describe(state: State) -> dict:
    """A JSON-ready description of a realizable, layered state."""
    fs = faces(state)
    names = state.segments()
    ends = end_faces(state, fs)
    over = closing_path(state)
    return {
        "notation": state.notation(),
        "canonical": state.canonical().notation(),
        "crossings": state.n,
        "segments": names,
        "faces": [
            {"id": f"F{i + 1}",
             "segments": [names[s.segment] for s in f],
             "sides": [{"segment": names[s.segment], "forward": s.forward} for s in f]}
            for i, f in enumerate(fs)],
        "ends": {e: f"F{i + 1}" for e, i in ends.items()},
        # how knotasp closes the rope into a knot (knotasp/model/closure.py): by an arc in
        # the face of both ends, or by one above the whole rope, over these segments
        "closure": "arc" if not over else "over",
        "closure_over": [names[k] for k, _ in over],
    }


def render_text(d: dict, title: str | None = None) -> str:
    """The human-readable form of :func:`describe`'s dict."""
    lines = []
    if title:
        lines.append(title)
    lines.append(f"  state      {d['notation']}")
    lines.append(f"  canonical  {d['canonical']}")
    lines.append(f"  crossings  {d['crossings']}")
    lines.append(f"  segments   {' '.join(d['segments'])}")
    n_faces = len(d["faces"])
    lines.append(f"  faces      {n_faces} (V - E + F = {d['crossings'] + 2} - "
                 f"{2 * d['crossings'] + 1} + {n_faces} = 2)")
    for f in d["faces"]:
        here = [e for e, fid in d["ends"].items() if fid == f["id"]]
        bound = " ".join(s["segment"] + ("" if s["forward"] else "'") for s in f["sides"])
        lines.append(f"    {f['id']:<4} {bound}" + (f"   <- {', '.join(here)}" if here else ""))
    lines.append("  ends       " + ", ".join(f"{e} in {fid}" for e, fid in d["ends"].items()))
    if d["ends"]:
        k = len(d["closure_over"])
        lines.append("  closure    " + (
            f"by an arc in {d['ends']['E_l']}, the face of both ends (no crossing added)"
            if d["closure"] == "arc" else
            f"by an arc above the whole rope from {d['ends']['E_r']} (E_r) to "
            f"{d['ends']['E_l']} (E_l), over {', '.join(d['closure_over'])} "
            f"({k} crossing{'s' if k > 1 else ''} added)"))
    return "\n".join(lines)
