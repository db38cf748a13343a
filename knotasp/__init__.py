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

import importlib

#: where each public name lives; a name is imported when first used (PEP 562), so that
#: ``import knotasp`` is cheap and the command line starts fast
_LAZY = {
    "KnotaspError": ".errors", "KnotaspInputError": ".errors", "NoPlanError": ".errors",
    "Passage": ".model.state", "State": ".model.state",
    "parse": ".model.notation", "parse_state": ".model.notation",
    "faces": ".model.planarity", "infer_layers": ".model.planarity",
    "is_realizable": ".model.planarity",
    "describe": ".model.description",
    "KnotTask": ".model.knotfile", "load": ".model.knotfile", "loads": ".model.knotfile",
    "Task": ".model.task", "Limits": ".search.options", "Method": ".search.options",
    "Grasp": ".manipulation.plans", "Plan": ".manipulation.plans", "Step": ".manipulation.plans",
    "PlanResult": ".search.planner", "network": ".search.planner", "plan": ".search.planner",
    "solve": ".search.planner",
    "explain": ".explanation.optimality",
}


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'knotasp' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))


def draw(what, **kw):
    """A matplotlib figure of a state (a :class:`State` or notation; keywords as
    :func:`knotasp.drawing.picture.draw_state`: ``segments``, ``grasp``, ``fixed``) or of a
    :class:`Plan` (a storyboard, :func:`knotasp.drawing.picture.draw_plan`: ``fixed``).
    Needs the ``draw`` extra."""
    from .drawing.picture import draw_plan, draw_state
    from .manipulation.plans import Plan
    if isinstance(what, Plan):
        return draw_plan(what.states, what.steps, **kw)
    return draw_state(_parse(what) if isinstance(what, str) else what, **kw)


def geometry(state):
    """The rope of ``state`` as 3-D points (:class:`knotasp.drawing.layout.Geometry`): what
    :func:`draw` draws, and what ``knotasp from-curve`` reads back as ``state``."""
    from .drawing.layout import geometry as _geometry
    return _geometry(_parse(state) if isinstance(state, str) else state)


def identify(state):
    """The knot of ``state``'s closure (a :class:`knotasp.model.knot_names.Identification`:
    ``knot``, ``candidates``, ``invariants``), as ``knotasp identify`` prints it."""
    from .model.knot_names import identify as _identify
    return _identify(_parse(state) if isinstance(state, str) else state)



def _parse(text: str):
    from .model.notation import parse
    return parse(text)


#: the public API, documented in docs/api.md
__all__ = ["Grasp", "KnotTask", "KnotaspError", "KnotaspInputError", "Limits", "Method",
           "NoPlanError", "Passage", "Plan", "PlanResult", "State", "Step", "Task", "describe", "draw", "explain", "faces", "geometry",
           "identify", "infer_layers",
           "is_realizable", "load", "loads", "network", "parse", "parse_state", "plan",
           "solve"]
