"""Make the figures of README.md and docs/ from the program itself.

    python docs/figures/make.py          # writes docs/figures/*.png and figures.json

figures.json records the drawn curve of every figure; tests/test_figures.py draws
them again and compares, so a change to the drawing fails the tests until this
script is run again.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent / "bench"))

import knotasp  # noqa: E402
from knotasp.layout import geometry  # noqa: E402
from knotasp.picture import draw_state, save  # noqa: E402


def figures():
    """name -> (state, drawing keywords, title)."""
    from network_bench import random_state
    overhand = knotasp.load("overhand")
    return {
        "overhand": (overhand.initial, {"fixed": overhand.fixed, "segments": True,
                                        "grasp": ["L_{3b,r}"]},
                     "the overhand knot (paper Fig. 7, S1), left end fixed, L_{3b,r} grasped"),
        "fig2": (knotasp.load("fig2").initial, {}, "the paper's Fig. 2 state"),
        "random12": (random_state(12, 3), {}, "a random 12-crossing state"),
    }


def record(state) -> dict:
    """What figures.json keeps of a drawing: its state and its curve (6 decimals)."""
    d = geometry(state).to_json()
    d["points"] = [[round(c, 6) for c in p] for p in d["points"]]
    return d


if __name__ == "__main__":
    data = {}
    for name, (state, kw, title) in figures().items():
        g = geometry(state)
        save(draw_state(g, title=title, **kw), HERE / f"{name}.png")
        data[name] = record(state)
    (HERE / "figures.json").write_text(json.dumps(data, indent=1) + "\n")
