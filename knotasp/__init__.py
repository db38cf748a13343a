"""knotasp: rope manipulation planning over qualitative crossing states.

The Python API, usable from a notebook::

    import knotasp
    s = knotasp.parse("E_l-C1+-C2+-C3+-C1+-C2+-C3+-E_r")   # layers inferred
    knotasp.describe(s)["faces"]
    task = knotasp.load("overhand")                        # a bundled knot file
    result = knotasp.solve(task, plans=3)                  # the 3 best, ranked
    best = result.plans[0]
    best.operations                 # ['RO_IV(C3)', 'RO_IV(C2)', 'RO_I(C1)']
    [str(g) for s in best.steps for g in s.grasps]   # ['T_c- of L_{3b,r}', ...]
    best.N_t, best.N_c, best.N_m, best.realizability # (3, 0, 1, 1.0)
    g = knotasp.network("fig2")                            # the networkx graph

Reference: docs/api.md.
"""

__version__ = "0.1.0"

from .describe import describe
from .explain import explain
from .errors import KnotaspError, KnotaspInputError, NoPlanError
from .knotfile import KnotTask, load, loads
from .notation import parse_state
from .planarity import faces, infer_layers, is_realizable
from .manipulation import Grasp, Plan, Step
from .planner import PlanResult, network, plan, solve
from .state import Passage, State


def draw(what, **kw):
    """A matplotlib figure of a state (a :class:`State` or notation; keywords as
    :func:`knotasp.picture.draw_state`: ``segments``, ``grasp``, ``fixed``) or of a
    :class:`Plan` (a storyboard, :func:`knotasp.picture.draw_plan`: ``fixed``).
    Needs the ``draw`` extra."""
    from .picture import draw_plan, draw_state
    if isinstance(what, Plan):
        return draw_plan(what.states, what.steps, **kw)
    return draw_state(parse(what) if isinstance(what, str) else what, **kw)


def geometry(state):
    """The rope of ``state`` as 3-D points (:class:`knotasp.layout.Geometry`): what
    :func:`draw` draws, and what ``knotasp from-curve`` reads back as ``state``."""
    from .layout import geometry as _geometry
    return _geometry(parse(state) if isinstance(state, str) else state)


def identify(state):
    """The knot of ``state``'s closure (a :class:`knotasp.knot_names.Identification`:
    ``knot``, ``candidates``, ``invariants``), as ``knotasp identify`` prints it."""
    from .knot_names import identify as _identify
    return _identify(parse(state) if isinstance(state, str) else state)


def parse(text: str) -> State:
    """Parse notation and complete the layers by planarity (checked)."""
    return infer_layers(parse_state(text))


#: the public API, documented in docs/api.md
__all__ = ["Grasp", "KnotTask", "KnotaspError", "KnotaspInputError", "NoPlanError", "Passage",
           "Plan", "PlanResult", "State", "Step", "describe", "draw", "explain", "faces", "geometry",
           "identify", "infer_layers",
           "is_realizable", "load", "loads", "network", "parse", "parse_state", "plan",
           "solve"]
