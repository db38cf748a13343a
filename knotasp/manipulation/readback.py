"""A model of the planning encodings read back: the state at every step, the
operation done at every step, and (into a :class:`GraspModel`) the grasps.  The
shown atoms are those of plan/show.lp."""

from __future__ import annotations

from ..model.state import Passage, State
from .plans import GraspModel


def read_states(symbols, horizon: int, grasps: GraspModel | None = None
                 ) -> tuple[list[State], dict[int, str]]:
    """The state at every step, and the operation term done at every step; the
    grasp atoms go into ``grasps``."""
    walks: dict[int, dict[int, tuple[int, str]]] = {t: {} for t in range(horizon + 1)}
    signs: dict[tuple[int, int], str] = {}
    done: dict[int, str] = {}
    for sym in symbols:
        a = sym.arguments
        if sym.name == "at":
            walks[a[0].number][a[1].number] = (a[2].number, a[3].name)
        elif sym.name == "sign":
            signs[(a[0].number, a[1].number)] = a[2].string
        elif sym.name == "do":
            done[a[0].number] = str(a[1])
        elif grasps is not None:
            grasps.add(sym)
    states = [State(tuple(Passage(c, signs[(t, c)], lay) for _, (c, lay) in sorted(w.items())))
              for t, w in sorted(walks.items())]
    return states, done
